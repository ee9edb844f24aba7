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
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSpinBox>
#include <QSplitter>
#include <QStandardPaths>
#include <QTableWidget>
#include <QThread>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <thread>

#include "DataPaths.h"
#include "HandOver.h"
#include "SettingEditors.h"
#include "TrainingPlots.h"
#include "WorkerThread.h"
#include "io/ConfigJson.h"
#include "ocean/IsolatedRead.h"

namespace oceanrl::ui {
namespace fs = std::filesystem;
namespace {

QString text(const std::string& s) { return QString::fromStdString(s); }

QString stateText(RunState s) {
  switch (s) {
    case RunState::Waiting:
      return ExperimentsPanel::tr("waiting");
    case RunState::Training:
      return ExperimentsPanel::tr("training");
    case RunState::Done:
      return ExperimentsPanel::tr("done");
    case RunState::Cancelled:
      return ExperimentsPanel::tr("cancelled");
  }
  return {};
}

}  // namespace

ExperimentsPanel::ExperimentsPanel(QWidget* parent) : QWidget(parent) {
  static const int registered = qRegisterMetaType<ExperimentsPanel::State>();
  (void)registered;
  // As the window: a study's reads fork while this GUI thread allocates (ocean/IsolatedRead.h).
  readInProcessUnderAddressSanitizer();
  buildTable();
  panelBox_ = new QComboBox;
  SettingEditor::guardWheel(panelBox_);
  panelBox_->setToolTip(tr("Which condition and parameter the plot shows"));
  curves_ = new QCustomPlot;
  styleLearningPlot(curves_, QString(), tr("Mean steps over seeds"));
  curves_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  // The legend beside the axes, not over them: a study's curves fill the whole plot. The
  // title goes: the Plot box above says what is drawn, and the axes keep its height.
  curves_->plotLayout()->removeAt(0);
  curves_->plotLayout()->simplify();
  curves_->axisRect()->insetLayout()->take(curves_->legend);
  auto* side = new QCPLayoutGrid;  // the legend at the top of a column beside the axes
  curves_->plotLayout()->addElement(0, 1, side);
  curves_->plotLayout()->setColumnStretchFactor(1, 0.001);
  side->addElement(0, 0, curves_->legend);
  side->addElement(1, 0, new QCPLayoutElement(curves_));
  side->setRowStretchFactor(0, 0.001);
  curves_->legend->setMargins(QMargins(6, 4, 6, 4));
  curves_->setMinimumSize(200, 80);
  curves_->xAxis->ticker()->setTickCount(4);  // beside the table: labels that do not touch
  auto* right = new QWidget;
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  auto* panelRow = new QHBoxLayout;
  panelRow->addWidget(new QLabel(tr("Plot")));
  panelRow->addWidget(panelBox_, 1);
  rightLayout->addLayout(panelRow);
  rightLayout->addWidget(curves_, 1);

  // Two columns: the study and its controls; the table of runs beside the curves where the
  // dock is wide, above them where it is narrow, so the table has the width for all its
  // columns and the curves the dock's height (resizeEvent).
  auto* results = results_ = new QSplitter(Qt::Vertical);
  results->addWidget(table_);
  results->addWidget(right);
  results->setStretchFactor(0, 3);
  results->setStretchFactor(1, 2);
  table_->setMinimumHeight(60);
  results->installEventFilter(this);
  auto* split = new QSplitter(Qt::Horizontal);
  // The controls scroll when the dock is short (a 700-pixel screen), instead of setting the
  // window's least height.
  auto* controls = new QScrollArea;
  QWidget* column = buildControls();
  const int bar = controls->verticalScrollBar()->sizeHint().width();
  controls->setMinimumWidth(column->minimumWidth() + bar);
  controls->setMaximumWidth(column->maximumWidth() + bar);
  controls->setWidget(column);
  controls->setWidgetResizable(true);
  controls->setFrameShape(QFrame::NoFrame);
  controls->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  split->addWidget(controls);
  split->addWidget(results);
  split->setStretchFactor(0, 0);
  split->setStretchFactor(1, 1);
  split->setSizes({340, 660});  // the controls near their narrowest: room for the results
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(split);

  replotTimer_.setSingleShot(true);
  replotTimer_.setInterval(33);
  connect(&replotTimer_, &QTimer::timeout, this, &ExperimentsPanel::redrawCurves);
  connect(preset_, qOverload<int>(&QComboBox::activated), this, &ExperimentsPanel::choosePreset);
  connect(open_, &QPushButton::clicked, this, &ExperimentsPanel::openStudyDialog);
  connect(browse_, &QPushButton::clicked, this, &ExperimentsPanel::chooseFolderDialog);
  connect(folder_, &QLineEdit::editingFinished, this, [this] {
    if (!isRunning()) showFolderResults();
  });
  connect(run_, &QPushButton::clicked, this, [this] { start(); });
  connect(cancel_, &QPushButton::clicked, this, &ExperimentsPanel::cancel);
  connect(panelBox_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int) { redrawCurves(); });
  for (QSpinBox* box : {episodes_, seeds_})
    connect(box, qOverload<int>(&QSpinBox::valueChanged), this, [this] {
      if (!isRunning()) rebuildPlan();
    });
  restoreChoices();
}

