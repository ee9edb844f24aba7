// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "ocean/Projection.h"

namespace oceanrl {

// Where a FlowField came from, in words a user recognises (shown by `oceanrl info`, the
// app's status bar and every run's config.json).
struct FieldOrigin {
  std::string path;       // file as given by the user
  std::string family;     // "ROMS native (C-grid)", "regular grid", ...
  std::string uVariable;  // e.g. "water_u", "u_sur", "u"
  std::string vVariable;
  std::string verticalLabel;  // "surface", "5 m", ...
  double depthMetres = 0.0;   // 0 for the surface
  bool surface = true;
};

// The one currents type the rest of the program sees: east/north velocity in m/s on a
// regular grid of a local tangent plane (metres, x east, y north), a water mask and the
// model times. Node (i, j) sits at (x0 + i*dx, y0 + j*dy). Storage is row-major
// [t][j][i] with u and v interleaved, so one bilinear lookup touches two cache lines.
//
// Water means "the model gives a current here at every time of the slice"; land, fill
// values, NaN gaps and points below the seabed are all not water. Land nodes hold 0 m/s.
// A node that is not water is land unless marked no data (setNoDataNode): the readers mark
// as no data what the file does not say is land (outside a rotated grid, gaps without a
// mask, points a mask calls water that hold no value); both are obstacles alike.
//
// Immutable after construction by a reader; safe to share between threads read-only.
class FlowField {
 public:
  FlowField() = default;
  FlowField(int nx, int ny, int nt, double x0, double y0, double dx, double dy,
            LocalProjection projection);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nt() const { return nt_; }
  double x0() const { return x0_; }
  double y0() const { return y0_; }
  double dx() const { return dx_; }
  double dy() const { return dy_; }
  double xMin() const { return x0_; }
  double yMin() const { return y0_; }
  double xMax() const { return x0_ + (nx_ - 1) * dx_; }
  double yMax() const { return y0_ + (ny_ - 1) * dy_; }
  const LocalProjection& projection() const { return projection_; }

  // Model times, seconds since 1970-01-01T00:00:00Z, strictly increasing, size nt().
  const std::vector<double>& times() const { return times_; }
  void setTimes(std::vector<double> t) { times_ = std::move(t); }
  // Index in the data file of the field's time 0 (a field read for hours 12..24 starts at
  // 12); settings and the command line speak of file indices.
  int firstTimeIndex() const { return firstTimeIndex_; }
  void setFirstTimeIndex(int index) { firstTimeIndex_ = index; }

  const FieldOrigin& origin() const { return origin_; }
  void setOrigin(FieldOrigin o) { origin_ = std::move(o); }

  // Raw access for readers and renderers.
  float& u(int t, int j, int i) { return uv_[index(t, j, i)]; }
  float& v(int t, int j, int i) { return uv_[index(t, j, i) + 1]; }
  float u(int t, int j, int i) const { return uv_[index(t, j, i)]; }
  float v(int t, int j, int i) const { return uv_[index(t, j, i) + 1]; }
  bool waterNode(int j, int i) const { return water_[static_cast<size_t>(j) * nx_ + i] != 0; }
  void setWaterNode(int j, int i, bool w) { water_[static_cast<size_t>(j) * nx_ + i] = w; }
  const float* uvData() const { return uv_.data(); }
  const std::uint8_t* waterData() const { return water_.data(); }

  // Inside the rectangle spanned by the nodes.
  bool inside(double x, double y) const {
    return x >= xMin() && x <= xMax() && y >= yMin() && y <= yMax();
  }
  // Water at (x, y): inside the region and the nearest node is water. Land is drawn and
  // treated as whole cells centred on the nodes.
  bool isWater(double x, double y) const {
    if (!inside(x, y)) return false;
    const int i = static_cast<int>((x - x0_) * invDx_ + 0.5);  // >= 0 inside: round half up
    const int j = static_cast<int>((y - y0_) * invDy_ + 0.5);
    return water_[static_cast<size_t>(j) * nx_ + i] != 0;
  }

