// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <initializer_list>
#include <memory>
#include <string>

#include "SyntheticFields.h"
#include "sim/Environment.h"

namespace oceanrl {
namespace {

using testing::makeField;
using testing::missionOnField;

// Building an environment for `s` on `f` throws a SettingsError whose message names every
// one of `words`.
void expectRefused(const std::shared_ptr<FlowField>& f, const RunSettings& s,
                   std::initializer_list<const char*> words) {
  try {
    Environment env(f, s);
    FAIL() << "expected SettingsError";
  } catch (const SettingsError& e) {
    for (const char* w : words)
      EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what();
  }
}

constexpr int kDrift = 6;
constexpr int kFullAhead = 0;

TEST(Physics, UniformCurrentWithZeroThrustDriftsExactlyUTimesT) {
  const double u = 0.3, v = -0.2;  // stored as float: the drift uses the stored value
  auto f = makeField(41, 41, 1000.0, 1, [&](double, double, int) { return Vec2{u, v}; });
  RunSettings s = missionOnField(*f, {-10000, 5000}, {15000, 15000});
  Environment env(f, s);
  const double uf = static_cast<float>(u), vf = static_cast<float>(v);
  for (int k = 1; k <= 20; ++k) {
    const StepOutcome out = env.step(kDrift);
    ASSERT_FALSE(out.terminal);
    ASSERT_FALSE(out.blocked);
    const double t = k * s.vehicle.dt;
    EXPECT_NEAR(env.state().x, -10000 + uf * t, 1e-9);
    EXPECT_NEAR(env.state().y, 5000 + vf * t, 1e-9);
    EXPECT_DOUBLE_EQ(env.state().elapsed, t);
    EXPECT_DOUBLE_EQ(out.reward, -0.1);
  }
}

TEST(Physics, ThrustTowardGoalInStillWaterTakesTheExpectedSteps) {
  auto f = makeField(41, 41, 1000.0, 1, testing::stillWater);
  RunSettings s = missionOnField(*f, {-5000, 0}, {5000, 0});
  s.mission.goalRadiusMetres = 1100.0;  // reach when within 1100 m: (10000-1100)/300 -> 30 steps
  Environment env(f, s);
  int steps = 0;
  StepOutcome out;
  do {
    out = env.step(kFullAhead);
    ++steps;
  } while (!out.terminal && steps < 1000);
  EXPECT_TRUE(out.reachedGoal);
  EXPECT_EQ(steps, 30);
  EXPECT_DOUBLE_EQ(out.reward, 100.0);
  EXPECT_NEAR(env.state().x, -5000 + 30 * 300.0, 1e-6);
}

TEST(Physics, HalfSpeedActionMovesHalfAsFar) {
  auto f = makeField(41, 41, 1000.0, 1, testing::stillWater);
  Environment env(f, missionOnField(*f, {-5000, 0}, {15000, 0}));
  env.step(1);
  EXPECT_NEAR(env.state().x, -5000 + 150.0, 1e-9);
}

TEST(Physics, GoalRelativeTurnOffsetsTheGoalBearing) {
  auto f = makeField(41, 41, 1000.0, 1, testing::stillWater);
  Environment env(f, missionOnField(*f, {0, 0}, {15000, 0}));
  env.step(3);  // (vmax, +dphi): 30 degrees left of the goal bearing
  EXPECT_NEAR(env.state().x, 300.0 * std::cos(30 * kDegToRad), 1e-9);
  EXPECT_NEAR(env.state().y, 300.0 * std::sin(30 * kDegToRad), 1e-9);
}

TEST(Physics, LandBlocksAndTheVehicleStaysWhereItWas) {
  // A wall of land at x in [-1000, 1000] across the whole region.
  auto f = makeField(41, 41, 500.0, 1, testing::stillWater,
                     [](double x, double) { return std::abs(x) <= 1000.0; });
  RunSettings s = missionOnField(*f, {-1600, 0}, {5000, 0});
  Environment env(f, s);
  const StepOutcome first = env.step(kFullAhead);  // to x = -1300: nearest node -1500 is water
  EXPECT_FALSE(first.blocked);
  const double x = env.state().x;
  const StepOutcome out = env.step(kFullAhead);  // to -1000: land
  EXPECT_TRUE(out.blocked);
  EXPECT_FALSE(out.terminal);
  EXPECT_DOUBLE_EQ(out.reward, -0.1);
  EXPECT_DOUBLE_EQ(env.state().x, x);
  EXPECT_DOUBLE_EQ(env.state().elapsed, 600.0);
}

TEST(Physics, ObstacleRuleEndEndsTheEpisode) {
  auto f = makeField(41, 41, 500.0, 1, testing::stillWater,
                     [](double x, double) { return std::abs(x) <= 1000.0; });
  RunSettings s = missionOnField(*f, {-1300, 0}, {5000, 0});
  s.environment.obstacleRule = ObstacleRule::EndEpisode;
  Environment env(f, s);
  const StepOutcome out = env.step(kFullAhead);
  EXPECT_TRUE(out.blocked);
  EXPECT_TRUE(out.terminal);
  EXPECT_FALSE(out.reachedGoal);
}

TEST(Physics, LeavingTheRegionIsBlocked) {
  // A 1 m/s eastward current pushes a drifting vehicle 300 m east, past the edge at +500 m.
  auto f = makeField(11, 11, 100.0, 1, [](double, double, int) { return Vec2{1.0, 0.0}; });
  Environment env(f, missionOnField(*f, {400, 0}, {-400, 0}));
  const StepOutcome out = env.step(kDrift);
  EXPECT_TRUE(out.blocked);
  EXPECT_NEAR(env.state().x, 400.0, 1e-6);
}

TEST(Physics, IncrementalHeadingTurnsByDphiPerStep) {
  auto f = makeField(41, 41, 1000.0, 1, testing::stillWater);
  RunSettings s = missionOnField(*f, {0, 0}, {15000, 0});
  s.vehicle.headingMode = HeadingMode::Incremental;
  s.vehicle.rk4Substeps = 4;  // RK4 is Simpson's rule on the arc: error ~ h^4
  Environment env(f, s);
  EXPECT_NEAR(env.state().heading, 0.0, 1e-12);
  env.step(3);  // +30 degrees, turning during the step
  EXPECT_NEAR(env.state().heading, 30 * kDegToRad, 1e-12);
  // Chord of an arc of 30 degrees with length 300 m: radius r = 300 / (pi/6).
  const double r = 300.0 / (30 * kDegToRad);
  EXPECT_NEAR(env.state().x, r * std::sin(30 * kDegToRad), 1e-4);
  EXPECT_NEAR(env.state().y, r * (1 - std::cos(30 * kDegToRad)), 1e-4);
  env.step(0);  // straight on at the new heading
  EXPECT_NEAR(env.state().heading, 30 * kDegToRad, 1e-12);
}

TEST(Physics, TimeVaryingCurrentIsLinearBetweenModelHours) {
  // u = 0 at hour 0, 1 m/s at hour 1: drifting one hour moves 1800 m (the mean).
  auto f = makeField(101, 11, 100.0, 2, [](double, double, int t) { return Vec2{t * 1.0, 0.0}; });
  RunSettings s = missionOnField(*f, {-4900, 0}, {4900, 0});
  s.data.timeVarying = true;
  Environment env(f, s);
  for (int k = 0; k < 12; ++k) env.step(kDrift);
  EXPECT_NEAR(env.state().x, -4900 + 1800.0, 1e-6);
  // Held after the last hour.
  env.step(kDrift);
  EXPECT_NEAR(env.state().x, -4900 + 1800.0 + 300.0, 1e-6);
}

TEST(Mission, StartOnLandIsRefusedWithAClearMessage) {
  auto f = makeField(41, 41, 500.0, 1, testing::stillWater,
                     [](double x, double) { return std::abs(x) <= 1000.0; });
  expectRefused(f, missionOnField(*f, {0, 0}, {5000, 0}), {"start", "land"});
}

TEST(Mission, GoalOutsideTheRegionIsRefusedWithAClearMessage) {
  auto f = makeField(11, 11, 100.0, 1, testing::stillWater);
  expectRefused(f, missionOnField(*f, {0, 0}, {5000, 0}), {"goal", "outside the region"});
}

TEST(Mission, DefaultGoalRadiusIsTenPercentOfTheDistance) {
  auto f = makeField(41, 41, 1000.0, 1, testing::stillWater);
  Environment env(f, missionOnField(*f, {-5000, 0}, {5000, 0}));
  EXPECT_NEAR(env.mission().distance, 10000.0, 1e-6);
  EXPECT_NEAR(env.mission().goalRadius, 1000.0, 1e-6);
}

}  // namespace
}  // namespace oceanrl
