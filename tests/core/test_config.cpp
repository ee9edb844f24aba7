// SPDX-License-Identifier: GPL-3.0-or-later
// config.json: every setting of the schema is written under its key with its value and reads
// back; unknown keys and wrong types are named; validate() names every range.
#include <gtest/gtest.h>

#include <set>

#include "io/ConfigJson.h"
#include "sim/Environment.h"
#include "sim/Presets.h"
#include "sim/SettingsSchema.h"

namespace oceanrl {
namespace {

using nlohmann::json;

// One setting: a value other than its default, set through the plain member, and the JSON
// that must appear for it under section.key, both written out by hand.
struct Case {
  const char* section;
  const char* key;
  void (*set)(RunSettings&);
  const char* json;
};

const Case kCases[] = {
    {"data", "path", [](RunSettings& s) { s.data.path = "other/file.nc"; }, R"("other/file.nc")"},
    {"data", "surface", [](RunSettings& s) { s.data.surface = false; }, "false"},
    {"data", "depth_m", [](RunSettings& s) { s.data.depthMetres = 12.5; }, "12.5"},
    {"data", "time_index", [](RunSettings& s) { s.data.timeIndex = 7; }, "7"},
    {"data", "time_varying", [](RunSettings& s) { s.data.timeVarying = true; }, "true"},
    {"data", "past_last_time", [](RunSettings& s) { s.data.pastLastTime = PastLastTime::Loop; },
     R"("loop")"},
    {"data", "time_range",
     [](RunSettings& s) {
       s.data.timeRangeFirst = 3;
       s.data.timeRangeLast = 9;
     },
     "[3, 9]"},
    {"data", "grid", [](RunSettings& s) { s.data.grid = "grid.nc"; }, R"("grid.nc")"},
    {"mission", "start",
     [](RunSettings& s) {
       s.mission.start = {-118.25, 33.5};
     },
     "[-118.25, 33.5]"},
    {"mission", "goal",
     [](RunSettings& s) {
       s.mission.goal = {-117.75, 33.25};
     },
     "[-117.75, 33.25]"},
    {"mission", "goal_radius_m", [](RunSettings& s) { s.mission.goalRadiusMetres = 1234; },
     "1234.0"},
    {"mission", "goal_radius_fraction", [](RunSettings& s) { s.mission.goalRadiusFraction = 0.25; },
     "0.25"},
    {"vehicle", "vmax_mps", [](RunSettings& s) { s.vehicle.vmax = 1.5; }, "1.5"},
    {"vehicle", "dt_s", [](RunSettings& s) { s.vehicle.dt = 120; }, "120.0"},
    {"vehicle", "turn_deg", [](RunSettings& s) { s.vehicle.turnDegrees = 45; }, "45.0"},
    {"vehicle", "rk4_substeps", [](RunSettings& s) { s.vehicle.rk4Substeps = 4; }, "4"},
    {"vehicle", "heading_mode",
     [](RunSettings& s) { s.vehicle.headingMode = HeadingMode::Incremental; }, R"("incremental")"},
    {"environment", "max_steps", [](RunSettings& s) { s.environment.maxSteps = 4321; }, "4321"},
    {"environment", "obstacle_rule",
     [](RunSettings& s) { s.environment.obstacleRule = ObstacleRule::EndEpisode; }, R"("end")"},
    {"environment", "coast", [](RunSettings& s) { s.environment.coast = "gshhg:h"; },
     R"("gshhg:h")"},
    {"environment", "no_go",
     [](RunSettings& s) { s.environment.noGo = "lanes.geojson,reserve.kml"; },
     R"("lanes.geojson,reserve.kml")"},
    {"environment", "bathymetry", [](RunSettings& s) { s.environment.bathymetry = "gebco.nc"; },
     R"("gebco.nc")"},
    {"environment", "bottom_clearance_m",
     [](RunSettings& s) { s.environment.bottomClearanceMetres = 7.5; }, "7.5"},
    {"environment", "clearance_m", [](RunSettings& s) { s.environment.clearanceMetres = 350.5; },
     "350.5"},
    {"learner", "episodes", [](RunSettings& s) { s.learner.episodes = 123; }, "123"},
    {"learner", "epsilon", [](RunSettings& s) { s.learner.epsilon = 0.05; }, "0.05"},
    {"learner", "epsilon_final", [](RunSettings& s) { s.learner.epsilonFinal = 0.01; }, "0.01"},
    {"learner", "alpha", [](RunSettings& s) { s.learner.alpha = 0.25; }, "0.25"},
    {"learner", "alpha_final", [](RunSettings& s) { s.learner.alphaFinal = 0.02; }, "0.02"},
    {"learner", "lambda", [](RunSettings& s) { s.learner.lambda = 0.5; }, "0.5"},
    {"learner", "gamma", [](RunSettings& s) { s.learner.gamma = 0.99; }, "0.99"},
    {"learner", "initial_value", [](RunSettings& s) { s.learner.initialValue = 100; }, "100.0"},
    // Beyond 2^53: a double would round it.
    {"learner", "seed", [](RunSettings& s) { s.learner.seed = 18446744073709551557ull; },
     "18446744073709551557"},
    {"learner", "tilings", [](RunSettings& s) { s.learner.tilings = 4; }, "4"},
    {"learner", "tiles", [](RunSettings& s) { s.learner.tiles = 40; }, "40"},
    {"learner", "tile_heading", [](RunSettings& s) { s.learner.tileHeading = true; }, "true"},
    {"learner", "tile_time", [](RunSettings& s) { s.learner.tileTime = true; }, "true"},
    {"learner", "random_start_hour", [](RunSettings& s) { s.learner.randomStartHour = true; },
     "true"},
    {"learner", "time_tiles", [](RunSettings& s) { s.learner.timeTiles = 16; }, "16"},
    {"learner", "tile_region", [](RunSettings& s) { s.learner.tileRegion = TileRegion::Mission; },
     R"("mission")"},
    {"learner", "tile_margin", [](RunSettings& s) { s.learner.tileMargin = 0.5; }, "0.5"},
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.section << "." << c.key; }

class ConfigSetting : public ::testing::TestWithParam<Case> {};

TEST_P(ConfigSetting, IsWrittenUnderItsKeyAndReadsBack) {
  const Case& c = GetParam();
  RunSettings s;
  c.set(s);
  const json j = settingsToJson(s);
  ASSERT_TRUE(j.contains(c.section) && j[c.section].contains(c.key)) << j.dump();
  const json expected = json::parse(c.json);
  EXPECT_EQ(j[c.section][c.key], expected) << j[c.section][c.key].dump();
  // The same JSON type as written by hand (a whole number stays whole, a double a double).
  EXPECT_EQ(j[c.section][c.key].is_number_integer(), expected.is_number_integer());
  const json defaults = settingsToJson(RunSettings{});
  EXPECT_NE(defaults[c.section].value(c.key, json()), expected) << "not a non-default value";
  // Every other key is the default's.
  json others = j, otherDefaults = defaults;
  others[c.section].erase(c.key);
  otherDefaults[c.section].erase(c.key);
  EXPECT_EQ(others, otherDefaults);

  const RunSettings back = settingsFromJson(json::parse(j.dump()));
  EXPECT_EQ(settingsToJson(back), j);
  const SettingDescriptor* d = findSetting(std::string(c.section) + "." + c.key);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(formatSettingValue(*d, d->get(back)), formatSettingValue(*d, d->get(s)));
  EXPECT_NE(formatSettingValue(*d, d->get(back)), formatSettingValue(*d, d->defaultValue()));
}

INSTANTIATE_TEST_SUITE_P(EverySetting, ConfigSetting, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.section) + "_" + info.param.key;
                         });

