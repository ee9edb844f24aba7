// SPDX-License-Identifier: GPL-3.0-or-later
#include "MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QThread>
#include <QToolBar>
#include <QUrl>
#include <algorithm>
#include <cmath>
#include <exception>

#include "DataPaths.h"
#include "ExperimentsPanel.h"
#include "MapView.h"
#include "PlotExport.h"
#include "TrainingPanel.h"
#include "TrainingPlots.h"
#include "ocean/CfTime.h"
#include "rl/TileCoder.h"
#include "sim/Environment.h"

namespace oceanrl::ui {
namespace {

constexpr const char* kBundledFile = "caroms_scb_san_pedro_bay_surface_20220101.nc";
constexpr int kMaxRecent = 8;

QString lonLatText(LonLat p) {
  return QStringLiteral("%1°, %2°").arg(p.lon, 0, 'f', 4).arg(p.lat, 0, 'f', 4);
}

}  // namespace

QString MainWindow::bundledDataPath() { return findDataFile(kBundledFile); }

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(QStringLiteral("oceanrl"));
  setAcceptDrops(true);
  map_ = new MapView(this);
  panel_ = new TrainingPanel;
  plots_ = new TrainingPlots;
  experiments_ = new ExperimentsPanel;
  planner_ = new BaselinePlanner(this);
  connect(planner_, &BaselinePlanner::planned, this, &MainWindow::onBaselinePlanned);
  refreshTimer_.setSingleShot(true);
  refreshTimer_.setInterval(33);
  connect(&refreshTimer_, &QTimer::timeout, this, &MainWindow::refresh);
  buildActions();
  buildLayout();

  connect(map_, &MapView::startPicked, this, [this](LonLat p) { setStart(p); });
  connect(map_, &MapView::goalPicked, this, [this](LonLat p) { setGoal(p); });
  connect(map_, &MapView::hovered, hoverLabel_, &QLabel::setText);
  connect(panel_, &TrainingPanel::startRequested, this, [this] { startTraining(); });
  connect(panel_, &TrainingPanel::pauseRequested, this, &MainWindow::pauseTraining);
  connect(panel_, &TrainingPanel::resumeRequested, this, &MainWindow::resumeTraining);
  connect(panel_, &TrainingPanel::stopRequested, this, &MainWindow::stopTraining);
  connect(panel_, &TrainingPanel::resetRequested, this, &MainWindow::resetResults);
  connect(panel_, &TrainingPanel::missionEdited, this, &MainWindow::onMissionEdited);
  resize(1500, 950);
}

MainWindow::~MainWindow() {
  shutdownWorker();
  experiments_->shutdown();
}

