// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/ConfigJson.h"

#include <climits>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "sim/Environment.h"

namespace oceanrl {
namespace {

using nlohmann::json;

json lonLat(LonLat p) { return json::array({p.lon, p.lat}); }

class Reader {
 public:
  Reader(const json& j, std::string section) : j_(j), section_(std::move(section)) {
    if (!j_.is_object()) fail("", "an object");
  }
  void number(const char* key, double* out) {
    if (const json* v = get(key)) {
      if (!v->is_number()) fail(key, "a number");
      *out = v->get<double>();
    }
  }
  void integer(const char* key, int* out) {
    if (const json* v = get(key)) {
      if (!v->is_number_integer()) fail(key, "a whole number");
      // Unsigned values above INT64_MAX and signed ones outside int: named, never wrapped.
      const bool fits = v->is_number_unsigned() ? v->get<std::uint64_t>() <= std::uint64_t(INT_MAX)
                                                : v->get<std::int64_t>() >= INT_MIN &&
                                                      v->get<std::int64_t>() <= INT_MAX;
      if (!fits)
        throw SettingsError("config: " + prefix() + key + " " + v->dump() +
                            " is out of range (at most " + std::to_string(INT_MAX) + ")");
      *out = static_cast<int>(v->get<std::int64_t>());
    }
  }
  // A number, or absent / null for "not set". Exactly -1 is how config.json and policy.nc
  // files written before null spelled "not set"; they still read as such. Any other value
  // is kept, so validate() refuses a negative one.
  void optionalNumber(const char* key, std::optional<double>* out) {
    if (const json* v = get(key)) {
      if (v->is_null()) {
        out->reset();
        return;
      }
      if (!v->is_number()) fail(key, "a number, or null (or left out) for none");
      const double x = v->get<double>();
      if (x == kLegacyUnset)
        out->reset();
      else
        *out = x;
    }
  }
  static constexpr double kLegacyUnset = -1.0;
  void seed(const char* key, std::uint64_t* out) {
    if (const json* v = get(key)) {
      // nlohmann keeps integers above INT64_MAX as uint64: every seed reads back exactly.
      if (!v->is_number_unsigned() && !(v->is_number_integer() && v->get<std::int64_t>() >= 0))
        fail(key, "a whole number from 0 to 18446744073709551615");
      *out = v->get<std::uint64_t>();
    }
  }
  void boolean(const char* key, bool* out) {
    if (const json* v = get(key)) {
      if (!v->is_boolean()) fail(key, "true or false");
      *out = v->get<bool>();
    }
  }
  void string(const char* key, std::string* out) {
    if (const json* v = get(key)) {
      if (!v->is_string()) fail(key, "a string");
      *out = v->get<std::string>();
    }
  }
  void lonLat(const char* key, LonLat* out) {
    if (const json* v = get(key)) {
      if (!v->is_array() || v->size() != 2 || !(*v)[0].is_number() || !(*v)[1].is_number())
        fail(key, "[lon, lat] in degrees");
      *out = {(*v)[0].get<double>(), (*v)[1].get<double>()};
    }
  }
  void timeRange(const char* key, int* first, int* last) {
    if (const json* v = get(key)) {
      if (!v->is_array() || v->size() != 2 || !(*v)[0].is_number_integer() ||
          !(*v)[1].is_number_integer())
        fail(key, "[first, last] model time indices");
      *first = (*v)[0].get<int>();
      *last = (*v)[1].get<int>();
    }
  }
  template <typename E>
  void choice(const char* key, E* out, bool (*parse)(const std::string&, E*), const char* names) {
    std::string s;
    string(key, &s);
    if (!s.empty() && !parse(s, out)) fail(key, names);
  }
  // Call last: every key must have been read.
  void finish() const {
    for (const auto& item : j_.items())
      if (!seen_.count(item.key()))
        throw SettingsError("config: unknown setting '" + prefix() + item.key() + "'");
  }

