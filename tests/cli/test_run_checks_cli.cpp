// SPDX-License-Identifier: GPL-3.0-or-later
// The real executable on hostile JSON (300,000 levels deep, repeated keys), integers that
// would wrap, a goal no path reaches, data changed since a config was written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <netcdf>
#include <string>
#include <vector>

#include "../support/NcFiles.h"
#include "CliRunner.h"

namespace oceanrl {
namespace {

using namespace testing;  // CliRunner.h
namespace fs = std::filesystem;

std::string nested(int depth, bool objects) {
  std::string s;
  for (int k = 0; k < depth; ++k) s += objects ? "{\"a\":" : "[";
  s += "1";
  for (int k = 0; k < depth; ++k) s += objects ? "}" : "]";
  return s;
}

void writeFile(const std::string& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// One message, exit 1, never a signal.
void expectRefused(const CliResult& r, const std::string& text) {
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find(text), std::string::npos) << r.output;
}

TEST(CliDeepJson, DeepConfigStudySweepJsonAndRunConfigAreRefusedNotACrash) {
  TempDir tmp("deep_json");
  for (const bool objects : {false, true}) {
    const std::string deep = "{\"learner\": {\"alpha\": " + nested(300000, objects) + "}}";
    writeFile(tmp / "deep.json", deep);
    expectRefused(runCli(quick("--config " + tmp / "deep.json" + " --out " + tmp / "out")),
                  tmp / "deep.json" + ": JSON nested deeper than 64 levels");
    EXPECT_FALSE(fs::exists(tmp / "out"));
    writeFile(tmp / "study.json", "{\"name\": \"s\", \"base\": " + deep + "}");
    expectRefused(
        runCli("sweep --config " + tmp / "study.json" + " --out " + tmp / "study --quiet"),
        "study.json: JSON nested deeper than 64 levels");
    EXPECT_FALSE(fs::exists(tmp / "study"));
  }
  // A study folder whose sweep.json was replaced (merge), a run folder whose config.json was
  // (render --run).
  fs::create_directories(tmp / "folder");
  writeFile(tmp / "folder/sweep.json", nested(300000, true));
  expectRefused(runCli("merge " + tmp / "folder" + " --quiet"),
                "sweep.json: JSON nested deeper than 64 levels");
  ASSERT_EQ(runCli(quick("--episodes 2 --out " + tmp / "run")).exitCode, 0);
  writeFile(tmp / "run/config.json", nested(300000, false));
  expectRefused(runCli("render --run " + tmp / "run" + " --out " + tmp / "map.png"),
                "config.json: JSON nested deeper than 64 levels");
  EXPECT_FALSE(fs::exists(tmp / "map.png"));
}

TEST(CliDeepJson, APolicysDeepConfigJsonIsRefusedNamingThePolicy) {
  TempDir tmp("deep_policy");
  ASSERT_EQ(runCli(quick("--episodes 2 --out " + tmp / "run")).exitCode, 0);
  const std::string policy = tmp / "policy.nc";
  copyNetcdf(tmp / "run/policy.nc", policy, netCDF::NcFile::classic64);
  {
    netCDF::NcFile nc(policy, netCDF::NcFile::write);
    nc.putAtt("config_json", "{\"learner\": {\"alpha\": " + nested(300000, true) + "}}");
  }
  expectRefused(runCli("evaluate --policy " + policy + " --out " + tmp / "eval"),
                policy + ": policy file's config_json: JSON nested deeper than 64 levels");
  expectRefused(runCli(quick("--init-policy " + policy + " --out " + tmp / "more")),
                "JSON nested deeper than 64 levels");
}

TEST(CliDuplicateKeys, AConfigWithAKeyTwiceIsRefused) {
  TempDir tmp("duplicate_keys");
  writeFile(tmp / "c.json", R"({"learner": {"episodes": 5, "episodes": 50}})");
  expectRefused(runCli(quick("--config " + tmp / "c.json" + " --out " + tmp / "out")),
                "c.json: key 'episodes' appears twice in learner");
  writeFile(tmp / "nul.json", R"({"data": {"path": "a.nc\u0000b"}})");
  expectRefused(runCli(quick("--config " + tmp / "nul.json" + " --out " + tmp / "out")),
                "data.path holds the character \\u0000");
}

TEST(CliIntegerWraps, TimeRangesBeyondIntAreRefusedAsTyped) {
  TempDir tmp("time_range");
  // Once ran hours 0-4.
  expectRefused(runCli(quick("--time-range 4294967296,4294967300 --out " + tmp / "out")),
                "--time-range 4294967296,4294967300 is out of range");
  // Once printed 0,1215752191.
  const CliResult r = runCli(quick("--time-range 0,99999999999 --out " + tmp / "out"));
  expectRefused(r, "--time-range 0,99999999999 is out of range");
  EXPECT_EQ(r.output.find("1215752191"), std::string::npos) << r.output;
  writeFile(tmp / "c.json", R"({"data": {"time_range": [4294967296, 4294967300]}})");
  expectRefused(runCli(quick("--config " + tmp / "c.json" + " --out " + tmp / "out")),
                "data.time_range [4294967296,4294967300] is out of range");
  EXPECT_FALSE(fs::exists(tmp / "out"));
  // Text that is not a range is still a usage error.
  EXPECT_EQ(runCli(quick("--time-range 1,x --out " + tmp / "out")).exitCode, 2);
  EXPECT_EQ(runCli(quick("--time-range -1,3 --out " + tmp / "out")).exitCode, 2);
  EXPECT_EQ(runCli(quick("--time-range 0,3 --out " + tmp / "ok")).exitCode, 0);
}

TEST(CliIntegerWraps, ADtThatGivesTooManyStepsIsRefused) {
  TempDir tmp("dt_steps");
  const CliResult r = runCli("optimal --data " + dataFile(kScb) + " --dt 1e-9 --out " + tmp / "o");
  expectRefused(r, "dt 1e-09 s cuts the optimal travel time");
  EXPECT_EQ(r.output.find("-2147483648"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(tmp / "o"));
}

// A 21 x 11 grid of still water split by three columns of land (fill values) from edge to
// edge (or, with `east`, all water with that current).
void writeTwoBasins(const std::string& path, float east = 0.0f) {
  netCDF::NcFile out(path, netCDF::NcFile::replace, netCDF::NcFile::classic);
  const int nx = 21, ny = 11;
  const auto t = out.addDim("time", 1), y = out.addDim("lat", ny), x = out.addDim("lon", nx);
  auto tv = out.addVar("time", netCDF::ncDouble, {t});
  tv.putAtt("units", "hours since 2020-01-01 00:00:00");
  auto yv = out.addVar("lat", netCDF::ncDouble, {y});
  yv.putAtt("units", "degrees_north");
  auto xv = out.addVar("lon", netCDF::ncDouble, {x});
  xv.putAtt("units", "degrees_east");
  auto u = out.addVar("u", netCDF::ncFloat, {t, y, x});
  auto v = out.addVar("v", netCDF::ncFloat, {t, y, x});
  for (auto* var : {&u, &v}) var->putAtt("_FillValue", netCDF::ncFloat, 1e20f);
  std::vector<double> lat, lon;
  for (int j = 0; j < ny; ++j) lat.push_back(33.50 + 0.01 * j);
  for (int i = 0; i < nx; ++i) lon.push_back(-118.10 + 0.01 * i);
  std::vector<float> uu, vv;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const bool wall = std::abs(i - nx / 2) <= 1 && east == 0.0f;
      uu.push_back(wall ? 1e20f : east);
      vv.push_back(wall ? 1e20f : 0.0f);
    }
  const double hour = 0.0;
  tv.putVar(&hour);
  yv.putVar(lat.data());
  xv.putVar(lon.data());
  u.putVar(uu.data());
  v.putVar(vv.data());
}

TEST(CliUnreachableGoal, TrainSeedsAndSweepRefuseWhatOptimalRefusesBeforeTraining) {
  TempDir tmp("unreachable");
  const std::string data = tmp / "basins.nc";
  writeTwoBasins(data);
  const std::string mission = " --data " + data + " --start -118.08,33.55 --goal -117.92,33.55";
  const std::string message = "start and goal are not connected through water";
  expectRefused(runCli("optimal" + mission + " --out " + tmp / "o"), message);
  const CliResult train =
      runCli("train" + mission + " --episodes 100000 --quiet --out " + tmp / "t");
  expectRefused(train, message);
  EXPECT_FALSE(fs::exists(tmp / "t"));
  expectRefused(runCli("train" + mission + " --episodes 5 --seeds 1-3 --quiet --out " + tmp / "s"),
                message);
  EXPECT_FALSE(fs::exists(tmp / "s"));
  writeFile(
      tmp / "study.json",
      R"({"name": "u", "base": {"data": {"path": ")" + data +
          R"("}, "mission": {"start": [-118.08, 33.55], "goal": [-117.92, 33.55]}, )"
          R"("learner": {"episodes": 5}}, "parameters": [{"name": "lambda", "values": [0.5]}]})");
  expectRefused(runCli("sweep --config " + tmp / "study.json" + " --out " + tmp / "study --quiet"),
                message);
  EXPECT_FALSE(fs::exists(tmp / "study"));
  // Connected, but a 3 m/s current against a 1 m/s vehicle: the planner's own message, and
  // the training stops when the plan is known.
  const std::string strong = tmp / "strong.nc";
  writeTwoBasins(strong, 3.0f);
  const std::string against = " --data " + strong + " --start -117.92,33.55 --goal -118.08,33.55";
  expectRefused(runCli("optimal" + against + " --out " + tmp / "o2"),
                "the goal cannot be reached from the start at vmax 1 m/s");
  expectRefused(runCli("train" + against + " --episodes 100000 --quiet --out " + tmp / "t2"),
                "the goal cannot be reached from the start at vmax 1 m/s");
  EXPECT_FALSE(fs::exists(tmp / "t2"));
}

