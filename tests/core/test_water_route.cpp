// SPDX-License-Identifier: GPL-3.0-or-later
// The shortest way through water to the goal (sim/WaterRoute), the route-relative heading
// that steers by it, and a greedy rollout that ends where it stops making progress.
#include <gtest/gtest.h>

#include <cmath>

#include "SyntheticFields.h"
#include "io/MissionExport.h"
#include "rl/Trainer.h"
#include "sim/Environment.h"
#include "sim/WaterRoute.h"

namespace oceanrl {
namespace {

using testing::makeField;
using testing::missionOnField;
using testing::oneCellWall;
using testing::stillWater;

std::shared_ptr<const ObstacleMap> obstaclesOf(const std::shared_ptr<FlowField>& f) {
  EnvironmentSettings e;
  e.coast = "none";
  e.clearanceMetres = 0.0;
  return ObstacleMap::forMission(f, e);
}

TEST(WaterRoute, InOpenWaterTheTargetIsTheGoalItselfAndTheLengthIsTheStraightLine) {
  auto f = makeField(81, 61, 250.0, 1, stillWater);
  const auto obstacles = obstaclesOf(f);
  const Vec2 goal{3210.5, -1234.25};
  const WaterRoute route(*obstacles, goal);
  for (double x = -9500; x <= 9500; x += 1370)
    for (double y = -7000; y <= 7000; y += 1110) {
      const Vec2 t = route.target(x, y);
      EXPECT_EQ(t.x, goal.x);
      EXPECT_EQ(t.y, goal.y);
      EXPECT_NEAR(route.distance(x, y), std::hypot(goal.x - x, goal.y - y), 1e-9);
    }
}

TEST(WaterRoute, BehindAWallTheRouteGoesRoundItsEndNoLongerThanANodeTooFar) {
  // The wall along x = 0 from the south edge to y = 4000; start and goal 5 km either side.
  auto f = oneCellWall(4000.0);
  const auto obstacles = obstaclesOf(f);
  const Vec2 start{-5000, -5000}, goal{5000, -5000};
  const WaterRoute route(*obstacles, goal);
  ASSERT_TRUE(route.reaches(start.x, start.y));
  const Vec2 t = route.target(start.x, start.y);
  // The corner is just past the wall's end (its last cell reaches 4055.5 m).
  EXPECT_GT(t.y, 4000.0);
  EXPECT_LT(t.y, 4055.5 + 2 * route.nodeSpacing());
  EXPECT_LT(std::abs(t.x), 2 * route.nodeSpacing());
  // Round the end: 2 x hypot(5000, 9055.5) at the least.
  const double shortest = 2 * std::hypot(5000.0, 9055.5);
  const double d = route.distance(start.x, start.y);
  EXPECT_GE(d, shortest - 1.0);
  EXPECT_LE(d, shortest + 4 * route.nodeSpacing());
  // The route's corners are each in sight of the next.
  Vec2 from = start;
  for (const Vec2 c : route.corners(start.x, start.y)) {
    EXPECT_TRUE(obstacles->segmentIsClear(from.x, from.y, c.x, c.y))
        << from.x << "," << from.y << " -> " << c.x << "," << c.y;
    from = c;
  }
  EXPECT_EQ(from.x, goal.x);
  EXPECT_EQ(from.y, goal.y);
}

TEST(WaterRoute, WaterCutOffFromTheGoalHasNoRoute) {
  // Land across the whole field at x = 0: the west half cannot reach a goal in the east.
  auto f =
      makeField(81, 61, 250.0, 1, stillWater, [](double x, double) { return std::abs(x) < 200.0; });
  const auto obstacles = obstaclesOf(f);
  const WaterRoute route(*obstacles, {5000, 0});
  EXPECT_FALSE(route.reaches(-5000, 0));
  EXPECT_TRUE(std::isinf(route.distance(-5000, 0)));
  EXPECT_TRUE(route.reaches(3000, 2000));
}

// Full speed along the reference bearing (action 0) for up to `steps` steps.
StepOutcome straightOn(Environment& env, int steps) {
  StepOutcome out;
  for (int k = 0; k < steps && !out.terminal; ++k) out = env.step(0);
  return out;
}

TEST(RouteRelative, StraightOnRoundsTheWallWhereTheGoalBearingIsPinnedOnIt) {
  auto f = oneCellWall(4000.0);
  RunSettings s = missionOnField(*f, {-5000, -5000}, {5000, -5000});
  s.mission.goalRadiusMetres = 300.0;
  s.vehicle.headingMode = HeadingMode::RouteRelative;
  Environment route(f, s);
  const StepOutcome viaRoute = straightOn(route, 400);
  EXPECT_TRUE(viaRoute.reachedGoal) << route.state().x << "," << route.state().y;
  // 2 x 10.35 km at 1 m/s in steps of 300 s: about 70 steps, a few more for the corners.
  s.vehicle.headingMode = HeadingMode::GoalRelative;
  Environment goal(f, s);
  EXPECT_FALSE(straightOn(goal, 400).reachedGoal);
  EXPECT_LT(goal.state().x, 0.0);  // against the wall's west face
}

TEST(RouteRelative, InOpenWaterItStepsExactlyAsGoalRelative) {
  auto f = makeField(81, 61, 250.0, 1, [](double x, double y, int) {
    return Vec2{0.2 * std::sin(y / 3000), 0.1 * std::cos(x / 2000)};
  });
  RunSettings s = missionOnField(*f, {-8000, -5000}, {7000, 4000});
  Environment a(f, s);
  s.vehicle.headingMode = HeadingMode::RouteRelative;
  Environment b(f, s);
  for (int k = 0; k < 40; ++k) {
    const int action = (k * 5) % kNumActions;
    const StepOutcome oa = a.step(action), ob = b.step(action);
    ASSERT_EQ(oa.terminal, ob.terminal);
    EXPECT_EQ(a.state().x, b.state().x) << "step " << k;
    EXPECT_EQ(a.state().y, b.state().y) << "step " << k;
    if (oa.terminal) break;
  }
}

TEST(GreedyRollout, APinnedVehicleEndsAtOnceAndSaysWhereItIsStuck) {
  // Untrained weights: the greedy action is 0 everywhere, straight at the goal, into the
  // wall. The rollout ends at the first repeat of a blocked step, not after 3000 steps.
  auto f = oneCellWall(4000.0);
  RunSettings s = missionOnField(*f, {-5000, -5000}, {5000, -5000});
  s.learner.episodes = 1;  // never run: the weights stay as they start
  const Trainer t(f, s);
  const RolloutResult r = t.greedyRollout();
  EXPECT_FALSE(r.reachedGoal);
  EXPECT_EQ(r.stuck, StuckReason::Pinned);
  EXPECT_LT(r.steps, 40);
  EXPECT_LT(r.path.back().x, 0.0);
  EXPECT_GT(r.path.back().x, -200.0);
  const nlohmann::json j = greedyJson(r, s.environment.maxSteps);
  EXPECT_EQ(j["stuck_at"]["reason"], "pinned");
  EXPECT_EQ(j["stuck_at"]["step"], r.steps);
  EXPECT_NE(greedyOutcome(r, s.environment.maxSteps).find("is stuck after"), std::string::npos);
}

TEST(GreedyRollout, AVehicleThatStopsMakingProgressEndsAfterTheWindow) {
  // Still water, and a policy whose greedy action is to stop (action 6, speed 0): the
  // vehicle never moves, no step is blocked, and the rollout ends after the window.
  auto f = makeField(81, 61, 250.0, 1, stillWater);
  RunSettings s = missionOnField(*f, {-8000, -5000}, {7000, 4000});
  s.learner.episodes = 1;  // never run: the weights stay as they start
  Trainer t(f, s);
  int feats[Trainer::kMaxTilings];
  AgentState st;
  st.x = -8000;
  st.y = -5000;
  t.features(st, feats);
  std::vector<double> w = t.learner().weights();
  for (int k = 0; k < s.learner.tilings; ++k)
    w[static_cast<size_t>(feats[k]) * kNumActions + (kNumActions - 1)] = 1.0;
  t.learner().setWeights(w);
  const RolloutResult r = t.greedyRollout();
  EXPECT_FALSE(r.reachedGoal);
  EXPECT_EQ(r.stuck, StuckReason::NoProgress);
  EXPECT_EQ(r.steps, noProgressSteps(s.environment.maxSteps));
  EXPECT_EQ(greedyJson(r, s.environment.maxSteps)["stuck_at"]["reason"], "no_progress");
}

TEST(GreedyRollout, ARolloutThatReachesTheGoalHasNoStuckAt) {
  auto f = makeField(81, 61, 250.0, 1, stillWater);
  RunSettings s = missionOnField(*f, {-8000, -5000}, {7000, 4000});
  s.learner.episodes = 1;  // never run: the weights stay as they start
  const Trainer t(f, s);
  const RolloutResult r = t.greedyRollout();
  EXPECT_TRUE(r.reachedGoal);
  EXPECT_EQ(r.stuck, StuckReason::None);
  EXPECT_TRUE(greedyJson(r, s.environment.maxSteps)["stuck_at"].is_null());
}

}  // namespace
}  // namespace oceanrl