bool ExperimentsPanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched == results_ && event->type() == QEvent::Resize) orientResults();
  return QWidget::eventFilter(watched, event);
}

void ExperimentsPanel::orientResults() {
  // Side by side once the table's columns fit in about half the results' width.
  int wanted = 170 + 30;  // the points' names, and the scroll bar
  for (int c = 0; c < table_->columnCount(); ++c)
    if (c != kPoint) wanted += table_->horizontalHeader()->sectionSize(c);
  const int width = results_->width();
  const Qt::Orientation o = width - wanted >= 420 ? Qt::Horizontal : Qt::Vertical;
  if (o == results_->orientation()) return;
  results_->setOrientation(o);
  if (o == Qt::Horizontal)
    results_->setSizes({wanted, width - wanted});
  else
    results_->setSizes({results_->height() * 3 / 5, results_->height() * 2 / 5});
}

ExperimentsPanel::~ExperimentsPanel() {
  shutdown();
  settleHandOvers();
}

void ExperimentsPanel::setStatus(const QString& t) {
  statusFull_ = t;
  status_->setText(t);
  status_->setToolTip(t);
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
  if (!p.isEmpty()) setOutputFolder(p);
}

void ExperimentsPanel::setOutputFolder(const QString& dir) {
  folder_->setText(dir);
  if (!isRunning()) showFolderResults();
}
QString ExperimentsPanel::outputFolder() const { return folder_->text().trimmed(); }
void ExperimentsPanel::setEpisodesOverride(int episodes) { episodes_->setValue(episodes); }
void ExperimentsPanel::setSeedsOverride(int seeds) { seeds_->setValue(seeds); }
void ExperimentsPanel::setThreads(int threads) { threads_->setValue(threads); }

void ExperimentsPanel::saveChoices() const {
  QSettings q;
  q.beginGroup("experiments");
  q.setValue("study", studyPath_);
  q.setValue("folder", outputFolder());
  q.setValue("episodes", episodes_->value());
  q.setValue("seeds", seeds_->value());
  q.endGroup();
}

