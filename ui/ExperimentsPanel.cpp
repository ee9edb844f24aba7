// SPDX-License-Identifier: GPL-3.0-or-later
#include "ExperimentsPanel.h"

#include <qcustomplot.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QStandardPaths>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <set>

#include "DataPaths.h"
#include "SweepPlots.h"
#include "TrainingPlots.h"
#include "io/ConfigJson.h"

namespace oceanrl::ui {
namespace fs = std::filesystem;
namespace {

QString text(const std::string& s) { return QString::fromStdString(s); }

// Colours of the values in a panel (tab10).
QColor valueColor(int k) {
  static const QColor colors[] = {QColor(31, 119, 180),  QColor(255, 127, 14),  QColor(44, 160, 44),
                                  QColor(214, 39, 40),   QColor(148, 103, 189), QColor(140, 86, 75),
                                  QColor(227, 119, 194), QColor(127, 127, 127)};
  return colors[k % 8];
}

QString panelLabel(const SweepPoint& p) {
  if (p.parameter.empty()) return text(p.condition);
  return QStringLiteral("%1: %2").arg(text(p.condition), text(p.parameter));
}

}  // namespace

ExperimentsPanel::ExperimentsPanel(QWidget* parent) : QWidget(parent) {
  static const int registered = qRegisterMetaType<ExperimentsPanel::State>();
  (void)registered;
  preset_ = new QComboBox;
  preset_->setToolTip(tr("A study bundled with oceanrl"));
  for (const QString& p : bundledPresets()) preset_->addItem(QFileInfo(p).completeBaseName(), p);
  open_ = new QPushButton(tr("Open study…"));
  open_->setToolTip(tr("A study JSON file (format: docs/EXPERIMENTS.md)"));
  studyLabel_ = new QLabel;
  studyLabel_->setWordWrap(true);
  folder_ = new QLineEdit;
  folder_->setToolTip(tr("The study folder: sweep.json, runs/, summary.csv, curves.csv, plots/"));
  browse_ = new QPushButton(tr("Browse…"));
  episodes_ = new QSpinBox;
  episodes_->setRange(0, 10000000);
  episodes_->setSpecialValueText(tr("as the study"));
  episodes_->setToolTip(tr("Episodes per run for every point (0 = as the study says)"));
  seeds_ = new QSpinBox;
  seeds_->setRange(0, 1000);
  seeds_->setSpecialValueText(tr("as the study"));
  seeds_->setToolTip(tr("Seeds 1..N for every point (0 = as the study says)"));
  threads_ = new QSpinBox;
  threads_->setRange(1, 256);
  threads_->setValue(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  threads_->setToolTip(tr("Runs trained at the same time"));
  overwrite_ = new QCheckBox(tr("Replace finished runs"));
  overwrite_->setToolTip(tr("Train again runs whose folders already hold results"));
  run_ = new QPushButton(tr("Run study"));
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setEnabled(false);
  progress_ = new QProgressBar;
  progress_->setRange(0, 1);
  progress_->setValue(0);
  status_ = new QLabel;
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* form = new QFormLayout;
  auto* studyRow = new QHBoxLayout;
  studyRow->addWidget(preset_, 1);
  studyRow->addWidget(open_);
  form->addRow(tr("Study"), studyRow);
  form->addRow(QString(), studyLabel_);
  auto* folderRow = new QHBoxLayout;
  folderRow->addWidget(folder_, 1);
  folderRow->addWidget(browse_);
  form->addRow(tr("Output folder"), folderRow);
  auto* overrides = new QHBoxLayout;
  overrides->addWidget(new QLabel(tr("Episodes")));
  overrides->addWidget(episodes_);
  overrides->addWidget(new QLabel(tr("Seeds")));
  overrides->addWidget(seeds_);
  overrides->addWidget(new QLabel(tr("Threads")));
  overrides->addWidget(threads_);
  overrides->addStretch();
  form->addRow(tr("Overrides"), overrides);
  form->addRow(QString(), overwrite_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  buttons->addWidget(progress_, 1);
  form->addRow(buttons);
  form->addRow(status_);

  table_ = new QTableWidget(0, 8);
  table_->setHorizontalHeaderLabels({tr("Point"), tr("Value"), tr("Seed"), tr("Status"),
                                     tr("Episodes"), tr("Final mean steps"), tr("Greedy steps"),
                                     tr("Gap")});
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->horizontalHeaderItem(kFinalSteps)
      ->setToolTip(tr("Mean steps over the last 100 episodes"));
  table_->horizontalHeaderItem(kGap)->setToolTip(
      tr("Optimality gap: greedy steps / time-optimal steps (n/a when the greedy path misses the "
         "goal)"));

  // Three columns: the study and its controls, the table of runs, the curves.
  auto* left = new QWidget;
  left->setLayout(form);
  left->setMinimumWidth(380);
  left->setMaximumWidth(520);
  panelBox_ = new QComboBox;
  panelBox_->setToolTip(tr("Which condition and parameter the plot shows"));
  curves_ = new QCustomPlot;
  styleLearningPlot(curves_, tr("Mean steps over seeds, per value"), tr("Steps (decisions)"));
  curves_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  auto* right = new QWidget;
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  auto* panelRow = new QHBoxLayout;
  panelRow->addWidget(new QLabel(tr("Plot")));
  panelRow->addWidget(panelBox_, 1);
  rightLayout->addLayout(panelRow);
  rightLayout->addWidget(curves_, 1);

  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(left);
  split->addWidget(table_);
  split->addWidget(right);
  split->setStretchFactor(0, 0);
  split->setStretchFactor(1, 3);
  split->setStretchFactor(2, 2);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(split);

  drainTimer_.setInterval(33);
  connect(&drainTimer_, &QTimer::timeout, this, &ExperimentsPanel::drainProgress);
  connect(preset_, qOverload<int>(&QComboBox::activated), this, &ExperimentsPanel::choosePreset);
  connect(open_, &QPushButton::clicked, this, &ExperimentsPanel::openStudyDialog);
  connect(browse_, &QPushButton::clicked, this, &ExperimentsPanel::chooseFolderDialog);
  connect(run_, &QPushButton::clicked, this, [this] { start(); });
  connect(cancel_, &QPushButton::clicked, this, &ExperimentsPanel::cancel);
  connect(panelBox_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int) { redrawCurves(); });
  for (QSpinBox* box : {episodes_, seeds_})
    connect(box, qOverload<int>(&QSpinBox::valueChanged), this, [this] {
      if (isRunning()) return;
      QString error;
      if (auto p = buildPlan(&error)) {
        plan_ = std::move(p);
        fillTable();
        fillPanels();
      }
    });

  if (preset_->count() > 0) {
    // The paper's Fig. 7 first, when bundled.
    choosePreset(std::max(0, preset_->findText(QStringLiteral("paper_fig7"))));
  } else {
    setStatus(tr("No bundled study found: open a study file"));
  }
}

ExperimentsPanel::~ExperimentsPanel() { shutdown(); }

QString ExperimentsPanel::statusText() const { return status_->text(); }

void ExperimentsPanel::setStatus(const QString& t) {
  status_->setText(t);
  emit statusChanged(t);
}

void ExperimentsPanel::showError(const QString& title, const QString& t) {
  lastError_ = t;
  setStatus(t);
  if (quietErrors_) return;
  auto* box = new QMessageBox(QMessageBox::Warning, title, t, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void ExperimentsPanel::choosePreset(int index) {
  if (index < 0 || index >= preset_->count()) return;
  loadStudy(preset_->itemData(index).toString());
}

void ExperimentsPanel::openStudyDialog() {
  const QString start = studyPath_.isEmpty() ? QDir::currentPath() : QFileInfo(studyPath_).path();
  const QString p = QFileDialog::getOpenFileName(this, tr("Open a study"), start,
                                                 tr("Study files (*.json);;All files (*)"));
  if (!p.isEmpty()) loadStudy(p);
}

void ExperimentsPanel::chooseFolderDialog() {
  const QString p = QFileDialog::getExistingDirectory(this, tr("Study folder"), folder_->text());
  if (!p.isEmpty()) folder_->setText(p);
}

void ExperimentsPanel::setOutputFolder(const QString& dir) { folder_->setText(dir); }
QString ExperimentsPanel::outputFolder() const { return folder_->text().trimmed(); }
void ExperimentsPanel::setEpisodesOverride(int episodes) { episodes_->setValue(episodes); }
void ExperimentsPanel::setSeedsOverride(int seeds) { seeds_->setValue(seeds); }
void ExperimentsPanel::setThreads(int threads) { threads_->setValue(threads); }

bool ExperimentsPanel::loadStudy(const QString& path) {
  if (isRunning()) {
    showError(tr("Study running"), tr("Cancel the running study before choosing another"));
    return false;
  }
  nlohmann::json config;
  try {
    config = readJsonFile(path.toStdString());
    SweepPlan::fromJson(config);  // refuses unknown keys and bad values now, not at Run
  } catch (const std::exception& e) {
    showError(tr("Cannot read the study"), QString::fromStdString(e.what()));
    return false;
  }
  studyPath_ = QFileInfo(path).absoluteFilePath();
  studyConfig_ = std::move(config);
  QString error;
  plan_ = buildPlan(&error);
  if (!plan_) {  // the overrides do not fit this study: drop them
    episodes_->setValue(0);
    seeds_->setValue(0);
    plan_ = buildPlan(&error);
  }
  const int i = preset_->findData(studyPath_);
  if (i >= 0) preset_->setCurrentIndex(i);
  const QString name = text(plan_->name());
  studyLabel_->setText(QStringLiteral("%1 — %2 points, %3 runs%4")
                           .arg(QFileInfo(studyPath_).fileName())
                           .arg(plan_->points().size())
                           .arg(plan_->runs().size())
                           .arg(studyConfig_.contains("description")
                                    ? "\n" + text(studyConfig_.value("description", std::string()))
                                    : QString()));
  studyLabel_->setToolTip(studyPath_);
  const QString docs = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  folder_->setText(QDir(docs.isEmpty() ? QDir::homePath() : docs)
                       .filePath(QStringLiteral("oceanrl-studies/%1").arg(name)));
  finalCurves_.clear();
  fillTable();
  fillPanels();
  setState(State::Idle);
  setStatus(tr("Study %1: %2 runs. Choose the output folder and press Run study.")
                .arg(name)
                .arg(plan_->runs().size()));
  return true;
}

std::optional<SweepPlan> ExperimentsPanel::buildPlan(QString* error) const {
  if (studyConfig_.is_null()) {
    *error = tr("Choose a study first");
    return std::nullopt;
  }
  try {
    SweepPlan plan = SweepPlan::fromJson(studyConfig_);
    if (episodes_->value() > 0) plan.overrideEpisodes(episodes_->value());
    if (seeds_->value() > 0) plan.overrideSeeds(seeds_->value());
    return plan;
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return std::nullopt;
  }
}

void ExperimentsPanel::fillTable() {
  runs_.assign(plan_ ? plan_->runs().size() : 0, RunView{});
  table_->setRowCount(static_cast<int>(runs_.size()));
  for (size_t k = 0; k < runs_.size(); ++k) {
    const SweepRunSpec& spec = plan_->runs()[k];
    const SweepPoint& point = plan_->points()[spec.point];
    runs_[k].status = tr("waiting");
    runs_[k].episodesTotal = spec.settings.learner.episodes;
    const int row = static_cast<int>(k);
    auto put = [&](int column, const QString& value, bool number) {
      auto* item = new QTableWidgetItem(value);
      if (number) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(row, column, item);
    };
    put(kPoint, text(point.name), false);
    put(kValue, text(sweepValueText(point.value)), true);
    put(kSeed, QString::number(spec.seed), true);
    for (int c : {kStatus, kEpisodes, kFinalSteps, kGreedySteps, kGap})
      put(c, QString(), c != kStatus);
    table_->item(row, kPoint)->setToolTip(text(spec.name));
    setRow(row);
  }
}

void ExperimentsPanel::fillPanels() {
  const QString current = panelBox_->currentText();
  panelBox_->blockSignals(true);
  panelBox_->clear();
  if (plan_) {
    QStringList seen;
    for (const SweepPoint& p : plan_->points()) {
      const QString label = panelLabel(p);
      if (!seen.contains(label)) seen << label;
    }
    panelBox_->addItems(seen);
    const int i = panelBox_->findText(current);
    panelBox_->setCurrentIndex(i >= 0 ? i : 0);
  }
  panelBox_->blockSignals(false);
  redrawCurves();
}

void ExperimentsPanel::setRow(int run) {
  const RunView& v = runs_[run];
  table_->item(run, kStatus)->setText(v.status);
  table_->item(run, kEpisodes)
      ->setText(v.episodesDone > 0
                    ? QStringLiteral("%1 / %2").arg(v.episodesDone).arg(v.episodesTotal)
                    : QString());
  table_->item(run, kFinalSteps)
      ->setText(v.episodesDone > 0 ? QString::number(v.meanStepsLast100, 'f', 1) : QString());
  table_->item(run, kGreedySteps)
      ->setText(v.greedySteps ? QString::number(*v.greedySteps) : QString());
  table_->item(run, kGap)->setText(!v.gap               ? QString()
                                   : std::isnan(*v.gap) ? tr("n/a")
                                                        : QString::number(*v.gap, 'f', 3));
}

bool ExperimentsPanel::start() {
  if (isRunning()) return false;
  QString error;
  std::optional<SweepPlan> plan = buildPlan(&error);
  if (!plan) {
    showError(tr("Cannot run the study"), error);
    return false;
  }
  const QString dir = outputFolder();
  if (dir.isEmpty()) {
    showError(tr("Cannot run the study"), tr("Choose an output folder"));
    return false;
  }
  if (thread_.joinable()) thread_.join();  // a finished study's thread
  plan_ = std::move(plan);
  finalCurves_.clear();
  fillTable();
  fillPanels();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.clear();
  }
  cancelRequested_.store(false);

  SweepRunner::Options options;
  options.threads = threads_->value();
  options.outDir = fs::path(QDir(dir).absolutePath().toStdString());
  options.overwriteRuns = overwrite_->isChecked();
  options.progressUpdates = 50;
  // Data paths of the study: as written, beside the study file, or (a bare name) bundled.
  const QString studyFolder = QFileInfo(studyPath_).absolutePath();
  options.resolvePath = [studyFolder](const std::string& p) {
    return resolveDataFile(QString::fromStdString(p), studyFolder).toStdString();
  };

  setState(State::Running);
  progress_->setRange(0, std::max<int>(1, static_cast<int>(plan_->runs().size())));
  progress_->setValue(0);
  setStatus(tr("Loading the current fields and checking every mission…"));
  drainTimer_.start();
  thread_ = std::thread([this, plan = *plan_, options] {
    std::vector<SweepRunResult> results;
    QString failure;
    try {
      SweepRunner runner(plan, options);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        runner_ = &runner;
      }
      if (cancelRequested_.load()) runner.cancel();
      runner.setProgressCallback([this](const SweepProgress& p) {
        std::lock_guard<std::mutex> lock(mutex_);
        queue_.push_back(p);
      });
      try {
        runner.prepare();  // every file and mission checked before a folder is made
        prepareSweepFolder(options.outDir, runner.plan());
        if (!runner.cancelled()) results = runner.run();
      } catch (const std::exception& e) {
        failure = QString::fromStdString(e.what());
      }
      std::lock_guard<std::mutex> lock(mutex_);
      runner_ = nullptr;
    } catch (const std::exception& e) {
      failure = QString::fromStdString(e.what());
    }
    const bool cancelled = cancelRequested_.load();
    QMetaObject::invokeMethod(
        this,
        [this, results = std::move(results), failure, cancelled]() mutable {
          onStudyDone(std::move(results), failure, cancelled);
        },
        Qt::QueuedConnection);
  });
  return true;
}

void ExperimentsPanel::cancel() {
  if (!isRunning()) return;
  cancelRequested_.store(true);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (runner_) runner_->cancel();
  }
  cancel_->setEnabled(false);
  setStatus(tr("Cancelling…"));
}

void ExperimentsPanel::shutdown() {
  cancelRequested_.store(true);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (runner_) runner_->cancel();
  }
  if (thread_.joinable()) thread_.join();
  drainTimer_.stop();
}

