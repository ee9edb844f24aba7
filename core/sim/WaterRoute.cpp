// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/WaterRoute.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "sim/RecentCache.h"

namespace oceanrl {
namespace {

constexpr int kMaxNodesAcross = 384;
constexpr double kInf = std::numeric_limits<double>::infinity();

double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

WaterRoute::WaterRoute(const ObstacleMap& obstacles, Vec2 goal) : goal_(goal) {
  const RasterGrid& g = obstacles.grid();
  const int f = std::max(1, (std::max(g.nx, g.ny) + kMaxNodesAcross - 1) / kMaxNodesAcross);
  cell_ = g.cell * f;
  inv_ = 1.0 / cell_;
  x0_ = g.x0;
  y0_ = g.y0;
  nx_ = (g.nx + f - 1) / f;
  ny_ = (g.ny + f - 1) / f;
  const size_t n = static_cast<size_t>(nx_) * static_cast<size_t>(ny_);
  corner_.assign(n, kNone);
  length_.assign(n, std::numeric_limits<float>::infinity());

  std::vector<std::uint8_t> usable(n), closed(n, 0);
  for (size_t k = 0; k < n; ++k) {
    const Vec2 c = centre(static_cast<std::int32_t>(k));
    usable[k] = obstacles.isClear(c.x, c.y);
  }
  std::vector<double> cost(n, kInf);
  auto pointOf = [&](std::int32_t c) { return c == kGoal ? goal_ : centre(c); };
  auto lengthOf = [&](std::int32_t c) { return c == kGoal ? 0.0 : cost[static_cast<size_t>(c)]; };
  auto clear = [&](Vec2 a, Vec2 b) { return obstacles.segmentIsClear(a.x, a.y, b.x, b.y); };

  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const long gk = nodeOf(goal.x, goal.y);
  if (gk < 0) return;
  const int gi = static_cast<int>(gk % nx_), gj = static_cast<int>(gk / nx_);
  for (int j = std::max(0, gj - 2); j <= std::min(ny_ - 1, gj + 2); ++j)
    for (int i = std::max(0, gi - 2); i <= std::min(nx_ - 1, gi + 2); ++i) {
      const std::int32_t k = j * nx_ + i;
      const Vec2 c = centre(k);
      if (!usable[static_cast<size_t>(k)] || !clear(goal_, c)) continue;
      cost[static_cast<size_t>(k)] = dist(goal_, c);
      corner_[static_cast<size_t>(k)] = kGoal;
      open.push({cost[static_cast<size_t>(k)], k});
    }

  static constexpr int kDi[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const auto [c0, k] = open.top();
    open.pop();
    const size_t ks = static_cast<size_t>(k);
    if (closed[ks] || c0 > cost[ks]) continue;
    const Vec2 p = centre(k);
    const int i = k % nx_, j = k / nx_;
    // Lazy Theta*: the corner was taken on trust when k was reached; check that k sees it,
    // else go through the best closed neighbour that does.
    if (!clear(p, pointOf(corner_[ks]))) {
      double best = kInf;
      std::int32_t via = kNone;
      for (int d = 0; d < 8; ++d) {
        const int mi = i + kDi[d], mj = j + kDj[d];
        if (mi < 0 || mj < 0 || mi >= nx_ || mj >= ny_) continue;
        const std::int32_t m = mj * nx_ + mi;
        if (!closed[static_cast<size_t>(m)]) continue;
        const double c = cost[static_cast<size_t>(m)] + dist(p, centre(m));
        if (c < best && clear(p, centre(m))) {
          best = c;
          via = m;
        }
      }
      if (via == kNone) continue;  // stays unreached
      corner_[ks] = via;
      cost[ks] = best;
    }
    closed[ks] = 1;
    length_[ks] = static_cast<float>(cost[ks]);
    const std::int32_t c = corner_[ks];
    const Vec2 cp = pointOf(c);
    const double cl = lengthOf(c);
    for (int d = 0; d < 8; ++d) {
      const int mi = i + kDi[d], mj = j + kDj[d];
      if (mi < 0 || mj < 0 || mi >= nx_ || mj >= ny_) continue;
      const std::int32_t m = mj * nx_ + mi;
      const size_t ms = static_cast<size_t>(m);
      if (!usable[ms] || closed[ms]) continue;
      const Vec2 q = centre(m);
      const double through = cl + dist(cp, q);
      if (through >= cost[ms] || !clear(p, q)) continue;
      cost[ms] = through;
      corner_[ms] = c;
      open.push({through, m});
    }
  }
  // Nodes reached but never closed (their corner failed and no neighbour helped) keep no way.
  for (size_t k = 0; k < n; ++k)
    if (!closed[k]) corner_[k] = kNone;
}

long WaterRoute::nearestReached(double x, double y, long k) const {
  const int i = static_cast<int>(k % nx_), j = static_cast<int>(k / nx_);
  const Vec2 p{x, y};
  double best = kInf;
  long found = k;
  for (int mj = std::max(0, j - 2); mj <= std::min(ny_ - 1, j + 2); ++mj)
    for (int mi = std::max(0, i - 2); mi <= std::min(nx_ - 1, i + 2); ++mi) {
      const std::int32_t m = mj * nx_ + mi;
      if (corner_[static_cast<size_t>(m)] == kNone) continue;
      const double d = static_cast<double>(length_[static_cast<size_t>(m)]) + dist(p, centre(m));
      if (d < best) {
        best = d;
        found = m;
      }
    }
  return found;
}

double WaterRoute::distance(double x, double y) const {
  long k = nodeOf(x, y);
  if (k < 0) return kInf;
  if (corner_[static_cast<size_t>(k)] == kNone) {
    // Near the coast: through the nearest usable node.
    const long m = nearestReached(x, y, k);
    if (m == k) return kInf;
    return static_cast<double>(length_[static_cast<size_t>(m)]) +
           dist({x, y}, centre(static_cast<std::int32_t>(m)));
  }
  const std::int32_t c = corner_[static_cast<size_t>(k)];
  if (c == kNone) return kInf;
  const Vec2 p{x, y};
  if (c == kGoal) return dist(p, goal_);
  return static_cast<double>(length_[static_cast<size_t>(c)]) + dist(p, centre(c));
}

bool WaterRoute::reaches(double x, double y) const { return std::isfinite(distance(x, y)); }

std::vector<Vec2> WaterRoute::corners(double x, double y) const {
  std::vector<Vec2> out;
  long k = nodeOf(x, y);
  if (k < 0) return out;
  if (corner_[static_cast<size_t>(k)] == kNone) {
    k = nearestReached(x, y, k);
    if (corner_[static_cast<size_t>(k)] == kNone) return out;
    out.push_back(centre(static_cast<std::int32_t>(k)));
  }
  for (std::int32_t c = corner_[static_cast<size_t>(k)]; c >= 0 && out.size() < corner_.size();
       c = corner_[static_cast<size_t>(c)])
    out.push_back(centre(c));
  out.push_back(goal_);
  return out;
}

std::shared_ptr<const WaterRoute> WaterRoute::forMission(
    const std::shared_ptr<const ObstacleMap>& obstacles, Vec2 goal) {
  static RecentCache<ObstacleMap, std::pair<double, double>, WaterRoute> cache;
  return cache.get(obstacles, {goal.x, goal.y},
                   [&] { return std::make_shared<const WaterRoute>(*obstacles, goal); });
}

}  // namespace oceanrl
