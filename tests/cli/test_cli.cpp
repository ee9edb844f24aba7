// SPDX-License-Identifier: GPL-3.0-or-later
// The command line as a user runs it: real executable, real files, exit codes and messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "CliRunner.h"

namespace oceanrl {
namespace {

using namespace testing;  // CliRunner.h
namespace fs = std::filesystem;

TEST(CliInfo, DescribesTheBundledField) {
  const auto r = runCli("info " + dataFile(kScb));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("water_u"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2022-01-01T19:00:00Z"), std::string::npos) << r.output;
}

TEST(CliInfo, EveryBundledFileLoads) {
  for (const auto& entry : fs::directory_iterator(std::string(OCEANRL_SOURCE_DIR) + "/data")) {
    if (entry.path().extension() != ".nc") continue;
    const auto r = runCli("info " + entry.path().string());
    EXPECT_EQ(r.exitCode, 0) << entry.path() << "\n" << r.output;
  }
}

TEST(CliInfo, PointOnLandSaysLand) {
  // Santa Catalina Island.
  const auto r = runCli("info " + dataFile(kScb) + " --at -118.44,33.37");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("land"), std::string::npos) << r.output;
}

TEST(CliTrain, WritesACompleteRunFolder) {
  TempDir tmp("train");
  const std::string out = tmp / "run";
  const auto r = runCli(quick("--out " + out));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* f :
       {"episodes.csv", "greedy_path.csv", "greedy_path.geojson", "config.json", "summary.json"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  const std::string csv = readFile(out + "/episodes.csv");
  EXPECT_EQ(csv.rfind("episode,steps,return,reached_goal", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 31);
  const auto summary = nlohmann::json::parse(readFile(out + "/summary.json"));
  EXPECT_EQ(summary["episodes"], 30);
  const auto geo = nlohmann::json::parse(readFile(out + "/greedy_path.geojson"));
  EXPECT_EQ(geo["type"], "FeatureCollection");
}

TEST(CliTrain, SameSeedGivesIdenticalEpisodesAndConfigRepeatsTheRun) {
  TempDir tmp("seed");
  ASSERT_EQ(runCli(quick("--seed 5 --out " + tmp / "a")).exitCode, 0);
  ASSERT_EQ(runCli(quick("--seed 5 --out " + tmp / "b")).exitCode, 0);
  const auto r = runCli("train --quiet --config " + tmp / "a/config.json --out " + tmp / "c");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string a = readFile(tmp / "a/episodes.csv");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, readFile(tmp / "b/episodes.csv"));
  EXPECT_EQ(a, readFile(tmp / "c/episodes.csv"));
  EXPECT_EQ(readFile(tmp / "a/greedy_path.csv"), readFile(tmp / "c/greedy_path.csv"));
  ASSERT_EQ(runCli(quick("--seed 6 --out " + tmp / "d")).exitCode, 0);
  EXPECT_NE(a, readFile(tmp / "d/episodes.csv"));
}

struct BadInput {
  std::string name;
  std::string args;
  std::string message;
};

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, OneClearMessageNonZeroExitNoOutputFolder) {
  TempDir tmp("bad");
  const std::string out = tmp / "run";
  std::string args = GetParam().args;
  for (size_t p; (p = args.find("{tmp}")) != std::string::npos;)
    args.replace(p, 5, tmp.path().string());
  const auto r = runCli(args + " --out " + out);
  EXPECT_NE(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find(GetParam().message), std::string::npos)
      << "expected '" << GetParam().message << "' in:\n"
      << r.output;
  EXPECT_FALSE(fs::exists(out)) << "partial output folder left behind";
  for (const auto& e : fs::directory_iterator(tmp.path()))
    EXPECT_EQ(e.path().filename().string().find(".run.partial"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Train, CliBadInput,
    ::testing::Values(
        BadInput{"MissingFile", "train --data /nonexistent/field.nc", "/nonexistent/field.nc"},
        BadInput{"NotNetcdf", "train --data " OCEANRL_SOURCE_DIR "/CMakeLists.txt",
                 "not a NetCDF file"},
        BadInput{"StartOnLand", quick("--start -118.44,33.37"), "start -118.44,33.37 is on land"},
        BadInput{"GoalOutside", quick("--goal -120.5,33.4"),
                 "goal -120.5,33.4 is outside the region"},
        BadInput{"EpsilonAboveOne", quick("--epsilon 1.5"), "epsilon must be in [0, 1], got 1.5"},
        BadInput{"LambdaNegative", quick("--lambda -0.2"), "lambda must be in [0, 1], got -0.2"},
        BadInput{"AlphaZero", quick("--alpha 0"), "alpha must be > 0, got 0"},
        BadInput{"EpisodesZero", quick("--episodes 0"), "episodes must be > 0, got 0"},
        BadInput{"NotANumber", quick("--alpha fast"), "--alpha expects a number, got 'fast'"},
        BadInput{"UnknownOption", quick("--epsilom 0.1"), "unknown option --epsilom"},
        BadInput{"BadLonLat", quick("--start 33.4"), "--start expects LON,LAT"},
        BadInput{"MissingConfig", quick("--config {tmp}/none.json"), "cannot open config file"},
        BadInput{"DepthOnSurfaceFile", quick("--depth 5"), "depth"}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

TEST(CliTrain, TruncatedFileIsRefused) {
  TempDir tmp("trunc");
  const std::string src = readFile(dataFile(kScb));
  const std::string cut = tmp / "cut.nc";
  std::ofstream(cut, std::ios::binary)
      .write(src.data(), static_cast<std::streamsize>(src.size() / 2));
  const auto r = runCli("train --data " + cut + " --out " + tmp / "run");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("cut.nc"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(tmp / "run"));
}

TEST(CliTrain, ExistingResultsAreNotOverwrittenByAccident) {
  TempDir tmp("keep");
  const std::string out = tmp / "run";
  ASSERT_EQ(runCli(quick("--out " + out)).exitCode, 0);
  const std::string before = readFile(out + "/episodes.csv");
  const auto again = runCli(quick("--seed 9 --out " + out));
  EXPECT_EQ(again.exitCode, 1);
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos) << again.output;
  EXPECT_EQ(readFile(out + "/episodes.csv"), before);
  // A failing run with --overwrite keeps the old results too.
  const auto failing = runCli(quick("--overwrite --start -118.44,33.37 --out " + out));
  EXPECT_NE(failing.exitCode, 0);
  EXPECT_EQ(readFile(out + "/episodes.csv"), before);
  ASSERT_EQ(runCli(quick("--overwrite --seed 9 --out " + out)).exitCode, 0);
  EXPECT_NE(readFile(out + "/episodes.csv"), before);
}

TEST(CliTrain, SummaryReportsTheOptimalityGap) {
  TempDir tmp("gap");
  const auto r = runCli(quick("--out " + tmp / "run"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto s = nlohmann::json::parse(readFile(tmp / "run/summary.json"));
  // The default SCB mission round the real coast with a 200 m clearance: 52.4 ks at 1 m/s =
  // 175 decisions of 300 s (see the planner tests).
  EXPECT_EQ(s["optimal_steps"], 175);
  EXPECT_NEAR(s["optimal_travel_time_s"].get<double>(), 52406.3, 150.0);
  if (s["greedy"]["reached_goal"].get<bool>())
    EXPECT_DOUBLE_EQ(s["optimality_gap"].get<double>(), s["greedy"]["steps"].get<double>() / 175.0);
  else
    EXPECT_TRUE(s["optimality_gap"].is_null());
}

TEST(CliTrain, PresetsSetTheLearnerAndUnknownOnesAreNamed) {
  TempDir tmp("preset");
  auto r = runCli(quick("--preset best --episodes 20 --out " + tmp / "best"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto c = nlohmann::json::parse(readFile(tmp / "best/config.json"));
  EXPECT_EQ(c["learner"]["tiles"], 70);
  EXPECT_EQ(c["learner"]["episodes"], 20);  // flags override the preset
  EXPECT_DOUBLE_EQ(c["learner"]["gamma"].get<double>(), 0.99);
  r = runCli(quick("--preset fastest --out " + tmp / "x"));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("unknown preset 'fastest' (known: paper, best)"), std::string::npos)
      << r.output;
}

TEST(CliEvaluate, TableOfEveryHourWithGap) {
  TempDir tmp("hours");
  ASSERT_EQ(runCli(quick("--out " + tmp / "run")).exitCode, 0);
  const auto r = runCli("evaluate --quiet --all-hours --policy " + tmp / "run/policy.nc" +
                        " --out " + tmp / "eval");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string csv = readFile(tmp / "eval/hours.csv");
  EXPECT_EQ(csv.rfind("file,time_index,time,reached_goal,steps,optimal_steps,optimality_gap", 0),
            0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 26);  // header + 25 model hours
  EXPECT_NE(csv.find("2022-01-02T19:00:00Z"), std::string::npos);
}

TEST(CliInfo, BadInputs) {
  auto r = runCli("info /nonexistent.nc");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("/nonexistent.nc"), std::string::npos) << r.output;
  r = runCli("info " + dataFile(kScb) + " --at -130,33");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("outside"), std::string::npos) << r.output;
  r = runCli("info " + dataFile(kScb) + " --at -118.5,33.5 --time-index 99");
  EXPECT_EQ(r.exitCode, 1);  // a setting out of range for the data, not command-line syntax
  EXPECT_NE(r.output.find("out of range"), std::string::npos) << r.output;
}

TEST(Cli, UnknownCommandPrintsUsage) {
  const auto r = runCli("fly");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("'fly' is neither a command nor a file"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace oceanrl
