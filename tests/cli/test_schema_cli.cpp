// SPDX-License-Identifier: GPL-3.0-or-later
// The command line of the settings schema: every setting's option is in --help, and every
// option, given on the command line, reaches its key in the run's config.json.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "CliRunner.h"
#include "sim/SettingsSchema.h"

namespace oceanrl {
// Test output names the setting, not its bytes.
void PrintTo(const SettingDescriptor& d, std::ostream* os) { *os << d.path(); }

namespace {

using nlohmann::json;
using namespace oceanrl::testing;

std::string testName(std::string s) {
  for (char& c : s)
    if (c == '-' || c == '.') c = '_';
  return s;
}

const std::string& helpOf(const std::string& command) {
  static std::map<std::string, std::string> cache;
  auto it = cache.find(command);
  if (it == cache.end()) it = cache.emplace(command, runCli(command + " --help").output).first;
  return it->second;
}

class SchemaHelp : public ::testing::TestWithParam<SettingDescriptor> {};

TEST_P(SchemaHelp, TrainAndBenchDocumentTheOption) {
  const SettingDescriptor& d = GetParam();
  ASSERT_FALSE(d.flag.empty()) << d.path() << " has no option";
  // An option line: two spaces, the option, then its value name or the help.
  const std::regex line("(^|\n)  --" + d.flag + "( |\n)");
  for (const std::string command : {"train", "bench"})
    EXPECT_TRUE(std::regex_search(helpOf(command), line))
        << command << " --help lacks --" << d.flag << ":\n"
        << helpOf(command);
}

INSTANTIATE_TEST_SUITE_P(EverySetting, SchemaHelp, ::testing::ValuesIn(settingsSchema()),
                         [](const ::testing::TestParamInfo<SettingDescriptor>& info) {
                           return testName(info.param.flag);
                         });

// One option with a value other than its default and the JSON config.json must then hold
// under section.key, written out by hand. Options of one `run` go on one command line.
struct FlagCase {
  const char* flag;
  const char* value;  // nullptr for a switch; "{scb}" is the bundled file
  const char* section;
  const char* key;
  const char* json;
  int run;
};

const FlagCase kFlags[] = {
    {"data", "{scb}", "data", "path", "{scb}", 0},
    {"surface", nullptr, "data", "surface", "true", 0},
    {"time-index", "1", "data", "time_index", "1", 0},
    {"time-range", "0,2", "data", "time_range", "[0, 2]", 0},
    {"past-last-time", "loop", "data", "past_last_time", R"("loop")", 0},
    {"start", "-118.6,33.4", "mission", "start", "[-118.6, 33.4]", 0},
    {"goal", "-118.2,33.35", "mission", "goal", "[-118.2, 33.35]", 0},
    {"goal-radius", "1500", "mission", "goal_radius_m", "1500.0", 0},
    {"goal-radius-fraction", "0.2", "mission", "goal_radius_fraction", "0.2", 0},
    {"vmax", "1.5", "vehicle", "vmax_mps", "1.5", 0},
    {"dt", "240", "vehicle", "dt_s", "240.0", 0},
    {"turn", "45", "vehicle", "turn_deg", "45.0", 0},
    {"substeps", "2", "vehicle", "rk4_substeps", "2", 0},
    {"heading-mode", "incremental", "vehicle", "heading_mode", R"("incremental")", 0},
    {"max-steps", "300", "environment", "max_steps", "300", 0},
    {"obstacle", "end", "environment", "obstacle_rule", R"("end")", 0},
    {"coast", "gshhg:h", "environment", "coast", R"("gshhg:h")", 0},
    {"bathymetry", OCEANRL_SOURCE_DIR "/tests/support/bathymetry-scb-bank.nc", "environment",
     "bathymetry", "\"" OCEANRL_SOURCE_DIR "/tests/support/bathymetry-scb-bank.nc\"", 0},
    {"bottom-clearance", "3", "environment", "bottom_clearance_m", "3.0", 0},
    {"no-go", OCEANRL_SOURCE_DIR "/tests/support/lane-south-of-catalina.geojson", "environment",
     "no_go", "\"" OCEANRL_SOURCE_DIR "/tests/support/lane-south-of-catalina.geojson\"", 0},
    {"clearance", "350", "environment", "clearance_m", "350.0", 0},
    {"episodes", "12", "learner", "episodes", "12", 0},
    {"epsilon", "0.2", "learner", "epsilon", "0.2", 0},
    {"epsilon-final", "0.05", "learner", "epsilon_final", "0.05", 0},
    {"alpha", "0.5", "learner", "alpha", "0.5", 0},
    {"alpha-final", "0.1", "learner", "alpha_final", "0.1", 0},
    {"lambda", "0.8", "learner", "lambda", "0.8", 0},
    {"gamma", "0.95", "learner", "gamma", "0.95", 0},
    {"initial-value", "5", "learner", "initial_value", "5.0", 0},
    {"seed", "18446744073709551557", "learner", "seed", "18446744073709551557", 0},
    {"tilings", "4", "learner", "tilings", "4", 0},
    {"tiles", "6", "learner", "tiles", "6", 0},
    {"tile-heading", nullptr, "learner", "tile_heading", "true", 0},
    {"tile-time", nullptr, "learner", "tile_time", "true", 0},
    {"random-start-hour", nullptr, "learner", "random_start_hour", "true", 0},
    {"time-tiles", "5", "learner", "time_tiles", "5", 0},
    {"tile-region", "mission", "learner", "tile_region", R"("mission")", 0},
    {"tile-margin", "0.5", "learner", "tile_margin", "0.5", 0},
    // --time-varying excludes --time-index; --depth 0 is the surface.
    {"time-varying", nullptr, "data", "time_varying", "true", 1},
    {"depth", "0", "data", "depth_m", "0.0", 1},
};
constexpr int kRuns = 2;
void PrintTo(const FlagCase& c, std::ostream* os) { *os << "--" << c.flag; }

std::string replaceScb(std::string s, const std::string& with) {
  for (size_t p; (p = s.find("{scb}")) != std::string::npos;) s.replace(p, 5, with);
  return s;
}

// config.json of each run, made once.
class SchemaFlags : public ::testing::TestWithParam<FlagCase> {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new TempDir("schema_flags");
    for (int run = 0; run < kRuns; ++run) {
      std::string args = "train --quiet --out " + (*tmp_ / std::to_string(run));
      if (run != 0) args += " --data " + dataFile(kScb) + " --episodes 2 --max-steps 50";
      for (const FlagCase& c : kFlags) {
        if (c.run != run) continue;
        args += std::string(" --") + c.flag;
        if (c.value) args += replaceScb(std::string("=").append(c.value), dataFile(kScb));
      }
      const CliResult r = runCli(args);
      outputs_[run] = args + "\n" + r.output;
      const std::string text = readFile(*tmp_ / (std::to_string(run) + "/config.json"));
      configs_[run] = text.empty() ? json() : json::parse(text);
    }
  }
  static void TearDownTestSuite() {
    delete tmp_;
    tmp_ = nullptr;
  }
  static TempDir* tmp_;
  static json configs_[kRuns];
  static std::string outputs_[kRuns];
};
TempDir* SchemaFlags::tmp_ = nullptr;
json SchemaFlags::configs_[kRuns];
std::string SchemaFlags::outputs_[kRuns];

TEST_P(SchemaFlags, ReachesItsConfigKey) {
  const FlagCase& c = GetParam();
  const json& config = configs_[c.run];
  ASSERT_TRUE(config.is_object()) << "the run wrote no config.json:\n" << outputs_[c.run];
  ASSERT_TRUE(config.contains(c.section) && config[c.section].contains(c.key)) << config.dump();
  const json expected = json::parse(replaceScb(c.json, json(dataFile(kScb)).dump()));
  EXPECT_EQ(config[c.section][c.key], expected) << outputs_[c.run];
}

INSTANTIATE_TEST_SUITE_P(EverySetting, SchemaFlags, ::testing::ValuesIn(kFlags),
                         [](const ::testing::TestParamInfo<FlagCase>& info) {
                           return testName(info.param.flag);
                         });

TEST(SchemaFlagsCoverage, EveryOptionOfTheSchemaHasACase) {
  std::set<std::string> cases{"grid"}, schema;  // --grid: GridOptionReachesTheReader
  for (const FlagCase& c : kFlags) cases.insert(c.flag);
  for (const SettingDescriptor& d : settingsSchema()) schema.insert(d.flag);
  EXPECT_EQ(cases, schema);
}

// A grid file only applies to a ROMS file: the message shows the option reached the reader.
TEST(SchemaFlagsCoverage, GridOptionReachesTheReader) {
  TempDir tmp("schema_grid");
  const CliResult r = runCli(quick("--grid " + dataFile(kScb) + " --out " + (tmp / "out")));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("--grid " + dataFile(kScb) + " applies to ROMS files only"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace oceanrl
