// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <optional>

#include "MissionPanel.h"
#include "sim/Settings.h"

class QAction;
class QMenu;

namespace oceanrl::ui {

class MainWindow;

// The app as a mission planner: File > Export mission… writes the greedy path shown (of the
// last run, a continued run or a loaded policy) and the time-optimal path of the mission
// into a folder, in the formats and under the names of the command line
// (core/io/MissionExport: greedy_path.*, waypoints.csv, mission.plan, optimal_path.*,
// optimal_waypoints.csv, optimal_mission.plan), all files together or none; and the mission
// dock (MissionPanel) with the distance and bearing readout and the greedy path's ETA table.
//
// The greedy path counts only for the mission it was rolled out on: a new start or goal, a
// reset or another field clears it. refresh() is called by the window whenever its results
// change; the end of a run and a loaded policy adopt a new greedy path.
//
// Threading: GUI thread only; writing the files (a few hundred kB) happens on it.
class MissionActions : public QObject {
  Q_OBJECT

 public:
  // The waypoint spacing of the command line's default (--waypoint-spacing 1000).
  static constexpr double kWaypointSpacingMetres = 1000.0;

  explicit MissionActions(MainWindow* window);

  // File > Export mission… (a folder dialog opening in the user's documents folder).
  void addActions(QMenu* file);
  QAction* exportAction() const { return export_; }
  MissionPanel* panel() const { return panel_; }

  // Brings the dock and the action up to date with the window's mission and results.
  void refresh();

  bool hasGreedy() const;
  bool hasOptimal() const;
  // The names Export mission writes now (empty when there is no path).
  QStringList filesToWrite() const;
  // Those of filesToWrite() that exist in `folder`.
  QStringList existingFiles(const QString& folder) const;
  // Writes every file into `folder` (existing ones replaced). False with *error (the file or
  // folder and the system's reason) when a file cannot be written; then `folder` is as it
  // was. *written gets the names written.
  bool exportTo(const QString& folder, QString* error, QStringList* written = nullptr);
  // The action after the folder dialog: asks once before replacing files, writes, reports
  // in the status bar, or shows the error in a message box.
  bool exportInteractively(const QString& folder);

 private:
  void adoptGreedy(RunSettings settings);

  MainWindow* window_;
  MissionPanel* panel_;
  QAction* export_ = nullptr;
  // The settings (hour included) of the greedy path shown; nullopt when there is none for
  // the mission shown.
  std::optional<RunSettings> greedySettings_;
  QString lastFolder_;
};

}  // namespace oceanrl::ui
