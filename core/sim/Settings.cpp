// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/Settings.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace oceanrl {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::uint64_t learnerFeatureCount(const RunSettings& s) {
  const LearnerSettings& l = s.learner;
  if (l.tilings < 1 || l.tiles < 1 || l.timeTiles < 1) return 0;
  std::uint64_t n = static_cast<std::uint64_t>(l.tilings);
  auto times = [&n](std::uint64_t k) {
    n = n > std::numeric_limits<std::uint64_t>::max() / k
            ? std::numeric_limits<std::uint64_t>::max()
            : n * k;
  };
  // A non-wrapping dimension needs one extra tile for the displaced tilings (TileCoder).
  times(static_cast<std::uint64_t>(l.tiles) + 1);
  times(static_cast<std::uint64_t>(l.tiles) + 1);
  if (l.tileHeading || s.vehicle.headingMode == HeadingMode::Incremental)
    times(static_cast<std::uint64_t>(l.tiles));
  if (l.tileTime) times(static_cast<std::uint64_t>(l.timeTiles) + 1);
  return n;
}

std::string formatBytes(double bytes) {
  char buf[48];
  if (bytes >= 1e12)
    std::snprintf(buf, sizeof buf, "%.1f TB", bytes / 1e12);
  else if (bytes >= double(1ull << 30))
    std::snprintf(buf, sizeof buf, "%.1f GiB", bytes / double(1ull << 30));
  else if (bytes >= double(1ull << 20))
    std::snprintf(buf, sizeof buf, "%.0f MiB", bytes / double(1ull << 20));
  else
    std::snprintf(buf, sizeof buf, "%.0f KiB", bytes / 1024.0);
  return buf;
}

