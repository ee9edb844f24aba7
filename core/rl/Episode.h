// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "ocean/Projection.h"

namespace oceanrl {

// What one learning episode gives the views and files: plain values, no learner inside, so
// files and views include this header and not the learner's.
struct EpisodeStats {
  int episode = 0;  // 1-based
  int steps = 0;
  double ret = 0.0;  // undiscounted sum of rewards
  bool reachedGoal = false;
  Vec2 endXY;
  LonLat end;
};

// One point of a path: the state after `step` steps.
struct PathPoint {
  int step = 0;
  double elapsed = 0.0;  // seconds since the start of the mission
  double x = 0.0, y = 0.0;
  LonLat position;
  double heading = 0.0;            // radians, counter-clockwise from east
  int action = -1;                 // the action that led here (-1 at the start)
  double speedThroughWater = 0.0;  // m/s commanded by that action
};

// Why a greedy rollout ended before the goal and the step limit.
enum class StuckReason {
  None,
  // A blocked step left the state (and so the greedy action) as it was, in currents that do
  // not change: every later step would be the same.
  Pinned,
  // The way through water to the goal (WaterRoute::distance) has not shortened for
  // kNoProgressSteps steps.
  NoProgress,
};

// A greedy rollout: the path and how it ended.
struct RolloutResult {
  std::vector<PathPoint> path;
  int steps = 0;
  double ret = 0.0;
  bool reachedGoal = false;
  double travelTime = 0.0;  // seconds
  // A rollout that stops making progress ends at once; it is stuck at path.back().
  StuckReason stuck = StuckReason::None;
};

// Steps without progress after which a greedy rollout of at most `maxSteps` steps is stuck:
// a tenth of the limit, at least 300 (25 h at the default 300 s step).
inline int noProgressSteps(int maxSteps) { return std::max(300, maxSteps / 10); }

// "pinned against an obstacle (the same blocked step repeats)", "no progress ...": for
// messages; "" for None.
inline std::string describe(StuckReason r, int maxSteps) {
  switch (r) {
    case StuckReason::Pinned:
      return "pinned against an obstacle (the same blocked step repeats)";
    case StuckReason::NoProgress:
      return "no progress towards the goal for " + std::to_string(noProgressSteps(maxSteps)) +
             " steps";
    case StuckReason::None:
      break;
  }
  return "";
}
// "pinned", "no_progress", "" for files.
inline const char* toString(StuckReason r) {
  return r == StuckReason::Pinned ? "pinned" : r == StuckReason::NoProgress ? "no_progress" : "";
}

// The optimality gap of a path of `steps` steps: steps over the time-optimal steps for the
// same mission (1 = optimal, 1.5 = half as long again). 0 when the path misses the goal or
// no plan reaches it (optimalSteps <= 0): files and tables show it as n/a.
inline double optimalityGap(int steps, bool reachedGoal, int optimalSteps) {
  return reachedGoal && optimalSteps > 0 ? static_cast<double>(steps) / optimalSteps : 0.0;
}

}  // namespace oceanrl
