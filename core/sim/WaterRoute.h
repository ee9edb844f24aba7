// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "ocean/FlowField.h"
#include "sim/ObstacleMap.h"

namespace oceanrl {

// The shortest way through water to the goal, without the currents: for every point of the
// field, the point to steer for (the goal where it is in sight, else the next corner of the
// shortest route round the obstacles) and the length of that route.
//
// Method: an any-angle shortest-path search (Lazy Theta*, Nash et al. 2010) from the goal
// over nodes at the centres of square cells a few obstacle cells wide (at most 384 across
// the field). A node is usable when its centre is clear; it keeps the corner it steers for,
// a node or the goal that it sees along a clear chord of the obstacle set
// (ObstacleMap::segmentIsClear). The route errs long by at most a node's width at each
// corner; where the goal is in sight the target is the goal itself, so in open water a
// route-relative heading is the goal bearing of paper Eq. 2.
//
// Immutable after construction; shared read-only between threads.
class WaterRoute {
 public:
  WaterRoute(const ObstacleMap& obstacles, Vec2 goal);

  // The route of `goal` on `obstacles`, built once per mission (a small cache of the routes
  // built last).
  static std::shared_ptr<const WaterRoute> forMission(
      const std::shared_ptr<const ObstacleMap>& obstacles, Vec2 goal);

  // The point to steer for from (x, y): the goal, or a corner of the route. The goal where
  // the route knows no way (outside the nodes, or a node the goal cannot be reached from).
  // A point whose own node is not usable (its centre in the clearance, near the coast) takes
  // the way of the nearest usable node around it (two nodes at most).
  Vec2 target(double x, double y) const {
    const long k = nodeOf(x, y);
    if (k < 0) return goal_;
    std::int32_t c = corner_[static_cast<size_t>(k)];
    if (c == kNone) [[unlikely]]
      c = corner_[static_cast<size_t>(nearestReached(x, y, k))];
    return c < 0 ? goal_ : centre(c);
  }
  // Metres through water from (x, y) to the goal along the route: the chord to the target
  // plus the target's route length. Infinite where the route knows no way.
  double distance(double x, double y) const;
  // The route knows a way from (x, y).
  bool reaches(double x, double y) const;

  // The route from (x, y) as its corners, the goal last (empty where there is none).
  std::vector<Vec2> corners(double x, double y) const;

  Vec2 goal() const { return goal_; }
  double nodeSpacing() const { return cell_; }
  int nodesX() const { return nx_; }
  int nodesY() const { return ny_; }

 private:
  static constexpr std::int32_t kGoal = -1, kNone = -2;
  long nodeOf(double x, double y) const {
    const double fx = (x - x0_) * inv_, fy = (y - y0_) * inv_;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < nx_ && fy < ny_)) return -1;
    return static_cast<long>(fy) * nx_ + static_cast<long>(fx);
  }
  // The reached node within two nodes of node k that gives (x, y) the shortest route; k
  // itself when there is none.
  long nearestReached(double x, double y, long k) const;
  Vec2 centre(std::int32_t k) const {
    return {x0_ + (k % nx_ + 0.5) * cell_, y0_ + (k / nx_ + 0.5) * cell_};
  }

  Vec2 goal_;
  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0, inv_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::int32_t> corner_;  // per node: kGoal, a node index, or kNone
  std::vector<float> length_;         // per node: route length from its centre, metres
};

}  // namespace oceanrl
