// SPDX-License-Identifier: GPL-3.0-or-later
#include "MissionActions.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <exception>

#include "MainWindow.h"
#include "MissionPanel.h"
#include "io/MissionExport.h"
#include "sim/ObstacleMap.h"

namespace oceanrl::ui {
namespace {

bool sameMission(const MissionSettings& a, const MissionSettings& b) {
  return a.start.lon == b.start.lon && a.start.lat == b.start.lat && a.goal.lon == b.goal.lon &&
         a.goal.lat == b.goal.lat && a.goalRadiusMetres == b.goalRadiusMetres &&
         a.goalRadiusFraction == b.goalRadiusFraction;
}

QStringList qtNames(const std::vector<std::string>& names) {
  QStringList out;
  for (const std::string& n : names) out << QString::fromStdString(n);
  return out;
}

}  // namespace

MissionActions::MissionActions(MainWindow* window)
    : QObject(window), window_(window), panel_(new MissionPanel(window)) {
  TrainingController* training = window->training();
  connect(training, &TrainingController::greedyReady, this, [this] {
    RunSettings s = window_->training()->request().settings;
    s.data.timeIndex = window_->training()->greedyTimeIndex();
    adoptGreedy(s);
  });
  connect(training, &TrainingController::stateChanged, this, &MissionActions::refresh);
  connect(training, &TrainingController::paused, this, &MissionActions::refresh);
  connect(window, &MainWindow::trainingFinished, this, &MissionActions::refresh);
  connect(window, &MainWindow::baselineReady, this, &MissionActions::refresh);
  connect(window, &MainWindow::policyLoaded, this, [this] {
    RunSettings s = window_->currentRunSettings();
    s.data.timeIndex = window_->training()->greedyTimeIndex();
    adoptGreedy(s);
  });
}

void MissionActions::addActions(QMenu* file) {
  export_ = file->addAction(tr("Export &mission…"), this, [this] {
    const QString start = lastFolder_.isEmpty()
                              ? QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation)
                              : lastFolder_;
    const QString folder =
        QFileDialog::getExistingDirectory(window_, tr("Export the mission into a folder"), start);
    if (!folder.isEmpty()) exportInteractively(folder);
  });
  file->setToolTipsVisible(true);
  refresh();
}

void MissionActions::adoptGreedy(RunSettings settings) {
  greedySettings_ = std::move(settings);
  refresh();
}

bool MissionActions::hasGreedy() const {
  return greedySettings_ && window_->lastGreedy() && window_->field();
}

bool MissionActions::hasOptimal() const {
  const auto& plan = window_->baseline();
  return window_->field() && plan && plan->reachable && !plan->path.empty() &&
         sameMission(plan->settings.mission, window_->mission());
}

void MissionActions::refresh() {
  const auto& field = window_->field();
  const MissionSettings& m = window_->mission();
  if (greedySettings_ &&
      (!window_->lastGreedy() || !field || !sameMission(greedySettings_->mission, m)))
    greedySettings_.reset();  // of another mission, reset, or another field

  std::optional<MissionLeg> leg;
  if (field) leg = missionLeg(*field, m);
  panel_->showMission(m, leg ? &*leg : nullptr);

  const auto& plan = window_->baseline();
  QString optimal;
  if (!field)
    optimal = tr("Open a current field to plan");
  else if (window_->baselinePending())
    optimal = tr("Time-optimal path: planning…");
  else if (hasOptimal())
    optimal = tr("Time-optimal path: %1 h = %2 steps of %3 s")
                  .arg(MissionPanel::hoursMinutes(plan->travelTime))
                  .arg(plan->steps)
                  .arg(plan->settings.vehicle.dt);
  else if (plan && sameMission(plan->settings.mission, m))
    optimal = tr("Time-optimal path: none (%1)")
                  .arg(plan->error.isEmpty() ? tr("the goal cannot be reached") : plan->error);
  panel_->showOptimal(optimal);

  if (hasGreedy()) {
    const RolloutResult& g = *window_->lastGreedy();
    const std::vector<Waypoint> waypoints = waypointsAlongPath(g.path, kWaypointSpacingMetres);
    const double along = waypoints.empty() ? 0.0 : waypoints.back().distanceMetres;
    const QString summary =
        (g.reachedGoal ? tr("Greedy path: reaches the goal in %1 steps (%2 h), %3 km")
         : g.stuck != StuckReason::None
             ? tr("Greedy path: stuck after %1 steps (%2 h), %3 km")
             : tr("Greedy path: misses the goal, %1 steps (%2 h), %3 km"))
            .arg(g.steps)
            .arg(MissionPanel::hoursMinutes(g.travelTime))
            .arg(along / 1000.0, 0, 'f', 1);
    panel_->showGreedy(summary, waypoints, missionStartTime(*field, *greedySettings_));
  } else if (window_->isTraining()) {
    panel_->clearGreedy(tr("Training: the ETA table fills in when the run ends"));
  } else {
    panel_->clearGreedy(tr("No path yet: press Start to train, or load a policy"));
  }

  if (!export_) return;
  export_->setEnabled(hasGreedy() || hasOptimal());
  export_->setToolTip(
      export_->isEnabled()
          ? tr("Write the greedy and the time-optimal path as GeoJSON, KML, GPX, waypoint "
               "CSV and a QGroundControl plan into a folder")
          : tr("No path to export yet: train (Start), load a policy, or wait for the "
               "time-optimal plan of the mission"));
}

