// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "SamePath.h"
#include "SyntheticFields.h"
#include "rl/GreedyPolicy.h"
#include "rl/Rng.h"
#include "rl/SarsaLambda.h"
#include "rl/Trainer.h"

namespace oceanrl {
namespace {

using testing::makeField;

// Algorithm 1 exactly as written: dense eligibility vector, a sweep over all weights.
class DenseSarsaLambda {
 public:
  DenseSarsaLambda(int weights, int actions, int active, double alpha, double gamma, double lambda)
      : w_(weights, 0.0),
        z_(weights, 0.0),
        actions_(actions),
        active_(active),
        alpha_(alpha / active),
        gamma_(gamma),
        lambda_(lambda) {}
  double value(const int* f, int a) const {
    double q = 0;
    for (int k = 0; k < active_; ++k) q += w_[f[k] * actions_ + a];
    return q;
  }
  void startEpisode() { std::fill(z_.begin(), z_.end(), 0.0); }
  void step(const int* f, int a, double r, const int* f2, int a2) {
    double delta = r;
    for (int k = 0; k < active_; ++k) {
      delta -= w_[f[k] * actions_ + a];
      z_[f[k] * actions_ + a] = 1.0;
    }
    if (!f2) {
      for (size_t i = 0; i < w_.size(); ++i) w_[i] += alpha_ * delta * z_[i];
      return;
    }
    for (int k = 0; k < active_; ++k) delta += gamma_ * w_[f2[k] * actions_ + a2];
    for (size_t i = 0; i < w_.size(); ++i) w_[i] += alpha_ * delta * z_[i];
    for (double& z : z_) z *= gamma_ * lambda_;
  }
  const std::vector<double>& weights() const { return w_; }

