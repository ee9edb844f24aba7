// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "ocean/Projection.h"
#include "rl/Episode.h"
#include "rl/SarsaLambda.h"
#include "rl/TileCoder.h"
#include "sim/Environment.h"
#include "sim/Settings.h"

namespace oceanrl {

// Which parts of the state the tile coder of a run codes besides the position (x, y): the
// one place that decides it. Heading is tiled when asked for and always in incremental
// heading mode (the actions turn relative to it); elapsed time when asked for.
struct TiledState {
  bool heading = false;
  bool time = false;
  int dimensions() const { return 2 + int(heading) + int(time); }
};
TiledState tiledStateOf(const RunSettings& settings);

// The greedy policy at the points of a grid, row-major [j][i] (xs across, ys up), each
// evaluated at the mission start heading for the goal (heading and time matter only when
// they are tiled).
struct PolicyRaster {
  int nx = 0, ny = 0;
  std::vector<signed char> action;  // greedy action; -1 on land
  std::vector<double> value;        // max over actions of q; NaN on land
  std::vector<double> heading;      // commanded heading (goal bearing + the action's turn),
                                    // radians counter-clockwise from east; NaN on land
  std::vector<double> speed;        // commanded speed through the water, m/s; 0 on land
};

// A linear action-value function over tile-coded states, acting greedily: the tile coder,
// the weights (a SarsaLambda, which the Trainer goes on training), the mapping of a state
// to its active tiles, the greedy action, the greedy rollout and the policy rasters. The
// Trainer, policy files and the app's overlays all act through it, so a stored policy
// replays exactly as it was trained.
//
// Threading: const members are re-entrant; a policy being trained belongs to its thread.
class GreedyPolicy {
 public:
  static constexpr int kMaxTilings = 64;

  // A fresh learner for `settings.learner` over `coder`.
  GreedyPolicy(TileCoder coder, const RunSettings& settings);
  // Fixed weights (weight(feature, action) at feature * kNumActions + action).
  GreedyPolicy(TileCoder coder, TiledState tiled, const std::vector<double>& weights);

  // The tiles were laid out in the plane `trained` and positions come in the plane `field`:
  // features map them through lon/lat first (a stored policy on another file's field). The
  // same plane again maps nothing.
  void setPlanes(const LocalProjection& trained, const LocalProjection& field);

  const TileCoder& tileCoder() const { return coder_; }
  const SarsaLambda& learner() const { return learner_; }
  SarsaLambda& learner() { return learner_; }
  TiledState tiled() const { return tiled_; }

  // The active tiles of state `s` (tileCoder().numTilings() indices).
  void features(const AgentState& s, int* out) const {
    double v[TileCoder::kMaxDims];
    int k = 0;
    if (remap_) [[unlikely]] {
      const Vec2 xy = trained_.toXY(field_.toLonLat({s.x, s.y}));
      v[k++] = xy.x;
      v[k++] = xy.y;
    } else {
      v[k++] = s.x;
      v[k++] = s.y;
    }
    if (tiled_.heading) v[k++] = s.heading;
    if (tiled_.time) v[k++] = s.elapsed;
    coder_.activeFeatures(v, out);
  }

  // The first of the largest values: ties go to the lowest action index, so a greedy path
  // is a pure function of the weights.
  static int argmaxFirst(const double* q) {
    int best = 0;
    for (int a = 1; a < kNumActions; ++a)
      if (q[a] > q[best]) best = a;
    return best;
  }

  int greedyAction(const AgentState& s) const;
  double stateValue(const AgentState& s) const;  // max over actions

  // The greedy path from the start of `env` (a copy, reset first): no exploration, no
  // learning, at most maxSteps steps.
  RolloutResult rollout(Environment env, int maxSteps) const;

  // The policy at (xs[i], ys[j]) in the plane of `env`'s field, at the start of its
  // mission heading for the goal; points that are not water are land in the raster.
  PolicyRaster raster(const Environment& env, const std::vector<double>& xs,
                      const std::vector<double>& ys) const;

 private:
  TileCoder coder_;
  SarsaLambda learner_;
  TiledState tiled_;
  bool remap_ = false;
  LocalProjection trained_, field_;
};

// The state of `env` after `step` steps, reached by `action` (-1 at the start), as a path point.
PathPoint pathPointOf(const Environment& env, int step, int action);

}  // namespace oceanrl
