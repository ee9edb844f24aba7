// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/Resample.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ocean/OceanReader.h"

namespace oceanrl {
namespace {

constexpr int kMaxNodesPerAxis = 400;

double wrapDegrees(double d) {
  while (d > 180.0) d -= 360.0;
  while (d < -180.0) d += 360.0;
  return d;
}

struct Bounds {
  double lonMin = std::numeric_limits<double>::infinity(), lonMax = -lonMin;
  double latMin = lonMin, latMax = -lonMin;
};

Bounds boundsOf(const NativeSlice& s) {
  Bounds b;
  for (size_t k = 0; k < s.lon.size(); ++k) {
    if (!std::isfinite(s.lon[k]) || !std::isfinite(s.lat[k])) continue;
    b.lonMin = std::min(b.lonMin, s.lon[k]);
    b.lonMax = std::max(b.lonMax, s.lon[k]);
    b.latMin = std::min(b.latMin, s.lat[k]);
    b.latMax = std::max(b.latMax, s.lat[k]);
  }
  if (!std::isfinite(b.lonMin)) throw DataError("no valid longitude/latitude points");
  return b;
}

void checkSlice(const NativeSlice& s) {
  const size_t n = static_cast<size_t>(s.nx) * s.ny;
  if (s.nx < 2 || s.ny < 2) throw DataError("horizontal grid smaller than 2x2 points");
  if (s.lon.size() != n || s.lat.size() != n || s.east.empty() || s.east.size() != s.north.size() ||
      s.east.size() != s.times.size() || (!s.land.empty() && s.land.size() != n))
    throw std::logic_error("inconsistent NativeSlice");
}

bool evenlySpaced(const std::vector<double>& axis) {
  const size_t n = axis.size();
  const double step = (axis.back() - axis.front()) / static_cast<double>(n - 1);
  if (!(std::fabs(step) > 0)) return false;
  for (size_t k = 0; k < n; ++k)
    if (!(std::fabs(axis[k] - (axis.front() + step * static_cast<double>(k))) <
          0.05 * std::fabs(step)))
      return false;
  return true;
}

void setOriginTimes(FlowField& field, const NativeSlice& s) { field.setTimes(s.times); }

}  // namespace

bool isRegularLonLatGrid(const std::vector<double>& lon, const std::vector<double>& lat, int nx,
                         int ny) {
  if (nx < 2 || ny < 2) return false;
  std::vector<double> lonAxis(nx), latAxis(ny);
  for (int i = 0; i < nx; ++i) lonAxis[i] = lon[i];
  for (int j = 0; j < ny; ++j) latAxis[j] = lat[static_cast<size_t>(j) * nx];
  const double lonTol = 1e-3 * std::fabs(lonAxis.back() - lonAxis.front()) / (nx - 1);
  const double latTol = 1e-3 * std::fabs(latAxis.back() - latAxis.front()) / (ny - 1);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const size_t k = static_cast<size_t>(j) * nx + i;
      if (!(std::fabs(lon[k] - lonAxis[i]) <= lonTol) ||
          !(std::fabs(lat[k] - latAxis[j]) <= latTol))
        return false;
    }
  return evenlySpaced(lonAxis) && evenlySpaced(latAxis);
}

FlowField buildFlowField(const NativeSlice& s, GridMapping* mapping) {
  checkSlice(s);
  if (!isRegularLonLatGrid(s.lon, s.lat, s.nx, s.ny)) return resampleCurvilinear(s, mapping);

  const Bounds b = boundsOf(s);
  const LocalProjection projection(0.5 * (b.lonMin + b.lonMax), 0.5 * (b.latMin + b.latMax));
  const bool flipI = s.lon[s.nx - 1] < s.lon[0];
  const bool flipJ = s.lat[static_cast<size_t>(s.ny - 1) * s.nx] < s.lat[0];
  const double dLon = (b.lonMax - b.lonMin) / (s.nx - 1);
  const double dLat = (b.latMax - b.latMin) / (s.ny - 1);
  const Vec2 corner = projection.toXY({b.lonMin, b.latMin});
  const int nt = static_cast<int>(s.times.size());
  FlowField field(s.nx, s.ny, nt, corner.x, corner.y, dLon * projection.metresPerDegLon(),
                  dLat * projection.metresPerDegLat(), projection);
  for (int j = 0; j < s.ny; ++j)
    for (int i = 0; i < s.nx; ++i) {
      const int si = flipI ? s.nx - 1 - i : i;
      const int sj = flipJ ? s.ny - 1 - j : j;
      const size_t k = static_cast<size_t>(sj) * s.nx + si;
      bool water = true;
      for (int t = 0; t < nt; ++t)
        if (!std::isfinite(s.east[t][k]) || !std::isfinite(s.north[t][k])) water = false;
      field.setWaterNode(j, i, water);
      field.setNoDataNode(j, i, !water && !s.land.empty() && !s.land[k]);
      for (int t = 0; t < nt && water; ++t) {
        field.u(t, j, i) = static_cast<float>(s.east[t][k]);
        field.v(t, j, i) = static_cast<float>(s.north[t][k]);
      }
    }
  setOriginTimes(field, s);
  if (mapping) {
    mapping->resampled = false;
    mapping->spacingMetres = std::min(field.dx(), field.dy());
    mapping->description = "regular lon/lat grid used directly (no interpolation)";
  }
  return field;
}