void ExperimentsPanel::restoreChoices() {
  // The study and folder of the last start, so the app reopens on its results.
  QSettings q;
  q.beginGroup("experiments");
  const QString study = q.value("study").toString();
  const QString folder = q.value("folder").toString();
  const int episodes = q.value("episodes", 0).toInt(), seeds = q.value("seeds", 0).toInt();
  q.endGroup();
  const bool quiet = quietErrors_;
  quietErrors_ = true;  // a study file that has gone since is not worth a dialog
  const bool restored = !study.isEmpty() && QFileInfo::exists(study) && loadStudy(study);
  quietErrors_ = quiet;
  if (restored) {
    episodes_->setValue(episodes);
    seeds_->setValue(seeds);
    if (!folder.isEmpty()) setOutputFolder(folder);
  } else if (preset_->count() > 0) {
    // The paper's Fig. 7 first, when bundled.
    choosePreset(std::max(0, preset_->findText(QStringLiteral("paper_fig7"))));
  } else {
    setStatus(tr("No bundled study found: open a study file"));
  }
}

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
  studyLabel_->setText(QStringLiteral("%1 — %2 points, %3 runs")
                           .arg(QFileInfo(studyPath_).fileName())
                           .arg(plan_->points().size())
                           .arg(plan_->runs().size()));
  studyLabel_->setToolTip(studyPath_ + "\n" +
                          text(studyConfig_.value("description", std::string())));
  const QString docs = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  folder_->setText(QDir(docs.isEmpty() ? QDir::homePath() : docs)
                       .filePath(QStringLiteral("oceanrl-studies/%1").arg(name)));
  setState(State::Idle);
  fillTable();
  fillPanels();
  showFolderResults();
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

void ExperimentsPanel::rebuildPlan() {
  QString error;
  if (auto p = buildPlan(&error)) {
    plan_ = std::move(p);
    fillTable();
    fillPanels();
    showFolderResults();
  }
}

