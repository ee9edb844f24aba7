// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ocean/Projection.h"

namespace oceanrl {

// Every setting of a run, with its default, in one place. Defaults reproduce Padrao et al.
// (8 tilings of 8x8, 2000 episodes, epsilon 0.15, alpha 0.7, lambda 0.9) on the bundled
// Southern California Bight field with an EcoMapper-class AUV. sim/SettingsSchema describes
// each member (config.json key, option, range, help) for everything that reads or writes one.

enum class HeadingMode { GoalRelative, Incremental, RouteRelative };
enum class ObstacleRule { Stay, EndEpisode };
enum class PastLastTime { Hold, Loop };
enum class TileRegion { Field, Mission };

struct DataSettings {
  std::string path = "data/caroms_scb_san_pedro_bay_surface_20220101.nc";
  bool surface = true;
  double depthMetres = 0.0;  // used when !surface, positive down
  int timeIndex = 0;         // the model hour used when !timeVarying, and the start hour
  bool timeVarying = false;  // currents linear in time between model steps
  PastLastTime pastLastTime = PastLastTime::Hold;
  // --time-range: the model times read, file indices first..last, both inclusive; -1 = the
  // times the run can reach (one hour, or the start hour to the end of the longest episode).
  int timeRangeFirst = -1, timeRangeLast = -1;
  std::string grid;  // --grid: ROMS grid file with the coordinates a history file lacks
};

struct MissionSettings {
  // West of Santa Catalina Island to the San Pedro Channel east of it: the straight line
  // crosses the island, so the vehicle has to route north or south of it.
  LonLat start{-118.70, 33.38};
  LonLat goal{-118.17, 33.36};
  double goalRadiusMetres = 0.0;     // > 0 overrides the fraction
  double goalRadiusFraction = 0.10;  // of the start-goal distance (paper Eq. 7, c)
};

struct VehicleSettings {
  double vmax = 1.0;          // m/s; EcoMapper cruises at about 2 knots
  double dt = 300.0;          // s per decision step (5 minutes, 300 m at full speed)
  double turnDegrees = 30.0;  // dphi of the turning actions
  int rk4Substeps = 1;        // RK4 sub-steps per decision step
  HeadingMode headingMode = HeadingMode::GoalRelative;
};

struct EnvironmentSettings {
  int maxSteps = 3000;  // episode step limit (250 h of vehicle time at dt = 300 s)
  ObstacleRule obstacleRule = ObstacleRule::Stay;  // a step into land or out of the region
  // The obstacles besides the model's land and no data (sim/ObstacleMap): the real shoreline,
  // "gshhg" (GSHHG at the resolution the obstacle raster's cells call for, where installed),
  // "gshhg:R" (R = f, h, i, l or c; refused when not installed) or "none".
  std::string coast = "gshhg";
  // Distance kept from every obstacle (metres). 200 m is two thirds of a decision step at
  // full speed, and about what an AUV navigating by dead reckoning between surface GPS fixes
  // drifts in the hour it spends under water (a few percent of 5 km travelled).
  double clearanceMetres = 200.0;
  // Polygon files of areas the vehicle must not enter (shipping lanes, protected or exercise
  // areas), read by GDAL/OGR: "A.geojson,B.kml"; empty for none (ocean/NoGoAreas).
  std::string noGo;
  // A bathymetry grid (CF netCDF on lon/lat: a GEBCO subset): water shallower than the
  // vehicle's depth plus bottomClearanceMetres is an obstacle; empty for none
  // (ocean/Bathymetry).
  std::string bathymetry;
  double bottomClearanceMetres = 5.0;  // water kept under the vehicle (metres)
};

struct LearnerSettings {
  int episodes = 2000;
  double epsilon = 0.15;
  double alpha = 0.7;  // shared across tilings: each weight moves alpha / tilings
  double lambda = 0.9;
  double gamma = 1.0;  // episodic task, undiscounted: the return counts steps
  std::uint64_t seed = 1;
  int tilings = 8;
  int tiles = 8;             // tiles per dimension
  bool tileHeading = false;  // add heading as a dimension (always on in incremental mode)
  bool tileTime = false;     // add elapsed time as a dimension (time-varying runs)
  int timeTiles = 8;
  // Time-varying currents: every training episode starts at a model hour drawn at random
  // (uniform over the field's hours), so the policy learns every start hour; the greedy path
  // still starts at data.timeIndex.
  bool randomStartHour = false;
  // Where the (x, y) tiles lie: over the field's whole region (the paper), or over the
  // mission's (the box around start, goal and the time-optimal path, widened on every side
  // by tileMargin times the start-goal distance, clipped to the field), so a tile's width
  // follows the mission's scale rather than the file's.
  TileRegion tileRegion = TileRegion::Field;
  double tileMargin = 0.25;
  // Initial q for every state and action. 0 as in the paper; the goal reward (100) makes
  // it optimistic, which explores every action systematically and converges faster.
  double initialValue = 0.0;
  // Annealing: epsilon and alpha move linearly from the values above (first episode) to
  // these (last episode). Absent = no annealing (the paper's constant values).
  std::optional<double> epsilonFinal;
  std::optional<double> alphaFinal;
};

// Limits that keep every input inside what one run can allocate. validate() refuses
// settings beyond them before anything is allocated, so the command line, config files,
// studies, policies and the app all get the same message.
struct SettingsLimits {
  static constexpr int kMaxEpisodes = 10'000'000;  // each keeps a 56-byte record
  static constexpr int kMaxSteps = 1'000'000;      // per episode; a path holds one point per step
  static constexpr int kMaxTilings = 64;
  static constexpr int kMaxTiles = 65536;  // per dimension; the memory limit comes first
  static constexpr int kMaxTimeTiles = 65536;
  // The learner keeps one block of weights, accumulator marks and traces per feature.
  static constexpr std::uint64_t kLearnerBytesPerFeature = 3 * 8 * 8 + 8 * 4;
  static constexpr std::uint64_t kLearnerMemoryLimit = std::uint64_t{2} << 30;  // 2 GiB
};

struct RunSettings {
  DataSettings data;
  MissionSettings mission;
  VehicleSettings vehicle;
  EnvironmentSettings environment;
  LearnerSettings learner;

  // Every problem with the values, one message each naming the setting and its valid
  // range (the schema's, see SettingsSchema.h); empty when the settings are usable.
  std::vector<std::string> validate() const;
};

// Features of the tile coder the learner settings ask for: tilings x (tiles+1)^2 for x and
// y, x tiles for heading (periodic), x (time tiles + 1) for time. Saturates at UINT64_MAX.
std::uint64_t learnerFeatureCount(const RunSettings& s);
// "4.1 TB", "512 MiB": a byte count for messages.
std::string formatBytes(double bytes);

const char* toString(HeadingMode m);
const char* toString(ObstacleRule r);
const char* toString(PastLastTime p);
const char* toString(TileRegion r);
// Parse the names above; return false for an unknown name.
bool parseHeadingMode(const std::string& s, HeadingMode* out);
bool parseObstacleRule(const std::string& s, ObstacleRule* out);
bool parsePastLastTime(const std::string& s, PastLastTime* out);
bool parseTileRegion(const std::string& s, TileRegion* out);
// environment.coast: "none", "gshhg" (resolution 0: chosen from the cells) or "gshhg:R".
bool parseCoast(const std::string& s, bool* on, char* resolution);

}  // namespace oceanrl