  // The straight segment (ax, ay)-(bx, by) stays in water inside the region: both ends
  // inside, and every land cell of isWater() (whole cells centred on the nodes) that the
  // segment passes through is water. An exact grid traversal (2-D DDA) of the cells the
  // segment crosses, so a corner cannot be clipped unseen; a segment that only touches a
  // cell corner takes the cell on the y side. The one obstacle test of the program: the
  // environment's steps and the planner's edges both use it. Allocation-free.
  bool segmentIsClear(double ax, double ay, double bx, double by) const {
    // The region is convex. One branch for both ends (the tests are combined without
    // short-circuit jumps: the hot loop runs this once per step).
    const bool endsInside = (ax >= xMin()) & (ax <= xMax()) & (ay >= yMin()) & (ay <= yMax()) &
                            (bx >= xMin()) & (bx <= xMax()) & (by >= yMin()) & (by <= yMax());
    if (!endsInside) return false;
    // Cell coordinates: cell i spans [i, i + 1) here, as isWater() rounds.
    const double fax = (ax - x0_) * invDx_ + 0.5, fay = (ay - y0_) * invDy_ + 0.5;
    const double fbx = (bx - x0_) * invDx_ + 0.5, fby = (by - y0_) * invDy_ + 0.5;
    int i = static_cast<int>(fax), j = static_cast<int>(fay);  // >= 0 inside
    int ib = static_cast<int>(fbx), jb = static_cast<int>(fby);
    if (i > nx_ - 1) i = nx_ - 1;
    if (j > ny_ - 1) j = ny_ - 1;
    if (ib > nx_ - 1) ib = nx_ - 1;
    if (jb > ny_ - 1) jb = ny_ - 1;
    const std::uint8_t* water = water_.data();
    const bool endsWet = (water[static_cast<size_t>(j) * nx_ + i] != 0) &
                         (water[static_cast<size_t>(jb) * nx_ + ib] != 0);
    // Within one cell or into a side neighbour (most steps): the two end cells decide.
    const int moves = std::abs(ib - i) + std::abs(jb - j);
    if (moves <= 1) return endsWet;
    if (!endsWet) return false;
    const double ddx = fbx - fax, ddy = fby - fay;
    const int stepI = ddx > 0 ? 1 : -1, stepJ = ddy > 0 ? 1 : -1;
    constexpr double kFar = 1e300;
    const double tDeltaX = ddx != 0 ? 1.0 / std::fabs(ddx) : kFar;
    const double tDeltaY = ddy != 0 ? 1.0 / std::fabs(ddy) : kFar;
    double tMaxX = ddx != 0 ? (stepI > 0 ? i + 1 - fax : fax - i) * tDeltaX : kFar;
    double tMaxY = ddy != 0 ? (stepJ > 0 ? j + 1 - fay : fay - j) * tDeltaY : kFar;
    // Exactly |ib - i| + |jb - j| cell moves end in the end cell; rounding can only choose
    // the order of moves, never overshoot.
    for (int n = moves; n > 1; --n) {
      if (j == jb || (i != ib && tMaxX < tMaxY)) {
        i += stepI;
        tMaxX += tDeltaX;
      } else {
        j += stepJ;
        tMaxY += tDeltaY;
      }
      if (!water[static_cast<size_t>(j) * nx_ + i]) return false;
    }
    return true;  // the last move lands on the end cell, checked above
  }

  // Bilinear east/north current at (x, y) for model time index t; outside the region the
  // nearest edge value is used (callers treat outside as an obstacle anyway).
  Vec2 velocity(double x, double y, int t) const { return velocityIn(timeSlice(t), x, y); }
  // The nodes of model time index t, for velocityIn(): a loop at one hour takes it once.
  const float* timeSlice(int t) const {
    return uv_.data() + 2 * static_cast<std::ptrdiff_t>(t) * nodesPerTime_;
  }
  // velocity(x, y, t) with slice = timeSlice(t): the same arithmetic.
  Vec2 velocityIn(const float* slice, double x, double y) const {
    CellHint cell;
    return velocityAtGrid(slice, gridX(x), gridY(y), &cell);
  }

  // Grid units: node (i, j) sits at (i, j). The hot loop integrates in them, so a lookup
  // needs no conversion from metres.
  double gridX(double x) const { return (x - x0_) * invDx_; }
  double gridY(double y) const { return (y - y0_) * invDy_; }
  double gridPerMetreX() const { return invDx_; }
  double gridPerMetreY() const { return invDy_; }

  // The grid cell of the last lookup, kept by a caller between lookups (one per thread).
  // Starts empty; any hint gives the same numbers, it only saves finding the cell.
  struct CellHint {
    double fi = std::numeric_limits<double>::quiet_NaN();  // lower-left node, grid units
    double fj = std::numeric_limits<double>::quiet_NaN();
    std::ptrdiff_t offset = 0;  // of the lower-left node's u in a time slice
  };
  // The bilinear current at grid point (gx, gy) of `slice` (clamped to the nodes). While
  // the point stays in the cell of `cell` (most lookups of a step of a few hundred metres
  // on a grid of kilometres) it skips the clamping and the float-to-int round trip that
  // find a cell: they would lie on the chain of dependent lookups of an RK4 step. In the
  // cell, gx - i is exact and equals what the search computes, so both ways give the same
  // tx, ty and the same numbers.
  Vec2 velocityAtGrid(const float* slice, double gx, double gy, CellHint* cell) const {
    const double sx = gx - cell->fi, sy = gy - cell->fj;
    if ((sx >= 0.0) & (sx < 1.0) & (sy >= 0.0) & (sy < 1.0)) [[likely]]
      return blend(slice + cell->offset, sx, sy);
    gx = gx < 0.0 ? 0.0 : (gx > lastI_ ? lastI_ : gx);
    gy = gy < 0.0 ? 0.0 : (gy > lastJ_ ? lastJ_ : gy);
    int i = static_cast<int>(gx);
    int j = static_cast<int>(gy);
    if (i > nx_ - 2) i = nx_ - 2;
    if (j > ny_ - 2) j = ny_ - 2;
    cell->fi = i;
    cell->fj = j;
    cell->offset = 2 * (static_cast<std::ptrdiff_t>(j) * nx_ + i);
    return blend(slice + cell->offset, gx - i, gy - j);
  }