void MainWindow::buildActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open NetCDF…"), this, [this] {
    const QString start = path_.isEmpty() ? QDir::currentPath() : QFileInfo(path_).absolutePath();
    const QString p =
        QFileDialog::getOpenFileName(this, tr("Open a current field"), start,
                                     tr("NetCDF files (*.nc *.nc4 *.cdf);;All files (*)"));
    if (!p.isEmpty()) openFile(p);
  });
  open->setShortcut(QKeySequence::Open);
  recentMenu_ = file->addMenu(tr("Open &recent"));
  file->addSeparator();
  file->addAction(tr("Export &map…"), this,
                  [this] { exportDialog(tr("Export map"), &MainWindow::exportMap, "map"); });
  file->addAction(tr("Export &steps plot…"), this, [this] {
    exportDialog(tr("Export steps plot"), &MainWindow::exportStepsPlot, "steps");
  });
  file->addAction(tr("Export &return plot…"), this, [this] {
    exportDialog(tr("Export return plot"), &MainWindow::exportReturnPlot, "return");
  });
  file->addAction(tr("Export learning curve (&CSV)…"), this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Export learning curve"),
                                                   "episodes.csv", tr("CSV (*.csv)"));
    QString error;
    if (!p.isEmpty() && !exportLearningCurve(p, &error)) showError(tr("Export failed"), error);
  });
  file->addSeparator();
  savePolicy_ = file->addAction(tr("Save &policy…"), this, [this] {
    const QString start =
        QDir(path_.isEmpty() ? QDir::currentPath() : QFileInfo(path_).absolutePath())
            .filePath("policy.nc");
    const QString p =
        QFileDialog::getSaveFileName(this, tr("Save policy"), start, tr("Policy files (*.nc)"));
    if (p.isEmpty()) return;
    QString error;
    if (!savePolicy(QFileInfo(p).suffix().isEmpty() ? p + ".nc" : p, &error))
      showError(tr("Cannot save the policy"), error);
  });
  savePolicy_->setToolTip(
      tr("Write the learned policy as policy.nc (replay it with Load policy "
         "or `oceanrl evaluate --policy`)"));
  file->addAction(tr("&Load policy…"), this, [this] {
    const QString p = QFileDialog::getOpenFileName(
        this, tr("Load policy"),
        path_.isEmpty() ? QDir::currentPath() : QFileInfo(path_).absolutePath(),
        tr("Policy files (*.nc);;All files (*)"));
    if (!p.isEmpty()) loadPolicy(p);
  });
  continueFromPolicy_ = file->addAction(tr("Start from the loaded policy"));
  continueFromPolicy_->setCheckable(true);
  continueFromPolicy_->setEnabled(false);
  continueFromPolicy_->setToolTip(
      tr("Start training from the loaded policy's weights instead of a fresh learner"));
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  showCurrents_ = view->addAction(tr("Current &arrows"));
  showCurrents_->setCheckable(true);
  showCurrents_->setChecked(true);
  connect(showCurrents_, &QAction::toggled, map_, &MapView::setCurrentArrowsVisible);
  showPolicy_ = view->addAction(tr("&Greedy actions"));
  showPolicy_->setCheckable(true);
  showPolicy_->setToolTip(tr("Arrows of the learned policy's greedy action"));
  connect(showPolicy_, &QAction::toggled, this, [this](bool on) {
    map_->setPolicyArrowsVisible(on);
    updateOverlayRequest();
  });
  showValue_ = view->addAction(tr("&Value function"));
  showValue_->setCheckable(true);
  showValue_->setToolTip(tr("Learned state value max over actions, as a colour map"));
  connect(showValue_, &QAction::toggled, this, [this](bool on) {
    map_->setValueMapVisible(on);
    updateOverlayRequest();
  });
  showOptimal_ = view->addAction(tr("&Time-optimal path"));
  showOptimal_->setCheckable(true);
  showOptimal_->setChecked(true);
  showOptimal_->setToolTip(
      tr("The fastest path at full speed for this mission (the baseline of "
         "the optimality gap)"));
  connect(showOptimal_, &QAction::toggled, map_, &MapView::setOptimalPathVisible);
  view->addSeparator();
  QAction* fit = view->addAction(tr("&Fit map"), map_, [this] { map_->fitToField(); });
  fit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));

  QToolBar* bar = addToolBar(tr("Data"));
  bar->setObjectName("dataToolBar");
  bar->setMovable(false);
  bar->addAction(open);
  bar->addSeparator();
  bar->addWidget(new QLabel(tr(" Depth ")));
  depth_ = new QComboBox;
  depth_->setToolTip(tr("Slice of the file: the surface, or a depth where the file allows it"));
  depth_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  bar->addWidget(depth_);
  connect(depth_, qOverload<int>(&QComboBox::activated), this, [this](int) {
    const double d = depth_->currentData().toDouble();
    setDepth(d < 0, d < 0 ? 0.0 : d);
  });
  bar->addSeparator();
  bar->addWidget(new QLabel(tr(" Time ")));
  time_ = new QSlider(Qt::Horizontal);
  time_->setMinimumWidth(260);
  time_->setToolTip(tr("Model hour shown and used as the start hour of training"));
  bar->addWidget(time_);
  timeLabel_ = new QLabel;
  timeLabel_->setMinimumWidth(230);
  bar->addWidget(timeLabel_);
  connect(time_, &QSlider::valueChanged, this, [this](int v) {
    map_->setTimeIndex(v);
    updateTimeLabel();
    // A run keeps the hour it started with, and so does its baseline.
    if (!isTraining() && field_) requestBaseline(currentRunSettings());
  });
  bar->addSeparator();
  bar->addAction(fit);
  bar->addAction(showCurrents_);
  bar->addAction(showPolicy_);
  bar->addAction(showValue_);
  bar->addAction(showOptimal_);
}

void MainWindow::buildLayout() {
  setCentralWidget(map_);
  auto* scroll = new QScrollArea;
  scroll->setWidget(panel_);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(panel_->sizeHint().width() + 24);
  auto* left = new QDockWidget(tr("Mission and training"), this);
  left->setObjectName("trainingDock");
  left->setWidget(scroll);
  left->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::LeftDockWidgetArea, left);
  auto* bottom = new QDockWidget(tr("Learning curves"), this);
  bottom->setObjectName("plotsDock");
  bottom->setWidget(plots_);
  bottom->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::BottomDockWidgetArea, bottom);
  auto* studies = new QDockWidget(tr("Experiments"), this);
  studies->setObjectName("experimentsDock");
  studies->setWidget(experiments_);
  studies->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::BottomDockWidgetArea, studies);
  tabifyDockWidget(bottom, studies);
  bottom->raise();
  resizeDocks({bottom}, {290}, Qt::Vertical);
  connect(experiments_, &ExperimentsPanel::statusChanged, this, [this](const QString& t) {
    statusBar()->showMessage(tr("Experiments: %1").arg(t), 10000);
  });
  hoverLabel_ = new QLabel;
  hoverLabel_->setMinimumWidth(520);
  dataLabel_ = new QLabel;
  statusBar()->addPermanentWidget(hoverLabel_);
  statusBar()->addPermanentWidget(dataLabel_);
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
}

void MainWindow::showStatus(const QString& text) { statusBar()->showMessage(text, 10000); }

bool MainWindow::openFile(const QString& path) {
  std::unique_ptr<OceanReader> reader;
  DatasetInfo info;
  try {
    reader = openOceanFile(path.toStdString());
    info = reader->info();
  } catch (const std::exception& e) {
    showError(tr("Cannot open file"), QString::fromStdString(e.what()));
    return false;
  }
  if (isTraining()) shutdownWorker();
  std::swap(reader_, reader);
  std::swap(info_, info);
  const QString oldPath = path_;
  path_ = QFileInfo(path).absoluteFilePath();
  if (!loadSlice(true, 0.0)) {
    std::swap(reader_, reader);
    std::swap(info_, info);
    path_ = oldPath;
    return false;
  }
  fillDepthChoices();
  addRecentFile(path_);
  setWindowTitle(QStringLiteral("oceanrl — %1").arg(QFileInfo(path_).fileName()));
  showStatus(tr("Opened %1").arg(path_));
  emit fileLoaded(path_);
  return true;
}

