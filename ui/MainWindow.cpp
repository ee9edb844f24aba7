// SPDX-License-Identifier: GPL-3.0-or-later
#include "MainWindow.h"

#include <QAction>
#include <QCloseEvent>
#include <QCoreApplication>
#include <QDir>
#include <QDockWidget>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QResizeEvent>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <algorithm>

#include "DataPaths.h"
#include "DataToolBar.h"
#include "ExperimentsPanel.h"
#include "LoadIndicator.h"
#include "MapView.h"
#include "MissionActions.h"
#include "RunView.h"
#include "StartupGuard.h"
#include "TrainingPanel.h"
#include "TrainingPlots.h"
#include "ocean/IsolatedRead.h"

namespace oceanrl::ui {
namespace {

// The local file of a drag and drop, or empty.
QString droppedFile(const QMimeData* m) {
  const QList<QUrl> urls = m->hasUrls() ? m->urls() : QList<QUrl>();
  return !urls.isEmpty() && urls.first().isLocalFile() ? urls.first().toLocalFile() : QString();
}

}  // namespace

QString MainWindow::bundledDataPath() { return findDataFile(kBundledFile); }

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  // The GUI thread allocates while the loader reads (core/ocean/IsolatedRead.h).
  readInProcessUnderAddressSanitizer();
  setWindowTitle(QStringLiteral("oceanrl"));
  setAcceptDrops(true);
  session_ = new FieldSession(this);
  loader_ = new FieldLoader(this);
  training_ = new TrainingController(this);
  policies_ = new PolicyActions(session_, training_, this);
  planner_ = new BaselinePlanner(this);
  // The obstacle set a plan kept out of is drawn with it (the start, an opened file, a new
  // mission or obstacle setting, a run's start).
  connect(planner_, &BaselinePlanner::planned, this,
          [this](const OptimalBaseline& b) { map_->setObstacles(b.obstacles); });
  map_ = new MapView(this);
  panel_ = new TrainingPanel;
  plots_ = new TrainingPlots;
  // The Experiments tab reopens the last study as it is made: a start that dies there
  // names it next time.
  StartupGuard::restoring(StartupStage::Kind::Study,
                          QSettings().value("experiments/study").toString());
  experiments_ = new ExperimentsPanel;
  StartupGuard::restoring(StartupStage::Kind::Settings);
  view_ = new RunView(training_, planner_, panel_, plots_, map_, this);
  missions_ = new MissionActions(this);
  refreshTimer_.setSingleShot(true);
  connect(&refreshTimer_, &QTimer::timeout, this, &MainWindow::refresh);
  buildActions();
  view_->attachDataBar(data_, session_);  // pace, play and Replay
  buildLayout();
  wireTraining();
  wireLoading();
  connect(map_, &MapView::startPicked, this, [this](LonLat p) { setStart(p); });
  connect(map_, &MapView::goalPicked, this, [this](LonLat p) { setGoal(p); });
  connect(map_, &MapView::hovered, hoverLabel_, &QLabel::setText);
  connect(panel_, &TrainingPanel::startRequested, this, [this] { startTraining(); });
  connect(panel_, &TrainingPanel::pauseRequested, this, &MainWindow::pauseTraining);
  connect(panel_, &TrainingPanel::resumeRequested, this, &MainWindow::resumeTraining);
  connect(panel_, &TrainingPanel::stopRequested, this, &MainWindow::stopTraining);
  connect(panel_, &TrainingPanel::resetRequested, this, &MainWindow::resetResults);
  connect(panel_, &TrainingPanel::missionEdited, this, &MainWindow::onMissionEdited);
  connect(policies_, &PolicyActions::continuesChanged, this,
          [this] { panel_->showLoadedPolicy(policies_->continuesText()); });
  connect(panel_, &TrainingPanel::dropPolicyRequested, this, [this] {
    if (isTraining()) return;
    policies_->forget();
    showStatus(tr("The loaded policy is dropped: Start trains a fresh learner"));
  });
  connect(panel_, &TrainingPanel::planSettingEdited, this, [this] {
    if (!isTraining()) requestBaseline();
  });
  // 1500x950, or the screen's free area where that is smaller (a 1024x700 screen).
  const QRect free = screen() ? screen()->availableGeometry() : QRect(0, 0, 1500, 950);
  resize(std::min(1500, free.width()), std::min(950, free.height()));
  sizeBottomDocks();
}