  // Current at a continuous time in seconds since the first model time, linear between
  // model times; before the first and after the last time the end values are held.
  Vec2 velocityAtElapsed(double x, double y, double elapsed) const {
    CellHint cell;
    return velocityAtElapsedGrid(gridX(x), gridY(y), elapsed, &cell);
  }
  // velocityAtElapsed at grid point (gx, gy), with a cell hint (velocityAtGrid).
  Vec2 velocityAtElapsedGrid(double gx, double gy, double elapsed, CellHint* cell) const;

  // Queries in lon/lat for choosing and checking missions (not for the hot loop).
  // Water at p, as isWater(x, y) in this field's plane.
  bool isWater(LonLat p) const {
    const Vec2 xy = projection_.toXY(p);
    return isWater(xy.x, xy.y);
  }
  // The water node nearest to p (in the plane), or nullopt when the field has no water.
  // With `connectedTo`, only nodes connected through water to the cell of that point count
  // (nullopt when that point is not in water).
  std::optional<LonLat> nearestWater(LonLat p,
                                     std::optional<LonLat> connectedTo = std::nullopt) const;
  // Both points are in water and a vehicle can pass from one to the other through water:
  // a flood fill over the water cells of isWater(), side to side (the cells a segment
  // crosses in segmentIsClear() always share a side).
  bool connectedThroughWater(LonLat a, LonLat b) const;

  // Largest current speed over water nodes and all times (m/s); 0 if no water.
  double maxSpeed() const;
  // Fraction of nodes that are not water.
  double landFraction() const;

  // What the file says of a node or a point: water, land (a mask, a declared fill value at
  // every hour, the seabed) or no data. Outside the region is no data.
  enum class NodeKind : std::uint8_t { Water, Land, NoData };
  NodeKind nodeKind(int j, int i) const {
    const size_t k = static_cast<size_t>(j) * nx_ + i;
    if (water_[k]) return NodeKind::Water;
    return !noData_.empty() && noData_[k] ? NodeKind::NoData : NodeKind::Land;
  }
  NodeKind kindAt(double x, double y) const {
    if (!inside(x, y)) return NodeKind::NoData;
    return nodeKind(static_cast<int>((y - y0_) * invDy_ + 0.5),
                    static_cast<int>((x - x0_) * invDx_ + 0.5));
  }
  void setNoDataNode(int j, int i, bool noData);

 private:
  // The cell of isWater() holding (x, y), as j * nx + i; -1 outside or on land.
  long waterCell(double x, double y) const;
  // 1 for every water cell connected side to side to water cell `seed`.
  std::vector<std::uint8_t> waterReachableFrom(long seed) const;
  // Bilinear in the cell whose lower-left node's u is at p, at (tx, ty) in [0, 1]: per
  // component a + b tx + c ty + d tx ty, as (a + c ty) + tx (b + d ty). The coefficients
  // come from the nodes alone, so two multiplies and adds follow tx and ty; at the nodes
  // it gives their values exactly.
  Vec2 blend(const float* p, double tx, double ty) const {
    const float* q = p + 2 * static_cast<std::ptrdiff_t>(nx_);
    const double au = p[0], bu = p[2] - au, cu = q[0] - au;
    const double du = (double(q[2]) - double(q[0])) - bu;
    const double av = p[1], bv = p[3] - av, cv = q[1] - av;
    const double dv = (double(q[3]) - double(q[1])) - bv;
    return {(au + cu * ty) + tx * (bu + du * ty), (av + cv * ty) + tx * (bv + dv * ty)};
  }
  size_t index(int t, int j, int i) const {
    return 2 * ((static_cast<size_t>(t) * ny_ + j) * nx_ + i);
  }

  int nx_ = 0, ny_ = 0, nt_ = 0;
  double x0_ = 0, y0_ = 0, dx_ = 1, dy_ = 1, invDx_ = 1, invDy_ = 1;
  double lastI_ = 0, lastJ_ = 0;     // nx - 1, ny - 1: the last node, in grid units
  std::ptrdiff_t nodesPerTime_ = 0;  // nx * ny
  LocalProjection projection_;
  std::vector<float> uv_;
  std::vector<std::uint8_t> water_;
  std::vector<std::uint8_t> noData_;  // empty: every node that is not water is land
  std::vector<double> times_;
  int firstTimeIndex_ = 0;
  FieldOrigin origin_;
};

}  // namespace oceanrl