bool MainWindow::loadSlice(bool surface, double depthMetres) {
  if (!reader_) return false;
  std::shared_ptr<FlowField> field;
  try {
    SliceRequest req;
    req.surface = surface;
    req.depthMetres = depthMetres;
    field = std::make_shared<FlowField>(reader_->read(req));
  } catch (const std::exception& e) {
    showError(tr("Cannot read the currents"), QString::fromStdString(e.what()));
    return false;
  }
  if (field->nx() < 2 || field->ny() < 2 || field->nt() < 1) {
    showError(tr("Cannot read the currents"), tr("%1 has no usable grid").arg(path_));
    return false;
  }
  if (isTraining()) shutdownWorker();
  resetResults();
  baseline_.reset();
  field_ = field;
  surface_ = surface;
  depthMetres_ = depthMetres;
  const int t = std::clamp(time_->value(), 0, field_->nt() - 1);
  {
    const QSignalBlocker block(time_);
    time_->setRange(0, field_->nt() - 1);
    time_->setValue(t);
    time_->setEnabled(field_->nt() > 1);
  }
  map_->setField(field_, t);
  updateTimeLabel();
  chooseMissionForField();
  dataLabel_->setText(tr("%1 · %2 · %3×%4 nodes · %5 h")
                          .arg(QString::fromStdString(info_.family),
                               surface ? tr("surface") : tr("%1 m").arg(depthMetres))
                          .arg(field_->nx())
                          .arg(field_->ny())
                          .arg(field_->nt()));
  return true;
}

void MainWindow::fillDepthChoices() {
  const QSignalBlocker block(depth_);
  depth_->clear();
  depth_->addItem(tr("Surface"), -1.0);
  if (info_.depthInterpolation) {
    // Round depths a user thinks in, down to the deepest level of a z-level file.
    double deepest = 1e9;
    const bool zLevels =
        QString::fromStdString(info_.verticalKind).contains("z", Qt::CaseInsensitive);
    if (zLevels && !info_.levels.empty())
      deepest = *std::max_element(info_.levels.begin(), info_.levels.end());
    std::vector<double> depths;
    for (double d : {5.0, 10.0, 20.0, 30.0, 50.0, 75.0, 100.0, 150.0, 200.0, 300.0, 500.0, 1000.0,
                     2000.0, 3000.0})
      if (d <= deepest) depths.push_back(d);
    if (!surface_ && std::find(depths.begin(), depths.end(), depthMetres_) == depths.end())
      depths.push_back(depthMetres_), std::sort(depths.begin(), depths.end());
    for (double d : depths) depth_->addItem(tr("%1 m").arg(d, 0, 'g', 5), d);
  }
  depth_->setEnabled(depth_->count() > 1);
  depth_->setToolTip(info_.depthInterpolation
                         ? tr("Depth of the slice")
                         : tr("Surface only: %1").arg(QString::fromStdString(info_.depthNote)));
  int index = 0;
  for (int k = 1; k < depth_->count(); ++k)
    if (!surface_ && std::abs(depth_->itemData(k).toDouble() - depthMetres_) < 1e-9) index = k;
  depth_->setCurrentIndex(index);
}

bool MainWindow::setDepth(bool surface, double depthMetres) {
  if (!surface && !info_.depthInterpolation) {
    showError(tr("Depth not available"),
              tr("%1 offers the surface only: %2")
                  .arg(QFileInfo(path_).fileName(), QString::fromStdString(info_.depthNote)));
    fillDepthChoices();
    return false;
  }
  const bool ok = loadSlice(surface, depthMetres);
  fillDepthChoices();
  return ok;
}

void MainWindow::setTimeIndex(int index) { time_->setValue(index); }

void MainWindow::updateTimeLabel() {
  if (!field_ || field_->times().empty()) {
    timeLabel_->clear();
    return;
  }
  const int t = std::clamp(time_->value(), 0, static_cast<int>(field_->times().size()) - 1);
  const double hours = (field_->times()[t] - field_->times().front()) / 3600.0;
  timeLabel_->setText(tr(" %1  (+%2 h, %3 of %4)")
                          .arg(QString::fromStdString(isoUtc(field_->times()[t])))
                          .arg(hours, 0, 'f', 1)
                          .arg(t + 1)
                          .arg(field_->nt()));
}

QString MainWindow::landCheck(LonLat p) const {
  if (!field_) return tr("no current field is loaded");
  const Vec2 xy = field_->projection().toXY(p);
  if (!field_->inside(xy.x, xy.y)) return tr("%1 is outside the data region").arg(lonLatText(p));
  if (!field_->isWater(xy.x, xy.y)) return tr("%1 is on land").arg(lonLatText(p));
  return QString();
}

