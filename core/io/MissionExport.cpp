// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/MissionExport.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <system_error>

#include "io/AtomicFile.h"
#include "io/RunFolder.h"
#include "ocean/CfTime.h"
#include "sim/ObstacleReport.h"

namespace oceanrl {
namespace fs = std::filesystem;

namespace {

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

double compassBearingDeg(double radiansFromEast) {
  double deg = std::fmod(90.0 - radiansFromEast / kDegToRad, 360.0);
  if (deg < 0) deg += 360.0;
  return deg >= 360.0 ? 0.0 : deg;  // -1e-15 + 360 rounds to 360
}

std::vector<Waypoint> waypointsAlongPath(const std::vector<PathPoint>& path, double spacing) {
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw SettingsError("waypoint spacing must be > 0 m");
  std::vector<Waypoint> out;
  if (path.empty()) return out;
  // The command sailed at point k is that of step k + 1 (the action leading to point k+1).
  auto commandAt = [&](size_t k, Waypoint* w) {
    const PathPoint& next = path[std::min(k + 1, path.size() - 1)];
    w->headingDeg = compassBearingDeg(next.heading);
    w->speedMps = next.speedThroughWater;
  };
  Waypoint first;
  first.position = path.front().position;
  first.elapsed = path.front().elapsed;
  commandAt(0, &first);
  out.push_back(first);
  double travelled = 0.0;
  double nextMark = spacing;
  for (size_t k = 1; k < path.size(); ++k) {
    const PathPoint& a = path[k - 1];
    const PathPoint& b = path[k];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    while (length > 0.0 && travelled + length >= nextMark) {
      const double f = (nextMark - travelled) / length;
      Waypoint w;
      w.position = {a.position.lon + f * (b.position.lon - a.position.lon),
                    a.position.lat + f * (b.position.lat - a.position.lat)};
      w.elapsed = a.elapsed + f * (b.elapsed - a.elapsed);
      w.distanceMetres = nextMark;
      commandAt(k - 1, &w);
      out.push_back(w);
      nextMark += spacing;
    }
    travelled += length;
  }
  const PathPoint& last = path.back();
  // The end point, unless a spaced waypoint already fell on it.
  if (path.size() > 1 && !(out.back().distanceMetres == travelled && out.size() > 1)) {
    Waypoint w;
    w.position = last.position;
    w.elapsed = last.elapsed;
    w.distanceMetres = travelled;
    w.headingDeg = compassBearingDeg(last.heading);
    w.speedMps = last.speedThroughWater;
    out.push_back(w);
  }
  return out;
}

void writeWaypointsCsv(const fs::path& file, const std::vector<Waypoint>& waypoints,
                       double startUnixSeconds) {
  std::string s = "index,lon,lat,time_utc,time_s,distance_m,heading_deg,speed_mps\n";
  char line[256];
  for (size_t i = 0; i < waypoints.size(); ++i) {
    const Waypoint& w = waypoints[i];
    std::snprintf(line, sizeof line, "%zu,%.6f,%.6f,%s,%.1f,%.1f,%.1f,%.3f\n", i, w.position.lon,
                  w.position.lat, isoUtc(startUnixSeconds + w.elapsed).c_str(), w.elapsed,
                  w.distanceMetres, w.headingDeg, w.speedMps);
    s += line;
  }
  writeTextFile(file, s);
}

void writePathKml(const fs::path& file, const std::vector<PathPoint>& path,
                  const MissionSettings& mission, double startUnixSeconds, const std::string& name,
                  const std::string& description) {
  std::string s;
  char buf[160];
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<kml xmlns=\"http://www.opengis.net/kml/2.2\" "
       "xmlns:gx=\"http://www.google.com/kml/ext/2.2\">\n";
  s += "<Document>\n  <name>" + xmlEscape(name) + "</name>\n";
  if (!description.empty()) s += "  <description>" + xmlEscape(description) + "</description>\n";
  s += "  <Style "
       "id=\"path\"><LineStyle><color>ff00a5ff</color><width>3</width></LineStyle></Style>\n";
  s += "  <Placemark>\n    <name>greedy path</name>\n    <styleUrl>#path</styleUrl>\n";
  s += "    <LineString>\n      <tessellate>1</tessellate>\n      <coordinates>\n";
  for (const PathPoint& p : path) {
    std::snprintf(buf, sizeof buf, "        %.6f,%.6f,0\n", p.position.lon, p.position.lat);
    s += buf;
  }
  s += "      </coordinates>\n    </LineString>\n  </Placemark>\n";
  auto point = [&](const char* label, LonLat p) {
    std::snprintf(buf, sizeof buf, "%.6f,%.6f,0", p.lon, p.lat);
    s += std::string("  <Placemark>\n    <name>") + label + "</name>\n    <Point><coordinates>" +
         buf + "</coordinates></Point>\n  </Placemark>\n";
  };
  point("start", mission.start);
  point("goal", mission.goal);
  if (!path.empty()) {
    s += "  <Placemark>\n    <name>greedy path (timed)</name>\n    <gx:Track>\n";
    for (const PathPoint& p : path)
      s += "      <when>" + isoUtc(startUnixSeconds + p.elapsed) + "</when>\n";
    for (const PathPoint& p : path) {
      std::snprintf(buf, sizeof buf, "      <gx:coord>%.6f %.6f 0</gx:coord>\n", p.position.lon,
                    p.position.lat);
      s += buf;
    }
    s += "    </gx:Track>\n  </Placemark>\n";
  }
  s += "</Document>\n</kml>\n";
  writeTextFile(file, s);
}

void writePathGpx(const fs::path& file, const std::vector<PathPoint>& path,
                  const MissionSettings& mission, double startUnixSeconds, double depthMetres,
                  const std::string& name, const std::string& description) {
  std::string s;
  char buf[200];
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<gpx version=\"1.1\" creator=\"oceanrl\" xmlns=\"http://www.topografix.com/GPX/1/1\" "
       "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:schemaLocation=\"http://www.topografix.com/GPX/1/1 "
       "http://www.topografix.com/GPX/1/1/gpx.xsd\">\n";
  // The schema's order within metadata: name, desc, ..., time.
  s += "  <metadata>\n    <name>" + xmlEscape(name) + "</name>\n";
  if (!description.empty()) s += "    <desc>" + xmlEscape(description) + "</desc>\n";
  s += "    <time>" + isoUtc(startUnixSeconds) + "</time>\n  </metadata>\n";
  // The schema's order: metadata, wpt*, rte*, trk*.
  auto waypoint = [&](const char* label, LonLat p) {
    std::snprintf(buf, sizeof buf, "  <wpt lat=\"%.6f\" lon=\"%.6f\">\n", p.lat, p.lon);
    s += buf;
    s += std::string("    <name>") + label + "</name>\n  </wpt>\n";
  };
  waypoint("start", mission.start);
  waypoint("goal", mission.goal);
  s += "  <trk>\n    <name>" + xmlEscape(name) + "</name>\n    <trkseg>\n";
  for (const PathPoint& p : path) {
    std::snprintf(buf, sizeof buf, "      <trkpt lat=\"%.6f\" lon=\"%.6f\">", p.position.lat,
                  p.position.lon);
    s += buf;
    if (depthMetres > 0) {
      std::snprintf(buf, sizeof buf, "<ele>%.2f</ele>", -depthMetres);
      s += buf;
    }
    s += "<time>" + isoUtc(startUnixSeconds + p.elapsed) + "</time></trkpt>\n";
  }
  s += "    </trkseg>\n  </trk>\n</gpx>\n";
  writeTextFile(file, s);
}

nlohmann::json missionPlanJson(const std::vector<Waypoint>& waypoints,
                               const VehiclePlanOptions& options) {
  using nlohmann::json;
  const double altitude = options.depthMetres > 0 ? -options.depthMetres : 0.0;
  auto rounded = [](double v, double scale) { return std::round(v * scale) / scale; };
  json items = json::array();
  for (size_t k = 0; k < waypoints.size(); ++k) {
    const Waypoint& w = waypoints[k];
    const bool last = k + 1 == waypoints.size();
    const double radius = last ? options.goalRadiusMetres : options.acceptanceRadiusMetres;
    items.push_back({{"type", "SimpleItem"},
                     {"autoContinue", true},
                     {"command", kMavCmdNavWaypoint},
                     {"doJumpId", static_cast<int>(k) + 1},
                     {"frame", kMavFrameGlobalRelativeAlt},
                     {"params",
                      {0, rounded(radius, 10), 0, rounded(w.headingDeg, 10),
                       rounded(w.position.lat, 1e7), rounded(w.position.lon, 1e7), altitude}},
                     {"Altitude", altitude},
                     {"AltitudeMode", 1},  // relative to home
                     {"AMSLAltAboveTerrain", nullptr}});
  }
  json home = json::array();
  if (!waypoints.empty())
    home = {rounded(waypoints.front().position.lat, 1e7),
            rounded(waypoints.front().position.lon, 1e7), 0};
  return {{"fileType", "Plan"},
          {"version", 1},
          {"groundStation", "oceanrl"},
          {"mission",
           {{"version", 2},
            {"firmwareType", kMavAutopilotArduPilot},
            {"vehicleType", kMavTypeSubmarine},
            {"cruiseSpeed", options.cruiseSpeedMps},
            {"hoverSpeed", options.cruiseSpeedMps},
            {"globalPlanAltitudeMode", 1},
            {"plannedHomePosition", home},
            {"items", items}}},
          {"geoFence", {{"version", 2}, {"circles", json::array()}, {"polygons", json::array()}}},
          {"rallyPoints", {{"version", 2}, {"points", json::array()}}},
          {"oceanrl",
           {{"obstacles", options.obstacles}, {"min_clearance_m", options.minClearanceMetres}}}};
}

void writeMissionPlan(const fs::path& file, const std::vector<Waypoint>& waypoints,
                      const VehiclePlanOptions& options) {
  writeTextFile(file, missionPlanJson(waypoints, options).dump(2) + "\n");
}

double missionStartTime(const FlowField& field, const RunSettings& s) {
  const int n = field.nt();
  const int index = std::clamp(s.data.timeIndex - field.firstTimeIndex(), 0, n - 1);
  return field.times()[index];
}

namespace {

// What the exports record of the obstacles: the set's settings and the path's least
// clearance ("obstacles: GSHHG full resolution (...), clearance 200 m, cells of 33 m; least
// clearance of the path 654 m"), and that clearance in metres (null when unknown).
struct ObstacleNote {
  std::string text;
  nlohmann::json minClearance;
};
ObstacleNote obstacleNote(const RunExportOptions& options, const std::vector<PathPoint>& path) {
  ObstacleNote note;
  if (options.obstacles == nullptr) return note;
  std::vector<Vec2> xy;
  for (const PathPoint& p : path) xy.push_back({p.x, p.y});
  note.text = obstacleDescription(*options.obstacles, xy);
  const double least =
      xy.empty() ? std::numeric_limits<double>::infinity() : options.obstacles->minClearance(xy);
  if (std::isfinite(least)) note.minClearance = least;
  return note;
}

// waypoints.csv and mission.plan (with `prefix`) of a path.
void writeWaypointFiles(const fs::path& folder, const std::string& prefix,
                        const std::vector<PathPoint>& path, const FlowField& field,
                        const RunSettings& settings, const RunExportOptions& options) {
  const double depth = settings.data.surface ? 0.0 : settings.data.depthMetres;
  const std::vector<Waypoint> waypoints = waypointsAlongPath(path, options.waypointSpacingMetres);
  writeWaypointsCsv(folder / (prefix + "waypoints.csv"), waypoints,
                    missionStartTime(field, settings));
  VehiclePlanOptions plan;
  plan.cruiseSpeedMps = settings.vehicle.vmax;
  plan.acceptanceRadiusMetres = options.waypointSpacingMetres / 2;
  plan.goalRadiusMetres = resolveMission(field, settings.mission).goalRadius;
  plan.depthMetres = depth;
  const ObstacleNote note = obstacleNote(options, path);
  plan.obstacles = note.text;
  plan.minClearanceMetres = note.minClearance;
  writeMissionPlan(folder / (prefix + "mission.plan"), waypoints, plan);
}

}  // namespace

void writePathExports(const fs::path& folder, const RolloutResult& rollout, const FlowField& field,
                      const RunSettings& settings, const RunExportOptions& options) {
  const double start = missionStartTime(field, settings);
  const ObstacleNote note = obstacleNote(options, rollout.path);
  writePathCsv(folder / "greedy_path.csv", rollout.path);
  nlohmann::json properties = {
      {"reached_goal", rollout.reachedGoal},
      {"steps", rollout.steps},
      {"travel_time_s", rollout.travelTime},
      {"stuck_at", greedyJson(rollout, settings.environment.maxSteps)["stuck_at"]}};
  if (options.obstacles) {
    properties["obstacles"] = note.text;
    properties["min_clearance_m"] = note.minClearance;
  }
  writePathGeoJson(folder / "greedy_path.geojson", rollout.path, settings.mission, properties,
                   isoUtc(start));
  const std::string name =
      "oceanrl greedy path: " + greedyOutcome(rollout, settings.environment.maxSteps);
  writePathKml(folder / "greedy_path.kml", rollout.path, settings.mission, start, name, note.text);
  const double depth = settings.data.surface ? 0.0 : settings.data.depthMetres;
  writePathGpx(folder / "greedy_path.gpx", rollout.path, settings.mission, start, depth, name,
               note.text);
  writeWaypointFiles(folder, "", rollout.path, field, settings, options);
}

nlohmann::json greedyJson(const RolloutResult& rollout, int maxSteps) {
  nlohmann::json stuck = nullptr;
  if (rollout.stuck != StuckReason::None && !rollout.path.empty()) {
    const PathPoint& at = rollout.path.back();
    stuck = {{"lon", at.position.lon},
             {"lat", at.position.lat},
             {"step", at.step},
             {"reason", toString(rollout.stuck)},
             {"why", describe(rollout.stuck, maxSteps)}};
  }
  return {{"reached_goal", rollout.reachedGoal},
          {"steps", rollout.steps},
          {"return", rollout.ret},
          {"travel_time_s", rollout.travelTime},
          {"stuck_at", stuck}};
}

std::string greedyOutcome(const RolloutResult& rollout, int maxSteps) {
  char buf[320];
  const double hours = rollout.travelTime / 3600.0;
  if (rollout.reachedGoal) {
    std::snprintf(buf, sizeof buf, "reaches the goal in %d steps (%.1f h)", rollout.steps, hours);
  } else if (rollout.stuck != StuckReason::None && !rollout.path.empty()) {
    const LonLat at = rollout.path.back().position;
    std::snprintf(buf, sizeof buf, "is stuck after %d steps (%.1f h) at %.6f,%.6f: %s",
                  rollout.steps, hours, at.lon, at.lat, describe(rollout.stuck, maxSteps).c_str());
  } else {
    std::snprintf(buf, sizeof buf, "does not reach the goal in %d steps (%.1f h)", rollout.steps,
                  hours);
  }
  return buf;
}

std::vector<PathPoint> pathOfPlan(const std::vector<PlanPoint>& plan, double vmax) {
  std::vector<PathPoint> line;
  for (size_t k = 0; k < plan.size(); ++k) {
    PathPoint q;
    q.step = static_cast<int>(k);
    q.elapsed = plan[k].time;
    q.x = plan[k].x;
    q.y = plan[k].y;
    q.position = {plan[k].lon, plan[k].lat};
    q.heading = plan[k].heading;
    q.speedThroughWater = vmax;
    line.push_back(q);
  }
  return line;
}

nlohmann::json optimalPathProperties(double travelTime, const RunSettings& settings) {
  return {{"kind", "time-optimal"},
          {"optimal_travel_time_s", travelTime},
          {"optimal_steps", optimalSteps(travelTime, settings.vehicle.dt)},
          {"dt_s", settings.vehicle.dt},
          {"vmax_mps", settings.vehicle.vmax}};
}

void writePlanCsv(const fs::path& file, const std::vector<PlanPoint>& plan) {
  std::string s = "index,time_s,lon,lat,x_m,y_m,heading_deg\n";
  char line[200];
  for (size_t k = 0; k < plan.size(); ++k) {
    const PlanPoint& p = plan[k];
    std::snprintf(line, sizeof line, "%zu,%.1f,%.6f,%.6f,%.2f,%.2f,%.2f\n", k, p.time, p.lon, p.lat,
                  p.x, p.y, compassBearingDeg(p.heading));
    s += line;
  }
  writeTextFile(file, s);
}

void writeOptimalPathExports(const fs::path& folder, const std::vector<PlanPoint>& plan,
                             double travelTime, const FlowField& field, const RunSettings& settings,
                             const RunExportOptions& options) {
  const double start = missionStartTime(field, settings);
  const int steps = optimalSteps(travelTime, settings.vehicle.dt);
  writePlanCsv(folder / "optimal_path.csv", plan);
  const std::vector<PathPoint> line = pathOfPlan(plan, settings.vehicle.vmax);
  const ObstacleNote note = obstacleNote(options, line);
  nlohmann::json properties = optimalPathProperties(travelTime, settings);
  if (options.obstacles) {
    properties["obstacles"] = note.text;
    properties["min_clearance_m"] = note.minClearance;
  }
  writePathGeoJson(folder / "optimal_path.geojson", line, settings.mission, properties, "");
  const std::string name =
      "oceanrl time-optimal path: " + std::to_string(steps) + " steps of the vehicle";
  writePathKml(folder / "optimal_path.kml", line, settings.mission, start, name, note.text);
  const double depth = settings.data.surface ? 0.0 : settings.data.depthMetres;
  writePathGpx(folder / "optimal_path.gpx", line, settings.mission, start, depth, name, note.text);
  // A plan point's heading is steered on the leg from it; a path point's into it.
  std::vector<PathPoint> steered = line;
  for (size_t k = 1; k < steered.size(); ++k) steered[k].heading = line[k - 1].heading;
  writeWaypointFiles(folder, "optimal_", steered, field, settings, options);
}

std::vector<std::string> pathExportFiles(bool greedy, bool optimal) {
  std::vector<std::string> names;
  if (greedy)
    names = {"greedy_path.csv", "greedy_path.geojson", "greedy_path.kml",
             "greedy_path.gpx", "waypoints.csv",       "mission.plan"};
  if (optimal)
    for (const char* n : {"optimal_path.csv", "optimal_path.geojson", "optimal_path.kml",
                          "optimal_path.gpx", "optimal_waypoints.csv", "optimal_mission.plan"})
      names.push_back(n);
  return names;
}

std::vector<std::string> writeFilesInto(const fs::path& folder,
                                        const std::function<void(const fs::path&)>& write) {
  const fs::path staging = folder / (".oceanrl-export-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(staging, ec);
  if (!fs::create_directory(staging, ec))
    throw SettingsError("cannot write into " + displayPath(folder) + ": " +
                        (ec ? ec.message() : writeFailureReason(folder)));
  std::vector<std::string> names;
  try {
    const DisplayAlias alias(staging, folder);
    write(staging);
    for (const auto& entry : fs::directory_iterator(staging))
      if (entry.path().filename().string().front() != '.')
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    for (const std::string& n : names) {
      fs::rename(staging / n, folder / n, ec);
      if (ec) throw SettingsError("cannot write " + displayPath(folder / n) + ": " + ec.message());
    }
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
  fs::remove_all(staging, ec);
  return names;
}

MissionLeg missionLeg(const FlowField& field, const MissionSettings& mission) {
  const Vec2 a = field.projection().toXY(mission.start);
  const Vec2 b = field.projection().toXY(mission.goal);
  return {std::hypot(b.x - a.x, b.y - a.y), compassBearingDeg(std::atan2(b.y - a.y, b.x - a.x))};
}

}  // namespace oceanrl
