// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/FlowField.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

Vec2 FlowField::velocityAtElapsedGrid(double gx, double gy, double elapsed, CellHint* cell) const {
  const double t = times_.front() + elapsed;
  if (nt_ == 1 || t <= times_.front()) return velocityAtGrid(timeSlice(0), gx, gy, cell);
  if (t >= times_.back()) return velocityAtGrid(timeSlice(nt_ - 1), gx, gy, cell);
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const int k = static_cast<int>(it - times_.begin()) - 1;
  const double w = (t - times_[k]) / (times_[k + 1] - times_[k]);
  const Vec2 a = velocityAtGrid(timeSlice(k), gx, gy, cell);
  const Vec2 b = velocityAtGrid(timeSlice(k + 1), gx, gy, cell);  // the same cell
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

void FlowField::setNoDataNode(int j, int i, bool noData) {
  if (noData_.empty()) {
    if (!noData) return;
    noData_.assign(water_.size(), 0);
  }
  noData_[static_cast<size_t>(j) * nx_ + i] = noData;
}

long FlowField::waterCell(double x, double y) const {
  if (!isWater(x, y)) return -1;
  const long i = static_cast<long>((x - x0_) * invDx_ + 0.5);
  const long j = static_cast<long>((y - y0_) * invDy_ + 0.5);
  return j * nx_ + i;
}

std::vector<std::uint8_t> FlowField::waterReachableFrom(long seed) const {
  std::vector<std::uint8_t> seen(water_.size(), 0);
  if (seed < 0 || !water_[static_cast<size_t>(seed)]) return seen;
  std::vector<long> stack{seed};
  seen[static_cast<size_t>(seed)] = 1;
  while (!stack.empty()) {
    const long c = stack.back();
    stack.pop_back();
    const long i = c % nx_, j = c / nx_;
    const long next[4] = {i > 0 ? c - 1 : -1, i + 1 < nx_ ? c + 1 : -1, j > 0 ? c - nx_ : -1,
                          j + 1 < ny_ ? c + nx_ : -1};
    for (long n : next) {
      if (n < 0 || seen[static_cast<size_t>(n)] || !water_[static_cast<size_t>(n)]) continue;
      seen[static_cast<size_t>(n)] = 1;
      stack.push_back(n);
    }
  }
  return seen;
}

std::optional<LonLat> FlowField::nearestWater(LonLat p, std::optional<LonLat> connectedTo) const {
  std::vector<std::uint8_t> allowed;
  if (connectedTo) {
    const Vec2 from = projection_.toXY(*connectedTo);
    allowed = waterReachableFrom(waterCell(from.x, from.y));
  }
  const Vec2 target = projection_.toXY(p);
  double best = std::numeric_limits<double>::infinity();
  std::optional<Vec2> at;
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const size_t c = static_cast<size_t>(j) * nx_ + i;
      if (!water_[c] || (connectedTo && !allowed[c])) continue;
      const double x = x0_ + i * dx_, y = y0_ + j * dy_;
      const double d = std::hypot(x - target.x, y - target.y);
      if (d < best) {
        best = d;
        at = Vec2{x, y};
      }
    }
  if (!at) return std::nullopt;
  return projection_.toLonLat(*at);
}

bool FlowField::connectedThroughWater(LonLat a, LonLat b) const {
  const Vec2 pa = projection_.toXY(a), pb = projection_.toXY(b);
  const long ca = waterCell(pa.x, pa.y), cb = waterCell(pb.x, pb.y);
  if (ca < 0 || cb < 0) return false;
  return ca == cb || waterReachableFrom(ca)[static_cast<size_t>(cb)] != 0;
}

}  // namespace oceanrl
