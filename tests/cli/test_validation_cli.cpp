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
  for (size_t p; (p = args.find("{quick}")) != std::string::npos;) args.replace(p, 7, quick());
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

// The table of bad inputs: tests/cli/bad_inputs.txt.
std::vector<Case> badInputs() {
  std::vector<Case> cases;
  std::ifstream in(std::string(OCEANRL_SOURCE_DIR) + "/tests/cli/bad_inputs.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    for (size_t start = 0;;) {
      const size_t bar = line.find(" | ", start);
      f.push_back(line.substr(start, bar - start));
      if (bar == std::string::npos) break;
      start = bar + 3;
    }
    if (f.size() == 4)
      cases.push_back(Case{f[0], f[1], std::stoi(f[2]), f[3]});
    else
      ADD_FAILURE() << "bad_inputs.txt: not 4 fields: " << line;
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(BadInputs, CliValidation, ::testing::ValuesIn(badInputs()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.name;
                         });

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
  // `evaluate` of `path` fails with exit 1 and one message holding `text`, and writes nothing.
  void expectRefused(const std::string& path, const std::string& text) {
    const std::string out = *dir_ / ("eval_" + fs::path(path).stem().string());
    const auto r = runCli("evaluate --quiet --policy " + path + " --out " + out);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find(text), std::string::npos) << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    expectNoInternalText(r.output);
    EXPECT_FALSE(fs::exists(out));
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
  expectRefused(path, "wrap.nc: policy file's tile coder dimension 1 has 536870938 tiles");
}

TEST_F(CliCraftedPolicy, EmptyTileRangeIsRefused) {
  const std::string path = craft("flat.nc");
  {
    netCDF::NcFile nc(path, netCDF::NcFile::write);
    const std::vector<double> lo{0.0, 0.0}, hi{0.0, 1000.0};
    nc.getVar("tile_coder").putAtt("lo", netCDF::ncDouble, lo.size(), lo.data());
    nc.getVar("tile_coder").putAtt("hi", netCDF::ncDouble, hi.size(), hi.data());
  }
  expectRefused(path, "flat.nc: policy file's tile coder dimension 1 spans lo");
  expectRefused(path, "needs finite lo < hi");
}

TEST_F(CliCraftedPolicy, TruncatedPolicyGivesOneMessageWithoutLibraryText) {
  const std::string whole = readFile(*dir_ / "run/policy.nc");
  const std::string path = *dir_ / "cut.nc";
  std::ofstream(path, std::ios::binary).write(whole.data(), whole.size() / 2);
  expectRefused(path, "cut.nc");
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
  for (const std::string& env :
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
