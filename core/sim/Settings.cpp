// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/Settings.h"

#include <cstdio>
#include <limits>

#include "sim/SettingsSchema.h"

namespace oceanrl {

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
  // The range of every setting, as the schema gives it.
  for (const SettingDescriptor& d : settingsSchema())
    if (!d.applies || d.applies(*this))
      if (auto problem = settingProblem(d, d.get(*this))) p.push_back(std::move(*problem));
  // What the settings need together: the learner's memory.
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
  bool coastOn = false;
  char coastResolution = 0;
  if (!parseCoast(environment.coast, &coastOn, &coastResolution))
    p.push_back("coast must be none, gshhg or gshhg:R with R one of f, h, i, l, c (got '" +
                environment.coast + "')");
  return p;
}

bool parseCoast(const std::string& s, bool* on, char* resolution) {
  *on = false;
  *resolution = 0;
  if (s == "none") return true;
  if (s == "gshhg") return *on = true;
  if (s.size() == 7 && s.rfind("gshhg:", 0) == 0 &&
      std::string("fhilc").find(s[6]) != std::string::npos) {
    *resolution = s[6];
    return *on = true;
  }
  return false;
}

namespace {

// The spellings of an enum setting are the schema's names, in enumerator order.
const std::vector<std::string>& namesOf(const char* path) { return findSetting(path)->names; }

template <typename E>
bool parseName(const char* path, const std::string& s, E* out) {
  const auto& names = namesOf(path);
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == s) {
      *out = static_cast<E>(i);
      return true;
    }
  return false;
}

}  // namespace

const char* toString(HeadingMode m) {
  return namesOf("vehicle.heading_mode").at(size_t(m)).c_str();
}
const char* toString(ObstacleRule r) {
  return namesOf("environment.obstacle_rule").at(size_t(r)).c_str();
}
const char* toString(PastLastTime p) {
  return namesOf("data.past_last_time").at(size_t(p)).c_str();
}

bool parseHeadingMode(const std::string& s, HeadingMode* out) {
  return parseName("vehicle.heading_mode", s, out);
}
bool parseObstacleRule(const std::string& s, ObstacleRule* out) {
  return parseName("environment.obstacle_rule", s, out);
}
bool parsePastLastTime(const std::string& s, PastLastTime* out) {
  return parseName("data.past_last_time", s, out);
}
bool parseTileRegion(const std::string& s, TileRegion* out) {
  return parseName("learner.tile_region", s, out);
}

}  // namespace oceanrl
