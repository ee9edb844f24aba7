// SPDX-License-Identifier: GPL-3.0-or-later
#include "TrainingPanel.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSaveFile>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QStandardPaths>
#include <QVBoxLayout>
#include <cmath>

#include "SettingEditors.h"
#include "io/ConfigJson.h"
#include "sim/Environment.h"
#include "sim/Presets.h"
#include "sim/SettingsSchema.h"

namespace oceanrl::ui {
namespace {

constexpr char kUserPrefix[] = "user:";  // item data of a user's preset in the selector

QString duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return QStringLiteral("–");
  const qint64 s = static_cast<qint64>(std::llround(seconds));
  if (s >= 3600) return QStringLiteral("%1 h %2 min").arg(s / 3600).arg((s % 3600) / 60);
  if (s >= 60) return QStringLiteral("%1 min %2 s").arg(s / 60).arg(s % 60);
  return QStringLiteral("%1 s").arg(s);
}

QString compact(double v) {
  if (v >= 1e6) return QStringLiteral("%1 M").arg(v / 1e6, 0, 'f', 2);
  if (v >= 1e4) return QStringLiteral("%1 k").arg(v / 1e3, 0, 'f', 1);
  return QString::number(v, 'f', 0);
}

// What the panel shows: everything but the data settings, which the window chooses.
bool inPanel(const SettingDescriptor& d) { return d.group != SettingGroup::Data; }

// The settings besides the mission that the time-optimal plan and the obstacles drawn
// depend on (ui/BaselinePlanner.h samePlan).
bool changesThePlan(const std::string& path) {
  return path == "vehicle.vmax_mps" || path == "vehicle.dt_s" || path == "environment.coast" ||
         path == "environment.clearance_m" || path == "environment.no_go" ||
         path == "environment.bathymetry" || path == "environment.bottom_clearance_m";
}
// What a preset file holds: the panel's settings but the mission.
bool inPresetFile(const SettingDescriptor& d) {
  return inPanel(d) && d.group != SettingGroup::Mission;
}

QString builtinTitle(const std::string& name) {
  QString t = QString::fromStdString(name);
  if (!t.isEmpty()) t[0] = t[0].toUpper();
  return t;
}

}  // namespace

TrainingPanel::TrainingPanel(QWidget* parent) : QWidget(parent) {
  auto* top = new QVBoxLayout(this);
  top->setContentsMargins(6, 6, 6, 6);
  top->setSpacing(6);
  top->addWidget(buildRunBox());
  top->addWidget(buildPresetRow());
  scroll_ = new QScrollArea;
  scroll_->setWidgetResizable(true);
  scroll_->setFrameShape(QFrame::NoFrame);
  scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  settingsBox_ = buildSettings();
  scroll_->setWidget(settingsBox_);
  scroll_->setMinimumWidth(settingsBox_->sizeHint().width() +
                           scroll_->verticalScrollBar()->sizeHint().width());
  top->addWidget(scroll_, 1);

  connect(start_, &QPushButton::clicked, this, &TrainingPanel::startRequested);
  connect(pause_, &QPushButton::clicked, this, &TrainingPanel::pauseRequested);
  connect(resume_, &QPushButton::clicked, this, &TrainingPanel::resumeRequested);
  connect(stop_, &QPushButton::clicked, this, &TrainingPanel::stopRequested);
  connect(reset_, &QPushButton::clicked, this, &TrainingPanel::resetRequested);
  connect(defaults_, &QPushButton::clicked, this, [this] {
    RunSettings d;
    d.mission = this->mission();
    setSettings(d);
  });
  connect(this, &TrainingPanel::presetFailed, this, &TrainingPanel::setResultText);
  setSettings(RunSettings{});
  setRunState(RunState::Idle);
}