TEST(CliChangedData, TrainConfigRefusesADataFileThatChangedAndInitPolicyWarns) {
  TempDir tmp("changed_data");
  const std::string data = tmp / "scb.nc";
  fs::copy_file(dataFile(kScb), data);
  ASSERT_EQ(runCli(quick("--episodes 3 --data " + data + " --out " + tmp / "run")).exitCode, 0);
  const std::string config = readFile(tmp / "run/config.json");
  EXPECT_NE(config.find("\"data_sha256\""), std::string::npos) << config;
  // Unchanged: the config repeats the run.
  EXPECT_EQ(runCli("train --quiet --config " + tmp / "run/config.json" + " --out " + tmp / "again")
                .exitCode,
            0);
  // The same name, other contents (its eastward currents scaled).
  copyNetcdf(dataFile(kScb), data, netCDF::NcFile::nc4,
             [](const std::string& name, std::vector<double>& values) {
               if (name != "water_u") return false;
               for (double& x : values)
                 if (std::fabs(x) < 100) x *= 1.5;  // not the fill values
               return true;
             });
  const CliResult r =
      runCli("train --quiet --config " + tmp / "run/config.json" + " --out " + tmp / "changed");
  expectRefused(r, "changed since " + tmp / "run/config.json" + " was written");
  EXPECT_NE(r.output.find(fs::weakly_canonical(data).string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--allow-changed-data"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(tmp / "changed"));
  EXPECT_EQ(runCli("train --quiet --allow-changed-data --config " + tmp / "run/config.json" +
                   " --out " + tmp / "changed")
                .exitCode,
            0);
  // A policy trained on the file before it changed: one warning line, the run goes on.
  const CliResult init = runCli(quick("--episodes 3 --data " + data + " --init-policy " +
                                      tmp / "run/policy.nc" + " --out " + tmp / "init"));
  EXPECT_EQ(init.exitCode, 0) << init.output;
  EXPECT_NE(init.output.find("warning: " + tmp / "run/policy.nc" + " was trained on scb.nc"),
            std::string::npos)
      << init.output;
  const CliResult same = runCli(quick("--episodes 3 --data " + data + " --init-policy " +
                                      tmp / "changed/policy.nc" + " --out " + tmp / "init2"));
  EXPECT_EQ(same.exitCode, 0) << same.output;
  EXPECT_EQ(same.output.find("warning"), std::string::npos) << same.output;
}

}  // namespace
}  // namespace oceanrl
