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
  if (tiledStateOf(s).heading) dims.push_back({-kPi, kPi, s.learner.tiles, true});
  if (tiledStateOf(s).time) {
    const double span = field.times().back() - field.times().front();
    const double horizon = span > 0.0 ? span : s.environment.maxSteps * s.vehicle.dt;
    dims.push_back({0.0, horizon, s.learner.timeTiles, false});
  }
  return TileCoder(s.learner.tilings, std::move(dims));
}

Trainer::Trainer(std::shared_ptr<const FlowField> field, const RunSettings& settings)
    : settings_(settings),
      env_(field, settings),
      policy_(makeTileCoder(*field, settings), settings),
      rng_(settings.learner.seed),
      epsilon_(settings.learner.epsilon),
      maxSteps_(settings.environment.maxSteps) {
  env_.setTrackHeading(policy_.tiled().heading);
  if (settings.learner.randomStartHour && settings.data.timeVarying && field->nt() > 1) {
    randomHours_ = field->nt();
    startHour_ = std::clamp(settings.data.timeIndex - field->firstTimeIndex(), 0, field->nt() - 1);
  }
}

void Trainer::applySchedule() {
  const LearnerSettings& l = settings_.learner;
  const double progress = l.episodes > 1 ? std::min(1.0, episodes_ / (l.episodes - 1.0)) : 1.0;
  if (l.epsilonFinal) epsilon_ = l.epsilon + (*l.epsilonFinal - l.epsilon) * progress;
  if (l.alphaFinal) policy_.learner().setAlpha(l.alpha + (*l.alphaFinal - l.alpha) * progress);
}

// The training loop is compiled for wider vectors too and the widest the processor has is
// chosen when the program starts (an ifunc). The code adds and multiplies in the same order
// (no fused multiply-add: -ffp-contract=off), so every version gives the same numbers bit
// for bit (Reproducibility.* checks them against numbers of the baseline code). Not under
// the sanitizers: their runtimes are not ready when the ifunc resolver runs at load time;
// not with -DOCEANRL_VECTOR_CLONES=OFF.
#if !defined(OCEANRL_NO_VECTOR_CLONES) && defined(__x86_64__) && defined(__GNUC__) && \
    !defined(__clang__) && defined(__linux__) && !defined(__SANITIZE_THREAD__) &&     \
    !defined(__SANITIZE_ADDRESS__)
#define OCEANRL_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define OCEANRL_VECTOR_CLONES
#endif

OCEANRL_VECTOR_CLONES EpisodeStats Trainer::runEpisode(std::vector<PathPoint>* path) {
  int bufferA[kMaxTilings], bufferB[kMaxTilings];
  int* f = bufferA;   // features of s
  int* f2 = bufferB;  // features of s'
  double q[kNumActions];
  SarsaLambda& learner = policy_.learner();
  applySchedule();
  if (randomHours_) env_.setStartHour(rng_.below(randomHours_));
  env_.reset();
  learner.resetTraces();
  if (path) {
    path->clear();
    if (path->capacity() < static_cast<size_t>(maxSteps_) + 1) path->reserve(maxSteps_ + 1);
    path->push_back(pathPointOf(env_, 0, -1));
  }
  features(env_.state(), f);
  learner.actionValues(f, q);
  int a = chooseAction(q);

  EpisodeStats stats;
  while (true) {
    const StepOutcome out = env_.step(a);
    ++stats.steps;
    stats.ret += out.reward;
    if (path) path->push_back(pathPointOf(env_, stats.steps, a));
    if (out.terminal) {
      learner.updateTerminal(f, a, out.reward);
      stats.reachedGoal = out.reachedGoal;
      break;
    }
    features(env_.state(), f2);
    learner.actionValues(f2, q);
    const int a2 = chooseAction(q);
    learner.update(f, a, out.reward, q[a2]);
    if (stats.steps >= maxSteps_) break;
    std::swap(f, f2);
    a = a2;
  }
  learner.resetTraces();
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
  if (randomHours_) env.setStartHour(startHour_);
  return policy_.rollout(env, maxSteps_);
}

}  // namespace oceanrl