double MainWindow::goalRadiusMetres(const MissionSettings& m) const {
  if (m.goalRadiusMetres > 0.0) return m.goalRadiusMetres;
  if (!field_) return 0.0;
  const Vec2 a = field_->projection().toXY(m.start), b = field_->projection().toXY(m.goal);
  return m.goalRadiusFraction * std::hypot(b.x - a.x, b.y - a.y);
}

void MainWindow::applyMission(const MissionSettings& m) {
  mission_ = m;
  panel_->setMission(m);
  map_->setMission(m.start, m.goal, goalRadiusMetres(m));
  map_->setMissionVisible(field_ != nullptr);
  if (field_ && !isTraining()) requestBaseline(currentRunSettings());
}

RunSettings MainWindow::currentRunSettings() const {
  RunSettings s = panel_->settings();
  s.mission = mission_;
  s.data.path = path_.toStdString();
  s.data.surface = surface_;
  s.data.depthMetres = depthMetres_;
  s.data.timeIndex = time_->value();
  return s;
}

void MainWindow::requestBaseline(const RunSettings& settings) {
  if (!field_) return;
  const OptimalBaseline* have = baseline_ ? &*baseline_ : nullptr;
  // Nothing to plan again when mission, vehicle and current rule are those planned.
  if (have && !baselinePending()) {
    const RunSettings& a = have->settings;
    const bool same = a.mission.start.lon == settings.mission.start.lon &&
                      a.mission.start.lat == settings.mission.start.lat &&
                      a.mission.goal.lon == settings.mission.goal.lon &&
                      a.mission.goal.lat == settings.mission.goal.lat &&
                      a.mission.goalRadiusMetres == settings.mission.goalRadiusMetres &&
                      a.mission.goalRadiusFraction == settings.mission.goalRadiusFraction &&
                      a.vehicle.vmax == settings.vehicle.vmax &&
                      a.vehicle.dt == settings.vehicle.dt &&
                      a.data.timeIndex == settings.data.timeIndex &&
                      a.data.timeVarying == settings.data.timeVarying &&
                      a.data.pastLastTime == settings.data.pastLastTime;
    if (same) return;
  }
  baseline_.reset();
  map_->setOptimalPath({});
  plots_->setOptimalSteps(-1);
  planner_->request(field_, settings);
  updateResultText();
  scheduleRefresh();
}

bool MainWindow::baselinePending() const {
  return planner_->lastRequest() > 0 &&
         (!baseline_ || baseline_->request != planner_->lastRequest());
}

void MainWindow::onBaselinePlanned(const OptimalBaseline& b) {
  baseline_ = b;
  map_->setOptimalPath(b.path);
  plots_->setOptimalSteps(b.steps);
  updateResultText();
  scheduleRefresh();
  emit baselineReady();
}

std::optional<double> MainWindow::optimalityGap() const {
  if (!lastGreedy_ || !baseline_) return std::nullopt;
  const double gap =
      oceanrl::optimalityGap(lastGreedy_->steps, lastGreedy_->reachedGoal, baseline_->steps);
  return gap > 0 ? std::optional<double>(gap) : std::nullopt;
}

void MainWindow::updateResultText() {
  QStringList lines;
  if (lastGreedy_) {
    const RolloutResult& r = *lastGreedy_;
    lines << (r.reachedGoal
                  ? tr("Greedy policy reaches the goal in %1 steps (%2 h of travel).")
                        .arg(r.steps)
                        .arg(r.travelTime / 3600.0, 0, 'f', 1)
                  : tr("Greedy policy does not reach the goal within %1 steps.").arg(r.steps));
  }
  if (baseline_) {
    if (!baseline_->error.isEmpty())
      lines << tr("No time-optimal path: %1").arg(baseline_->error);
    else if (!baseline_->reachable)
      lines << tr("No time-optimal path: the goal cannot be reached at full speed.");
    else
      lines << tr("Time-optimal path: %1 steps (%2 h).")
                   .arg(baseline_->steps)
                   .arg(baseline_->travelTime / 3600.0, 0, 'f', 1);
  } else if (baselinePending()) {
    lines << tr("Planning the time-optimal path…");
  }
  if (lastGreedy_ && baseline_ && baseline_->steps > 0) {
    if (const auto gap = optimalityGap())
      lines << tr("Optimality gap: %1 (greedy %2 / optimal %3 steps).")
                   .arg(*gap, 0, 'f', 3)
                   .arg(lastGreedy_->steps)
                   .arg(baseline_->steps);
    else
      lines << tr("Optimality gap: n/a (the greedy path does not reach the goal).");
  }
  resultText_ = lines.join('\n');
  panel_->setResultText(resultText_);
}

bool MainWindow::setStart(LonLat p) { return setMissionPoint(true, p); }

bool MainWindow::setGoal(LonLat p) { return setMissionPoint(false, p); }

bool MainWindow::setMissionPoint(bool start, LonLat p) {
  if (isTraining()) {
    showStatus(tr("Stop training to change the mission"));
    return false;
  }
  const QString what = start ? tr("Start") : tr("Goal");
  const QString why = landCheck(p);
  if (!why.isEmpty()) {
    lastError_ = tr("%1 refused: %2").arg(what, why);
    showStatus(lastError_);
    applyMission(mission_);
    return false;
  }
  MissionSettings m = mission_;
  (start ? m.start : m.goal) = p;
  applyMission(m);
  showStatus(tr("%1 set to %2").arg(what, lonLatText(p)));
  return true;
}