void MainWindow::sizeBottomDocks(bool onlyShrink) {
  // The curves and study docks: 290 px, less on a low screen so the map and the settings
  // keep room (30% of the height).
  auto* bottom = findChild<QDockWidget*>("plotsDock");
  if (!bottom) return;
  const int wanted = std::min(290, height() * 3 / 10);
  if (onlyShrink && bottom->height() <= wanted) return;
  resizeDocks({bottom}, {wanted}, Qt::Vertical);
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  // A window made lower keeps the bottom docks within 30% of it (a larger one keeps the
  // height the user gave them).
  if (docksPlaced_ && event->size().height() < event->oldSize().height()) sizeBottomDocks(true);
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  // Once, at the size the window is shown at, unless the user's layout was restored.
  if (docksPlaced_) return;
  docksPlaced_ = true;
  sizeBottomDocks();
}

void MainWindow::fitFrameToScreen() {
  if (!screen() || isMaximized() || isFullScreen()) return;
  const QRect free = screen()->availableGeometry();
  const QRect frame = frameGeometry();
  if (free.contains(frame)) return;
  const int frameW = frame.width() - width(), frameH = frame.height() - height();
  resize(std::min(width(), free.width() - frameW), std::min(height(), free.height() - frameH));
  const QRect now = frameGeometry();
  move(std::clamp(now.left(), free.left(), std::max(free.left(), free.right() - now.width() + 1)),
       std::clamp(now.top(), free.top(), std::max(free.top(), free.bottom() - now.height() + 1)));
}

MainWindow::~MainWindow() {
  training_->shutdown();
  experiments_->shutdown();
}