TEST(Config, EverySchemaSettingHasARoundTripCase) {
  std::set<std::string> cases, schema;
  for (const Case& c : kCases) cases.insert(std::string(c.section) + "." + c.key);
  for (const SettingDescriptor& d : settingsSchema()) schema.insert(d.path());
  EXPECT_EQ(cases, schema);
  EXPECT_EQ(schema.size(), settingsSchema().size()) << "two descriptors share a key";
}

TEST(Config, DefaultsLeaveOutOnlyTheUnsetOptionalKeys) {
  const json j = settingsToJson(RunSettings{});
  EXPECT_FALSE(j["data"].contains("grid"));
  EXPECT_FALSE(j["data"].contains("time_range"));
  EXPECT_TRUE(j["learner"]["epsilon_final"].is_null());
  EXPECT_TRUE(j["learner"]["alpha_final"].is_null());
  EXPECT_EQ(j["data"]["path"], "data/caroms_scb_san_pedro_bay_surface_20220101.nc");
  EXPECT_EQ(j["mission"]["start"], json::parse("[-118.70, 33.38]"));
}

TEST(Config, LegacyMinusOneReadsAsNoAnnealing) {
  json j = settingsToJson(RunSettings{});
  j["learner"]["epsilon_final"] = -1;
  j["learner"]["alpha_final"] = -1.0;
  const RunSettings s = settingsFromJson(j);
  EXPECT_FALSE(s.learner.epsilonFinal.has_value());
  EXPECT_FALSE(s.learner.alphaFinal.has_value());
}

