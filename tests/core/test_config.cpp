// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "io/ConfigJson.h"
#include "sim/Environment.h"

namespace oceanrl {
namespace {

TEST(Config, RoundTripKeepsEverySetting) {
  RunSettings s;
  s.data.path = "x.nc";
  s.data.surface = false;
  s.data.depthMetres = 5;
  s.data.timeVarying = true;
  s.data.pastLastTime = PastLastTime::Loop;
  s.mission.start = {-118.1, 33.2};
  s.mission.goalRadiusMetres = 1234;
  s.vehicle.headingMode = HeadingMode::Incremental;
  s.vehicle.dt = 120;
  s.environment.obstacleRule = ObstacleRule::EndEpisode;
  s.learner.seed = 123456789012345ULL;
  s.learner.epsilon = 0.05;
  s.learner.tileTime = true;
  const RunSettings r = settingsFromJson(settingsToJson(s));
  EXPECT_EQ(settingsToJson(r), settingsToJson(s));
  EXPECT_EQ(r.learner.seed, s.learner.seed);
}

TEST(Config, UnknownKeyIsRefusedByName) {
  nlohmann::json j = settingsToJson(RunSettings{});
  j["learner"]["epsilom"] = 0.1;
  try {
    settingsFromJson(j);
    FAIL();
  } catch (const SettingsError& e) {
    EXPECT_NE(std::string(e.what()).find("learner.epsilom"), std::string::npos) << e.what();
  }
}

TEST(Config, WrongTypeIsRefusedByName) {
  nlohmann::json j = {{"learner", {{"episodes", "many"}}}};
  try {
    settingsFromJson(j);
    FAIL();
  } catch (const SettingsError& e) {
    EXPECT_NE(std::string(e.what()).find("learner.episodes must be a whole number"),
              std::string::npos)
        << e.what();
  }
}

TEST(Settings, OutOfRangeValuesAreNamed) {
  RunSettings s;
  s.learner.epsilon = 1.5;
  s.learner.lambda = -0.1;
  s.learner.alpha = 0;
  s.learner.episodes = 0;
  const auto p = s.validate();
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], "epsilon must be in [0, 1], got 1.5");
  EXPECT_EQ(p[1], "lambda must be in [0, 1], got -0.1");
  EXPECT_EQ(p[2], "alpha must be > 0, got 0");
  EXPECT_EQ(p[3], "episodes must be > 0, got 0");
  EXPECT_TRUE(RunSettings{}.validate().empty());
}

}  // namespace
}  // namespace oceanrl