void MainWindow::onMissionEdited() {
  const MissionSettings m = panel_->mission();
  for (const auto& [what, p] : {std::pair{tr("Start"), m.start}, std::pair{tr("Goal"), m.goal}}) {
    const QString why = landCheck(p);
    if (!why.isEmpty()) {
      lastError_ = tr("%1 refused: %2").arg(what, why);
      showStatus(lastError_);
      applyMission(mission_);
      return;
    }
  }
  applyMission(m);
}

void MainWindow::chooseMissionForField() {
  if (!field_) return;
  if (landCheck(mission_.start).isEmpty() && landCheck(mission_.goal).isEmpty()) {
    applyMission(mission_);
    return;
  }
  MissionSettings m = mission_;
  const MissionSettings defaults;
  if (landCheck(defaults.start).isEmpty() && landCheck(defaults.goal).isEmpty()) {
    m.start = defaults.start;
    m.goal = defaults.goal;
  } else {
    // Water nodes nearest to the west and east thirds of the middle row.
    const FlowField& f = *field_;
    auto nearestWater = [&](double fx, double fy) {
      const double tx = f.xMin() + fx * (f.xMax() - f.xMin());
      const double ty = f.yMin() + fy * (f.yMax() - f.yMin());
      double best = -1;
      Vec2 at{tx, ty};
      for (int j = 0; j < f.ny(); ++j)
        for (int i = 0; i < f.nx(); ++i) {
          if (!f.waterNode(j, i)) continue;
          const double x = f.x0() + i * f.dx(), y = f.y0() + j * f.dy();
          const double d = std::hypot(x - tx, y - ty);
          if (best < 0 || d < best) {
            best = d;
            at = {x, y};
          }
        }
      return f.projection().toLonLat(at);
    };
    m.start = nearestWater(0.25, 0.5);
    m.goal = nearestWater(0.75, 0.5);
    showStatus(
        tr("The saved mission is not in open water here: start and goal were placed "
           "automatically; click the map to change them"));
  }
  applyMission(m);
}

bool MainWindow::startTraining() {
  if (isTraining()) return false;
  if (!field_) {
    showError(tr("Cannot train"), tr("Open a current field first"));
    return false;
  }
  RunSettings s = currentRunSettings();
  const auto problems = s.validate();
  if (!problems.empty()) {
    QStringList all;
    for (const auto& p : problems) all << QString::fromStdString(p);
    showError(tr("Invalid settings"), all.join('\n'));
    return false;
  }
  try {
    resolveMission(*field_, s.mission);
  } catch (const std::exception& e) {
    showError(tr("Invalid mission"), QString::fromStdString(e.what()));
    return false;
  }
  std::vector<double> initialWeights;
  if (continuesFromPolicy()) {
    try {
      requireSameShape(*loadedPolicy_, makeTileCoder(*field_, s), kNumActions,
                       loadedPolicyPath_.toStdString());
    } catch (const std::exception& e) {
      showError(tr("Cannot start from the loaded policy"),
                tr("%1\nChange the tile settings back, or untick File > Start from the loaded "
                   "policy.")
                    .arg(QString::fromStdString(e.what())));
      return false;
    }
    initialWeights = loadedPolicy_->weights;
  }
  resetResults();
  requestBaseline(s);
  plots_->setExpectedEpisodes(s.learner.episodes);
  thread_ = new QThread(this);
  thread_->setObjectName("TrainingWorker");
  worker_ = new TrainingWorker(field_, s, std::move(initialWeights));
  worker_->moveToThread(thread_);
  connect(thread_, &QThread::started, worker_, &TrainingWorker::run);
  connect(worker_, &TrainingWorker::snapshot, this, &MainWindow::onSnapshot);
  connect(worker_, &TrainingWorker::overlay, this, &MainWindow::onOverlay);
  connect(worker_, &TrainingWorker::greedyPath, this, &MainWindow::onGreedyPath);
  connect(worker_, &TrainingWorker::failed, this,
          [this](const QString& m) { showError(tr("Training failed"), m); });
  connect(worker_, &TrainingWorker::paused, this,
          [this](int done) { showStatus(tr("Paused after %1 episodes").arg(done)); });
  connect(worker_, &TrainingWorker::finished, this, &MainWindow::onWorkerFinished);
  connect(worker_, &TrainingWorker::policySaved, this,
          [this](const QString& path, const QString& error) {
            if (error.isEmpty())
              showStatus(tr("Saved the policy to %1").arg(path));
            else
              showError(tr("Cannot save the policy"), error);
          });
  updateOverlayRequest();
  stopping_ = false;
  panel_->setRunState(TrainingPanel::RunState::Running);
  panel_->setProgress(0, s.learner.episodes, 0, 0);
  map_->setMarkersEditable(false);
  thread_->start();
  showStatus(initialWeights.empty() ? tr("Training %1 episodes…").arg(s.learner.episodes)
                                    : tr("Training %1 episodes from the policy %2…")
                                          .arg(s.learner.episodes)
                                          .arg(QFileInfo(loadedPolicyPath_).fileName()));
  return true;
}

void MainWindow::pauseTraining() {
  if (!worker_) return;
  worker_->requestPause();
  panel_->setRunState(TrainingPanel::RunState::Paused);
}

