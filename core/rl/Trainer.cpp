// SPDX-License-Identifier: GPL-3.0-or-later
#include "rl/Trainer.h"

#include <algorithm>

#include "rl/TileRegion.h"

namespace oceanrl {

TileCoder makeTileCoder(const FlowField& field, const RunSettings& s) {
  std::vector<TileCoder::Dimension> dims;
  const TileBox box = tiledRegion(field, s);
  dims.push_back({box.xMin, box.xMax, s.learner.tiles, false});
  dims.push_back({box.yMin, box.yMax, s.learner.tiles, false});
  if (s.learner.tileHeading || s.vehicle.headingMode == HeadingMode::Incremental)
    dims.push_back({-kPi, kPi, s.learner.tiles, true});
  if (s.learner.tileTime) {
    const double span = field.times().back() - field.times().front();
    const double horizon = span > 0.0 ? span : s.environment.maxSteps * s.vehicle.dt;
    dims.push_back({0.0, horizon, s.learner.timeTiles, false});
  }
  return TileCoder(s.learner.tilings, std::move(dims));
}

Trainer::Trainer(std::shared_ptr<const FlowField> field, const RunSettings& settings)
    : settings_(settings),
      env_(field, settings),
      coder_(makeTileCoder(*field, settings)),
      learner_(coder_.numFeatures(), kNumActions, settings.learner.tilings, settings.learner.alpha,
               settings.learner.gamma, settings.learner.lambda, settings.learner.initialValue),
      rng_(settings.learner.seed),
      epsilon_(settings.learner.epsilon),
      maxSteps_(settings.environment.maxSteps) {
  if (settings.learner.tilings > kMaxTilings)
    throw SettingsError("tilings must be at most " + std::to_string(kMaxTilings));
  tileHeading_ =
      settings.learner.tileHeading || settings.vehicle.headingMode == HeadingMode::Incremental;
  tileTime_ = settings.learner.tileTime;
  env_.setTrackHeading(tileHeading_);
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

void Trainer::applySchedule() {
  const LearnerSettings& l = settings_.learner;
  const double progress = l.episodes > 1 ? std::min(1.0, episodes_ / (l.episodes - 1.0)) : 1.0;
  if (l.epsilonFinal) epsilon_ = l.epsilon + (*l.epsilonFinal - l.epsilon) * progress;
  if (l.alphaFinal) learner_.setAlpha(l.alpha + (*l.alphaFinal - l.alpha) * progress);
}

EpisodeStats Trainer::runEpisode(std::vector<PathPoint>* path) {
  int bufferA[kMaxTilings], bufferB[kMaxTilings];
  int* f = bufferA;   // features of s
  int* f2 = bufferB;  // features of s'
  double q[kNumActions];
  applySchedule();
  env_.reset();
  learner_.resetTraces();
  if (path) {
    path->clear();
    if (path->capacity() < static_cast<size_t>(maxSteps_) + 1) path->reserve(maxSteps_ + 1);
    path->push_back(pathPointOf(env_, 0, -1));
  }
  features(env_.state(), f);
  learner_.actionValues(f, q);
  int a = chooseAction(q);

  EpisodeStats stats;
  while (true) {
    const StepOutcome out = env_.step(a);
    ++stats.steps;
    stats.ret += out.reward;
    if (path) path->push_back(pathPointOf(env_, stats.steps, a));
    if (out.terminal) {
      learner_.updateTerminal(f, a, out.reward);
      stats.reachedGoal = out.reachedGoal;
      break;
    }
    features(env_.state(), f2);
    learner_.actionValues(f2, q);
    const int a2 = chooseAction(q);
    learner_.update(f, a, out.reward, q[a2]);
    if (stats.steps >= maxSteps_) break;
    std::swap(f, f2);
    a = a2;
  }
  learner_.resetTraces();
  stats.episode = ++episodes_;
  totalSteps_ += stats.steps;
  stats.endXY = {env_.state().x, env_.state().y};
  stats.end = env_.field().projection().toLonLat(stats.endXY);
  return stats;
}

void Trainer::run(const std::function<void(const EpisodeStats&)>& onEpisode,
                  const std::atomic<bool>* cancel) {
  while (episodes_ < settings_.learner.episodes) {
    if (cancel && cancel->load(std::memory_order_relaxed)) return;
    const EpisodeStats s = runEpisode();
    if (onEpisode) onEpisode(s);
  }
}

RolloutResult Trainer::greedyRollout() const {
  Environment env = env_;
  env.reset();
  RolloutResult r;
  r.path.reserve(maxSteps_ + 1);
  r.path.push_back(pathPointOf(env, 0, -1));
  int f[kMaxTilings];
  double q[kNumActions];
  while (r.steps < maxSteps_) {
    features(env.state(), f);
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
  }
  r.travelTime = env.state().elapsed;
  return r;
}

int Trainer::greedyAction(const AgentState& s) const {
  int f[kMaxTilings];
  double q[kNumActions];
  features(s, f);
  learner_.actionValues(f, q);
  return argmaxFirst(q);
}

double Trainer::stateValue(const AgentState& s) const {
  int f[kMaxTilings];
  double q[kNumActions];
  features(s, f);
  learner_.actionValues(f, q);
  return *std::max_element(q, q + kNumActions);
}

}  // namespace oceanrl