 private:
  std::vector<double> w_, z_;
  int actions_, active_;
  double alpha_, gamma_, lambda_;
};

void compareSparseWithDense(double alpha, double gamma, double lambda, int steps) {
  const int features = 60, actions = 7, active = 4;
  SarsaLambda sparse(features, actions, active, alpha, gamma, lambda);
  DenseSarsaLambda dense(features * actions, actions, active, alpha, gamma, lambda);
  Rng rng(42);
  auto randomState = [&](int* f) {
    // One feature per "tiling" block, as a tile coder gives.
    for (int k = 0; k < active; ++k) f[k] = k * 15 + rng.below(15);
  };
  int f[4], f2[4];
  double q[7];
  int episodeSteps = 0;
  randomState(f);
  int a = rng.below(actions);
  dense.startEpisode();
  for (int s = 0; s < steps; ++s) {
    const bool terminal = rng.uniform() < 0.004 || episodeSteps > 900;
    const double r = terminal ? 100.0 : -0.1;
    if (terminal) {
      sparse.updateTerminal(f, a, r);
      dense.step(f, a, r, nullptr, 0);
      sparse.resetTraces();
      dense.startEpisode();
      randomState(f);
      a = rng.below(actions);
      episodeSteps = 0;
      continue;
    }
    randomState(f2);
    sparse.actionValues(f2, q);
    // Greedy on the sparse values most of the time, so weights grow as in training.
    const int a2 = rng.uniform() < 0.3 ? rng.below(actions)
                                       : static_cast<int>(std::max_element(q, q + actions) - q);
    ASSERT_NEAR(q[a2], dense.value(f2, a2), 1e-9) << "step " << s;
    sparse.update(f, a, r, q[a2]);
    dense.step(f, a, r, f2, a2);
    std::copy(f2, f2 + active, f);
    a = a2;
    ++episodeSteps;
  }
  const std::vector<double> ws = sparse.weights();
  double maxDiff = 0, maxAbs = 0;
  for (size_t i = 0; i < ws.size(); ++i) {
    maxDiff = std::max(maxDiff, std::abs(ws[i] - dense.weights()[i]));
    maxAbs = std::max(maxAbs, std::abs(dense.weights()[i]));
  }
  EXPECT_LT(maxDiff, 1e-9) << "largest weight " << maxAbs;
  EXPECT_GT(maxAbs, 1.0);  // the comparison is not trivially between zeros
}

TEST(SarsaLambda, LazyTracesGiveTheDenseAlgorithmWeights) {
  compareSparseWithDense(0.7, 1.0, 0.9, 60000);
}
TEST(SarsaLambda, LazyTracesMatchDenseWithDiscountAndShortTraces) {
  compareSparseWithDense(0.3, 0.95, 0.5, 30000);
}
TEST(SarsaLambda, LazyTracesMatchDenseWithLambdaZeroAndOne) {
  compareSparseWithDense(0.5, 1.0, 0.0, 20000);
  compareSparseWithDense(0.1, 1.0, 1.0, 20000);
}

TEST(SarsaLambda, WeightsRoundTrip) {
  SarsaLambda a(10, 7, 2, 0.5, 1.0, 0.9);
  const int f[2] = {1, 6};
  a.update(f, 3, -0.1, 2.0);
  a.updateTerminal(f, 3, 100.0);
  const std::vector<double> w = a.weights();
  SarsaLambda b(10, 7, 2, 0.5, 1.0, 0.9);
  b.setWeights(w);
  EXPECT_EQ(b.weights(), w);
  EXPECT_THROW(b.setWeights(std::vector<double>(3)), std::invalid_argument);
}

// A straight water corridor 5.3 km long and 670 m wide in still water. The fastest way to
// the goal circle is full speed ahead: (3200 - 1450) / 300 -> 6 steps. A discount below 1
// and optimistic initial values make the step-count differences between actions large
// enough for 8 tilings of 8x8 to resolve.
std::shared_ptr<FlowField> corridor() {
  return makeField(41, 11, 4000.0 / 30, 1, testing::stillWater,
                   [](double, double y) { return std::abs(y) > 4000.0 / 12; });
}

RunSettings corridorSettings(const FlowField& f) {
  RunSettings s;
  s.mission.start = f.projection().toLonLat({-1600, 0});
  s.mission.goal = f.projection().toLonLat({1600, 0});
  s.mission.goalRadiusMetres = 1450.0;
  s.learner.episodes = 1000;
  s.learner.gamma = 0.9;
  s.learner.alpha = 0.2;
  s.learner.epsilon = 0.1;
  s.learner.initialValue = 100.0;
  s.environment.maxSteps = 300;
  return s;
}

// A field with a current across it and an island, so the greedy policy turns, heading is
// tiled (incremental mode) and some raster points are land.
std::shared_ptr<FlowField> crossCurrentWithIsland() {
  return makeField(
      31, 21, 200.0, 1,
      [](double, double y, int) {
        return Vec2{0.0, 0.3 + y * 1e-4};
      },
      [](double x, double y) { return std::hypot(x - 200.0, y - 600.0) < 500.0; });
}

RunSettings crossCurrentSettings(const FlowField& f) {
  RunSettings s;
  s.mission.start = f.projection().toLonLat({-2400, -1000});
  s.mission.goal = f.projection().toLonLat({2400, 1000});
  s.mission.goalRadiusMetres = 400.0;
  s.vehicle.headingMode = HeadingMode::Incremental;
  s.learner.episodes = 40;
  s.learner.seed = 3;
  s.environment.maxSteps = 120;
  return s;
}

// Checks `path` step by step against the greedy rule written out on the tile coder and the
// learner, independently of GreedyPolicy: at every state the action taken is the first
// largest q over the (x, y, heading) tiles, and stepping it gives the next point.
void expectGreedyByHand(const Trainer& t, const std::vector<PathPoint>& path) {
  Environment env = t.environment();
  env.setTrackHeading(true);
  env.reset();
  for (size_t k = 1; k < path.size(); ++k) {
    const double state[3] = {env.state().x, env.state().y, env.state().heading};
    int f[GreedyPolicy::kMaxTilings];
    double q[SarsaLambda::kLanes];
    t.tileCoder().activeFeatures(state, f);
    t.learner().actionValues(f, q);
    const int best = static_cast<int>(std::max_element(q, q + kNumActions) - q);
    ASSERT_EQ(path[k].action, best) << "step " << k;
    env.step(best);
    ASSERT_EQ(path[k].x, env.state().x) << "step " << k;
    ASSERT_EQ(path[k].y, env.state().y) << "step " << k;
  }
}

TEST(GreedyPolicy, TheHeadingIsTiledWhenAskedForAndAlwaysInIncrementalMode) {
  RunSettings s;
  EXPECT_FALSE(tiledStateOf(s).heading);
  EXPECT_EQ(tiledStateOf(s).dimensions(), 2);
  s.learner.tileHeading = true;
  EXPECT_TRUE(tiledStateOf(s).heading);
  s.learner.tileHeading = false;
  s.vehicle.headingMode = HeadingMode::Incremental;
  s.learner.tileTime = true;
  EXPECT_TRUE(tiledStateOf(s).heading);
  EXPECT_TRUE(tiledStateOf(s).time);
  EXPECT_EQ(tiledStateOf(s).dimensions(), 4);
}

TEST(GreedyPolicy, RolloutFromStoredWeightsIsTheTrainersGreedyPathStepForStep) {
  auto f = crossCurrentWithIsland();
  Trainer t(f, crossCurrentSettings(*f));
  t.run();
  const RolloutResult trainer = t.greedyRollout();
  expectGreedyByHand(t, trainer.path);
  const GreedyPolicy stored(t.tileCoder(), tiledStateOf(t.settings()), t.learner().weights());
  const RolloutResult replayed = stored.rollout(Environment(f, t.settings()), 120);
  ASSERT_GT(trainer.steps, 1);
  testing::expectSamePath(replayed, trainer);
  // Weights for another number of tile dimensions are refused by name.
  EXPECT_THROW(GreedyPolicy(t.tileCoder(), TiledState{}, t.learner().weights()), SettingsError);
}

TEST(GreedyPolicy, RasterIsTheGreedyActionAndValueAtEachWaterPointFacingTheGoal) {
  auto f = crossCurrentWithIsland();
  Trainer t(f, crossCurrentSettings(*f));
  t.run();
  const Environment& env = t.environment();
  std::vector<double> xs, ys;
  for (int i = 0; i < 13; ++i) xs.push_back(-2900 + 480.0 * i);
  for (int j = 0; j < 9; ++j) ys.push_back(-1900 + 470.0 * j);
  const PolicyRaster r = t.policy().raster(env, xs, ys);
  ASSERT_EQ(r.nx, 13);
  ASSERT_EQ(r.ny, 9);
  ASSERT_EQ(r.action.size(), 13u * 9u);
  const GreedyPolicy stored(t.tileCoder(), tiledStateOf(t.settings()), t.learner().weights());
  const PolicyRaster again = stored.raster(env, xs, ys);
  int land = 0, turning = 0;
  for (int j = 0; j < 9; ++j) {
    for (int i = 0; i < 13; ++i) {
      const size_t k = static_cast<size_t>(j) * 13 + i;
      EXPECT_EQ(again.action[k], r.action[k]);
      if (!f->isWater(xs[i], ys[j])) {
        ++land;
        EXPECT_EQ(r.action[k], -1);
        EXPECT_TRUE(std::isnan(r.value[k]));
        EXPECT_EQ(r.speed[k], 0.0);
        continue;
      }
      AgentState s;
      s.x = xs[i];
      s.y = ys[j];
      s.heading = std::atan2(env.mission().goal.y - s.y, env.mission().goal.x - s.x);
      const int a = t.greedyAction(s);
      EXPECT_EQ(r.action[k], a) << i << "," << j;
      EXPECT_EQ(r.value[k], t.stateValue(s)) << i << "," << j;
      EXPECT_EQ(again.value[k], r.value[k]);
      EXPECT_EQ(r.heading[k], s.heading + env.actionTurn(a));
      EXPECT_EQ(r.speed[k], env.actionSpeed(a));
      turning += env.actionTurn(a) != 0.0;
    }
  }
  EXPECT_GT(land, 0) << "the island is in the raster";
  EXPECT_GT(turning, 0) << "the policy turns somewhere, so heading is tested";
}

TEST(Trainer, CorridorConvergesToTheOptimalStepCount) {
  auto f = corridor();
  for (std::uint64_t seed : {1, 2, 3}) {
    RunSettings s = corridorSettings(*f);
    s.learner.seed = seed;
    Trainer trainer(f, s);
    std::vector<EpisodeStats> history;
    trainer.run([&](const EpisodeStats& e) { history.push_back(e); });
    ASSERT_EQ(history.size(), 1000u);
    const RolloutResult greedy = trainer.greedyRollout();
    EXPECT_TRUE(greedy.reachedGoal) << "seed " << seed;
    EXPECT_EQ(greedy.steps, 6) << "seed " << seed;
    // The exploring episodes improve too: early ones wander, late ones are near optimal.
    double early = 0, late = 0;
    for (size_t i = 0; i < 20; ++i) early += history[i].steps;
    for (size_t i = history.size() - 100; i < history.size(); ++i) late += history[i].steps;
    EXPECT_GT(early / 20, 9.0) << "seed " << seed;
    EXPECT_LT(late / 100, 8.0) << "seed " << seed;
  }
}

TEST(Trainer, SameSeedGivesIdenticalEpisodes) {
  auto f = corridor();
  RunSettings s = corridorSettings(*f);
  s.learner.episodes = 50;
  s.learner.initialValue = 0.0;  // ties at the start exercise the random tie-breaking
  auto runOnce = [&](std::uint64_t seed) {
    s.learner.seed = seed;
    Trainer t(f, s);
    std::vector<std::pair<int, double>> out;
    t.run([&](const EpisodeStats& e) { out.emplace_back(e.steps, e.ret); });
    return std::make_pair(out, t.learner().weights());
  };
  const auto a = runOnce(7), b = runOnce(7), c = runOnce(8);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.first, c.first);
}

TEST(Trainer, AnnealsEpsilonLinearlyToTheFinalValue) {
  auto f = corridor();
  RunSettings s = corridorSettings(*f);
  s.learner.episodes = 5;
  s.learner.epsilon = 0.4;
  s.learner.epsilonFinal = 0.0;
  s.learner.alphaFinal = 0.01;
  Trainer t(f, s);
  std::vector<double> eps;
  t.run([&](const EpisodeStats&) { eps.push_back(t.epsilon()); });
  ASSERT_EQ(eps.size(), 5u);
  EXPECT_DOUBLE_EQ(eps.front(), 0.4);
  EXPECT_DOUBLE_EQ(eps[2], 0.2);
  EXPECT_DOUBLE_EQ(eps.back(), 0.0);
  s.learner.epsilonFinal.reset();  // no annealing: the paper's constant rate
  Trainer constant(f, s);
  constant.run();
  EXPECT_DOUBLE_EQ(constant.epsilon(), 0.4);
}

TEST(Trainer, CancelStopsBetweenEpisodes) {
  auto f = corridor();
  RunSettings s = corridorSettings(*f);
  Trainer t(f, s);
  std::atomic<bool> cancel{false};
  t.run(
      [&](const EpisodeStats& e) {
        if (e.episode == 5) cancel = true;
      },
      &cancel);
  EXPECT_EQ(t.episodesDone(), 5);
}

TEST(Trainer, RecordsTheEpisodePath) {
  auto f = corridor();
  Trainer t(f, corridorSettings(*f));
  std::vector<PathPoint> path;
  const EpisodeStats e = t.runEpisode(&path);
  ASSERT_EQ(path.size(), static_cast<size_t>(e.steps) + 1);
  EXPECT_NEAR(path.front().x, -1600, 1e-6);
  EXPECT_NEAR(path.back().x, e.endXY.x, 1e-9);
}

}  // namespace
}  // namespace oceanrl
