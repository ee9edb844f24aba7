// SPDX-License-Identifier: GPL-3.0-or-later
#include "rl/GreedyPolicy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace oceanrl {

TiledState tiledStateOf(const RunSettings& s) {
  TiledState t;
  t.heading = s.learner.tileHeading || s.vehicle.headingMode == HeadingMode::Incremental;
  t.time = s.learner.tileTime;
  return t;
}

GreedyPolicy::GreedyPolicy(TileCoder coder, const RunSettings& s)
    : coder_(std::move(coder)),
      learner_(coder_.numFeatures(), kNumActions, s.learner.tilings, s.learner.alpha,
               s.learner.gamma, s.learner.lambda, s.learner.initialValue),
      tiled_(tiledStateOf(s)) {
  if (coder_.numTilings() > kMaxTilings)
    throw SettingsError("tilings must be at most " + std::to_string(kMaxTilings));
}

GreedyPolicy::GreedyPolicy(TileCoder coder, TiledState tiled, const std::vector<double>& weights)
    : coder_(std::move(coder)),
      learner_(coder_.numFeatures(), kNumActions, coder_.numTilings(), 1.0, 1.0, 0.0),
      tiled_(tiled) {
  if (coder_.numTilings() > kMaxTilings)
    throw SettingsError("tilings must be at most " + std::to_string(kMaxTilings));
  if (coder_.numDimensions() != tiled.dimensions())
    throw SettingsError("the policy's tile coder has " + std::to_string(coder_.numDimensions()) +
                        " dimensions, which the heading mode and tiling settings do not give");
  learner_.setWeights(weights);
}

void GreedyPolicy::setPlanes(const LocalProjection& trained, const LocalProjection& field) {
  remap_ = trained.lon0() != field.lon0() || trained.lat0() != field.lat0();
  trained_ = trained;
  field_ = field;
}

int GreedyPolicy::greedyAction(const AgentState& s) const {
  int f[kMaxTilings];
  double q[SarsaLambda::kLanes];
  features(s, f);
  learner_.actionValues(f, q);
  return argmaxFirst(q);
}

double GreedyPolicy::stateValue(const AgentState& s) const {
  int f[kMaxTilings];
  double q[SarsaLambda::kLanes];
  features(s, f);
  learner_.actionValues(f, q);
  return *std::max_element(q, q + kNumActions);
}

PathPoint pathPointOf(const Environment& env, int step, int action) {
  const AgentState& s = env.state();
  PathPoint p;
  p.step = step;
  p.elapsed = s.elapsed;
  p.x = s.x;
  p.y = s.y;
  p.position = env.field().projection().toLonLat({s.x, s.y});
  p.heading = env.heading();
  p.action = action;
  p.speedThroughWater = action >= 0 ? env.actionSpeed(action) : 0.0;
  return p;
}

RolloutResult GreedyPolicy::rollout(Environment env, int maxSteps) const {
  env.setTrackHeading(tiled_.heading);
  env.reset();
  RolloutResult r;
  r.path.reserve(static_cast<size_t>(std::max(maxSteps, 0)) + 1);
  r.path.push_back(pathPointOf(env, 0, -1));
  int f[kMaxTilings], next[kMaxTilings];
  double q[SarsaLambda::kLanes];
  const int tilings = coder_.numTilings();
  // Progress: the water route's length to the goal, its best so far and when.
  const WaterRoute& route = env.waterRoute();
  double best = route.distance(env.state().x, env.state().y);
  int bestStep = 0;
  const int window = noProgressSteps(maxSteps);
  features(env.state(), f);
  while (r.steps < maxSteps) {
    learner_.actionValues(f, q);
    const int a = argmaxFirst(q);
    const StepOutcome out = env.step(a);
    ++r.steps;
    r.ret += out.reward;
    r.path.push_back(pathPointOf(env, r.steps, a));
    if (out.terminal) {
      r.reachedGoal = out.reachedGoal;
      break;
    }
    features(env.state(), next);
    if (out.blocked && !env.timeVarying() && std::equal(f, f + tilings, next)) {
      r.stuck = StuckReason::Pinned;
      break;
    }
    std::copy(next, next + tilings, f);
    const double d = route.distance(env.state().x, env.state().y);
    if (d < best - 1.0) {
      best = d;
      bestStep = r.steps;
    } else if (r.steps - bestStep >= window) {
      r.stuck = StuckReason::NoProgress;
      break;
    }
  }
  r.travelTime = env.state().elapsed;
  return r;
}

PolicyRaster GreedyPolicy::raster(const Environment& env, const std::vector<double>& xs,
                                  const std::vector<double>& ys) const {
  const FlowField& field = env.field();
  PolicyRaster r;
  r.nx = static_cast<int>(xs.size());
  r.ny = static_cast<int>(ys.size());
  const size_t cells = xs.size() * ys.size();
  r.action.assign(cells, -1);
  r.value.assign(cells, std::numeric_limits<double>::quiet_NaN());
  r.heading.assign(cells, std::numeric_limits<double>::quiet_NaN());
  r.speed.assign(cells, 0.0);
  int f[kMaxTilings];
  double q[SarsaLambda::kLanes];
  for (size_t j = 0; j < ys.size(); ++j) {
    for (size_t i = 0; i < xs.size(); ++i) {
      if (!field.isWater(xs[i], ys[j])) continue;
      AgentState s;  // at the mission start, facing the goal
      s.x = xs[i];
      s.y = ys[j];
      const Vec2 aim = env.aimFrom(s.x, s.y);
      s.heading = std::atan2(aim.y - s.y, aim.x - s.x);
      features(s, f);
      learner_.actionValues(f, q);
      const int a = argmaxFirst(q);
      const size_t k = j * xs.size() + i;
      r.action[k] = static_cast<signed char>(a);
      r.value[k] = *std::max_element(q, q + kNumActions);
      // Goal- and route-relative and incremental turns start from the reference bearing here.
      r.heading[k] = s.heading + env.actionTurn(a);
      r.speed[k] = env.actionSpeed(a);
    }
  }
  return r;
}

}  // namespace oceanrl
