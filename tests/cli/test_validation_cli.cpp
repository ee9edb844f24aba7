// SPDX-License-Identifier: GPL-3.0-or-later
// Every bad setting, config, study file or policy, run through the real executable: the
// exit code (1 data and settings, 2 command-line syntax), one message naming the setting or
// file, and none of the libraries' internal text.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <netcdf>
#include <nlohmann/json.hpp>

#include "../core/PolicyCraft.h"
#include "CliRunner.h"

namespace oceanrl {
namespace {

using namespace testing;  // CliRunner.h
namespace fs = std::filesystem;

// As runCli, with environment changes before the executable (`env -u DISPLAY ...`).
testing::CliResult runWithEnv(const std::string& env, const std::string& args) {
  return testing::runShell(env + " " + testing::oceanrlCommand(args) + " 2>&1");
}

// Text that must never reach a user: library locations, exception names, HDF5 dumps.
void expectNoInternalText(const std::string& output) {
  for (const char* internal :
       {".cpp", "line:", "NativeSlice", "basic_filebuf", "HDF5-DIAG", "json.exception",
        "NcException", "std::", "what()", "terminate", "Segmentation", "Aborted", "core dumped"})
    EXPECT_EQ(output.find(internal), std::string::npos)
        << "internal text '" << internal << "' in:\n"
        << output;
}

// Lines of output, leaving out Qt's note about the runtime folder of a root session
// (render starts Qt before it reads its options' data).
size_t lines(const std::string& s) {
  size_t n = 0;
  for (size_t start = 0; start < s.size();) {
    const size_t end = s.find('\n', start);
    if (s.compare(start, 15, "QStandardPaths:") != 0) ++n;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return n;
}

struct Case {
  std::string name;
  std::string args;  // {tmp} is the test's folder, {scb} the bundled field
  int exitCode;
  std::string message;
};

// Files the table's cases read: a config of another version, a study with a repeated
// seed, a folder given as a config, JSON with a syntax error.
void writeFixtures(const TempDir& tmp) {
  std::ofstream(tmp / "v2.json") << R"({"version": 2, "learner": {"episodes": 5}})";
  std::ofstream(tmp / "bigint.json") << R"({"learner": {"episodes": 99999999999}})";
  std::ofstream(tmp / "negfinal.json") << R"({"learner": {"alpha_final": -0.5}})";
  std::ofstream(tmp / "broken.json") << "{\n  \"learner\": {\"alpha\": }\n}\n";
  std::ofstream(tmp / "dupseeds.json")
      << R"({"name": "d", "seeds": [4, 7, 4], "base": {"learner": {"episodes": 5}}})";
  std::ofstream(tmp / "manyseeds.json") << R"({"name": "m", "seeds": 1000000000})";
  std::ofstream(tmp / "badname.json") << R"({"name": 12})";
  fs::create_directories(tmp.path() / "folder.json");
  fs::create_directories(tmp.path() / "folder.nc");
}

class CliValidation : public ::testing::TestWithParam<Case> {};

TEST_P(CliValidation, ExitCodeAndOneMessageNamingTheSetting) {
  TempDir tmp("validation");
  writeFixtures(tmp);
  std::string args = GetParam().args;
  for (size_t p; (p = args.find("{tmp}")) != std::string::npos;)
    args.replace(p, 5, tmp.path().string());
  for (size_t p; (p = args.find("{scb}")) != std::string::npos;) args.replace(p, 5, dataFile(kScb));
  const auto r = runCli(args);
  EXPECT_EQ(r.exitCode, GetParam().exitCode) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(GetParam().message), std::string::npos)
      << "expected '" << GetParam().message << "' in:\n"
      << r.output;
  // One message: one line for data and settings; a usage error adds the --help hint.
  EXPECT_EQ(lines(r.output), GetParam().exitCode == 2 ? 2u : 1u) << r.output;
  expectNoInternalText(r.output);
  EXPECT_FALSE(fs::exists(tmp / "out")) << "output folder left behind";
}

INSTANTIATE_TEST_SUITE_P(
    BadInputs, CliValidation,
    ::testing::Values(
        // Annealing: absent = none; a negative value is refused, not read as "none".
        Case{"NegativeAlphaFinal", quick("--alpha-final -1 --out {tmp}/out"), 1,
             "final alpha must be > 0 (leave it out for no annealing), got -1"},
        Case{"NegativeEpsilonFinal", quick("--epsilon-final -0.5 --out {tmp}/out"), 1,
             "final epsilon must be in [0, 1]"},
        Case{"NegativeFinalInConfig", quick("--config {tmp}/negfinal.json --out {tmp}/out"), 1,
             "final alpha must be > 0"},
        // Seeds: any uint64 exactly; beyond it or negative is a setting, text is syntax.
        Case{"SeedBeyondUint64", quick("--seed 18446744073709551616 --out {tmp}/out"), 1,
             "--seed must be a whole number from 0 to 18446744073709551615"},
        Case{"NegativeSeed", quick("--seed -3 --out {tmp}/out"), 1, "--seed must be a whole"},
        Case{"SeedNotANumber", quick("--seed lucky --out {tmp}/out"), 2,
             "--seed expects a whole number, got 'lucky'"},
        // Config files.
        Case{"ConfigOfAnotherVersion", quick("--config {tmp}/v2.json --out {tmp}/out"), 1,
             "config: version 2 is not known"},
        Case{"ConfigIsAFolder", quick("--config {tmp}/folder.json --out {tmp}/out"), 1,
             "folder.json: it is a folder"},
        Case{"ConfigWithSyntaxError", quick("--config {tmp}/broken.json --out {tmp}/out"), 1,
             "broken.json is not valid JSON (line 2"},
        Case{"ConfigIntegerBeyondInt", quick("--config {tmp}/bigint.json --out {tmp}/out"), 1,
             "learner.episodes 99999999999 is out of range"},
        // Bounds, checked before anything is allocated.
        Case{"EpisodesBeyondInt", quick("--episodes 99999999999 --out {tmp}/out"), 1,
             "--episodes 99999999999 is out of range"},
        Case{"EpisodesBeyondLimit", quick("--episodes 50000000 --out {tmp}/out"), 1,
             "episodes must be at most 10000000"},
        Case{"MaxStepsBeyondLimit", quick("--max-steps 50000000 --out {tmp}/out"), 1,
             "max steps must be between 1 and 1000000"},
        Case{"TilesBeyondMemory", quick("--tiles 60000 --tilings 8 --out {tmp}/out"), 1,
             "tiles 60000 x 60000 with 8 tilings needs 6.5 TB for the weights; the limit is "
             "2.0 GiB"},
        Case{"WaypointSpacingZero", quick("--waypoint-spacing 0 --out {tmp}/out"), 1,
             "--waypoint-spacing must be > 0 metres"},
        Case{"ResolutionZero", "optimal --data {scb} --resolution 0 --out {tmp}/out", 1,
             "--resolution must be between 10 and 4000 cells, got 0"},
        Case{"InfoTimeIndexOutOfRange", "info {scb} --at -118.5,33.5 --time-index 99", 1,
             "--time-index 99 is out of range"},
        Case{"RenderTimeIndexOutOfRange", "render --data {scb} --time-index 99 --out {tmp}/m.png",
             1, "--time-index 99 is out of range"},
        Case{"RenderTooLarge", "render --data {scb} --width 50000 --out {tmp}/m.png", 1,
             "--width and --height must be between 200x150 and 10000x10000 pixels"},
        // Study files: refused at parse time, before a folder is made.
        Case{"StudyWithDuplicateSeed", "sweep --config {tmp}/dupseeds.json --out {tmp}/out", 1,
             "sweep: seed 4 is listed twice"},
        Case{"StudyWithTooManyRuns", "sweep --config {tmp}/manyseeds.json --out {tmp}/out", 1,
             "more than the 100000 runs a study may have"},
        Case{"StudyNameNotText", "sweep --config {tmp}/badname.json --list", 1,
             "sweep: name must be a string"},
        // Policies.
        Case{"PolicyIsAFolder", "evaluate --policy {tmp}/folder.nc --out {tmp}/out", 1,
             "folder.nc"},
        // Syntax stays exit 2.
        Case{"UnknownFlag", quick("--tilez 8 --out {tmp}/out"), 2, "unknown option --tilez"},
        Case{"MissingValue", quick("--out {tmp}/out --seed"), 2, "--seed needs a value"},
        Case{"NotANumber", "optimal --data {scb} --resolution fine --out {tmp}/out", 2,
             "--resolution expects a whole number, got 'fine'"}),
    [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(CliValidationSeeds, AnyUint64SeedIsTakenAndWrittenBackExactly) {
  TempDir tmp("seed");
  const auto r = runCli(quick("--episodes 3 --seed 18446744073709551615 --out " + tmp / "run"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string config = readFile(tmp / "run/config.json");
  EXPECT_NE(config.find("18446744073709551615"), std::string::npos) << config;
  EXPECT_EQ(nlohmann::json::parse(config)["learner"]["seed"].get<std::uint64_t>(),
            18446744073709551615ull);
  // The written config repeats the run with that seed.
  const auto again =
      runCli("train --quiet --config " + tmp / "run/config.json" + " --out " + tmp / "again");
  ASSERT_EQ(again.exitCode, 0) << again.output;
  EXPECT_EQ(readFile(tmp / "again/episodes.csv"), readFile(tmp / "run/episodes.csv"));
  // A study file keeps a seed above 2^53 exactly too.
  std::ofstream(tmp / "study.json") << R"({"name": "big", "seeds": [9007199254740993]})";
  const auto list = runCli("sweep --config " + tmp / "study.json" + " --list");
  ASSERT_EQ(list.exitCode, 0) << list.output;
  const auto plan = runCli("sweep --config " + tmp / "study.json" + " --list");
  EXPECT_NE(plan.output.find("1 run(s)"), std::string::npos) << plan.output;
}

// A policy written by `train`, then altered as a crafted or damaged file would be.
class CliCraftedPolicy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("crafted");
    const auto r = runCli(quick("--episodes 3 --out " + *dir_ / "run"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  std::string craft(const std::string& name) {
    const std::string path = *dir_ / name;
    fs::copy_file(*dir_ / "run/policy.nc", path, fs::copy_options::overwrite_existing);
    testing::makeEditablePolicy(path);
    return path;
  }
  static TempDir* dir_;
};
TempDir* CliCraftedPolicy::dir_ = nullptr;

TEST_F(CliCraftedPolicy, TileCountsThatWrapIntAreRefusedNotACrash) {
  const std::string path = craft("wrap.nc");
  {
    netCDF::NcFile nc(path, netCDF::NcFile::write);
    const std::vector<int> tiles{536870938, 2};
    nc.getVar("tile_coder").putAtt("tiles", netCDF::ncInt, tiles.size(), tiles.data());
  }
  const auto r = runCli("evaluate --quiet --policy " + path + " --out " + *dir_ / "eval1");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("wrap.nc: policy file's tile coder dimension 1 has 536870938 tiles"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(lines(r.output), 1u) << r.output;
  expectNoInternalText(r.output);
  EXPECT_FALSE(fs::exists(*dir_ / "eval1"));
}

TEST_F(CliCraftedPolicy, EmptyTileRangeIsRefused) {
  const std::string path = craft("flat.nc");
  {
    netCDF::NcFile nc(path, netCDF::NcFile::write);
    const std::vector<double> lo{0.0, 0.0}, hi{0.0, 1000.0};
    nc.getVar("tile_coder").putAtt("lo", netCDF::ncDouble, lo.size(), lo.data());
    nc.getVar("tile_coder").putAtt("hi", netCDF::ncDouble, hi.size(), hi.data());
  }
  const auto r = runCli("evaluate --quiet --policy " + path + " --out " + *dir_ / "eval2");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("flat.nc: policy file's tile coder dimension 1 spans lo"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("needs finite lo < hi"), std::string::npos) << r.output;
  expectNoInternalText(r.output);
}

TEST_F(CliCraftedPolicy, TruncatedPolicyGivesOneMessageWithoutLibraryText) {
  const std::string whole = readFile(*dir_ / "run/policy.nc");
  const std::string path = *dir_ / "cut.nc";
  std::ofstream(path, std::ios::binary).write(whole.data(), whole.size() / 2);
  const auto r = runCli("evaluate --quiet --policy " + path + " --out " + *dir_ / "eval3");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("cut.nc"), std::string::npos) << r.output;
  EXPECT_EQ(lines(r.output), 1u) << r.output;
  expectNoInternalText(r.output);
}

TEST_F(CliCraftedPolicy, InitPolicyOfAnotherRegionIsRefusedNamingBothRegions) {
  // The same tile coder shape on another file: its tiles stand for other places.
  const auto r = runCli("train --quiet --episodes 3 --max-steps 300 --data " +
                        dataFile("roms_wcofs_ncal_offshore_surface_20220728.nc") +
                        " --start -126.6,38.05 --goal -126.45,38.25 --init-policy " +
                        *dir_ / "run/policy.nc" + " --out " + *dir_ / "other");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("the policy's tiles cover the region lon -118.7400 to -117.6300"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("but this field's region is lon -126.8105 to -126.3089"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(lines(r.output), 1u) << r.output;
  EXPECT_FALSE(fs::exists(*dir_ / "other"));
}

// Without a display the desktop app cannot open: say how to run headless, exit 2.
const char* kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM";

TEST(CliDesktop, BareOceanrlWithoutADisplayExplainsHeadlessUse) {
  const auto r = runWithEnv(kNoDisplay, "");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("no display"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("`oceanrl --help`"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("train"), std::string::npos) << r.output;
  expectNoInternalText(r.output);
}

TEST(CliDesktop, UnreachableXDisplayIsReportedNotAnAbort) {
  const auto r = runWithEnv("env -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM DISPLAY=:987", "");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("the X display :987 does not answer"), std::string::npos) << r.output;
}

TEST(CliDesktop, UnknownTopLevelOptionIsAUsageErrorWithOrWithoutADisplay) {
  for (const std::string env :
       {std::string(kNoDisplay), std::string("QT_QPA_PLATFORM=offscreen")}) {
    const auto r = runWithEnv(env, "--frobnicate");
    EXPECT_EQ(r.exitCode, 2) << env << "\n" << r.output;
    EXPECT_NE(r.output.find("unknown option '--frobnicate'"), std::string::npos) << r.output;
    expectNoInternalText(r.output);
  }
  const auto r = runWithEnv("QT_QPA_PLATFORM=offscreen", "-platform");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("-platform needs a value"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace oceanrl
