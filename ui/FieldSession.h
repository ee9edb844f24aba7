// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "FieldLoader.h"
#include "ocean/FlowField.h"
#include "ocean/OceanReader.h"
#include "sim/Settings.h"

namespace oceanrl::ui {

// The data and mission the app trains on: the open file and its reader, the slice (surface
// or a depth) and model hour, what the reader says about the file, and the mission checked
// against the field (start and goal in open water, connected through water). A new field
// keeps the mission where it still fits, else the default mission, else start and goal
// placed automatically in water connected to each other.
//
// Threading: GUI thread only. Files are read by a FieldLoader on its worker thread; the
// session takes the result (apply). The field is immutable and shared (shared_ptr<const>)
// with the loader, the training worker and the planner threads.
class FieldSession : public QObject {
  Q_OBJECT

 public:
  explicit FieldSession(QObject* parent = nullptr);
  ~FieldSession() override;

  // Shows `loaded` (a file, or another slice of the open one) from now on.
  void apply(const LoadedField& loaded);

  const std::shared_ptr<const FlowField>& field() const { return field_; }
  const DatasetInfo& info() const { return info_; }
  const QString& path() const { return path_; }
  bool surface() const { return surface_; }
  double depthMetres() const { return depthMetres_; }
  int timeIndex() const { return timeIndex_; }
  void setTimeIndex(int t);

  const MissionSettings& mission() const { return mission_; }
  void setMission(const MissionSettings& m) { mission_ = m; }
  // Empty when p can be the mission's `what` ("start", "goal") on this field with the
  // obstacle settings `env` (the mission's obstacle set, sim/ObstacleMap), else why not, as
  // the command line says it ("goal -118.58,33.46 is on land by the GSHHG shoreline …").
  QString pointProblem(LonLat p, const EnvironmentSettings& env, const char* what) const;
  // Whether the proposed mission `m` may replace the current one: false when a point is
  // outside, on land, in the obstacle set, or when a goal is proposed (`what` = "Goal") in
  // water the start cannot reach. *message says so ("Goal refused: …"; `what` names the point
  // proposed, empty = either), or what was set and whether start and goal are connected.
  bool accepts(const MissionSettings& m, const EnvironmentSettings& env, const QString& what,
               QString* message) const;
  // Empty when the mission can be flown here: start and goal clear and connected through
  // the clear water of the obstacle set.
  QString missionProblem(const MissionSettings& m, const EnvironmentSettings& env) const;
  // Start and goal are joined through the clear water of the obstacle set.
  bool connected(const MissionSettings& m, const EnvironmentSettings& env) const;
  double goalRadiusMetres(const MissionSettings& m) const;
  // Empty when a run with `s` can start here, else every problem, one a line.
  QString runProblem(const RunSettings& s) const;
  // Sets the mission for the field: `wanted` if it fits, else the default mission if that
  // fits, else start and goal at the water nearest to the west and east thirds of the
  // middle row, connected through water. Returns true when the points were auto-placed.
  bool placeMission(const MissionSettings& wanted, const EnvironmentSettings& env);

  // `s` with this session's data (file, slice, hour) and mission.
  RunSettings withData(RunSettings s) const;
  // Depths offered for the slice (metres; empty for a surface-only file).
  std::vector<double> depthChoices() const;
  // "ROMS native · surface · 120×90 nodes · 25 h", the time label of hour t.
  QString sliceText() const;
  QString timeText(int t) const;
  // The model hour nearest the clock of a vehicle that set off at hour `startHour` and has
  // travelled `elapsed` seconds (start time + step x dt); past the last hour the last one,
  // or round from the first again when `loop` (data.pastLastTime = loop).
  int hourAt(int startHour, double elapsed, bool loop) const;

 private:
  DatasetInfo info_;
  QString path_;
  bool surface_ = true;
  double depthMetres_ = 0.0;
  int timeIndex_ = 0;
  std::shared_ptr<const FlowField> field_;
  MissionSettings mission_;
};

// "-118.7000°, 33.3800°"
QString lonLatText(LonLat p);

}  // namespace oceanrl::ui