void MainWindow::resumeTraining() {
  if (!worker_) return;
  worker_->requestResume();
  panel_->setRunState(TrainingPanel::RunState::Running);
  showStatus(tr("Resumed"));
}

void MainWindow::stopTraining() {
  if (!worker_) return;
  stopping_ = true;
  worker_->requestStop();
  panel_->stopButton()->setEnabled(false);
  panel_->pauseButton()->setEnabled(false);
  panel_->resumeButton()->setEnabled(false);
  showStatus(tr("Stopping…"));
}

void MainWindow::resetResults() {
  if (isTraining()) return;
  history_.clear();
  plots_->clear();
  map_->clearTrainingResults();
  panel_->setProgress(0, panel_->settings().learner.episodes, 0, 0);
  lastGreedy_.reset();
  updateResultText();
  map_->replot();
}

void MainWindow::updateOverlayRequest() {
  if (worker_) worker_->setOverlaysWanted(showPolicy_->isChecked() || showValue_->isChecked());
}

void MainWindow::onSnapshot(const TrainingSnapshot& s) {
  ++snapshots_;
  history_.insert(history_.end(), s.newEpisodes.begin(), s.newEpisodes.end());
  plots_->append(s.newEpisodes);
  map_->addEndPoints(s.newEpisodes);
  if (!s.latestPath.empty()) map_->setCurrentPath(s.latestPath);
  panel_->setProgress(s.episodesDone, s.episodesTotal, s.episodesPerSecond, s.stepsPerSecond);
  if (worker_) worker_->acknowledgeSnapshot();
  scheduleRefresh();
}

void MainWindow::onOverlay(const PolicyOverlay& o) {
  map_->setPolicyOverlay(o);
  scheduleRefresh();
}

void MainWindow::onGreedyPath(const RolloutResult& r) {
  map_->setGreedyPath(r.path);
  lastGreedy_ = r;
  updateResultText();
  scheduleRefresh();
}

void MainWindow::onWorkerFinished(bool completed) {
  if (thread_) {
    thread_->quit();
    thread_->wait();
  }
  if (worker_) trainer_ = worker_->takeTrainer();
  delete worker_;
  worker_ = nullptr;
  delete thread_;
  thread_ = nullptr;
  panel_->setRunState(TrainingPanel::RunState::Idle);
  map_->setMarkersEditable(true);
  QString gap;
  if (lastGreedy_ && baseline_ && baseline_->steps > 0) {
    const auto g = optimalityGap();
    gap = g ? tr("; optimality gap %1").arg(*g, 0, 'f', 3) : tr("; optimality gap n/a");
  }
  showStatus((completed ? tr("Training finished: %1 episodes").arg(history_.size())
                        : tr("Training stopped after %1 episodes").arg(history_.size())) +
             gap);
  refresh();
  emit trainingFinished(completed);
}

