// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "ocean/FlowField.h"
#include "rl/Episode.h"
#include "rl/GreedyPolicy.h"
#include "rl/Rng.h"
#include "rl/SarsaLambda.h"
#include "rl/TileCoder.h"
#include "sim/Environment.h"
#include "sim/Settings.h"

namespace oceanrl {

// Runs SARSA(lambda) episodes on one Environment: the training loop of the program, shared
// by the command line, the app's worker thread and the sweeps.
//
// Threading: a Trainer lives on one thread. The only cross-thread entry is the cancel flag
// passed to run(), read once per episode. Views get copies (EpisodeStats, paths), never
// pointers into the learner.
class Trainer {
 public:
  Trainer(std::shared_ptr<const FlowField> field, const RunSettings& settings);

  const RunSettings& settings() const { return settings_; }
  const Environment& environment() const { return env_; }
  const TileCoder& tileCoder() const { return policy_.tileCoder(); }
  const SarsaLambda& learner() const { return policy_.learner(); }
  SarsaLambda& learner() { return policy_.learner(); }
  // The policy being learned: its greedy actions, rollouts and rasters.
  const GreedyPolicy& policy() const { return policy_; }
  int episodesDone() const { return episodes_; }
  // Episodes the starting weights had already learned (a policy training continues from);
  // policy files store episodesBefore() + episodesDone() as what they learned in all.
  void setEpisodesBefore(int episodes) { episodesBefore_ = episodes; }
  int episodesBefore() const { return episodesBefore_; }
  std::int64_t totalSteps() const { return totalSteps_; }
  // Exploration rate of the last episode run (annealed if the settings ask for it).
  double epsilon() const { return epsilon_; }

  // One epsilon-greedy learning episode from the start. With `path`, the visited points
  // are written there (cleared first; its capacity is reserved once).
  EpisodeStats runEpisode(std::vector<PathPoint>* path = nullptr);

  // Runs until settings().learner.episodes episodes are done in total or `cancel` is set.
  void run(const std::function<void(const EpisodeStats&)>& onEpisode = {},
           const std::atomic<bool>* cancel = nullptr);

  // The greedy policy from the start: no exploration, no learning, ties go to the lowest
  // action index so the path is a pure function of the weights (GreedyPolicy::rollout).
  RolloutResult greedyRollout() const;

  // Policy overlays at a state (heading and elapsed time matter only if they are tiled).
  int greedyAction(const AgentState& s) const { return policy_.greedyAction(s); }
  double stateValue(const AgentState& s) const { return policy_.stateValue(s); }  // max

  void features(const AgentState& s, int* out) const { policy_.features(s, out); }

  static constexpr int kMaxTilings = GreedyPolicy::kMaxTilings;

 private:
  int chooseAction(const double* q) {
    if (rng_.uniform() < epsilon_) return rng_.below(kNumActions);
    // Without ties the first largest value wins: found without a branch, since which action
    // leads is unpredictable and a mispredicted jump costs more than the search.
    double top = q[0];
    int first = 0;
    bool tie = false;
    for (int a = 1; a < kNumActions; ++a) {
      tie |= q[a] == top;
      const bool above = q[a] > top;
      first = above ? a : first;
      top = above ? q[a] : top;
    }
    if (!tie) return first;
    // A value equal to the lead so far: draw among the tied as they come (the draws are part
    // of the seeded sequence).
    int best = 0, ties = 1;
    for (int a = 1; a < kNumActions; ++a) {
      if (q[a] > q[best]) {
        best = a;
        ties = 1;
      } else if (q[a] == q[best] && rng_.below(++ties) == 0) {
        best = a;
      }
    }
    return best;
  }
  // Epsilon and alpha of the coming episode (LearnerSettings annealing).
  void applySchedule();

  RunSettings settings_;
  Environment env_;
  GreedyPolicy policy_;
  Rng rng_;
  double epsilon_;
  int maxSteps_;
  int randomHours_ = 0;  // learner.randomStartHour: episodes start at hour 0..randomHours_-1
  int startHour_ = 0;    // the field's index of data.timeIndex, where the greedy path starts
  int episodes_ = 0;
  int episodesBefore_ = 0;
  std::int64_t totalSteps_ = 0;
};

// The tile coder a run uses: (x, y) over tiledRegion (the field's or the mission's region), plus
// heading (incremental heading mode or tileHeading) and elapsed time (tileTime) when asked for.
TileCoder makeTileCoder(const FlowField& field, const RunSettings& settings);

}  // namespace oceanrl
