// SPDX-License-Identifier: GPL-3.0-or-later
// Checks a run makes before and after training: step counts that would wrap an int, a goal
// no path reaches, data files that changed since a config was written, and the metadata of a
// long series, which must never cost the finished training.
#include <gtest/gtest.h>

#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <netcdf>
#include <string>
#include <vector>

#include "CoreTestSupport.h"
#include "SyntheticFields.h"
#include "io/ConfigJson.h"
#include "io/DataChecksums.h"
#include "io/PolicyFile.h"
#include "io/RunFolder.h"
#include "plan/OptimalPlanner.h"
#include "run/TrainingRun.h"
#include "sim/Environment.h"
#include "sim/RunData.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(StepCounts, ATinyDtIsRefusedNotWrapped) {
  // optimal --dt 1e-9 once reported -2147483648 steps.
  EXPECT_EQ(optimalSteps(3600.0, 1e-9), -1);
  const std::string m = messageOf([] { requireOptimalSteps(3600.0, 1e-9); });
  EXPECT_NE(m.find("dt 1e-09 s cuts the optimal travel time of 3600.0 s into 3.6e+12 decision "
                   "steps; at most 2147483647 steps can be counted: give a dt of at least "
                   "1.68e-06 s"),
            std::string::npos)
      << m;
  EXPECT_EQ(requireOptimalSteps(3600.0, 1.0), 3600);
  EXPECT_EQ(requireOptimalSteps(2147483647.0, 1.0), 2147483647);
  EXPECT_NE(messageOf([] { requireOptimalSteps(2147483648.0, 1.0); }), "");
  EXPECT_EQ(optimalSteps(2147483648.0, 1.0), -1);
  EXPECT_EQ(optimalSteps(1e300, 1e-300), -1);
  EXPECT_EQ(requireOptimalSteps(std::numeric_limits<double>::infinity(), 1.0), -1);
}

// Two basins split by a wall of land from edge to edge, x = 0.
std::shared_ptr<FlowField> twoBasins() {
  return testing::makeField(41, 21, 500.0, 1, testing::stillWater,
                            [](double x, double) { return std::abs(x) < 300.0; });
}

TEST(UnreachableGoal, StartAndGoalInSeparateWatersAreRefusedBeforeTraining) {
  const auto field = twoBasins();
  const RunSettings s = testing::missionOnField(*field, {-5000, 0}, {5000, 0});
  const std::string m = messageOf([&] { requireConnectedThroughWater(*field, s.mission); });
  EXPECT_EQ(m.rfind("start and goal are not connected through water", 0), 0u) << m;
  const RunSettings same = testing::missionOnField(*field, {-5000, 0}, {-1000, 3000});
  EXPECT_NO_THROW(requireConnectedThroughWater(*field, same.mission));
}

TEST(UnreachableGoal, TrainingStopsWithTheOptimalMessageWhenThePlannerFindsNoPath) {
  // A 3 m/s current to the east and a 1 m/s vehicle with the goal to the west: connected
  // through water, but no path makes way against the current.
  const auto field = testing::makeField(21, 21, 500.0, 1, [](double, double, int) {
    return Vec2{3.0, 0.0};
  });
  RunSettings s = testing::missionOnField(*field, {3000, 0}, {-3000, 0});
  s.learner.episodes = 100000;
  s.environment.maxSteps = 200;
  TrainingRun run(field, s);
  const std::string m = messageOf([&] { run.train(); });
  EXPECT_EQ(m, unreachableGoalMessage(s.vehicle.vmax));
  EXPECT_LT(run.episodes().size(), 100000u);  // refused as soon as the plan was known
}

// A grid of 6 x 6 nodes and one hour, in classic format (fast to write).
void writeSmallGrid(const std::string& path, double hour, float east = 0.2f) {
  netCDF::NcFile out(path, netCDF::NcFile::replace, netCDF::NcFile::classic);
  const auto t = out.addDim("time", 1), y = out.addDim("lat", 6), x = out.addDim("lon", 6);
  auto tv = out.addVar("time", netCDF::ncDouble, {t});
  tv.putAtt("units", "hours since 2020-01-01 00:00:00");
  auto yv = out.addVar("lat", netCDF::ncDouble, {y});
  yv.putAtt("units", "degrees_north");
  auto xv = out.addVar("lon", netCDF::ncDouble, {x});
  xv.putAtt("units", "degrees_east");
  auto u = out.addVar("u", netCDF::ncFloat, {t, y, x});
  auto v = out.addVar("v", netCDF::ncFloat, {t, y, x});
  std::vector<double> lat, lon;
  for (int k = 0; k < 6; ++k) {
    lat.push_back(33.50 + 0.01 * k);
    lon.push_back(-118.05 + 0.01 * k);
  }
  const std::vector<float> uu(36, east), vv(36, 0.05f);
  tv.putVar(&hour);
  yv.putVar(lat.data());
  xv.putVar(lon.data());
  u.putVar(uu.data());
  v.putVar(vv.data());
}