QWidget* TrainingPanel::buildRunBox() {
  auto* run = new QGroupBox(tr("Training"));
  auto* rl = new QGridLayout(run);
  rl->setContentsMargins(8, 6, 8, 6);
  start_ = new QPushButton(tr("Start"));
  pause_ = new QPushButton(tr("Pause"));
  resume_ = new QPushButton(tr("Resume"));
  stop_ = new QPushButton(tr("Stop"));
  reset_ = new QPushButton(tr("Reset"));
  defaults_ = new QPushButton(tr("Defaults"));
  start_->setToolTip(tr("Start a new run from scratch with these settings"));
  stop_->setToolTip(tr("End the run; the greedy path of what was learned is shown"));
  reset_->setToolTip(tr("Clear the plots and the paths of the last run"));
  defaults_->setToolTip(tr("Restore the default settings (the mission is kept)"));
  start_->setDefault(true);
  rl->addWidget(start_, 0, 0);
  rl->addWidget(pause_, 0, 1);
  rl->addWidget(resume_, 0, 2);
  rl->addWidget(stop_, 1, 0);
  rl->addWidget(reset_, 1, 1);
  rl->addWidget(defaults_, 1, 2);
  progress_ = new QProgressBar;
  progress_->setTextVisible(true);
  progress_->setFormat(tr("%v / %m episodes"));
  progress_->setRange(0, 1);
  progress_->setValue(0);
  rate_ = new QLabel(tr("Idle"));
  result_ = new QLabel;
  result_->setWordWrap(true);
  rl->addWidget(progress_, 2, 0, 1, 3);
  rl->addWidget(rate_, 3, 0, 1, 3);
  rl->addWidget(result_, 4, 0, 1, 3);
  // A loaded policy that Start continues from, and the one click that drops it.
  policyRow_ = new QWidget;
  auto* pl = new QHBoxLayout(policyRow_);
  pl->setContentsMargins(0, 0, 0, 0);
  policy_ = new QLabel;
  policy_->setWordWrap(true);
  policy_->setObjectName(QStringLiteral("loadedPolicy"));
  dropPolicy_ = new QPushButton(tr("Drop"));
  dropPolicy_->setToolTip(tr("Train a fresh learner with the panel's settings instead"));
  pl->addWidget(policy_, 1);
  pl->addWidget(dropPolicy_, 0, Qt::AlignTop);
  policyRow_->setVisible(false);
  rl->addWidget(policyRow_, 5, 0, 1, 3);
  connect(dropPolicy_, &QPushButton::clicked, this, &TrainingPanel::dropPolicyRequested);
  return run;
}

void TrainingPanel::showLoadedPolicy(const QString& text) {
  policy_->setText(text);
  policyRow_->setVisible(!text.isEmpty());
}

QString TrainingPanel::loadedPolicyText() const {
  return policyRow_->isVisibleTo(this) ? policy_->text() : QString();
}

QWidget* TrainingPanel::buildPresetRow() {
  auto* w = new QWidget;
  auto* l = new QHBoxLayout(w);
  l->setContentsMargins(0, 0, 0, 0);
  preset_ = new QComboBox;
  preset_->setObjectName(QStringLiteral("preset"));
  preset_->setPlaceholderText(tr("Custom"));  // settings that are no preset
  SettingEditor::guardWheel(preset_);         // a wheel over it never applies a preset
  preset_->setToolTip(
      tr("Applies a preset's learner settings; every learner setting it does not name goes "
         "back to its default. Your own presets also hold the vehicle and episode settings."));
  savePreset_ = new QPushButton(tr("Save as preset…"));
  savePreset_->setToolTip(tr("Save these settings (but the mission) as a preset of your own"));
  l->addWidget(new QLabel(tr("Preset")));
  l->addWidget(preset_, 1);
  l->addWidget(savePreset_);
  listPresets();
  connect(preset_, &QComboBox::activated, this, [this](int index) {
    QString key = preset_->itemData(index).toString();
    if (key.startsWith(kUserPrefix)) key = key.mid(int(sizeof kUserPrefix) - 1);
    applyPreset(key);
  });
  connect(savePreset_, &QPushButton::clicked, this, &TrainingPanel::saveAsPresetDialog);
  return w;
}

QWidget* TrainingPanel::buildSettings() {
  auto* content = new QWidget;
  auto* layout = new QVBoxLayout(content);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(6);
  const std::pair<SettingGroup, QString> groups[] = {
      {SettingGroup::Mission, tr("Mission")},
      {SettingGroup::Learner, tr("Learner: SARSA(λ)")},
      {SettingGroup::Vehicle, tr("Vehicle")},
      {SettingGroup::Episode, tr("Episode")}};
  for (const auto& [group, title] : groups) {
    auto* box = new QGroupBox(title);
    auto* form = new QFormLayout(box);
    form->setLabelAlignment(Qt::AlignRight);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setContentsMargins(8, 6, 8, 6);
    form->setVerticalSpacing(4);
    for (const SettingDescriptor& d : settingsSchema()) {
      if (d.group != group || !inPanel(d)) continue;
      SettingEditor* e = SettingEditor::create(d);
      editors_.insert(d.path(), e);
      // A check box carries its own words.
      const QString label = d.type == SettingType::Bool ? QString() : QString::fromUtf8(d.title);
      form->addRow(label, e);
      if (auto* l = qobject_cast<QLabel*>(form->labelForField(e))) {
        l->setToolTip(e->toolTip());
        l->setWordWrap(true);
      }
      if (group == SettingGroup::Mission)
        connect(e, &SettingEditor::edited, this, &TrainingPanel::missionEdited);
      else
        connect(e, &SettingEditor::edited, this, &TrainingPanel::showMatchingPreset);
      if (changesThePlan(d.path()))
        connect(e, &SettingEditor::edited, this, &TrainingPanel::planSettingEdited);
    }
    if (group == SettingGroup::Mission) {
      auto* hint =
          new QLabel(tr("Left click: start · right click: goal · drag a marker to move it"));
      hint->setWordWrap(true);
      hint->setStyleSheet(QStringLiteral("color: palette(mid);"));
      form->addRow(hint);
    }
    layout->addWidget(box);
  }
  layout->addStretch(1);
  return content;
}