void ExperimentsPanel::drainProgress() {
  std::vector<SweepProgress> batch;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    batch.swap(queue_);
  }
  if (batch.empty()) return;
  for (const SweepProgress& p : batch) {
    if (p.run < 0 || p.run >= static_cast<int>(runs_.size())) continue;
    RunView& v = runs_[p.run];
    v.episodesDone = p.episodesDone;
    v.episodesTotal = p.episodesTotal;
    v.meanStepsLast100 = p.meanStepsLast100;
    if (p.episodesDone > 0) v.samples.push_back({p.episodesDone, p.meanStepsLast100});
    if (p.finished) {
      v.status = tr("done");
      readRunSummary(p.run);
    } else if (p.cancelled) {
      v.status = tr("cancelled");
    } else {
      v.status = tr("training");
    }
    setRow(p.run);
  }
  int done = 0, training = 0;
  for (const RunView& v : runs_) {
    done += v.status == tr("done");
    training += v.status == tr("training");
  }
  progress_->setValue(done);
  if (!cancelRequested_.load())
    setStatus(tr("%1 of %2 runs finished, %3 training").arg(done).arg(runs_.size()).arg(training));
  redrawCurves();
}

void ExperimentsPanel::readRunSummary(int run) {
  // The run folder is committed before the runner reports the run finished.
  const fs::path file =
      fs::path(outputFolder().toStdString()) / "runs" / plan_->runs()[run].name / "summary.json";
  try {
    const nlohmann::json j = readJsonFile(file.string());
    RunView& v = runs_[run];
    v.greedySteps = j.at("greedy").at("steps").get<int>();
    const auto gap = j.find("optimality_gap");
    v.gap = gap != j.end() && gap->is_number() ? gap->get<double>() : std::nan("");
  } catch (const std::exception&) {
    // Filled from memory when the study ends.
  }
}

