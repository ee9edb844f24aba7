// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/Environment.h"
#include "sim/ObstacleMap.h"

namespace oceanrl {

// The obstacle settings a run used, for summary.json, the plan and the path files: the
// coast (setting, file, resolution), the clearance and the raster's cell.
nlohmann::json obstaclesToJson(const ObstacleMap& map, const EnvironmentSettings& settings);

// The least clearance of a path (metres, to within a raster cell) and where, as JSON
// {"min_clearance_m", "at": [lon, lat]}; null for a path of no points.
nlohmann::json pathClearanceJson(const ObstacleMap& map, const std::vector<Vec2>& path);

// One line for a GPX file's metadata: "coast GSHHG full resolution, clearance 200 m; least
// clearance 412 m".
std::string obstacleDescription(const ObstacleMap& map, const std::vector<Vec2>& path);

// SettingsError when the goal can be reached from the start only through an obstacle (the
// mission's start and goal are each clear): "not connected", naming the obstacles.
void requireConnected(const Environment& environment);
// Its message for `start` and `goal` (in the plane of the map's field), or "" when they are
// connected through clear cells.
std::string connectionProblem(const ObstacleMap& map, Vec2 start, Vec2 goal);

}  // namespace oceanrl
