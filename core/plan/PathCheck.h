// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ocean/FlowField.h"
#include "sim/ObstacleMap.h"
#include "sim/Settings.h"

namespace oceanrl {

// Where a path runs through an obstacle: from where it enters to where it leaves.
struct PathCrossing {
  ObstacleKind kind = ObstacleKind::Clear;  // Model, Coast, NoGo, Shallow or Clearance
  // "land by the GSHHG shoreline", "the no-go area 'A' (FILE)", "the clearance of 200 m";
  // every hard obstacle the run meets, joined by " and ".
  std::string what;
  LonLat from, to;
  int leg = 0;          // the leg (0-based: from point leg to point leg + 1) it enters on
  double metres = 0.0;  // length inside
  double fromAlong = 0.0, toAlong = 0.0;  // metres along the path where it enters and leaves
};

struct PathCheck {
  std::size_t points = 0;
  double lengthMetres = 0.0;
  double minClearance = 0.0;  // metres to the nearest hard obstacle (model, coast, no-go)
  LonLat minClearanceAt;
  std::vector<PathCrossing> crossings;  // in order along the path
  // The time a vehicle at vmax through the water takes along the path in the currents
  // (heading so that its track stays on each leg), or why it cannot: a current across a
  // leg stronger than the vehicle, a point outside the field.
  std::optional<double> travelSeconds;
  std::string travelProblem;
  bool clear() const { return crossings.empty(); }
};

// Checks `points` (lon/lat, in order) against the obstacle set of `settings` on `field`
// (ObstacleMap: the model's land, the coast, the no-go areas and the clearance), sampling
// every leg every half raster cell, and times it in the currents of `settings.data` (its
// hour, or from it on when time-varying) at settings.vehicle.vmax.
PathCheck checkPath(const std::shared_ptr<const FlowField>& field, const RunSettings& settings,
                    const std::vector<LonLat>& points);

nlohmann::json pathCheckJson(const PathCheck& check);
// The lines `oceanrl check` prints.
std::string pathCheckText(const PathCheck& check);

}  // namespace oceanrl
