// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/ObstacleReport.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "Errors.h"

namespace oceanrl {

nlohmann::json obstaclesToJson(const ObstacleMap& map, const EnvironmentSettings& settings) {
  nlohmann::json j;
  j["coast"] = settings.coast;
  j["coast_file"] = map.coastOn() ? nlohmann::json(map.coastFile()) : nullptr;
  j["coast_resolution"] =
      map.coastOn() ? nlohmann::json(std::string(1, map.coastResolution())) : nullptr;
  nlohmann::json noGo = nlohmann::json::array();
  for (const NoGoArea& a : map.noGoAreas()) noGo.push_back({{"file", a.file}, {"name", a.name}});
  j["no_go_files"] = noGoFileList(settings.noGo);
  j["no_go_areas"] = noGo;
  j["bathymetry"] =
      settings.bathymetry.empty() ? nlohmann::json(nullptr) : nlohmann::json(settings.bathymetry);
  j["bottom_clearance_m"] = settings.bottomClearanceMetres;
  j["shallow_limit_m"] = map.bathymetry() ? nlohmann::json(map.shallowLimit()) : nullptr;
  j["clearance_m"] = map.clearance();
  j["raster_cell_m"] = map.grid().cell;
  j["description"] = map.describe();
  return j;
}

nlohmann::json pathClearanceJson(const ObstacleMap& map, const std::vector<Vec2>& path) {
  if (path.empty()) return nullptr;
  Vec2 at;
  const double least = map.minClearance(path, &at);
  const LonLat ll = map.field().projection().toLonLat(at);
  nlohmann::json j;
  j["min_clearance_m"] = std::isfinite(least) ? nlohmann::json(least) : nullptr;
  j["at"] = {ll.lon, ll.lat};
  return j;
}

std::string obstacleDescription(const ObstacleMap& map, const std::vector<Vec2>& path) {
  std::ostringstream s;
  s << "obstacles: " << map.describe();
  if (!path.empty()) {
    const double least = map.minClearance(path);
    if (std::isfinite(least)) s << "; least clearance of the path " << std::lround(least) << " m";
  }
  return s.str();
}

std::string connectionProblem(const ObstacleMap& map, Vec2 start, Vec2 goal) {
  if (map.connected(start, goal)) return std::string();
  std::ostringstream s;
  s << "start and goal are not connected: the goal can be reached only through an obstacle ("
    << "the model's land";
  if (map.coastOn()) s << ", the coast";
  if (map.clearance() > 0) s << ", the clearance of " << map.clearance() << " m";
  if (!map.noGoAreas().empty()) s << ", the no-go areas";
  if (map.bathymetry()) s << ", water shallower than " << map.shallowLimit() << " m";
  s << "); move the start or the goal";
  if (map.clearance() > 0) s << ", or lower --clearance";
  return s.str();
}

void requireConnected(const Environment& environment) {
  const MissionXY& m = environment.mission();
  if (std::string problem = connectionProblem(environment.obstacles(), m.start, m.goal);
      !problem.empty())
    throw SettingsError(problem);
}

}  // namespace oceanrl
