#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "rl/Trainer.h"

namespace oceanrl {

// What a run folder holds besides the learning history; shared by `train`, `evaluate`,
// sweeps and the app's "save run".
struct RunExportOptions {
  double waypointSpacingMetres = 1000.0;  // along the ground track; start and end always kept
  bool writePolicy = true;                // policy.nc (train and sweeps; not evaluate)
};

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
                  const MissionSettings& mission, double startUnixSeconds, const std::string& name);

// The model time the run starts at (seconds since 1970): the start hour of the settings.
double missionStartTime(const FlowField& field, const RunSettings& settings);

// greedy_path.csv, greedy_path.geojson, greedy_path.kml and waypoints.csv for a rollout.
void writePathExports(const std::filesystem::path& folder, const RolloutResult& rollout,
                      const FlowField& field, const RunSettings& settings,
                      const RunExportOptions& options);

}  // namespace oceanrl
