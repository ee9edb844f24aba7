// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "experiments/Sweep.h"
#include "rl/Trainer.h"

namespace oceanrl {

// Where one run of a study stands. Views translate it; nothing compares its text.
enum class RunState {
  Waiting,    // not started (or not run in this study yet)
  Training,   // episodes being trained
  Done,       // trained, greedy rollout done, folder written (or kept from an earlier start)
  Cancelled,  // stopped by cancel before it finished; nothing of it was written
};

// What a view of a running study needs per run (sent while it trains and when it ends).
struct SweepProgress {
  int run = 0;  // index into SweepPlan::runs()
  RunState state = RunState::Training;
  int episodesDone = 0;
  int episodesTotal = 0;
  int lastSteps = 0;
  double lastReturn = 0.0;
  double meanStepsLast100 = 0.0;
  double successRateLast100 = 0.0;
  // With state Done:
  bool greedyReached = false;
  int greedySteps = 0;
  double optimalityGap = 0.0;  // 0 when the greedy path misses the goal or no plan exists
};

// The outcome of one run, kept in memory for merging and for views.
struct SweepRunResult {
  SweepRunSpec spec;
  std::vector<EpisodeStats> episodes;
  RolloutResult greedy;
  nlohmann::json summary;  // TrainingRun::summary()
  bool completed = false;
};

}  // namespace oceanrl