void TrainingPanel::listPresets() {
  const QString current = preset_->currentData().toString();
  preset_->clear();
  for (const Preset& p : presets()) {
    preset_->addItem(builtinTitle(p.name), QString::fromStdString(p.name));
    preset_->setItemData(preset_->count() - 1, QString::fromStdString(p.description),
                         Qt::ToolTipRole);
  }
  const QStringList files =
      QDir(presetFolder()).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
  if (!files.isEmpty()) preset_->insertSeparator(preset_->count());
  for (const QString& f : files) {
    const QString name = QFileInfo(f).completeBaseName();
    preset_->addItem(name, kUserPrefix + name);
    preset_->setItemData(preset_->count() - 1, QDir(presetFolder()).filePath(f), Qt::ToolTipRole);
  }
  preset_->setCurrentIndex(preset_->findData(current));
  showMatchingPreset();
}

QString TrainingPanel::presetFolder() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation))
      .filePath(QStringLiteral("presets"));
}

void TrainingPanel::applyPreset(const QString& name) {
  RunSettings s = settings();
  const std::string builtin = name.trimmed().toLower().toStdString();
  QString key;
  if (const Preset* p = presetNamed(builtin)) {
    oceanrl::applyPreset(*p, &s);
    key = QString::fromStdString(p->name);
  } else {
    const QString file = QDir(presetFolder()).filePath(name + QStringLiteral(".json"));
    if (!QFileInfo(file).isFile()) {
      emit presetFailed(tr("There is no preset called %1").arg(name));
      return;
    }
    try {
      s = settingsFromJson(readJsonFile(file.toStdString()), s);
    } catch (const std::exception& e) {
      emit presetFailed(tr("Preset %1 was not applied: %2").arg(name, QString::fromUtf8(e.what())));
      return;
    }
    key = kUserPrefix + name;
  }
  setSettings(s);
  if (const int i = preset_->findData(key); i >= 0) preset_->setCurrentIndex(i);
}

bool TrainingPanel::savePreset(const QString& name, QString* error) {
  const QString n = name.trimmed();
  static const QRegularExpression kBad(QStringLiteral("[/\\\\:*?\"<>|]"));
  if (n.isEmpty() || n.startsWith('.') || n.contains(kBad)) {
    *error = tr("A preset name must not be empty, start with a dot or hold / \\ : * ? \" < > |");
    return false;
  }
  if (presetNamed(n.toLower().toStdString())) {
    *error = tr("%1 is a built-in preset; choose another name").arg(n);
    return false;
  }
  nlohmann::json j = settingsToJson(settings(), inPresetFile);
  j["version"] = kConfigVersion;
  const QString folder = presetFolder();
  QSaveFile file(QDir(folder).filePath(n + QStringLiteral(".json")));
  const QByteArray bytes = QByteArray::fromStdString(j.dump(2) + "\n");
  if (!QDir().mkpath(folder) || !file.open(QIODevice::WriteOnly) ||
      file.write(bytes) != bytes.size() || !file.commit()) {
    *error = tr("Cannot write %1: %2").arg(file.fileName(), file.errorString());
    return false;
  }
  listPresets();
  preset_->setCurrentIndex(std::max(0, preset_->findData(kUserPrefix + n)));
  return true;
}

void TrainingPanel::saveAsPresetDialog() {
  bool ok = false;
  const QString name =
      QInputDialog::getText(this, tr("Save as preset"),
                            tr("Name of the preset (the settings but the mission are saved):"),
                            QLineEdit::Normal, QString(), &ok);
  if (!ok) return;
  QString error;
  if (!savePreset(name, &error)) QMessageBox::warning(this, tr("Preset not saved"), error);
}

QSpinBox* TrainingPanel::episodesBox() const {
  return editor("learner.episodes")->findChild<QSpinBox*>();
}
QSpinBox* TrainingPanel::maxStepsBox() const {
  return editor("environment.max_steps")->findChild<QSpinBox*>();
}
SeedEdit* TrainingPanel::seedBox() const { return editor("learner.seed")->findChild<SeedEdit*>(); }

MissionSettings TrainingPanel::mission() const { return settings().mission; }