void MainWindow::buildActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open NetCDF…"), this, [this] {
    const QString p = QFileDialog::getOpenFileName(
        this, tr("Open a current field"),
        currentFile().isEmpty() ? QDir::currentPath() : QFileInfo(currentFile()).absolutePath(),
        tr("NetCDF files (*.nc *.nc4 *.cdf);;All files (*)"));
    if (!p.isEmpty()) requestOpen(p);
  });
  open->setShortcut(QKeySequence::Open);
  recentMenu_ = file->addMenu(tr("Open &recent"));
  file->addSeparator();
  view_->addExportActions(
      file, this, [this] { return baseline() && baseline()->steps > 0 ? baseline()->steps : -1; });
  file->addSeparator();
  policies_->addActions(file, this);
  missions_->addActions(file);
  pathChecks_ = new PathCheckActions([this] { return field(); },
                                     [this] { return currentRunSettings(); }, map_, this);
  pathChecks_->addActions(file, this);
  connect(policies_, &PolicyActions::loadChosen, this,
          [this](const QString& path) { startPolicyLoad(path, {}); });
  connect(policies_, &PolicyActions::saveChosen, this, [this](const QString& p) {
    QString error;
    if (!savePolicy(p, &error)) showError(tr("Cannot save the policy"), error);
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  trainMore_ = run->addAction(tr("Train &more"), this, &MainWindow::trainMore);
  trainMore_->setToolTip(tr("Train the last run's learner further, with the same settings"));
  trainMore_->setEnabled(false);

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  const RunView::Layers& layers = view_->addLayerActions(viewMenu_);
  showCurrents_ = layers.currents;
  showPolicy_ = layers.policy;
  showValue_ = layers.value;
  showOptimal_ = layers.optimal;
  viewMenu_->addSeparator();
  QAction* fit = viewMenu_->addAction(tr("&Fit map"), map_, [this] { map_->fitToField(); });
  fit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
  viewMenu_->addSeparator();  // the docks' toggles follow (buildLayout)

  data_ = new DataToolBar(this);
  addToolBar(data_);
  addToolBarBreak();
  addToolBar(data_->paceBar());
  data_->insertAction(data_->actions().value(0), open);
  connect(data_, &DataToolBar::depthChosen, this, &MainWindow::requestDepth);
  connect(data_, &DataToolBar::timeChosen, this, [this](int v) {
    session_->setTimeIndex(v);
    map_->setTimeIndex(v);
    data_->showTime(*session_);
    if (!isTraining()) requestBaseline();  // a run keeps the hour it started with
  });
  // The map's layers on the second row, beside the pace: on the first they went behind the
  // overflow button on a 1024-pixel screen.
  auto* layersBar = new QToolBar(tr("Map layers"), this);
  layersBar->setObjectName("layersToolBar");
  layersBar->setMovable(false);
  for (QAction* a : {fit, showCurrents_, showPolicy_, showValue_, showOptimal_})
    layersBar->addAction(a);
  addToolBar(layersBar);
}

void MainWindow::buildLayout() {
  setCentralWidget(map_);
  // The panel scrolls its settings itself, so its run controls stay in view; the bottom
  // docks keep the window's whole width (a study's table needs it).
  auto dock = [this](const QString& title, const char* name, QWidget* w, Qt::DockWidgetArea a) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(w);
    addDockWidget(a, d);
    viewMenu_->addAction(d->toggleViewAction());  // closable, and back from View
    return d;
  };
  dock(tr("Mission and training"), "trainingDock", panel_, Qt::LeftDockWidgetArea);
  QDockWidget* bottom = dock(tr("Learning curves"), "plotsDock", plots_, Qt::BottomDockWidgetArea);
  tabifyDockWidget(
      bottom, dock(tr("Experiments"), "experimentsDock", experiments_, Qt::BottomDockWidgetArea));
  tabifyDockWidget(
      bottom, dock(tr("Mission"), "missionDock", missions_->panel(), Qt::BottomDockWidgetArea));
  bottom->raise();
  connect(experiments_, &ExperimentsPanel::statusChanged, this, [this](const QString& t) {
    statusBar()->showMessage(tr("Experiments: %1").arg(t), 10000);
  });
  // The hover readout keeps the width of its longest text (MapView::describePoint), so it
  // neither jumps nor is squeezed away by a message.
  hoverLabel_ = new QLabel;
  hoverLabel_->setMinimumWidth(hoverLabel_->fontMetrics().horizontalAdvance(QStringLiteral(
                                   "lon -180.0000°, lat -90.0000°   u -0.000 m/s   v -0.000 m/s  "
                                   " speed 0.000 m/s")) +
                               hoverLabel_->fontMetrics().averageCharWidth());
  hoverLabel_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Preferred);
  dataLabel_ = new QLabel;
  loadIndicator_ = new LoadIndicator;
  statusBar()->addPermanentWidget(loadIndicator_);
  statusBar()->addPermanentWidget(hoverLabel_, 0);
  statusBar()->addPermanentWidget(dataLabel_);
}

void MainWindow::wireTraining() {
  connect(view_, &RunView::changed, this, &MainWindow::scheduleRefresh);
  connect(view_, &RunView::greedyShown, this, &MainWindow::updateResultText);
  connect(view_, &RunView::planShown, this, [this] {
    updateResultText();
    emit baselineReady();
  });
  connect(view_, &RunView::message, this, [this](const QString& text, bool error) {
    error ? showError(tr("oceanrl"), text) : showStatus(text);
  });
  connect(training_, &TrainingController::stateChanged, this, [this](auto s) {
    trainMore_->setEnabled(s == TrainingController::State::Idle && training_->trainer() &&
                           training_->request().field == field());
  });
  connect(training_, &TrainingController::finished, this, &MainWindow::onFinished);
}

