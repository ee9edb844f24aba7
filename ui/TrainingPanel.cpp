// SPDX-License-Identifier: GPL-3.0-or-later
#include "TrainingPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <climits>
#include <cmath>

namespace oceanrl::ui {
namespace {

QDoubleSpinBox* doubleBox(double lo, double hi, int decimals, double step, const QString& suffix,
                          const QString& tip) {
  auto* b = new QDoubleSpinBox;
  b->setRange(lo, hi);
  b->setDecimals(decimals);
  b->setSingleStep(step);
  b->setSuffix(suffix);
  b->setToolTip(tip);
  b->setKeyboardTracking(false);
  b->setAlignment(Qt::AlignRight);
  return b;
}

QSpinBox* intBox(int lo, int hi, const QString& suffix, const QString& tip) {
  auto* b = new QSpinBox;
  b->setRange(lo, hi);
  b->setSuffix(suffix);
  b->setToolTip(tip);
  b->setKeyboardTracking(false);
  b->setGroupSeparatorShown(true);
  b->setAlignment(Qt::AlignRight);
  return b;
}

QFormLayout* form(QGroupBox* g) {
  auto* f = new QFormLayout(g);
  f->setLabelAlignment(Qt::AlignRight);
  f->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  f->setContentsMargins(8, 6, 8, 6);
  f->setVerticalSpacing(4);
  return f;
}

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

}  // namespace

TrainingPanel::TrainingPanel(QWidget* parent) : QWidget(parent) {
  auto* top = new QVBoxLayout(this);
  top->setContentsMargins(6, 6, 6, 6);
  top->setSpacing(6);

  auto* missionBox = new QGroupBox(tr("Mission"));
  auto* mf = form(missionBox);
  startLon_ = doubleBox(-180, 360, 4, 0.01, QStringLiteral("°"), tr("Start longitude (°E)"));
  startLat_ = doubleBox(-90, 90, 4, 0.01, QStringLiteral("°"), tr("Start latitude (°N)"));
  goalLon_ = doubleBox(-180, 360, 4, 0.01, QStringLiteral("°"), tr("Goal longitude (°E)"));
  goalLat_ = doubleBox(-90, 90, 4, 0.01, QStringLiteral("°"), tr("Goal latitude (°N)"));
  radiusFraction_ = doubleBox(0.1, 99, 1, 1, QStringLiteral(" %"),
                              tr("Goal radius as a share of the start-goal distance"));
  radiusMetres_ = doubleBox(0, 1e7, 0, 100, QStringLiteral(" m"),
                            tr("Fixed goal radius in metres; 0 = use the share of the distance"));
  radiusMetres_->setSpecialValueText(tr("from share"));
  auto pair = [](QWidget* a, QWidget* b) {
    auto* w = new QWidget;
    auto* l = new QHBoxLayout(w);
    l->setContentsMargins(0, 0, 0, 0);
    l->addWidget(a);
    l->addWidget(b);
    return w;
  };
  mf->addRow(tr("Start lon / lat"), pair(startLon_, startLat_));
  mf->addRow(tr("Goal lon / lat"), pair(goalLon_, goalLat_));
  mf->addRow(tr("Goal radius"), pair(radiusFraction_, radiusMetres_));
  auto* hint = new QLabel(tr("Left click: start · right click: goal · drag a marker to move it"));
  hint->setWordWrap(true);
  hint->setStyleSheet(QStringLiteral("color: palette(mid);"));
  mf->addRow(hint);
  for (QDoubleSpinBox* b :
       {startLon_, startLat_, goalLon_, goalLat_, radiusFraction_, radiusMetres_})
    connect(b, &QDoubleSpinBox::editingFinished, this, &TrainingPanel::missionEdited);

  auto* vehicle = new QGroupBox(tr("Vehicle"));
  auto* vf = form(vehicle);
  vmax_ = doubleBox(0.01, 50, 2, 0.1, QStringLiteral(" m/s"), tr("Top speed through the water"));
  dt_ = doubleBox(1, 86400, 0, 30, QStringLiteral(" s"), tr("Time per decision step"));
  turn_ = doubleBox(1, 180, 1, 5, QStringLiteral("°"), tr("Heading change of the turning actions"));
  rk4_ = intBox(1, 1000, QString(), tr("RK4 sub-steps per decision step"));
  heading_ = new QComboBox;
  heading_->addItem(tr("goal-relative"), static_cast<int>(HeadingMode::GoalRelative));
  heading_->addItem(tr("incremental"), static_cast<int>(HeadingMode::Incremental));
  heading_->setToolTip(
      tr("Goal-relative: turn relative to the goal bearing (paper Eq. 2). "
         "Incremental: turn relative to the current heading."));
  vf->addRow(tr("Top speed vmax"), vmax_);
  vf->addRow(tr("Decision step dt"), dt_);
  vf->addRow(tr("Turn angle Δφ"), turn_);
  vf->addRow(tr("RK4 sub-steps"), rk4_);
  vf->addRow(tr("Heading mode"), heading_);

  auto* episode = new QGroupBox(tr("Episode"));
  auto* ef = form(episode);
  maxSteps_ = intBox(1, 10000000, QString(), tr("Episode step limit"));
  obstacle_ = new QComboBox;
  obstacle_->addItem(tr("stay in place"), static_cast<int>(ObstacleRule::Stay));
  obstacle_->addItem(tr("end the episode"), static_cast<int>(ObstacleRule::EndEpisode));
  obstacle_->setToolTip(tr("What a step into land or out of the region does"));
  timeVarying_ = new QCheckBox(tr("Currents change with time"));
  timeVarying_->setToolTip(tr("Interpolate between model hours from the chosen hour on"));
  pastLast_ = new QComboBox;
  pastLast_->addItem(tr("hold last hour"), static_cast<int>(PastLastTime::Hold));
  pastLast_->addItem(tr("loop"), static_cast<int>(PastLastTime::Loop));
  ef->addRow(tr("Step limit"), maxSteps_);
  ef->addRow(tr("Obstacle"), obstacle_);
  ef->addRow(QString(), timeVarying_);
  ef->addRow(tr("After last hour"), pastLast_);

  auto* learner = new QGroupBox(tr("Learner: SARSA(λ)"));
  auto* lf = form(learner);
  episodes_ = intBox(1, 100000000, QString(), tr("Learning episodes"));
  epsilon_ = doubleBox(0, 1, 3, 0.01, QString(), tr("Exploration rate ε"));
  alpha_ = doubleBox(0.0001, 100, 4, 0.05, QString(), tr("Step size α, shared across tilings"));
  lambda_ = doubleBox(0, 1, 3, 0.05, QString(), tr("Trace decay λ"));
  gamma_ = doubleBox(0, 1, 3, 0.01, QString(), tr("Discount γ"));
  seed_ = intBox(0, INT_MAX, QString(), tr("Random seed"));
  seed_->setGroupSeparatorShown(false);
  tilings_ = intBox(1, 64, QString(), tr("Number of tilings"));
  tiles_ = intBox(1, 256, QString(), tr("Tiles per dimension"));
  tileHeading_ = new QCheckBox(tr("Tile the heading too"));
  tileTime_ = new QCheckBox(tr("Tile elapsed time"));
  timeTiles_ = intBox(1, 256, QString(), tr("Tiles along elapsed time"));
  lf->addRow(tr("Episodes"), episodes_);
  lf->addRow(tr("Exploration ε"), epsilon_);
  lf->addRow(tr("Step size α"), alpha_);
  lf->addRow(tr("Trace decay λ"), lambda_);
  lf->addRow(tr("Discount γ"), gamma_);
  lf->addRow(tr("Seed"), seed_);
  lf->addRow(tr("Tilings"), tilings_);
  lf->addRow(tr("Tiles per dimension"), tiles_);
  lf->addRow(QString(), tileHeading_);
  lf->addRow(QString(), tileTime_);
  lf->addRow(tr("Time tiles"), timeTiles_);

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

  top->addWidget(run);
  top->addWidget(missionBox);
  top->addWidget(learner);
  top->addWidget(vehicle);
  top->addWidget(episode);
  top->addStretch(1);

  settingWidgets_ = {vehicle,       episode,   learner,   defaults_, radiusFraction_,
                     radiusMetres_, startLon_, startLat_, goalLon_,  goalLat_};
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
  setSettings(RunSettings{});
  setRunState(RunState::Idle);
}

MissionSettings TrainingPanel::mission() const {
  MissionSettings m;
  m.start = {startLon_->value(), startLat_->value()};
  m.goal = {goalLon_->value(), goalLat_->value()};
  m.goalRadiusFraction = radiusFraction_->value() / 100.0;
  m.goalRadiusMetres = radiusMetres_->value();
  return m;
}

void TrainingPanel::setMission(const MissionSettings& m) {
  startLon_->setValue(m.start.lon);
  startLat_->setValue(m.start.lat);
  goalLon_->setValue(m.goal.lon);
  goalLat_->setValue(m.goal.lat);
  radiusFraction_->setValue(m.goalRadiusFraction * 100.0);
  radiusMetres_->setValue(m.goalRadiusMetres);
}

RunSettings TrainingPanel::settings() const {
  RunSettings s;
  s.mission = mission();
  s.vehicle.vmax = vmax_->value();
  s.vehicle.dt = dt_->value();
  s.vehicle.turnDegrees = turn_->value();
  s.vehicle.rk4Substeps = rk4_->value();
  s.vehicle.headingMode = static_cast<HeadingMode>(heading_->currentData().toInt());
  s.environment.maxSteps = maxSteps_->value();
  s.environment.obstacleRule = static_cast<ObstacleRule>(obstacle_->currentData().toInt());
  s.data.timeVarying = timeVarying_->isChecked();
  s.data.pastLastTime = static_cast<PastLastTime>(pastLast_->currentData().toInt());
  s.learner.episodes = episodes_->value();
  s.learner.epsilon = epsilon_->value();
  s.learner.alpha = alpha_->value();
  s.learner.lambda = lambda_->value();
  s.learner.gamma = gamma_->value();
  s.learner.seed = static_cast<std::uint64_t>(seed_->value());
  s.learner.tilings = tilings_->value();
  s.learner.tiles = tiles_->value();
  s.learner.tileHeading = tileHeading_->isChecked();
  s.learner.tileTime = tileTime_->isChecked();
  s.learner.timeTiles = timeTiles_->value();
  return s;
}

void TrainingPanel::setSettings(const RunSettings& s) {
  setMission(s.mission);
  vmax_->setValue(s.vehicle.vmax);
  dt_->setValue(s.vehicle.dt);
  turn_->setValue(s.vehicle.turnDegrees);
  rk4_->setValue(s.vehicle.rk4Substeps);
  heading_->setCurrentIndex(heading_->findData(static_cast<int>(s.vehicle.headingMode)));
  maxSteps_->setValue(s.environment.maxSteps);
  obstacle_->setCurrentIndex(obstacle_->findData(static_cast<int>(s.environment.obstacleRule)));
  timeVarying_->setChecked(s.data.timeVarying);
  pastLast_->setCurrentIndex(pastLast_->findData(static_cast<int>(s.data.pastLastTime)));
  episodes_->setValue(s.learner.episodes);
  epsilon_->setValue(s.learner.epsilon);
  alpha_->setValue(s.learner.alpha);
  lambda_->setValue(s.learner.lambda);
  gamma_->setValue(s.learner.gamma);
  seed_->setValue(static_cast<int>(std::min<std::uint64_t>(s.learner.seed, INT_MAX)));
  tilings_->setValue(s.learner.tilings);
  tiles_->setValue(s.learner.tiles);
  tileHeading_->setChecked(s.learner.tileHeading);
  tileTime_->setChecked(s.learner.tileTime);
  timeTiles_->setValue(s.learner.timeTiles);
}

void TrainingPanel::setRunState(RunState s) {
  state_ = s;
  const bool idle = s == RunState::Idle;
  start_->setEnabled(idle);
  pause_->setEnabled(s == RunState::Running);
  resume_->setEnabled(s == RunState::Paused);
  stop_->setEnabled(!idle);
  reset_->setEnabled(idle);
  for (QWidget* w : settingWidgets_) w->setEnabled(idle);
  if (s == RunState::Paused) rate_->setText(tr("Paused"));
  if (idle) rate_->clear();  // no rate or time left once a run has ended
}

void TrainingPanel::setProgress(int done, int total, double episodesPerSecond,
                                double stepsPerSecond) {
  progress_->setRange(0, std::max(1, total));
  progress_->setValue(std::min(done, std::max(1, total)));
  const double left = episodesPerSecond > 0.0 ? (total - done) / episodesPerSecond : -1.0;
  rate_->setText(tr("%1 episodes/s · %2 steps/s · %3 left")
                     .arg(compact(episodesPerSecond), compact(stepsPerSecond),
                          done >= total ? QStringLiteral("0 s") : duration(left)));
}

void TrainingPanel::setResultText(const QString& text) { result_->setText(text); }

}  // namespace oceanrl::ui