void ExperimentsPanel::onStudyDone(std::vector<SweepRunResult> results, QString failure,
                                   bool cancelled) {
  if (thread_.joinable()) thread_.join();
  drainProgress();
  drainTimer_.stop();
  if (!failure.isEmpty()) {
    setState(State::Failed);
    showError(tr("Study failed"), failure);
    emit finished(state_);
    return;
  }
  std::vector<SweepRecord> records;
  for (const SweepRunResult& r : results) {
    if (!r.completed) continue;
    records.push_back(recordOf(r, *plan_));
    const SweepRecord& rec = records.back();
    RunView& v = runs_[rec.run];
    v.status = tr("done");
    v.episodesDone = static_cast<int>(rec.steps.size());
    v.meanStepsLast100 = finalMeanSteps(rec);
    v.greedySteps = rec.greedySteps;
    v.gap = rec.optimalityGap() > 0 ? rec.optimalityGap() : std::nan("");
  }
  for (size_t k = 0; k < runs_.size(); ++k) {
    if (runs_[k].status != tr("done"))
      runs_[k].status = cancelled ? tr("cancelled") : tr("not run");
    setRow(static_cast<int>(k));
  }
  progress_->setValue(static_cast<int>(records.size()));
  const QString dir = outputFolder();
  if (cancelled) {
    setState(State::Cancelled);
    setStatus(tr("Cancelled: %1 of %2 runs finished; they are kept in %3/runs (run again with "
                 "`oceanrl sweep --resume`, or here with Replace finished runs)")
                  .arg(records.size())
                  .arg(runs_.size())
                  .arg(dir));
    emit finished(state_);
    return;
  }
  // The study folder's tables and figure, as `oceanrl merge` writes them.
  try {
    finalCurves_ = aggregateCurves(records);
    const fs::path out(dir.toStdString());
    writeSummaryCsv(out / "summary.csv", records);  // each written whole, then renamed
    writeCurvesCsv(out / "curves.csv", finalCurves_);
  } catch (const std::exception& e) {
    setState(State::Failed);
    showError(tr("Cannot write the study tables"), QString::fromStdString(e.what()));
    emit finished(state_);
    return;
  }
  const std::string caption = plan_->config().value("caption", std::string());
  const QString title =
      text(plan_->config().value("title", plan_->name()) + (caption.empty() ? "" : "\n" + caption));
  QString plotError;
  const bool plotted =
      writeSweepPlots(finalCurves_, QDir(dir).filePath("plots/sweep"), title, &plotError, 50);
  redrawCurves();
  setState(State::Finished);
  if (!plotted) {
    showError(tr("Cannot draw the study figure"), plotError);
  } else {
    setStatus(tr("Finished %1 runs: %2/summary.csv, curves.csv, plots/sweep.png")
                  .arg(records.size())
                  .arg(dir));
  }
  emit finished(state_);
}