void MainWindow::shutdownWorker() {
  if (!thread_) return;
  worker_->requestStop();
  worker_->requestResume();
  thread_->quit();
  thread_->wait();
  trainer_ = worker_->takeTrainer();
  delete worker_;
  worker_ = nullptr;
  delete thread_;
  thread_ = nullptr;
  panel_->setRunState(TrainingPanel::RunState::Idle);
  map_->setMarkersEditable(true);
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

bool MainWindow::exportMap(const QString& path, QString* error) {
  const auto gap =
      lastGreedy_ && baseline_ && baseline_->steps > 0 ? optimalityGap() : std::nullopt;
  map_->setCaptionNote(gap ? tr("optimality gap %1").arg(*gap, 0, 'f', 3) : QString());
  return savePlot(map_, path, error, 0, 0, 2.0);
}

bool MainWindow::exportStepsPlot(const QString& path, QString* error) {
  return savePlot(plots_->stepsPlot(), path, error, 0, 0, 2.0);
}

bool MainWindow::exportReturnPlot(const QString& path, QString* error) {
  return savePlot(plots_->returnPlot(), path, error, 0, 0, 2.0);
}

bool MainWindow::exportLearningCurve(const QString& path, QString* error) {
  const int best = baseline_ && baseline_->steps > 0 ? baseline_->steps : -1;
  return writeLearningCurveCsv(history_, path, error, best);
}

bool MainWindow::continuesFromPolicy() const {
  return loadedPolicy_ && continueFromPolicy_->isChecked();
}

void MainWindow::setContinueFromPolicy(bool on) { continueFromPolicy_->setChecked(on); }

bool MainWindow::savePolicy(const QString& path, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    lastError_ = why;
    return false;
  };
  if (worker_) {
    worker_->requestPolicySave(path);  // written on the worker thread, between episodes
    showStatus(tr("Saving the policy to %1…").arg(path));
    return true;
  }
  if (!trainer_) return fail(tr("There is no learned policy to save yet: train first"));
  try {
    writePolicyFile(path.toStdString(), *trainer_,
                    "oceanrl app: " + std::to_string(trainer_->episodesDone()) +
                        " episodes trained on " + trainer_->environment().field().origin().path);
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  showStatus(tr("Saved the policy to %1").arg(path));
  return true;
}

bool MainWindow::loadPolicy(const QString& path) {
  if (isTraining()) {
    showError(tr("Cannot load the policy"), tr("Stop training before loading a policy"));
    return false;
  }
  if (!field_) {
    showError(tr("Cannot load the policy"), tr("Open a current field first"));
    return false;
  }
  // Everything that can fail happens before any state changes.
  auto policy = std::make_shared<PolicyData>();
  RunSettings s;
  RolloutResult replay;
  try {
    *policy = readPolicyFile(path.toStdString());
    s = policy->settings;
    // The current field, slice and hour; the policy's own mission, vehicle and learner.
    s.data.path = path_.toStdString();
    s.data.surface = surface_;
    s.data.depthMetres = depthMetres_;
    s.data.timeIndex = time_->value();
    for (const auto& [what, p] :
         {std::pair{tr("start"), s.mission.start}, std::pair{tr("goal"), s.mission.goal}}) {
      const QString why = landCheck(p);
      if (!why.isEmpty())
        throw SettingsError(
            tr("the policy's %1 does not fit this field: %2").arg(what, why).toStdString());
    }
    replay = greedyRolloutOfPolicy(*policy, field_, s);
  } catch (const std::exception& e) {
    showError(tr("Cannot load the policy"),
              tr("%1: %2").arg(QFileInfo(path).fileName(), QString::fromStdString(e.what())));
    return false;
  }
  bool shapeFits = true;
  try {
    requireSameShape(*policy, makeTileCoder(*field_, s), kNumActions, path.toStdString());
  } catch (const std::exception&) {
    shapeFits = false;
  }
  resetResults();
  loadedPolicy_ = policy;
  loadedPolicyPath_ = QFileInfo(path).absoluteFilePath();
  panel_->setSettings(s);
  applyMission(s.mission);
  map_->setGreedyPath(replay.path);
  lastGreedy_ = replay;
  continueFromPolicy_->setEnabled(shapeFits);
  continueFromPolicy_->setChecked(shapeFits);
  updateResultText();
  showStatus(tr("Loaded %1 (%2 episodes on %3): greedy path %4 in %5 steps%6")
                 .arg(QFileInfo(path).fileName())
                 .arg(policy->episodesTrained)
                 .arg(QString::fromStdString(policy->sourceFile))
                 .arg(replay.reachedGoal ? tr("reaches the goal") : tr("misses the goal"))
                 .arg(replay.steps)
                 .arg(shapeFits ? tr("; Start continues training from it")
                                : tr("; its tile coder does not fit this field, so training "
                                     "starts fresh")));
  scheduleRefresh();
  return true;
}

void MainWindow::exportDialog(const QString& title,
                              bool (MainWindow::*fn)(const QString&, QString*),
                              const QString& baseName) {
  QString selected;
  const QString p = QFileDialog::getSaveFileName(
      this, title, baseName + ".png",
      tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)"), &selected);
  if (p.isEmpty()) return;
  QString target = p;
  if (QFileInfo(target).suffix().isEmpty())
    target += selected.contains("svg") ? ".svg" : selected.contains("pdf") ? ".pdf" : ".png";
  QString error;
  if ((this->*fn)(target, &error))
    showStatus(tr("Saved %1").arg(target));
  else
    showError(tr("Export failed"), error);
}

void MainWindow::addRecentFile(const QString& path) {
  recent_.removeAll(path);
  recent_.prepend(path);
  while (recent_.size() > kMaxRecent) recent_.removeLast();
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  for (const QString& p : recent_)
    recentMenu_->addAction(QFileInfo(p).fileName(), this, [this, p] { openFile(p); })
        ->setToolTip(p);
  recentMenu_->setEnabled(!recent_.isEmpty());
}

void MainWindow::loadSettings() {
  QSettings q;
  restoreGeometry(q.value("window/geometry").toByteArray());
  restoreState(q.value("window/state").toByteArray());
  recent_ = q.value("data/recent").toStringList();
  rebuildRecentMenu();
  RunSettings s;
  q.beginGroup("run");
  s.vehicle.vmax = q.value("vmax", s.vehicle.vmax).toDouble();
  s.vehicle.dt = q.value("dt", s.vehicle.dt).toDouble();
  s.vehicle.turnDegrees = q.value("turnDegrees", s.vehicle.turnDegrees).toDouble();
  s.vehicle.rk4Substeps = q.value("rk4Substeps", s.vehicle.rk4Substeps).toInt();
  parseHeadingMode(q.value("headingMode", toString(s.vehicle.headingMode)).toString().toStdString(),
                   &s.vehicle.headingMode);
  s.environment.maxSteps = q.value("maxSteps", s.environment.maxSteps).toInt();
  parseObstacleRule(
      q.value("obstacle", toString(s.environment.obstacleRule)).toString().toStdString(),
      &s.environment.obstacleRule);
  s.data.timeVarying = q.value("timeVarying", s.data.timeVarying).toBool();
  parsePastLastTime(q.value("pastLastTime", toString(s.data.pastLastTime)).toString().toStdString(),
                    &s.data.pastLastTime);
  s.learner.episodes = q.value("episodes", s.learner.episodes).toInt();
  s.learner.epsilon = q.value("epsilon", s.learner.epsilon).toDouble();
  s.learner.alpha = q.value("alpha", s.learner.alpha).toDouble();
  s.learner.lambda = q.value("lambda", s.learner.lambda).toDouble();
  s.learner.gamma = q.value("gamma", s.learner.gamma).toDouble();
  s.learner.seed = q.value("seed", static_cast<qulonglong>(s.learner.seed)).toULongLong();
  s.learner.tilings = q.value("tilings", s.learner.tilings).toInt();
  s.learner.tiles = q.value("tiles", s.learner.tiles).toInt();
  s.learner.tileHeading = q.value("tileHeading", s.learner.tileHeading).toBool();
  s.learner.tileTime = q.value("tileTime", s.learner.tileTime).toBool();
  s.learner.timeTiles = q.value("timeTiles", s.learner.timeTiles).toInt();
  q.endGroup();
  q.beginGroup("mission");
  s.mission.start.lon = q.value("startLon", s.mission.start.lon).toDouble();
  s.mission.start.lat = q.value("startLat", s.mission.start.lat).toDouble();
  s.mission.goal.lon = q.value("goalLon", s.mission.goal.lon).toDouble();
  s.mission.goal.lat = q.value("goalLat", s.mission.goal.lat).toDouble();
  s.mission.goalRadiusFraction = q.value("radiusFraction", s.mission.goalRadiusFraction).toDouble();
  s.mission.goalRadiusMetres = q.value("radiusMetres", s.mission.goalRadiusMetres).toDouble();
  q.endGroup();
  panel_->setSettings(s);
  mission_ = s.mission;
  showCurrents_->setChecked(q.value("view/currents", true).toBool());
  showPolicy_->setChecked(q.value("view/policy", false).toBool());
  showValue_->setChecked(q.value("view/value", false).toBool());

  const QString last = q.value("data/lastFile").toString();
  const bool surface = q.value("data/surface", true).toBool();
  const double depth = q.value("data/depth", 0.0).toDouble();
  const int timeIndex = q.value("data/timeIndex", 0).toInt();
  QString file = !last.isEmpty() && QFileInfo(last).isFile() ? last : bundledDataPath();
  if (file.isEmpty()) {
    showStatus(tr("The bundled data file %1 was not found: use File > Open").arg(kBundledFile));
    return;
  }
  if (!openFile(file) && file != bundledDataPath() && !bundledDataPath().isEmpty())
    openFile(bundledDataPath());
  if (!surface && info_.depthInterpolation) setDepth(false, depth);
  if (field_) time_->setValue(std::clamp(timeIndex, 0, field_->nt() - 1));
}

void MainWindow::saveSettings() const {
  QSettings q;
  q.setValue("window/geometry", saveGeometry());
  q.setValue("window/state", saveState());
  q.setValue("data/recent", recent_);
  q.setValue("data/lastFile", path_);
  q.setValue("data/surface", surface_);
  q.setValue("data/depth", depthMetres_);
  q.setValue("data/timeIndex", time_->value());
  const RunSettings s = panel_->settings();
  q.beginGroup("run");
  q.setValue("vmax", s.vehicle.vmax);
  q.setValue("dt", s.vehicle.dt);
  q.setValue("turnDegrees", s.vehicle.turnDegrees);
  q.setValue("rk4Substeps", s.vehicle.rk4Substeps);
  q.setValue("headingMode", toString(s.vehicle.headingMode));
  q.setValue("maxSteps", s.environment.maxSteps);
  q.setValue("obstacle", toString(s.environment.obstacleRule));
  q.setValue("timeVarying", s.data.timeVarying);
  q.setValue("pastLastTime", toString(s.data.pastLastTime));
  q.setValue("episodes", s.learner.episodes);
  q.setValue("epsilon", s.learner.epsilon);
  q.setValue("alpha", s.learner.alpha);
  q.setValue("lambda", s.learner.lambda);
  q.setValue("gamma", s.learner.gamma);
  q.setValue("seed", static_cast<qulonglong>(s.learner.seed));
  q.setValue("tilings", s.learner.tilings);
  q.setValue("tiles", s.learner.tiles);
  q.setValue("tileHeading", s.learner.tileHeading);
  q.setValue("tileTime", s.learner.tileTime);
  q.setValue("timeTiles", s.learner.timeTiles);
  q.endGroup();
  q.beginGroup("mission");
  q.setValue("startLon", mission_.start.lon);
  q.setValue("startLat", mission_.start.lat);
  q.setValue("goalLon", mission_.goal.lon);
  q.setValue("goalLat", mission_.goal.lat);
  q.setValue("radiusFraction", mission_.goalRadiusFraction);
  q.setValue("radiusMetres", mission_.goalRadiusMetres);
  q.endGroup();
  q.setValue("view/currents", showCurrents_->isChecked());
  q.setValue("view/policy", showPolicy_->isChecked());
  q.setValue("view/value", showValue_->isChecked());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!experiments_->confirmClose()) return event->ignore();  // asks during a study
  shutdownWorker();
  experiments_->shutdown();
  saveSettings();
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const QMimeData* m = event->mimeData();
  if (m->hasUrls() && !m->urls().isEmpty() && m->urls().first().isLocalFile())
    event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (urls.isEmpty() || !urls.first().isLocalFile()) return;
  event->acceptProposedAction();
  openFile(urls.first().toLocalFile());
}

}  // namespace oceanrl::ui
