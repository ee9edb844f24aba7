// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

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

// A greedy rollout: the path and how it ended.
struct RolloutResult {
  std::vector<PathPoint> path;
  int steps = 0;
  double ret = 0.0;
  bool reachedGoal = false;
  double travelTime = 0.0;  // seconds
};

// The optimality gap of a path of `steps` steps: steps over the time-optimal steps for the
// same mission (1 = optimal, 1.5 = half as long again). 0 when the path misses the goal or
// no plan reaches it (optimalSteps <= 0): files and tables show it as n/a.
inline double optimalityGap(int steps, bool reachedGoal, int optimalSteps) {
  return reachedGoal && optimalSteps > 0 ? static_cast<double>(steps) / optimalSteps : 0.0;
}

}  // namespace oceanrl
