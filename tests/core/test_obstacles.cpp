// SPDX-License-Identifier: GPL-3.0-or-later
// Land between the ends of a step: the environment and the planner share one obstacle test
// (FlowField::segmentIsClear), so a learned path can never slip through land the optimum
// has to go round, and a training run can never "beat" the optimum.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "SyntheticFields.h"
#include "ocean/OceanReader.h"
#include "plan/OptimalPlanner.h"
#include "rl/Trainer.h"
#include "sim/Environment.h"
#include "sim/Presets.h"

namespace oceanrl {
namespace {

using testing::makeField;
using testing::missionOnField;
using testing::oneCellWall;

// Land nodes of `f` whose cells a straight segment touches, by fine sampling (an
// independent check of the exact traversal).
bool sampledSegmentHitsLand(const FlowField& f, Vec2 a, Vec2 b) {
  const int n = 2000;
  for (int k = 0; k <= n; ++k) {
    const double w = static_cast<double>(k) / n;
    if (!f.isWater(a.x + w * (b.x - a.x), a.y + w * (b.y - a.y))) return true;
  }
  return false;
}

TEST(SegmentIsClear, AgreesWithFineSamplingAndCatchesCornerClips) {
  auto f = oneCellWall();
  // The wall spans x in [-46, 46]; a segment from -200 to +100 jumps it at both samples
  // the old step test used (the midpoint -50 and the end +100 are water).
  EXPECT_TRUE(f->isWater(-50, 0));
  EXPECT_TRUE(f->isWater(100, 0));
  EXPECT_FALSE(f->segmentIsClear(-200, 0, 100, 0));
  EXPECT_FALSE(f->segmentIsClear(100, 0, -200, 0));
  EXPECT_TRUE(f->segmentIsClear(-200, 0, -60, 300));
  // Over the top of the wall (its last node is at y <= 4000) is clear.
  EXPECT_TRUE(f->segmentIsClear(-200, 4300, 200, 4300));
  // Leaving the region is not clear.
  EXPECT_FALSE(f->segmentIsClear(f->xMax() - 10, 0, f->xMax() + 10, 0));
  // Many random segments: exact traversal and dense sampling agree.
  std::uint64_t state = 12345;
  auto uniform = [&](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  int disagreements = 0, blocked = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec2 a{uniform(-600, 600), uniform(3000, 5000)};
    const Vec2 b{a.x + uniform(-400, 400), a.y + uniform(-400, 400)};
    if (!f->inside(b.x, b.y)) continue;
    const bool clear = f->segmentIsClear(a.x, a.y, b.x, b.y);
    blocked += !clear;
    // Sampling can miss a clipped corner (it says clear, traversal says blocked) but never
    // sees land the traversal missed.
    if (clear && sampledSegmentHitsLand(*f, a, b)) ++disagreements;
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(blocked, 1000);
}

TEST(Physics, AStepWhoseChordCrossesAOneCellWallIsBlocked) {
  auto f = oneCellWall();
  for (HeadingMode mode : {HeadingMode::GoalRelative, HeadingMode::Incremental})
    for (int substeps : {1, 4}) {
      RunSettings s = missionOnField(*f, {-200, 0}, {5000, 0});
      s.vehicle.headingMode = mode;
      s.vehicle.rk4Substeps = substeps;
      Environment env(f, s);
      const StepOutcome out = env.step(0);  // full speed east: 300 m, over the wall
      EXPECT_TRUE(out.blocked) << "substeps " << substeps;
      EXPECT_NEAR(env.state().x, -200.0, 1e-9) << "the vehicle stays where it was";
      // The same step north of the wall's end goes through.
      RunSettings north = missionOnField(*f, {-200, 5000}, {5000, 5000});
      north.vehicle.headingMode = mode;
      north.vehicle.rk4Substeps = substeps;
      Environment free(f, north);
      EXPECT_FALSE(free.step(0).blocked);
      EXPECT_NEAR(free.state().x, 100.0, 1e-6);
    }
}

TEST(SegmentIsClear, ASegmentClippingTheCornerOfTheWallsLastCellIsBlocked) {
  auto f = oneCellWall();
  // The wall's northernmost cell spans x -46..46, y 3940.5..4051.5. This segment passes
  // through its top part while its midpoint and both ends are water.
  const Vec2 a{-200, 4150}, b{90, 3990};
  EXPECT_TRUE(f->isWater(a.x, a.y));
  EXPECT_TRUE(f->isWater(b.x, b.y));
  EXPECT_TRUE(f->isWater(0.5 * (a.x + b.x), 0.5 * (a.y + b.y)));
  EXPECT_FALSE(f->segmentIsClear(a.x, a.y, b.x, b.y));
  EXPECT_FALSE(f->segmentIsClear(b.x, b.y, a.x, a.y));
  // Passing just above the cell is clear.
  EXPECT_TRUE(f->segmentIsClear(-200, 4200, 90, 4060));
}

RunSettings trainingSettings(const FlowField& f, Vec2 start, Vec2 goal, double goalRadius,
                             int episodes) {
  RunSettings s = missionOnField(f, start, goal);
  s.mission.goalRadiusMetres = goalRadius;
  applyPreset("best", &s);  // near time-optimal learner, fewer episodes
  s.learner.episodes = episodes;
  s.learner.seed = 3;
  s.environment.maxSteps = 400;
  return s;
}

// The planner refines its grid path continuously; what is left of its error is well under
// 1% (test_planner: straight line, Zermelo disc and shear flow all within 1%). A learned
// path can therefore come out at most that much faster than the planner's time, and the
// step counts are compared with that allowance: steps >= ceil(T_plan * (1 - 1%) / dt).
constexpr double kPlannerTolerance = 0.01;

struct GapCheck {
  RolloutResult greedy;
  OptimalPath optimum;
  int optimalSteps = -1;
  int lowestPossibleSteps = -1;
};

GapCheck trainAndPlan(std::shared_ptr<const FlowField> f, const RunSettings& s) {
  Trainer trainer(f, s);
  trainer.run();
  GapCheck g;
  g.greedy = trainer.greedyRollout();
  g.optimum = planTimeOptimal(trainer.environment());
  g.optimalSteps = optimalSteps(g.optimum.travelTime, s.vehicle.dt);
  g.lowestPossibleSteps =
      optimalSteps(g.optimum.travelTime * (1.0 - kPlannerTolerance), s.vehicle.dt);
  return g;
}

void expectNoFasterThanOptimal(const GapCheck& g, const std::string& what) {
  ASSERT_TRUE(g.optimum.reachable) << what;
  ASSERT_TRUE(g.greedy.reachedGoal)
      << what << ": the greedy policy must reach the goal; it ended at " << g.greedy.path.back().x
      << "," << g.greedy.path.back().y << " after " << g.greedy.steps << " steps";
  const double gap = static_cast<double>(g.greedy.steps) / g.optimalSteps;
  std::printf("%s: greedy %d steps, optimal %d steps (%.1f s), gap %.3f\n", what.c_str(),
              g.greedy.steps, g.optimalSteps, g.optimum.travelTime, gap);
  EXPECT_GE(g.greedy.steps, g.lowestPossibleSteps) << what << ": gap " << gap;
  EXPECT_GE(g.greedy.steps * 1.0, g.optimum.travelTime * (1.0 - kPlannerTolerance) / 300.0) << what;
}

TEST(OptimalityGap, TrainedGreedyPathNeverCrossesTheOneCellWall) {
  // The wall ends at y = 0 (its last cell reaches 55.5 m); the straight line 1 km south of
  // its end crosses it. The way round starts 12 degrees off the goal bearing, well within
  // the 30-degree turn (a vehicle pinned against the wall further south could not get
  // away: every action heads within 30 degrees of the goal).
  auto f = oneCellWall(0.0);
  const RunSettings s = trainingSettings(*f, {-5000, -1000}, {5000, -1000}, 600.0, 10000);
  const GapCheck g = trainAndPlan(f, s);
  ASSERT_TRUE(g.greedy.reachedGoal) << g.greedy.path.back().x << "," << g.greedy.path.back().y
                                    << " after " << g.greedy.steps << " steps";
  const auto& p = g.greedy.path;
  for (size_t k = 1; k < p.size(); ++k) {
    const Vec2 a{p[k - 1].x, p[k - 1].y}, b{p[k].x, p[k].y};
    EXPECT_TRUE(f->segmentIsClear(a.x, a.y, b.x, b.y)) << "segment " << k;
    EXPECT_FALSE(sampledSegmentHitsLand(*f, a, b)) << "segment " << k;
    // Crossing x = 0 is only possible north of the wall's end.
    if ((a.x < 0) != (b.x < 0)) {
      EXPECT_GT(std::min(a.y, b.y), 0.0) << "segment " << k;
    }
  }
  expectNoFasterThanOptimal(g, "one-cell wall");
  EXPECT_GE(static_cast<double>(g.greedy.steps) / g.optimalSteps, 1.0);
}

TEST(OptimalityGap, NoFixedPolicyGetsAcrossTheWallFasterThanTheOptimum) {
  // Every constant action from a start whose straight run east jumps the wall between
  // two step ends (x = -200 -> +100, midpoint -50: both sides of the 92 m cell). Sampling
  // only the midpoint and the end let the straight run through in 32 steps, beating the
  // optimum round the wall's end (33 steps).
  auto f = oneCellWall(0.0);
  RunSettings s = missionOnField(*f, {-5000, -1000}, {5000, -1000});
  s.mission.goalRadiusMetres = 600.0;
  Environment env(f, s);
  const OptimalPath optimum = planTimeOptimal(env);
  ASSERT_TRUE(optimum.reachable);
  const int lowest = optimalSteps(optimum.travelTime * (1.0 - kPlannerTolerance), s.vehicle.dt);
  for (int action = 0; action < kNumActions; ++action) {
    env.reset();
    int steps = 0;
    StepOutcome out;
    do {
      const AgentState before = env.state();
      out = env.step(action);
      ++steps;
      EXPECT_TRUE(f->segmentIsClear(before.x, before.y, env.state().x, env.state().y));
      if ((before.x < 0) != (env.state().x < 0)) {
        EXPECT_GT(std::min(before.y, env.state().y), 0.0) << "action " << action;
      }
    } while (!out.terminal && steps < 400);
    if (out.reachedGoal) {
      EXPECT_GE(steps, lowest) << "action " << action;
    }
  }
}

TEST(OptimalityGap, AtLeastOneOnEverySyntheticField) {
  struct Case {
    std::string name;
    std::shared_ptr<FlowField> field;
    Vec2 start, goal;
  };
  const double spacing = 200.0;
  std::vector<Case> cases;
  cases.push_back(
      {"still water", makeField(61, 41, spacing, 1, testing::stillWater), {-4000, 0}, {4000, 0}});
  cases.push_back({"uniform current",
                   makeField(61, 41, spacing, 1,
                             [](double, double, int) {
                               return Vec2{0.3, 0.2};
                             }),
                   {-4000, -1000},
                   {4000, 1000}});
  cases.push_back({"shear flow",
                   makeField(61, 41, spacing, 1,
                             [](double, double y, int) {
                               return Vec2{0.5 * y / 4000.0, 0.0};
                             }),
                   {-4000, 0},
                   {4000, 0}});
  cases.push_back({"island",
                   makeField(61, 41, spacing, 1, testing::stillWater,
                             [](double x, double y) { return std::hypot(x, y) < 1200.0; }),
                   {-4000, 0},
                   {4000, 0}});
  cases.push_back({"time-varying",
                   makeField(61, 41, spacing, 3,
                             [](double, double, int t) {
                               return Vec2{t == 0 ? 0.4 : -0.4, 0.0};
                             }),
                   {-4000, 0},
                   {4000, 0}});
  cases.push_back({"one-cell wall", oneCellWall(0.0), {-5000, -1000}, {5000, -1000}});
  for (const Case& c : cases) {
    RunSettings s = trainingSettings(*c.field, c.start, c.goal, 600.0, 10000);
    if (c.name == "time-varying") s.data.timeVarying = true;
    expectNoFasterThanOptimal(trainAndPlan(c.field, s), c.name);
  }
}

TEST(OptimalityGap, AtLeastOneOnTheBundledScbDefaultMission) {
  auto field = std::make_shared<const FlowField>(loadFlowField(
      OCEANRL_SOURCE_DIR "/data/caroms_scb_san_pedro_bay_surface_20220101.nc", SliceRequest{}));
  RunSettings s;  // the default mission
  applyPreset("best", &s);
  s.learner.episodes = 10000;
  // The model's land alone (the shared test of the environment and the planner); with the
  // real coast and the clearance the `best` preset needs all its episodes (CliCoast.*).
  s.environment.coast = "none";
  s.environment.clearanceMetres = 0.0;
  expectNoFasterThanOptimal(trainAndPlan(field, s), "SCB default mission");
}

}  // namespace
}  // namespace oceanrl