TEST(Config, MissingKeysKeepTheBase) {
  RunSettings base;
  base.learner.tiles = 33;
  const RunSettings s = settingsFromJson(json::parse(R"({"learner": {"alpha": 0.3}})"), base);
  EXPECT_EQ(s.learner.tiles, 33);
  EXPECT_DOUBLE_EQ(s.learner.alpha, 0.3);
}

TEST(Config, UnknownKeyIsRefusedByName) {
  json j = settingsToJson(RunSettings{});
  j["learner"]["epsilom"] = 0.1;
  try {
    settingsFromJson(j);
    FAIL();
  } catch (const SettingsError& e) {
    EXPECT_NE(std::string(e.what()).find("learner.epsilom"), std::string::npos) << e.what();
  }
  EXPECT_THROW(settingsFromJson(json::parse(R"({"learnr": {}})")), SettingsError);
}

TEST(Config, WrongTypeIsRefusedByName) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"learner": {"episodes": "many"}})", "learner.episodes must be a whole number"},
      {R"({"vehicle": {"heading_mode": "sideways"}})",
       R"(vehicle.heading_mode must be "goal-relative", "incremental" or "route-relative")"},
      {R"({"mission": {"start": [1]}})", "mission.start must be [lon, lat] in degrees"},
      {R"({"data": {"time_range": [1.5, 2]}})", "data.time_range must be [first, last]"},
      {R"({"learner": {"tile_time": 1}})", "learner.tile_time must be true or false"},
      {R"({"learner": {"alpha_final": "none"}})", "learner.alpha_final must be a number, or null"},
  };
  for (const auto& [text, message] : cases) {
    try {
      settingsFromJson(json::parse(text));
      ADD_FAILURE() << text;
    } catch (const SettingsError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

TEST(Settings, OutOfRangeValuesAreNamed) {
  RunSettings s;
  s.learner.epsilon = 1.5;
  s.learner.lambda = -0.1;
  s.learner.alpha = 0;
  s.learner.episodes = 0;
  s.vehicle.turnDegrees = 181;
  s.data.timeIndex = -1;
  const auto p = s.validate();
  const std::set<std::string> got(p.begin(), p.end());
  const std::set<std::string> expected{"epsilon must be in [0, 1], got 1.5",
                                       "lambda must be in [0, 1], got -0.1",
                                       "alpha must be > 0, got 0",
                                       "episodes must be > 0, got 0",
                                       "turn must be in (0, 180] degrees, got 181",
                                       "time index must be >= 0, got -1"};
  EXPECT_EQ(got, expected);
  EXPECT_TRUE(RunSettings{}.validate().empty());
}

TEST(Settings, DepthIsCheckedBelowTheSurfaceOnly) {
  RunSettings s;
  s.data.depthMetres = -5;
  EXPECT_TRUE(s.validate().empty());
  s.data.surface = false;
  ASSERT_EQ(s.validate().size(), 1u);
  EXPECT_EQ(s.validate()[0], "depth must be >= 0 m (positive down), got -5");
}

// validate()'s messages but the learner's memory (many tiles also exceed it).
std::vector<std::string> rangeProblems(const RunSettings& s) {
  std::vector<std::string> p;
  for (const std::string& m : s.validate())
    if (m.find("for the weights") == std::string::npos) p.push_back(m);
  return p;
}

// The number just outside each bound of each setting is refused by a message naming it.
TEST(Settings, EveryBoundOfTheSchemaIsChecked) {
  for (const SettingDescriptor& d : settingsSchema()) {
    if (d.type != SettingType::Int && d.type != SettingType::Double &&
        d.type != SettingType::OptionalDouble)
      continue;
    for (const bool low : {true, false}) {
      if (low ? !d.range.hasMin() : !d.range.hasMax()) continue;
      const double edge = low ? d.range.min : d.range.max;
      const bool open = low ? d.range.minOpen : d.range.maxOpen;
      const double step = d.type == SettingType::Int ? 1.0 : 1e-9;
      const double outside = open ? edge : low ? edge - step : edge + step;
      RunSettings s;
      s.data.surface = false;  // so that depth is checked
      if (d.type == SettingType::Int)
        d.set(s, static_cast<int>(outside));
      else
        d.set(s, outside);
      const auto p = rangeProblems(s);
      ASSERT_EQ(p.size(), 1u) << d.path() << " at " << outside;
      EXPECT_EQ(p[0].rfind(std::string(d.label) + " must be ", 0), 0u) << p[0];
      const double inside = open ? (low ? edge + step : edge - step) : edge;
      if (d.type == SettingType::Int)
        d.set(s, static_cast<int>(inside));
      else
        d.set(s, inside);
      EXPECT_TRUE(rangeProblems(s).empty()) << d.path() << " at " << inside;
    }
  }
}

TEST(Presets, BestGivesItsLearnerSettingsAndDefaultsTheRest) {
  RunSettings s;
  s.learner.seed = 42;
  s.learner.tileTime = true;
  s.vehicle.vmax = 2.0;
  ASSERT_TRUE(applyPreset("best", &s));
  EXPECT_EQ(s.learner.episodes, 30000);
  EXPECT_EQ(s.learner.tilings, 8);
  EXPECT_EQ(s.learner.tiles, 70);
  EXPECT_DOUBLE_EQ(s.learner.gamma, 0.99);
  EXPECT_DOUBLE_EQ(s.learner.lambda, 0.7);
  EXPECT_DOUBLE_EQ(s.learner.initialValue, 100.0);
  EXPECT_DOUBLE_EQ(s.learner.epsilon, 0.1);
  EXPECT_EQ(s.learner.epsilonFinal, std::optional<double>(0.0));
  EXPECT_DOUBLE_EQ(s.learner.alpha, 0.4);
  EXPECT_EQ(s.learner.alphaFinal, std::optional<double>(0.02));
  EXPECT_EQ(s.learner.tileRegion, TileRegion::Mission);
  EXPECT_EQ(s.learner.seed, 1u);          // a learner setting: back to its default
  EXPECT_FALSE(s.learner.tileTime);       // likewise
  EXPECT_DOUBLE_EQ(s.vehicle.vmax, 2.0);  // not a learner setting: kept
  ASSERT_TRUE(applyPreset("paper", &s));
  EXPECT_EQ(settingsToJson(s)["learner"], settingsToJson(RunSettings{})["learner"]);
  EXPECT_FALSE(applyPreset("fastest", &s));
}

TEST(Presets, EveryPresetNamesSettingsOfTheSchemaAndValidates) {
  for (const Preset& p : presets()) {
    for (const auto& [path, value] : p.values) EXPECT_NE(findSetting(path), nullptr) << path;
    RunSettings s;
    applyPreset(p, &s);
    EXPECT_TRUE(s.validate().empty()) << p.name;
  }
}

}  // namespace
}  // namespace oceanrl