std::vector<std::string> RunSettings::validate() const {
  using L = SettingsLimits;
  std::vector<std::string> p;
  auto inUnit = [&](const char* name, double v) {
    if (!(v >= 0.0 && v <= 1.0))
      p.push_back(std::string(name) + " must be in [0, 1], got " + num(v));
  };
  auto between = [&](const char* name, long long v, long long lo, long long hi) {
    if (v < lo || v > hi)
      p.push_back(std::string(name) + " must be between " + std::to_string(lo) + " and " +
                  std::to_string(hi) + ", got " + std::to_string(v));
  };
  auto finite = [&](const char* name, double v) {
    if (!std::isfinite(v)) p.push_back(std::string(name) + " must be a finite number");
  };
  inUnit("epsilon", learner.epsilon);
  inUnit("lambda", learner.lambda);
  inUnit("gamma", learner.gamma);
  if (learner.epsilonFinal && !(*learner.epsilonFinal >= 0.0 && *learner.epsilonFinal <= 1.0))
    p.push_back("final epsilon must be in [0, 1] (leave it out for no annealing), got " +
                num(*learner.epsilonFinal));
  if (learner.alphaFinal && !(*learner.alphaFinal > 0.0 && std::isfinite(*learner.alphaFinal)))
    p.push_back("final alpha must be > 0 (leave it out for no annealing), got " +
                num(*learner.alphaFinal));
  if (!(learner.alpha > 0.0) || !std::isfinite(learner.alpha))
    p.push_back("alpha must be > 0, got " + num(learner.alpha));
  if (learner.episodes <= 0)
    p.push_back("episodes must be > 0, got " + num(learner.episodes));
  else if (learner.episodes > L::kMaxEpisodes)
    p.push_back("episodes must be at most " + std::to_string(L::kMaxEpisodes) + ", got " +
                std::to_string(learner.episodes));
  finite("initial value", learner.initialValue);
  if (!(learner.tileMargin >= 0.0 && learner.tileMargin <= 100.0))
    p.push_back("tile margin must be in [0, 100] (times the start-goal distance), got " +
                num(learner.tileMargin));
  between("tilings", learner.tilings, 1, L::kMaxTilings);
  between("tiles", learner.tiles, 1, L::kMaxTiles);
  between("time tiles", learner.timeTiles, 1, L::kMaxTimeTiles);
  if (learner.tilings >= 1 && learner.tilings <= L::kMaxTilings && learner.tiles >= 1 &&
      learner.tiles <= L::kMaxTiles && learner.timeTiles >= 1 &&
      learner.timeTiles <= L::kMaxTimeTiles) {
    const std::uint64_t features = learnerFeatureCount(*this);
    const double bytes = double(features) * double(L::kLearnerBytesPerFeature);
    if (bytes > double(L::kLearnerMemoryLimit)) {
      const bool heading = learner.tileHeading || vehicle.headingMode == HeadingMode::Incremental;
      std::string shape =
          "tiles " + std::to_string(learner.tiles) + " x " + std::to_string(learner.tiles);
      if (heading) shape += " x " + std::to_string(learner.tiles) + " (heading)";
      if (learner.tileTime) shape += " x " + std::to_string(learner.timeTiles) + " (time)";
      p.push_back(shape + " with " + std::to_string(learner.tilings) + " tilings needs " +
                  formatBytes(bytes) + " for the weights; the limit is " +
                  formatBytes(double(L::kLearnerMemoryLimit)) + " (fewer tiles or tilings)");
    }
  }
  if (!(vehicle.vmax > 0.0) || !std::isfinite(vehicle.vmax))
    p.push_back("vmax must be > 0 m/s, got " + num(vehicle.vmax));
  if (!(vehicle.dt > 0.0) || !std::isfinite(vehicle.dt))
    p.push_back("dt must be > 0 s, got " + num(vehicle.dt));
  if (!(vehicle.turnDegrees > 0.0 && vehicle.turnDegrees <= 180.0))
    p.push_back("turn must be in (0, 180] degrees, got " + num(vehicle.turnDegrees));
  between("rk4 substeps", vehicle.rk4Substeps, 1, 1000);
  between("max steps", environment.maxSteps, 1, L::kMaxSteps);
  if (!(mission.goalRadiusMetres >= 0.0) || !std::isfinite(mission.goalRadiusMetres))
    p.push_back("goal radius must be >= 0 m (0 = fraction of the distance), got " +
                num(mission.goalRadiusMetres));
  if (!(mission.goalRadiusFraction > 0.0 && mission.goalRadiusFraction < 1.0))
    p.push_back("goal radius fraction must be in (0, 1), got " + num(mission.goalRadiusFraction));
  for (const auto& [name, point] :
       {std::pair<const char*, LonLat>{"start", mission.start}, {"goal", mission.goal}})
    if (!(point.lat >= -90.0 && point.lat <= 90.0 && point.lon >= -360.0 && point.lon <= 360.0))
      p.push_back(std::string(name) + " " + num(point.lon) + "," + num(point.lat) +
                  " is not a valid longitude,latitude");
  if (!data.surface && !(data.depthMetres >= 0.0 && std::isfinite(data.depthMetres)))
    p.push_back("depth must be >= 0 m (positive down), got " + num(data.depthMetres));
  if (data.timeIndex < 0) p.push_back("time index must be >= 0, got " + num(data.timeIndex));
  return p;
}

const char* toString(HeadingMode m) {
  return m == HeadingMode::GoalRelative ? "goal-relative" : "incremental";
}
const char* toString(ObstacleRule r) { return r == ObstacleRule::Stay ? "stay" : "end"; }
const char* toString(PastLastTime p) { return p == PastLastTime::Hold ? "hold" : "loop"; }
const char* toString(TileRegion r) { return r == TileRegion::Field ? "field" : "mission"; }

bool parseHeadingMode(const std::string& s, HeadingMode* out) {
  if (s == "goal-relative")
    *out = HeadingMode::GoalRelative;
  else if (s == "incremental")
    *out = HeadingMode::Incremental;
  else
    return false;
  return true;
}
bool parseObstacleRule(const std::string& s, ObstacleRule* out) {
  if (s == "stay")
    *out = ObstacleRule::Stay;
  else if (s == "end")
    *out = ObstacleRule::EndEpisode;
  else
    return false;
  return true;
}
bool parsePastLastTime(const std::string& s, PastLastTime* out) {
  if (s == "hold")
    *out = PastLastTime::Hold;
  else if (s == "loop")
    *out = PastLastTime::Loop;
  else
    return false;
  return true;
}

bool parseTileRegion(const std::string& s, TileRegion* out) {
  if (s == "field")
    *out = TileRegion::Field;
  else if (s == "mission")
    *out = TileRegion::Mission;
  else
    return false;
  return true;
}

}  // namespace oceanrl