void MainWindow::showError(const QString& title, const QString& text) {
  lastError_ = text;
  statusBar()->showMessage(text, 15000);
  if (quietErrors_) return;
  auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::setQuietErrors(bool quiet) {
  quietErrors_ = quiet;
  experiments_->setQuietErrors(quiet);
  if (pathChecks_) pathChecks_->setQuiet(quiet);
}

void MainWindow::showStatus(const QString& text) { statusBar()->showMessage(text, 10000); }

void MainWindow::showMessage(const QString& text, int ms) { statusBar()->showMessage(text, ms); }

void MainWindow::showSlice() {
  resetResults();
  planner_->clear();
  data_->showSession(*session_);
  map_->setField(field(), session_->timeIndex());
  if (QAction* shore = view_->layers().shoreline) {
    shore->setEnabled(map_->hasShoreline());
    shore->setStatusTip(map_->shorelineSource());
  }
  if (session_->placeMission(session_->mission(), currentRunSettings().environment))
    showStatus(
        tr("The saved mission is not in open water here: start and goal were placed "
           "automatically; click the map to change them"));
  applyMission(session_->mission());
  dataLabel_->setText(session_->sliceText());
}

void MainWindow::applyMission(const MissionSettings& m) {
  session_->setMission(m);
  panel_->setMission(m);
  map_->setMission(m.start, m.goal, session_->goalRadiusMetres(m));
  map_->setMissionVisible(field() != nullptr);
  if (!isTraining()) requestBaseline();
  updateResultText();
}

void MainWindow::requestBaseline() {
  if (!field()) return;
  planner_->requestIfChanged(field(), currentRunSettings());
  view_->showPlanRequested();
  updateResultText();
  scheduleRefresh();
}

void MainWindow::updateResultText() {
  const MissionSettings& m = mission();
  // Through the water clear of the obstacle set (a run that trains was checked at Start).
  const bool connected = isTraining() || session_->connected(m, currentRunSettings().environment);
  resultText_ = view_->showResults(connected);
  missions_->refresh();
}

bool MainWindow::setMissionPoint(bool start, LonLat p) {
  MissionSettings m = mission();
  (start ? m.start : m.goal) = p;
  return proposeMission(m, start ? tr("Start") : tr("Goal"));
}

void MainWindow::onMissionEdited() { proposeMission(panel_->mission(), QString()); }

bool MainWindow::proposeMission(const MissionSettings& m, const QString& what) {
  QString message = tr("Stop training to change the mission");
  const bool ok =
      !isTraining() && session_->accepts(m, currentRunSettings().environment, what, &message);
  if (!ok) lastError_ = message;
  applyMission(ok ? m : mission());
  if (!message.isEmpty()) showStatus(message);
  return ok;
}

bool MainWindow::startTraining() {
  if (isTraining()) return false;
  const RunSettings s = currentRunSettings();
  requestBaseline();  // the plan, and the obstacles drawn, of what is trained
  if (const QString problem = session_->runProblem(s); !problem.isEmpty()) {
    showError(tr("Cannot train"), problem);
    return false;
  }
  if (!continuesFromPolicy())
    return launch(TrainingRequest{field(), s, {}, 0}, tr("Training %1 episodes…"));
  QString error;
  auto request = policies_->continueRequest(s, &error);
  if (!request)
    showError(tr("Cannot start from the loaded policy"),
              error + tr("\n\nOr press Drop beside the policy in the panel to train a fresh "
                         "learner."));
  return launch(std::move(request), tr("Training %1 episodes from the policy %2…")
                                        .arg("%1", QFileInfo(policies_->path()).fileName()));
}

bool MainWindow::trainMore() {
  if (isTraining() || !training_->trainer()) return false;
  TrainingRequest r = training_->trainMoreRequest();
  if (r.field != field()) {
    showError(tr("Cannot train more"), tr("The last run trained on another field or slice"));
    return false;
  }
  return launch(std::move(r), tr("Training %1 more episodes…"));
}

bool MainWindow::launch(std::optional<TrainingRequest> request, const QString& what) {
  if (!request) return false;
  const int episodes = request->settings.learner.episodes;
  resetResults();
  requestBaseline();
  view_->prepare(*request);
  if (!training_->start(std::move(*request))) return false;
  showStatus(what.arg(episodes));
  return true;
}

void MainWindow::resumeTraining() {
  training_->resume();
  showStatus(tr("Resumed"));
}

void MainWindow::stopTraining() {
  if (!isTraining()) return;
  training_->stop();
  showStatus(tr("Stopping…"));
}

void MainWindow::resetResults() {
  if (isTraining()) return;
  training_->clearResults();
  view_->clear();
  updateResultText();
}

void MainWindow::onFinished(bool completed) {
  showStatus(view_->finishedText(completed));
  refresh();
  emit trainingFinished(completed);
}

void MainWindow::scheduleRefresh() {
  if (refreshTimer_.isActive()) return;
  // At most one redraw per ~33 ms, and no later than 33 ms after the previous one.
  const qint64 since = sinceRefresh_.isValid() ? sinceRefresh_.elapsed() : 1000;
  refreshTimer_.start(static_cast<int>(std::max<qint64>(0, 33 - since)));
}

void MainWindow::refresh() {
  ++refreshes_;
  sinceRefresh_.start();
  map_->replot(QCustomPlot::rpImmediateRefresh);
  plots_->replot();
}

bool MainWindow::savePolicy(const QString& path, QString* error) {
  QString why;
  if (!policies_->save(path, &why)) {
    lastError_ = why;
    if (error) *error = why;
    return false;
  }
  showStatus(isTraining() ? tr("Saving the policy to %1…").arg(path)
                          : tr("Saved the policy to %1").arg(path));
  return true;
}

bool MainWindow::loadPolicy(const QString& path) {
  std::optional<bool> result;
  startPolicyLoad(path, [&result](bool ok) { result = ok; });
  // The window stays responsive while the file is read off the GUI thread.
  while (!result && policies_->loading())
    QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
  return result.value_or(false);  // false too when a newer load or the window cancelled it
}

void MainWindow::startPolicyLoad(const QString& path, std::function<void(bool)> then) {
  auto finish = [this, then](std::optional<PolicyActions::Loaded> loaded, const QString& why) {
    const QString error =
        loaded && isTraining() ? tr("Stop training before loading a policy") : why;
    if (!loaded || isTraining()) {
      showError(tr("Cannot load the policy"), error);
      if (then) then(false);
      return;
    }
    resetResults();
    store_.applyToPanel(panel_, loaded->settings);
    applyMission(loaded->settings.mission);
    training_->setGreedy(loaded->replay, loaded->settings.data);
    emit policyLoaded();
    map_->setGreedyPath(loaded->replay.path);
    map_->setPolicyOverlay(loaded->overlay);
    updateResultText();
    showStatus(loaded->status);
    scheduleRefresh();
    if (then) then(true);
  };
  if (isTraining()) return finish(std::nullopt, tr("Stop training before loading a policy"));
  showStatus(tr("Reading the policy %1…").arg(QFileInfo(path).fileName()));
  policies_->startLoad(path, finish);
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  for (const QString& p : recent_)
    recentMenu_->addAction(QFileInfo(p).fileName(), this, [this, p] { requestOpen(p); })
        ->setToolTip(p);
  recentMenu_->setEnabled(!recent_.isEmpty());
}

void MainWindow::saveSettings() const {
  SettingsStore::saveRun(currentRunSettings());
  SettingsStore::saveWindow({saveGeometry(), saveState(), recent_, showCurrents_->isChecked(),
                             showPolicy_->isChecked(), showValue_->isChecked(),
                             static_cast<int>(map_->flowStyle())});
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!experiments_->confirmClose()) return event->ignore();
  policies_->cancelLoad();
  pathChecks_->cancel();
  training_->shutdown();
  experiments_->shutdown();
  saveSettings();
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!droppedFile(event->mimeData()).isEmpty()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QString file = droppedFile(event->mimeData());
  if (file.isEmpty()) return;
  event->acceptProposedAction();
  openPaths({file});  // a field, or a policy to load on the field shown
}

}  // namespace oceanrl::ui