void ExperimentsPanel::redrawCurves() {
  curves_->clearGraphs();
  if (!plan_ || panelBox_->count() == 0) {
    curves_->replot(QCustomPlot::rpQueuedReplot);
    return;
  }
  const QString panel = panelBox_->currentText();
  int colour = 0;
  double xMax = 1.0, yMin = 1e300, yMax = -1e300;
  for (const SweepPoint& p : plan_->points()) {
    if (panelLabel(p) != panel) continue;
    QVector<double> x, y;
    const auto curve = std::find_if(finalCurves_.begin(), finalCurves_.end(),
                                    [&](const SweepCurve& c) { return c.point == p.index; });
    if (curve != finalCurves_.end()) {
      // Finished: the mean over seeds per episode, smoothed as the study figure.
      const int window =
          std::max(1, std::min<int>(50, static_cast<int>(curve->meanSteps.size()) / 4));
      const std::vector<double> smooth = movingAverage(curve->meanSteps, window);
      for (size_t k = 0; k < smooth.size(); ++k) {
        x.push_back(static_cast<double>(k + 1));
        y.push_back(smooth[k]);
      }
    } else {
      // Live: mean over the seeds reported so far of the mean steps of their last 100.
      std::map<int, std::pair<double, int>> byEpisode;
      for (const int run : plan_->runsOfPoint(p.index))
        for (const Sample& s : runs_[run].samples) {
          auto& [sum, n] = byEpisode[s.episode];
          sum += s.meanSteps;
          ++n;
        }
      for (const auto& [episode, acc] : byEpisode) {
        x.push_back(episode);
        y.push_back(acc.first / acc.second);
      }
    }
    QCPGraph* g = curves_->addGraph();
    g->setName(p.parameter.empty() ? text(p.condition)
                                   : QStringLiteral("%1 = %2").arg(text(p.parameter),
                                                                   text(sweepValueText(p.value))));
    g->setPen(QPen(valueColor(colour++), 1.5));
    g->setData(x, y, true);
    for (double v : y) yMin = std::min(yMin, v), yMax = std::max(yMax, v);
    xMax = std::max<double>(xMax, p.settings.learner.episodes);
  }
  curves_->yAxis->setLabel(finalCurves_.empty() ? tr("Mean steps, last 100 episodes")
                                                : tr("Mean steps per episode (smoothed)"));
  curves_->xAxis->setRange(0, xMax * 1.01);
  if (yMax >= yMin) {
    const double pad = std::max(1.0, 0.05 * (yMax - yMin));
    curves_->yAxis->setRange(std::max(0.0, yMin - pad), yMax + pad);
  }
  curves_->replot(QCustomPlot::rpQueuedReplot);
}

void ExperimentsPanel::setState(State s) {
  state_ = s;
  const bool running = s == State::Running;
  run_->setEnabled(!running);
  cancel_->setEnabled(running);
  for (QWidget* w : std::initializer_list<QWidget*>{preset_, open_, folder_, browse_, episodes_,
                                                    seeds_, threads_, overwrite_})
    w->setEnabled(!running);
}

}  // namespace oceanrl::ui