FlowField resampleCurvilinear(const NativeSlice& s, GridMapping* mapping) {
  checkSlice(s);
  const Bounds b = boundsOf(s);
  const LocalProjection projection(0.5 * (b.lonMin + b.lonMax), 0.5 * (b.latMin + b.latMax));
  const size_t n = static_cast<size_t>(s.nx) * s.ny;
  std::vector<Vec2> xy(n, {std::nan(""), std::nan("")});
  for (size_t k = 0; k < n; ++k)
    if (std::isfinite(s.lon[k]) && std::isfinite(s.lat[k]))
      xy[k] = projection.toXY({s.lon[k], s.lat[k]});

  // Native spacing: median distance between neighbours along both grid directions.
  std::vector<double> gaps;
  for (int j = 0; j < s.ny; ++j)
    for (int i = 0; i < s.nx; ++i) {
      const size_t k = static_cast<size_t>(j) * s.nx + i;
      if (i + 1 < s.nx) gaps.push_back(std::hypot(xy[k + 1].x - xy[k].x, xy[k + 1].y - xy[k].y));
      if (j + 1 < s.ny)
        gaps.push_back(std::hypot(xy[k + s.nx].x - xy[k].x, xy[k + s.nx].y - xy[k].y));
    }
  gaps.erase(std::remove_if(gaps.begin(), gaps.end(), [](double g) { return !(g > 0); }),
             gaps.end());
  if (gaps.empty()) throw DataError("longitude/latitude points do not span an area");
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  double spacing = gaps[gaps.size() / 2];

  double xMin = std::numeric_limits<double>::infinity(), xMax = -xMin, yMin = xMin, yMax = -xMin;
  for (const Vec2& p : xy)
    if (std::isfinite(p.x)) {
      xMin = std::min(xMin, p.x);
      xMax = std::max(xMax, p.x);
      yMin = std::min(yMin, p.y);
      yMax = std::max(yMax, p.y);
    }
  spacing = std::max(
      {spacing, (xMax - xMin) / (kMaxNodesPerAxis - 1), (yMax - yMin) / (kMaxNodesPerAxis - 1)});
  const int nx = std::max(2, static_cast<int>(std::floor((xMax - xMin) / spacing)) + 1);
  const int ny = std::max(2, static_cast<int>(std::floor((yMax - yMin) / spacing)) + 1);
  // Centre the node lattice in the bounding box so both edges lose the same sliver.
  const double x0 = xMin + 0.5 * ((xMax - xMin) - (nx - 1) * spacing);
  const double y0 = yMin + 0.5 * ((yMax - yMin) - (ny - 1) * spacing);

  // For every target node: containing quad (its lower-left source index) and (s, t) in it.
  struct Weight {
    long quad = -1;
    double s = 0, t = 0;
  };
  std::vector<Weight> weights(static_cast<size_t>(nx) * ny);
  for (int j = 0; j + 1 < s.ny; ++j)
    for (int i = 0; i + 1 < s.nx; ++i) {
      const size_t k00 = static_cast<size_t>(j) * s.nx + i;
      const Vec2 p00 = xy[k00], p10 = xy[k00 + 1], p01 = xy[k00 + s.nx], p11 = xy[k00 + s.nx + 1];
      if (!std::isfinite(p00.x) || !std::isfinite(p10.x) || !std::isfinite(p01.x) ||
          !std::isfinite(p11.x))
        continue;
      const double qxMin = std::min({p00.x, p10.x, p01.x, p11.x});
      const double qxMax = std::max({p00.x, p10.x, p01.x, p11.x});
      const double qyMin = std::min({p00.y, p10.y, p01.y, p11.y});
      const double qyMax = std::max({p00.y, p10.y, p01.y, p11.y});
      const int iLo = std::max(0, static_cast<int>(std::ceil((qxMin - x0) / spacing)));
      const int iHi = std::min(nx - 1, static_cast<int>(std::floor((qxMax - x0) / spacing)));
      const int jLo = std::max(0, static_cast<int>(std::ceil((qyMin - y0) / spacing)));
      const int jHi = std::min(ny - 1, static_cast<int>(std::floor((qyMax - y0) / spacing)));
      // P(s,t) = a + b s + c t + d s t
      const Vec2 bb{p10.x - p00.x, p10.y - p00.y}, cc{p01.x - p00.x, p01.y - p00.y};
      const Vec2 dd{p00.x - p10.x - p01.x + p11.x, p00.y - p10.y - p01.y + p11.y};
      for (int tj = jLo; tj <= jHi; ++tj)
        for (int ti = iLo; ti <= iHi; ++ti) {
          Weight& w = weights[static_cast<size_t>(tj) * nx + ti];
          if (w.quad >= 0) continue;
          const double X = x0 + ti * spacing, Y = y0 + tj * spacing;
          double ss = 0.5, tt = 0.5;
          bool converged = false;
          for (int it = 0; it < 30; ++it) {
            const double fx = p00.x + bb.x * ss + cc.x * tt + dd.x * ss * tt - X;
            const double fy = p00.y + bb.y * ss + cc.y * tt + dd.y * ss * tt - Y;
            const double j11 = bb.x + dd.x * tt, j12 = cc.x + dd.x * ss;
            const double j21 = bb.y + dd.y * tt, j22 = cc.y + dd.y * ss;
            const double det = j11 * j22 - j12 * j21;
            if (std::fabs(det) < 1e-12) break;
            const double ds = (fx * j22 - fy * j12) / det;
            const double dt = (fy * j11 - fx * j21) / det;
            ss -= ds;
            tt -= dt;
            if (std::fabs(ds) + std::fabs(dt) < 1e-12) {
              converged = true;
              break;
            }
          }
          constexpr double kEdge = 1e-9;
          if (converged && ss >= -kEdge && ss <= 1 + kEdge && tt >= -kEdge && tt <= 1 + kEdge)
            w = {static_cast<long>(k00), std::clamp(ss, 0.0, 1.0), std::clamp(tt, 0.0, 1.0)};
        }
    }

  const int nt = static_cast<int>(s.times.size());
  FlowField field(nx, ny, nt, x0, y0, spacing, spacing, projection);
  for (int tj = 0; tj < ny; ++tj)
    for (int ti = 0; ti < nx; ++ti) {
      const Weight& w = weights[static_cast<size_t>(tj) * nx + ti];
      bool water = w.quad >= 0;
      const size_t corners[4] = {static_cast<size_t>(w.quad), static_cast<size_t>(w.quad) + 1,
                                 static_cast<size_t>(w.quad) + s.nx,
                                 static_cast<size_t>(w.quad) + s.nx + 1};
      const double cw[4] = {(1 - w.s) * (1 - w.t), w.s * (1 - w.t), (1 - w.s) * w.t, w.s * w.t};
      for (int t = 0; t < nt && water; ++t)
        for (size_t c : corners)
          if (!std::isfinite(s.east[t][c]) || !std::isfinite(s.north[t][c])) water = false;
      field.setWaterNode(tj, ti, water);
      if (!water && !s.land.empty()) {
        // Outside every quad, or a quad none of whose corners the file calls land: no data.
        bool land = false;
        if (w.quad >= 0)
          for (size_t c : corners) land = land || s.land[c];
        field.setNoDataNode(tj, ti, !land);
      }
      if (!water) continue;
      for (int t = 0; t < nt; ++t) {
        double e = 0, nn = 0;
        for (int c = 0; c < 4; ++c) {
          e += cw[c] * s.east[t][corners[c]];
          nn += cw[c] * s.north[t][corners[c]];
        }
        field.u(t, tj, ti) = static_cast<float>(e);
        field.v(t, tj, ti) = static_cast<float>(nn);
      }
    }
  setOriginTimes(field, s);
  if (mapping) {
    mapping->resampled = true;
    mapping->spacingMetres = spacing;
    char text[160];
    std::snprintf(text, sizeof text,
                  "curvilinear grid resampled bilinearly to a regular %dx%d grid, %.0f m spacing",
                  nx, ny, spacing);
    mapping->description = text;
  }
  return field;
}

std::vector<double> gridAngleFromLonLat(const std::vector<double>& lon,
                                        const std::vector<double>& lat, int nx, int ny) {
  std::vector<double> angle(static_cast<size_t>(nx) * ny, std::nan(""));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int iA = std::max(0, i - 1), iB = std::min(nx - 1, i + 1);
      const size_t a = static_cast<size_t>(j) * nx + iA, b = static_cast<size_t>(j) * nx + iB;
      const size_t k = static_cast<size_t>(j) * nx + i;
      const double east = wrapDegrees(lon[b] - lon[a]) * std::cos(lat[k] * kDegToRad);
      const double north = lat[b] - lat[a];
      if (std::isfinite(east) && std::isfinite(north) && (east != 0 || north != 0))
        angle[k] = std::atan2(north, east);
    }
  return angle;
}

void rotateToEastNorth(std::vector<double>& u, std::vector<double>& v,
                       const std::vector<double>& angle) {
  for (size_t k = 0; k < u.size(); ++k) {
    const double c = std::cos(angle[k]), sn = std::sin(angle[k]);
    const double e = u[k] * c - v[k] * sn;
    const double n = u[k] * sn + v[k] * c;
    u[k] = e;
    v[k] = n;
  }
}

}  // namespace oceanrl