void TrainingPanel::setMission(const MissionSettings& m) {
  RunSettings s;
  s.mission = m;
  for (SettingEditor* e : editors_)
    if (e->descriptor().group == SettingGroup::Mission) e->setValue(e->descriptor().get(s));
}

RunSettings TrainingPanel::settings() const {
  RunSettings s;
  for (const SettingEditor* e : editors_) e->descriptor().set(s, e->value());
  return s;
}

void TrainingPanel::setSettings(const RunSettings& s) {
  for (SettingEditor* e : editors_) e->setValue(e->descriptor().get(s));
  showMatchingPreset();
}

void TrainingPanel::showMatchingPreset() {
  const RunSettings s = settings();
  const nlohmann::json now = settingsToJson(s);
  // The preset the settings are, if any: the one shown, else a built-in one.
  auto matches = [&](const QString& key) {
    RunSettings t = s;
    if (key.startsWith(kUserPrefix)) {
      const QString file =
          QDir(presetFolder()).filePath(key.mid(int(sizeof kUserPrefix) - 1) + ".json");
      try {
        t = settingsFromJson(readJsonFile(file.toStdString()), s);
      } catch (const std::exception&) {
        return false;
      }
    } else if (const Preset* p = presetNamed(key.toStdString())) {
      oceanrl::applyPreset(*p, &t);
    } else {
      return false;
    }
    return settingsToJson(t) == now;
  };
  const QString shown = preset_->currentData().toString();
  if (!shown.isEmpty() && matches(shown)) return;
  for (const Preset& p : presets()) {
    if (matches(QString::fromStdString(p.name))) {
      preset_->setCurrentIndex(preset_->findData(QString::fromStdString(p.name)));
      return;
    }
  }
  preset_->setCurrentIndex(-1);  // shows "Custom"
}

void TrainingPanel::setRunState(RunState s) {
  state_ = s;
  const bool idle = s == RunState::Idle;
  // The button the next press goes to keeps the focus, so disabling the pressed one does not
  // hand it down the focus chain (into the settings, scrolling them away).
  QPushButton* next = idle ? start_ : s == RunState::Running ? pause_ : resume_;
  const bool hadFocus = isAncestorOf(QApplication::focusWidget());
  next->setEnabled(true);
  if (hadFocus) next->setFocus(Qt::OtherFocusReason);
  start_->setEnabled(idle);
  pause_->setEnabled(s == RunState::Running);
  resume_->setEnabled(s == RunState::Paused);
  stop_->setEnabled(!idle);
  reset_->setEnabled(idle);
  for (QWidget* w : {settingsBox_, static_cast<QWidget*>(defaults_), static_cast<QWidget*>(preset_),
                     static_cast<QWidget*>(savePreset_), static_cast<QWidget*>(dropPolicy_)})
    w->setEnabled(idle);
  if (s == RunState::Paused) rate_->setText(tr("Paused"));
  if (idle) {  // no rate or time left once a run has ended
    rate_->clear();
    recent_.clear();
  }
  if (s == RunState::Paused) recent_.clear();  // the pause is not a slow rate
}

void TrainingPanel::setProgress(int done, int total, double episodesPerSecond,
                                double stepsPerSecond, qint64 nowMs) {
  progress_->setRange(0, std::max(1, total));
  progress_->setValue(std::min(done, std::max(1, total)));
  if (done <= 0 || episodesPerSecond <= 0.0) {  // nothing measured yet: no rate to give
    recent_.clear();
    rate_->clear();
    return;
  }
  static const QElapsedTimer clock = [] {
    QElapsedTimer t;
    t.start();
    return t;
  }();
  const qint64 now = nowMs >= 0 ? nowMs : clock.elapsed();
  if (!recent_.empty() && (done < recent_.back().done || now < recent_.back().ms))
    recent_.clear();  // another run
  recent_.push_back({now, done});
  constexpr qint64 kWindowMs = 5000;
  while (recent_.size() > 2 && now - recent_[1].ms >= kWindowMs) recent_.pop_front();
  // The recent rate once the window spans a second; the run's average before.
  double rate = episodesPerSecond;
  const Sample& first = recent_.front();
  if (now - first.ms >= 1000 && done > first.done) {
    rate = (done - first.done) * 1000.0 / static_cast<double>(now - first.ms);
  }
  const double left = (total - done) / rate;
  rate_->setText(tr("%1 episodes/s · %2 steps/s · %3 left")
                     .arg(compact(rate), compact(stepsPerSecond),
                          done >= total ? QStringLiteral("0 s") : duration(left)));
}

QString TrainingPanel::rateText() const { return rate_->text(); }

void TrainingPanel::setResultText(const QString& text) { result_->setText(text); }

}  // namespace oceanrl::ui
