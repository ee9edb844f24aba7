// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <memory>

#include "ocean/FlowField.h"
#include "sim/Settings.h"

namespace oceanrl::testing {

// A field of nx x ny nodes, spacing `spacing` metres, centred on (lon0, lat0), with the
// current given by a function of (x, y, time index). All water unless `land` says not.
inline std::shared_ptr<FlowField> makeField(
    int nx, int ny, double spacing, int nt,
    const std::function<Vec2(double x, double y, int t)>& current,
    const std::function<bool(double x, double y)>& land = {}, double lon0 = -118.0,
    double lat0 = 33.5) {
  const double x0 = -0.5 * (nx - 1) * spacing, y0 = -0.5 * (ny - 1) * spacing;
  auto f = std::make_shared<FlowField>(nx, ny, nt, x0, y0, spacing, spacing,
                                       LocalProjection(lon0, lat0));
  for (int t = 0; t < nt; ++t)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double x = x0 + i * spacing, y = y0 + j * spacing;
        const bool isLand = land && land(x, y);
        const Vec2 c = isLand ? Vec2{0, 0} : current(x, y, t);
        f->u(t, j, i) = static_cast<float>(c.x);
        f->v(t, j, i) = static_cast<float>(c.y);
        if (t == 0) f->setWaterNode(j, i, !isLand);
      }
  return f;
}

inline Vec2 stillWater(double, double, int) { return {0.0, 0.0}; }

// Still water over 20 x 16.65 km in cells of 92 x 111 m (217 x 151 nodes) with a land wall
// one cell thick along x = 0 (the nodes i = 108), from the south edge up to y = wallTop:
// thinner than a 300 m step, so a step can jump it unless its whole chord is tested.
inline std::shared_ptr<FlowField> oneCellWall(double wallTop = 4000.0) {
  const int nx = 217, ny = 151;
  const double dx = 92.0, dy = 111.0;
  auto f = std::make_shared<FlowField>(nx, ny, 1, -0.5 * (nx - 1) * dx, -0.5 * (ny - 1) * dy, dx,
                                       dy, LocalProjection(-118.0, 33.5));
  for (int j = 0; j < ny; ++j)
    if (f->y0() + j * dy <= wallTop) f->setWaterNode(j, nx / 2, false);
  return f;
}

// A current uniform in space that changes linearly in time, c(t) = c0 + rate * t (t in s
// since the first model time), on n x n nodes over a square of side `extent` metres and
// nt hourly model times: linear interpolation between the hours reproduces it exactly
// (up to float storage) until the last hour, after which it is held.
inline std::shared_ptr<FlowField> linearInTime(Vec2 c0, Vec2 rate, int nt, double extent = 40000.0,
                                               int n = 21) {
  return makeField(n, n, extent / (n - 1), nt, [&](double, double, int t) {
    return Vec2{c0.x + rate.x * 3600.0 * t, c0.y + rate.y * 3600.0 * t};
  });
}

// Default settings with the mission's start and goal given in the field's metres. The
// obstacles are the field's land alone: a made-up field has no real coast, and the
// clearance is tested on its own (test_coast_obstacles.cpp).
inline RunSettings missionOnField(const FlowField& f, Vec2 start, Vec2 goal) {
  RunSettings s;
  s.environment.coast = "none";
  s.environment.clearanceMetres = 0.0;
  s.mission.start = f.projection().toLonLat(start);
  s.mission.goal = f.projection().toLonLat(goal);
  return s;
}

}  // namespace oceanrl::testing
