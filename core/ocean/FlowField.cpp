// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/FlowField.h"

#include <algorithm>
#include <stdexcept>

namespace oceanrl {

FlowField::FlowField(int nx, int ny, int nt, double x0, double y0, double dx, double dy,
                     LocalProjection projection)
    : nx_(nx),
      ny_(ny),
      nt_(nt),
      x0_(x0),
      y0_(y0),
      dx_(dx),
      dy_(dy),
      invDx_(1.0 / dx),
      invDy_(1.0 / dy),
      lastI_(nx - 1),
      lastJ_(ny - 1),
      nodesPerTime_(static_cast<std::ptrdiff_t>(nx) * ny),
      projection_(projection),
      uv_(2 * static_cast<size_t>(nx) * ny * nt, 0.0f),
      water_(static_cast<size_t>(nx) * ny, 1),
      times_(nt, 0.0) {
  if (nx < 2 || ny < 2 || nt < 1 || !(dx > 0) || !(dy > 0))
    throw std::invalid_argument(
        "FlowField needs at least 2x2 nodes, one time and positive spacing");
  for (int t = 0; t < nt; ++t) times_[t] = t * 3600.0;
}

Vec2 FlowField::velocityAtElapsed(double x, double y, double elapsed) const {
  if (nt_ == 1) return velocity(x, y, 0);
  const double t = times_.front() + elapsed;
  if (t <= times_.front()) return velocity(x, y, 0);
  if (t >= times_.back()) return velocity(x, y, nt_ - 1);
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const int k = static_cast<int>(it - times_.begin()) - 1;
  const double w = (t - times_[k]) / (times_[k + 1] - times_[k]);
  const Vec2 a = velocity(x, y, k);
  const Vec2 b = velocity(x, y, k + 1);
  return {a.x + w * (b.x - a.x), a.y + w * (b.y - a.y)};
}

double FlowField::maxSpeed() const {
  double best = 0.0;
  for (int t = 0; t < nt_; ++t)
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i)
        if (waterNode(j, i))
          best = std::max(best, std::hypot(double(u(t, j, i)), double(v(t, j, i))));
  return best;
}

double FlowField::landFraction() const {
  const auto land = std::count(water_.begin(), water_.end(), std::uint8_t{0});
  return water_.empty() ? 0.0 : static_cast<double>(land) / static_cast<double>(water_.size());
}

}  // namespace oceanrl