 private:
  const json* get(const char* key) {
    seen_.insert(key);
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  std::string prefix() const { return section_.empty() ? "" : section_ + "."; }
  [[noreturn]] void fail(const std::string& key, const char* expected) const {
    throw SettingsError("config: " + prefix() + key + " must be " + expected);
  }
  const json& j_;
  std::string section_;
  std::set<std::string> seen_;
};

}  // namespace

json settingsToJson(const RunSettings& s) {
  json j;
  j["data"] = {{"path", s.data.path},
               {"surface", s.data.surface},
               {"depth_m", s.data.depthMetres},
               {"time_index", s.data.timeIndex},
               {"time_varying", s.data.timeVarying},
               {"past_last_time", toString(s.data.pastLastTime)}};
  if (s.data.timeRangeFirst >= 0)
    j["data"]["time_range"] = {s.data.timeRangeFirst, s.data.timeRangeLast};
  if (!s.data.grid.empty()) j["data"]["grid"] = s.data.grid;
  j["mission"] = {{"start", lonLat(s.mission.start)},
                  {"goal", lonLat(s.mission.goal)},
                  {"goal_radius_m", s.mission.goalRadiusMetres},
                  {"goal_radius_fraction", s.mission.goalRadiusFraction}};
  j["vehicle"] = {{"vmax_mps", s.vehicle.vmax},
                  {"dt_s", s.vehicle.dt},
                  {"turn_deg", s.vehicle.turnDegrees},
                  {"rk4_substeps", s.vehicle.rk4Substeps},
                  {"heading_mode", toString(s.vehicle.headingMode)}};
  j["environment"] = {{"max_steps", s.environment.maxSteps},
                      {"obstacle_rule", toString(s.environment.obstacleRule)}};
  j["learner"] = {
      {"episodes", s.learner.episodes},
      {"epsilon", s.learner.epsilon},
      {"alpha", s.learner.alpha},
      {"lambda", s.learner.lambda},
      {"gamma", s.learner.gamma},
      {"seed", s.learner.seed},
      {"tilings", s.learner.tilings},
      {"tiles", s.learner.tiles},
      {"tile_heading", s.learner.tileHeading},
      {"tile_time", s.learner.tileTime},
      {"time_tiles", s.learner.timeTiles},
      {"tile_region", toString(s.learner.tileRegion)},
      {"tile_margin", s.learner.tileMargin},
      {"initial_value", s.learner.initialValue},
      // null: no annealing (the key is kept so studies can sweep it)
      {"epsilon_final", s.learner.epsilonFinal ? json(*s.learner.epsilonFinal) : json(nullptr)},
      {"alpha_final", s.learner.alphaFinal ? json(*s.learner.alphaFinal) : json(nullptr)}};
  return j;
}

RunSettings settingsFromJson(const json& j, const RunSettings& base) {
  RunSettings s = base;
  if (!j.is_object()) throw SettingsError("config: the top level must be a JSON object");
  static const json kEmpty = json::object();
  auto section = [&](const char* name) -> const json& {
    const auto it = j.find(name);
    return it == j.end() ? kEmpty : *it;
  };
  if (const auto v = j.find("version"); v != j.end()) {
    const bool known = v->is_number_unsigned()  ? v->get<std::uint64_t>() == kConfigVersion
                       : v->is_number_integer() ? v->get<std::int64_t>() == kConfigVersion
                                                : false;
    if (!known)
      throw SettingsError("config: version " + v->dump() +
                          " is not known; this oceanrl reads "
                          "version " +
                          std::to_string(kConfigVersion) + " (written by another oceanrl?)");
  }
  if (const auto v = j.find("program"); v != j.end() && !v->is_string())
    throw SettingsError("config: program must be a string");
  for (const char* name : {"data", "mission", "vehicle", "environment", "learner"})
    if (j.contains(name) && !j[name].is_object())
      throw SettingsError(std::string("config: ") + name + " must be an object");
  {
    Reader r(section("data"), "data");
    r.string("path", &s.data.path);
    r.boolean("surface", &s.data.surface);
    r.number("depth_m", &s.data.depthMetres);
    r.integer("time_index", &s.data.timeIndex);
    r.boolean("time_varying", &s.data.timeVarying);
    r.choice("past_last_time", &s.data.pastLastTime, parsePastLastTime, "\"hold\" or \"loop\"");
    r.timeRange("time_range", &s.data.timeRangeFirst, &s.data.timeRangeLast);
    r.string("grid", &s.data.grid);
    r.finish();
  }
  {
    Reader r(section("mission"), "mission");
    r.lonLat("start", &s.mission.start);
    r.lonLat("goal", &s.mission.goal);
    r.number("goal_radius_m", &s.mission.goalRadiusMetres);
    r.number("goal_radius_fraction", &s.mission.goalRadiusFraction);
    r.finish();
  }
  {
    Reader r(section("vehicle"), "vehicle");
    r.number("vmax_mps", &s.vehicle.vmax);
    r.number("dt_s", &s.vehicle.dt);
    r.number("turn_deg", &s.vehicle.turnDegrees);
    r.integer("rk4_substeps", &s.vehicle.rk4Substeps);
    r.choice("heading_mode", &s.vehicle.headingMode, parseHeadingMode,
             "\"goal-relative\" or \"incremental\"");
    r.finish();
  }
  {
    Reader r(section("environment"), "environment");
    r.integer("max_steps", &s.environment.maxSteps);
    r.choice("obstacle_rule", &s.environment.obstacleRule, parseObstacleRule,
             "\"stay\" or \"end\"");
    r.finish();
  }
  {
    Reader r(section("learner"), "learner");
    r.integer("episodes", &s.learner.episodes);
    r.number("epsilon", &s.learner.epsilon);
    r.number("alpha", &s.learner.alpha);
    r.number("lambda", &s.learner.lambda);
    r.number("gamma", &s.learner.gamma);
    r.seed("seed", &s.learner.seed);
    r.integer("tilings", &s.learner.tilings);
    r.integer("tiles", &s.learner.tiles);
    r.boolean("tile_heading", &s.learner.tileHeading);
    r.boolean("tile_time", &s.learner.tileTime);
    r.integer("time_tiles", &s.learner.timeTiles);
    r.choice("tile_region", &s.learner.tileRegion, parseTileRegion, "\"field\" or \"mission\"");
    r.number("tile_margin", &s.learner.tileMargin);
    r.number("initial_value", &s.learner.initialValue);
    r.optionalNumber("epsilon_final", &s.learner.epsilonFinal);
    r.optionalNumber("alpha_final", &s.learner.alphaFinal);
    r.finish();
  }
  for (const auto& item : j.items()) {
    static const std::set<std::string> kSections{"data",    "mission", "vehicle", "environment",
                                                 "learner", "version", "program"};
    if (!kSections.count(item.key()))
      throw SettingsError("config: unknown setting '" + item.key() + "'");
  }
  return s;
}

json readJsonFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw SettingsError("cannot open config file " + path + ": not found");
  if (fs::is_directory(path, ec))
    throw SettingsError("cannot open config file " + path + ": it is a folder");
  const auto size = fs::file_size(path, ec);
  if (!ec && size > kMaxJsonFileBytes)
    throw SettingsError("config file " + path + " is " + formatBytes(double(size)) +
                        "; a config or study file is at most " +
                        formatBytes(double(kMaxJsonFileBytes)));
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SettingsError("cannot open config file " + path);
    std::ostringstream buf;
    buf << in.rdbuf();
    if (in.bad()) throw SettingsError("cannot read config file " + path);
    text = buf.str();
  }
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // e.byte is 1-based; name the line and column rather than nlohmann's own text.
    size_t line = 1, column = 1;
    for (size_t k = 0; k + 1 < e.byte && k < text.size(); ++k) {
      if (text[k] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw SettingsError("config file " + path + " is not valid JSON (line " + std::to_string(line) +
                        ", column " + std::to_string(column) + ")");
  } catch (const json::exception&) {
    throw SettingsError("config file " + path + " is not valid JSON");
  }
}

}  // namespace oceanrl