void ExperimentsPanel::fillTable() {
  runs_.assign(plan_ ? plan_->runs().size() : 0, RunView{});
  samples_.assign(runs_.size(), {});
  finalCurves_.clear();
  table_->setRowCount(static_cast<int>(runs_.size()));
  for (size_t k = 0; k < runs_.size(); ++k) {
    const SweepRunSpec& spec = plan_->runs()[k];
    const SweepPoint& point = plan_->points()[spec.point];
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
  sizeColumns();
}

void ExperimentsPanel::fillPanels() {
  const QString current = panelBox_->currentText();
  panelBox_->blockSignals(true);
  panelBox_->clear();
  if (plan_) {
    QStringList seen;
    for (const SweepPoint& p : plan_->points()) {
      const QString label = studyPanelLabel(p);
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
  auto put = [&](int column, const QString& t) {  // only a changed text repaints its cell
    if (QTableWidgetItem* item = table_->item(run, column); item->text() != t) item->setText(t);
  };
  put(kStatus, stateText(v.state));
  put(kEpisodes, v.episodesDone > 0
                     ? QStringLiteral("%1 / %2").arg(v.episodesDone).arg(v.episodesTotal)
                     : QString());
  put(kFinalSteps, v.episodesDone > 0 ? QString::number(v.meanStepsLast100, 'f', 1) : QString());
  put(kGreedySteps, v.greedySteps ? QString::number(*v.greedySteps) : QString());
  put(kGap, !v.gap ? QString() : std::isnan(*v.gap) ? tr("n/a") : QString::number(*v.gap, 'f', 3));
}

void ExperimentsPanel::showRecord(const SweepRecord& r) {
  RunView& v = runs_[r.run];
  v.state = RunState::Done;
  v.episodesDone = static_cast<int>(r.steps.size());
  v.meanStepsLast100 = finalMeanSteps(r);
  v.greedySteps = r.greedySteps;
  v.gap = r.optimalityGap() > 0 ? r.optimalityGap() : std::nan("");
  setRow(r.run);
  // Its curve among the live ones (a resumed study draws the kept runs too): the mean steps of
  // the last 100 episodes, at about 200 episodes along the run, as the progress reports give.
  if (static_cast<size_t>(r.run) < samples_.size()) {
    std::vector<LiveSample>& out = samples_[r.run];
    out.clear();
    const int n = static_cast<int>(r.steps.size());
    const int every = std::max(1, n / 200);
    double sum = 0.0;
    for (int k = 0; k < n; ++k) {
      sum += r.steps[k];
      if (k >= 100) sum -= r.steps[k - 100];
      if ((k + 1) % every == 0 || k + 1 == n) out.push_back({k + 1, sum / std::min(k + 1, 100)});
    }
  }
}

void ExperimentsPanel::showFolderResults() {
  if (!plan_) return;
  const QString dir = outputFolder();
  int done = 0;
  if (!dir.isEmpty() && Study::folderHoldsPlan(fs::path(dir.toStdString()), *plan_)) {
    try {
      StudyOptions options;
      options.folder = dir.toStdString();
      const Study folder(*plan_, options);
      std::vector<std::string> missing;
      const std::vector<SweepRecord> records = folder.records(&missing);
      for (const SweepRecord& r : records) showRecord(r);
      done = static_cast<int>(records.size());
      if (missing.empty() && done > 0) finalCurves_ = aggregateCurves(records);
      if (done > 0)
        setStatus(
            missing.empty()
                ? tr("Finished: %1 runs in %2 (summary.csv, curves.csv, plots/)").arg(done).arg(dir)
                : tr("%1 of %2 runs finished in %3. Press Resume study to train the rest.")
                      .arg(done)
                      .arg(runs_.size())
                      .arg(dir));
    } catch (const std::exception& e) {
      setStatus(
          tr("The folder's results cannot be read: %1").arg(QString::fromStdString(e.what())));
    }
  }
  if (done == 0) {
    // Nothing of this study in the folder: no rows or status of another folder's results.
    if (std::any_of(runs_.begin(), runs_.end(),
                    [](const RunView& r) { return r.state == RunState::Done; }))
      fillTable();
    setStatus(tr("Study %1: %2 runs, to be written to %3. Press Run study.")
                  .arg(text(plan_->name()))
                  .arg(runs_.size())
                  .arg(dir));
  }
  run_->setText(done > 0 && done < static_cast<int>(runs_.size()) ? tr("Resume study")
                                                                  : tr("Run study"));
  progress_->setRange(0, std::max<int>(1, static_cast<int>(runs_.size())));
  progress_->setValue(done);
  redrawCurves();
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
  plan_ = std::move(plan);
  fillTable();
  fillPanels();
  const bool replace = overwrite_->isChecked();
  if (!replace) showFolderResults();  // the runs that are kept
  saveChoices();

  StudyOptions options;
  options.threads = threads_->value();
  options.folder = fs::path(QDir(dir).absolutePath().toStdString());
  options.finishedRuns =
      replace ? StudyOptions::FinishedRuns::Replace : StudyOptions::FinishedRuns::Keep;
  options.progressUpdates = 50;
  // Data paths of the study: as written, beside the study file, or (a bare name) bundled.
  const QString studyFolder = QFileInfo(studyPath_).absolutePath();
  options.resolvePath = [studyFolder](const std::string& p) {
    return resolveDataFile(QString::fromStdString(p), studyFolder).toStdString();
  };
  study_ = std::make_shared<Study>(*plan_, std::move(options));

  auto* worker = new StudyWorker(study_);
  QThread* thread = moveToWorkerThread(worker, nullptr, "StudyWorker");
  connect(worker, &StudyWorker::progress, this, &ExperimentsPanel::onProgress);
  connect(worker, &StudyWorker::prepared, this, [this](const std::vector<int>& kept) {
    setStatus(tr("Training %1 runs (%2 finished runs kept)")
                  .arg(runs_.size() - kept.size())
                  .arg(kept.size()));
  });
  connect(worker, &StudyWorker::finished, this, &ExperimentsPanel::onStudyDone);
  thread_ = thread;
  setState(State::Running);
  setStatus(tr("Loading the current fields and planning every mission…"));
  thread->start();
  return true;
}

void ExperimentsPanel::cancel() {
  if (!isRunning() || !study_) return;
  study_->cancel();
  cancel_->setEnabled(false);
  setStatus(tr("Cancelling…"));
}

bool ExperimentsPanel::confirmClose() {
  if (!isRunning()) return true;
  if (!quietErrors_) {
    const auto answer = QMessageBox::question(
        this, tr("A study is running"),
        tr("Stop the study and quit? The finished runs are kept and summarised in summary.csv; "
           "the study resumes from them when you run it again."),
        QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
    if (answer != QMessageBox::Yes) return false;
  }
  const std::shared_ptr<Study> study = study_;
  shutdown();
  // The worker has stopped; the study is this thread's now. Its finished runs' tables:
  try {
    if (study && !study->records(nullptr).empty()) study->finish(true, false);
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
  }
  return true;
}

void ExperimentsPanel::shutdown() {
  if (study_) study_->cancel();
  if (thread_) thread_->wait();
}

void ExperimentsPanel::onProgress(const SweepProgress& p) {
  if (p.run < 0 || p.run >= static_cast<int>(runs_.size())) return;
  RunView& v = runs_[p.run];
  v.state = p.state;
  v.episodesDone = p.episodesDone;
  v.episodesTotal = p.episodesTotal;
  v.meanStepsLast100 = p.meanStepsLast100;
  if (p.episodesDone > 0) samples_[p.run].push_back({p.episodesDone, p.meanStepsLast100});
  if (p.state == RunState::Done) {
    v.greedySteps = p.greedySteps;
    v.gap = p.optimalityGap > 0 ? p.optimalityGap : std::nan("");
  }
  setRow(p.run);
  updateCounts();
  if (!replotTimer_.isActive()) replotTimer_.start();
}

void ExperimentsPanel::updateCounts() {
  int done = 0, training = 0;
  for (const RunView& v : runs_) {
    done += v.state == RunState::Done;
    training += v.state == RunState::Training;
  }
  progress_->setValue(done);
  if (study_ && !study_->cancelled())
    setStatus(tr("%1 of %2 runs finished, %3 training").arg(done).arg(runs_.size()).arg(training));
}

void ExperimentsPanel::onStudyDone(const StudyOutcome& outcome) {
  study_.reset();
  replotTimer_.stop();
  if (outcome.end == StudyOutcome::End::Failed) {
    setState(State::Failed);
    showError(tr("Study failed"), outcome.error);
    emit finished(state_);
    return;
  }
  for (const SweepRecord& r : outcome.records) showRecord(r);
  for (size_t k = 0; k < runs_.size(); ++k) {
    if (runs_[k].state != RunState::Done) runs_[k].state = RunState::Cancelled;
    setRow(static_cast<int>(k));
  }
  const int done = static_cast<int>(outcome.records.size());
  progress_->setValue(done);
  const QString dir = outputFolder();
  if (outcome.end == StudyOutcome::End::Cancelled) {
    setState(State::Cancelled);
    run_->setText(tr("Resume study"));
    setStatus(tr("Cancelled: %1 of %2 runs finished and are kept in %3. Press Resume study to "
                 "train the rest.")
                  .arg(done)
                  .arg(runs_.size())
                  .arg(dir));
    redrawCurves();
    emit finished(state_);
    return;
  }
  finalCurves_ = outcome.curves;
  run_->setText(tr("Run study"));
  QString plotError;
  const bool plotted = writeSweepPlots(finalCurves_, QDir(dir).filePath("plots/sweep"),
                                       text(studyFigureTitle(*plan_)), &plotError, 50);
  redrawCurves();
  setState(State::Finished);
  if (!plotted) {
    showError(tr("Cannot draw the study figure"), plotError);
  } else {
    setStatus(
        tr("Finished %1 runs: %2/summary.csv, curves.csv, plots/sweep.png").arg(done).arg(dir));
  }
  emit finished(state_);
}

void ExperimentsPanel::redrawCurves() {
  if (!plan_ || panelBox_->count() == 0) {
    curves_->clearGraphs();
    curves_->replot(QCustomPlot::rpQueuedReplot);
    return;
  }
  drawStudyPanel(curves_, *plan_, panelBox_->currentText(), finalCurves_, samples_);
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