RunSettings smallGridRun(const std::string& path) {
  RunSettings s;
  s.data.path = path;
  s.mission.start = {-118.045, 33.525};
  s.mission.goal = {-118.005, 33.525};
  s.learner.episodes = 2;
  s.environment.maxSteps = 30;
  return s;
}

TEST(DataChecksums, ConfigJsonRecordsEveryFileAndAChangedFileIsNamedWithBothChecksums) {
  testing::Scratch dir("data_checksums");
  const std::string a = (dir / "a.nc").string(), b = (dir / "b.nc").string();
  writeSmallGrid(a, 0.0);
  writeSmallGrid(b, 1.0);
  const RunSettings s = smallGridRun(a + "," + b);
  TrainingRun run(loadRunField(s, s.data.path), s);
  run.train();
  {
    OutputFolder out(dir / "run", false);
    run.writeRunFolder(out);
    out.commit();
  }
  const nlohmann::json config = readJsonFile((dir / "run" / "config.json").string());
  ASSERT_TRUE(config.contains(kDataChecksumsKey)) << config.dump();
  const nlohmann::json& recorded = config[kDataChecksumsKey];
  ASSERT_EQ(recorded.size(), 2u) << recorded.dump();
  const std::string keyA = fs::weakly_canonical(a).string();
  EXPECT_EQ(recorded[keyA].get<std::string>().size(), 64u);
  EXPECT_NO_THROW(settingsFromJson(config));  // the key is part of config.json
  // The same files: nothing to say.
  EXPECT_NO_THROW(requireUnchangedData(recorded, dataFileChecksums({a, b}), "C"));
  const std::string before = recorded[keyA].get<std::string>();
  writeSmallGrid(a, 0.0, 0.3f);  // other currents, same name
  const nlohmann::json now = dataFileChecksums({a, b});
  const std::string m = messageOf([&] { requireUnchangedData(recorded, now, "C"); });
  EXPECT_NE(m.find(keyA + " changed since C was written"), std::string::npos) << m;
  EXPECT_NE(m.find(before), std::string::npos) << m;
  EXPECT_NE(m.find(now[keyA].get<std::string>()), std::string::npos) << m;
  EXPECT_NE(m.find("--allow-changed-data"), std::string::npos) << m;
  // Other data than the config's: nothing recorded for it, nothing checked.
  EXPECT_NO_THROW(requireUnchangedData(recorded, dataFileChecksums({b}), "C"));
  EXPECT_NE(messageOf([] { requireUnchangedData(nlohmann::json::array(), {}, "C"); }), "");
}

TEST(LongSeries, SevenHundredTwentyFilesWithLongNamesKeepTheTrainingAndTheirNames) {
  testing::Scratch dir("long_series");
  // 720 hourly files whose names are 100 characters: the names joined are 73 KB, beyond
  // HDF5's 64 KB for an attribute, as are the paths in config_json.
  const std::string stem(88, 'h');
  std::string list;
  for (int k = 0; k < 720; ++k) {
    char name[16];
    std::snprintf(name, sizeof name, "_%03d.nc", k);
    const std::string path = (dir / ("roms_" + stem + name)).string();
    writeSmallGrid(path, k);
    list += (list.empty() ? "" : ",") + path;
  }
  const RunSettings s = smallGridRun(list);
  TrainingRun run(loadRunField(s, s.data.path), s);
  run.train();
  {
    OutputFolder out(dir / "run", false);
    run.writeRunFolder(out);
    out.commit();
  }
  const PolicyData p = readPolicyFile((dir / "run" / "policy.nc").string());
  EXPECT_GT(p.sourceFile.size(), 65536u);
  EXPECT_NE(p.sourceFile.find("roms_" + stem + "_000.nc, "), std::string::npos);
  EXPECT_NE(p.sourceFile.find("_719.nc"), std::string::npos);
  EXPECT_EQ(p.sourceFile.find(dir.path().string()), std::string::npos);  // names, no folders
  EXPECT_EQ(p.settings.data.path, list);
  EXPECT_EQ(p.weights, run.trainer().learner().weights());
  const nlohmann::json config = readJsonFile((dir / "run" / "config.json").string());
  EXPECT_EQ(config[kDataChecksumsKey].size(), 720u);
}

}  // namespace
}  // namespace oceanrl
