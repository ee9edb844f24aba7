// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plan/OptimalPlanner.h"
#include "rl/Episode.h"
#include "sim/Environment.h"

namespace oceanrl {

// What a run folder holds besides the learning history; shared by `train`, `evaluate`,
// sweeps and the app's "save run".
struct RunExportOptions {
  double waypointSpacingMetres = 1000.0;  // along the ground track; start and end always kept
  bool writePolicy = true;                // policy.nc (train and sweeps; not evaluate)
  // SHA-256 of the field's data file for policy.nc, when the caller has it (a study hashes
  // each file once); empty: policy.nc hashes the file itself.
  std::string sourceSha256;
  // config.json's data_sha256 (io/DataChecksums.h), when the caller has it; null: the run
  // folder hashes its data files itself.
  nlohmann::json dataSha256;
  // The run's obstacle set, when the caller has it: its settings and the path's least
  // clearance go into the GPX and KML descriptions, the GeoJSON properties and the plan.
  const ObstacleMap* obstacles = nullptr;
};

// Compass bearing in degrees, clockwise from north in [0, 360), of a mathematical angle in
// radians counter-clockwise from east (PathPoint::heading, PlanPoint::heading). Every
// `heading_deg` the program writes is this bearing: 0 north, 90 east, 180 south, 270 west.
double compassBearingDeg(double radiansFromEast);

// A waypoint for a vehicle's own waypoint planner: where to be and when, and what the
// learned policy commands there.
struct Waypoint {
  LonLat position;
  double elapsed = 0.0;         // planned arrival, seconds after the start
  double headingDeg = 0.0;      // commanded heading, compass degrees (0 north, 90 east)
  double speedMps = 0.0;        // commanded speed through water
  double distanceMetres = 0.0;  // along the ground track from the start
};

// Points every `spacingMetres` along the path's ground track (linear between steps, times
// interpolated the same way), plus the first and the last point. The heading and speed are
// those of the step being sailed at each waypoint (of the first step at the start).
// Throws SettingsError unless spacing > 0.
std::vector<Waypoint> waypointsAlongPath(const std::vector<PathPoint>& path, double spacingMetres);

// index,lon,lat,time_utc,time_s,distance_m,heading_deg,speed_mps. startUnixSeconds is the
// model time of the start (ISO times are start + time_s).
void writeWaypointsCsv(const std::filesystem::path& file, const std::vector<Waypoint>& waypoints,
                       double startUnixSeconds);

// KML 2.2 for Google Earth: a Document with the path as a LineString Placemark
// (lon,lat,0 tuples), start and goal Placemarks, and a gx:Track with a <when> per point.
void writePathKml(const std::filesystem::path& file, const std::vector<PathPoint>& path,
                  const MissionSettings& mission, double startUnixSeconds, const std::string& name,
                  const std::string& description = "");

// GPX 1.1 (OpenCPN, QGIS, GPS tools): the start and the goal as <wpt>s, and the path as one
// <trk> with a <trkseg> of <trkpt>s, each with its <time> (start + elapsed) and, below the
// surface, <ele> = -depthMetres.
// `description` (when not empty) is the metadata's <desc>.
void writePathGpx(const std::filesystem::path& file, const std::vector<PathPoint>& path,
                  const MissionSettings& mission, double startUnixSeconds, double depthMetres,
                  const std::string& name, const std::string& description = "");

// What a QGroundControl plan needs besides the waypoints.
struct VehiclePlanOptions {
  double cruiseSpeedMps = 1.0;        // the vehicle's speed through water
  double acceptanceRadiusMetres = 0;  // of every waypoint but the last (0: autopilot default)
  double goalRadiusMetres = 0;        // acceptance radius of the last waypoint
  double depthMetres = 0.0;           // positive down; altitude -depth relative to the surface
  // The obstacles the path keeps out of and its least clearance (null: not known), kept in
  // the plan's "oceanrl" object (QGroundControl reads the keys it knows).
  std::string obstacles;
  nlohmann::json minClearanceMetres;
};

// MAVLink codes the plan uses.
inline constexpr int kMavAutopilotArduPilot = 3;      // MAV_AUTOPILOT_ARDUPILOTMEGA
inline constexpr int kMavTypeSubmarine = 12;          // MAV_TYPE_SUBMARINE
inline constexpr int kMavCmdNavWaypoint = 16;         // MAV_CMD_NAV_WAYPOINT
inline constexpr int kMavFrameGlobalRelativeAlt = 3;  // MAV_FRAME_GLOBAL_RELATIVE_ALT

// QGroundControl plan (JSON, fileType "Plan", version 1) for an ArduSub vehicle: home at the
// first waypoint on the surface, one MAV_CMD_NAV_WAYPOINT SimpleItem per waypoint in frame
// MAV_FRAME_GLOBAL_RELATIVE_ALT (altitude relative to home, so -depth below the surface and
// 0 at it), params [hold 0 s, acceptance radius, pass radius 0, yaw = commanded compass
// heading, lat, lon, altitude]; empty geoFence and rallyPoints.
nlohmann::json missionPlanJson(const std::vector<Waypoint>& waypoints,
                               const VehiclePlanOptions& options);
void writeMissionPlan(const std::filesystem::path& file, const std::vector<Waypoint>& waypoints,
                      const VehiclePlanOptions& options);

// The model time the run starts at (seconds since 1970): the start hour of the settings.
double missionStartTime(const FlowField& field, const RunSettings& settings);

// greedy_path.csv, greedy_path.geojson, greedy_path.kml, greedy_path.gpx, waypoints.csv and
// mission.plan (QGroundControl, of the waypoints of waypoints.csv) for a rollout.
void writePathExports(const std::filesystem::path& folder, const RolloutResult& rollout,
                      const FlowField& field, const RunSettings& settings,
                      const RunExportOptions& options);

// The time-optimal planner's path as path points for the writers above: step = index,
// elapsed = the plan's time, speed = vmax and heading = the plan's (steered on the leg from
// each point, as `oceanrl optimal` writes it).
// The greedy rollout in summary.json: reached_goal, steps, return, travel_time_s and stuck_at
// (null, or where and why a rollout that stopped making progress ended).
nlohmann::json greedyJson(const RolloutResult& rollout, int maxSteps);
// "reaches the goal in 181 steps (15.1 h)", "does not reach the goal in 3000 steps (250.0 h)",
// "is stuck after 40 steps (3.3 h) at -118.512345,33.301234: pinned against an obstacle (...)".
std::string greedyOutcome(const RolloutResult& rollout, int maxSteps);

std::vector<PathPoint> pathOfPlan(const std::vector<PlanPoint>& plan, double vmax);

// The properties of the time-optimal path's GeoJSON line: kind, optimal_travel_time_s,
// optimal_steps, dt_s, vmax_mps.
nlohmann::json optimalPathProperties(double travelTime, const RunSettings& settings);

// index,time_s,lon,lat,x_m,y_m,heading_deg: optimal_path.csv of `oceanrl optimal`.
void writePlanCsv(const std::filesystem::path& file, const std::vector<PlanPoint>& plan);

// The time-optimal path of `settings`' mission as the greedy path's formats: optimal_path.csv,
// optimal_path.geojson (as `oceanrl optimal` writes them), optimal_path.kml, optimal_path.gpx,
// optimal_waypoints.csv and optimal_mission.plan (QGroundControl, of those waypoints).
void writeOptimalPathExports(const std::filesystem::path& folder,
                             const std::vector<PlanPoint>& plan, double travelTime,
                             const FlowField& field, const RunSettings& settings,
                             const RunExportOptions& options);

// The names writePathExports (greedy) and writeOptimalPathExports (optimal) write.
std::vector<std::string> pathExportFiles(bool greedy, bool optimal);

// Writes files into an existing folder all together: `write` writes them into a hidden
// staging folder inside `folder` (messages name them as in `folder`), then each is renamed
// into `folder`, replacing a file of the same name. A failure of `write` (a read-only
// folder, a full disk) removes the staging folder and leaves `folder` as it was. Returns the
// names of the files moved in; throws SettingsError naming the file or the folder.
std::vector<std::string> writeFilesInto(
    const std::filesystem::path& folder,
    const std::function<void(const std::filesystem::path& staging)>& write);

// Start to goal in the field's local plane: straight-line distance (as resolveMission) and
// the initial compass bearing (0 north, 90 east). Also for points on land.
struct MissionLeg {
  double distanceMetres = 0.0;
  double bearingDeg = 0.0;
};
MissionLeg missionLeg(const FlowField& field, const MissionSettings& mission);

}  // namespace oceanrl