QStringList MissionActions::filesToWrite() const {
  return qtNames(pathExportFiles(hasGreedy(), hasOptimal()));
}

QStringList MissionActions::existingFiles(const QString& folder) const {
  QStringList out;
  for (const QString& n : filesToWrite())
    if (QFileInfo::exists(QDir(folder).filePath(n))) out << n;
  return out;
}

bool MissionActions::exportTo(const QString& folder, QString* error, QStringList* written) {
  if (!hasGreedy() && !hasOptimal()) {
    *error = tr("There is no path to export yet");
    return false;
  }
  const bool greedy = hasGreedy(), optimal = hasOptimal();
  const FlowField& field = *window_->field();
  RunExportOptions options;
  options.waypointSpacingMetres = kWaypointSpacingMetres;
  try {
    const auto names = writeFilesInto(folder.toStdString(), [&](const std::filesystem::path& dir) {
      // The obstacle set each path was made in, recorded in its files.
      if (greedy) {
        const auto obstacles =
            ObstacleMap::forMission(window_->field(), greedySettings_->environment);
        RunExportOptions withObstacles = options;
        withObstacles.obstacles = obstacles.get();
        writePathExports(dir, *window_->lastGreedy(), field, *greedySettings_, withObstacles);
      }
      if (optimal) {
        const OptimalBaseline& plan = *window_->baseline();
        const auto obstacles = ObstacleMap::forMission(window_->field(), plan.settings.environment);
        RunExportOptions withObstacles = options;
        withObstacles.obstacles = obstacles.get();
        writeOptimalPathExports(dir, plan.path, plan.travelTime, field, plan.settings,
                                withObstacles);
      }
    });
    if (written) *written = qtNames(names);
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

bool MissionActions::exportInteractively(const QString& folder) {
  const QStringList existing = existingFiles(folder);
  if (!existing.isEmpty() &&
      QMessageBox::question(
          window_, tr("Export mission"),
          (existing.size() == 1 ? tr("Replace the mission file %1 in %2?").arg(existing.front())
                                : tr("Replace the %1 mission files in %2?").arg(existing.size()))
              .arg(QDir::toNativeSeparators(folder)),
          QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel) != QMessageBox::Yes)
    return false;
  QString error;
  QStringList written;
  if (!exportTo(folder, &error, &written)) {
    window_->statusBar()->showMessage(error, 15000);
    QMessageBox::warning(window_, tr("Cannot export the mission"), error);
    return false;
  }
  lastFolder_ = folder;
  const QString which = hasGreedy() && hasOptimal() ? tr("the greedy and the time-optimal path")
                        : hasGreedy()               ? tr("the greedy path")
                                                    : tr("the time-optimal path");
  window_->statusBar()->showMessage(
      tr("Exported %1 to %2: %3")
          .arg(which, QDir::toNativeSeparators(folder), written.join(QStringLiteral(", "))),
      15000);
  return true;
}

}  // namespace oceanrl::ui
