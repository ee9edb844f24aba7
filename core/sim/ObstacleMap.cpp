// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/ObstacleMap.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <sstream>

#include "Errors.h"
#include "sim/RecentCache.h"

namespace oceanrl {
namespace {

constexpr double kSqrt2 = 1.4142135623730951;
// Cells of the raster at most (memory: a byte and a float each).
constexpr double kMaxCells = 16e6;
// A block is at least this wide, so that a decision step's chord (300 m at 1 m/s and
// dt = 300 s, plus the current) fits in one: open-water steps take the block test alone.
constexpr double kMinBlockMetres = 1000.0;

// Squared Euclidean distance transform along one line (Felzenszwalb and Huttenlocher):
// d[q] = min_p (q - p)^2 + f[p].
void distanceLine(const double* f, int n, double* d, std::vector<int>& v, std::vector<double>& z) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (!(f[q] < kInf)) continue;
    double s = 0.0;
    while (k >= 0) {
      const int p = v[k];
      s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -kInf : s;
    z[k + 1] = kInf;
  }
  if (k < 0) {
    std::fill(d, d + n, kInf);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double e = q - v[j];
    d[q] = e * e + f[v[j]];
  }
}

// Distance in cells from every cell centre to the nearest centre of a cell in `hard`.
std::vector<float> distanceToHard(const RasterGrid& g, const std::vector<std::uint8_t>& hard) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int n = std::max(g.nx, g.ny);
  std::vector<double> f(n), d(n), z(n + 1), column(g.size());
  std::vector<int> v(n);
  for (int i = 0; i < g.nx; ++i) {
    for (int j = 0; j < g.ny; ++j) f[j] = hard[static_cast<size_t>(j) * g.nx + i] ? 0.0 : kInf;
    distanceLine(f.data(), g.ny, d.data(), v, z);
    for (int j = 0; j < g.ny; ++j) column[static_cast<size_t>(j) * g.nx + i] = d[j];
  }
  std::vector<float> out(g.size());
  for (int j = 0; j < g.ny; ++j) {
    distanceLine(&column[static_cast<size_t>(j) * g.nx], g.nx, d.data(), v, z);
    for (int i = 0; i < g.nx; ++i)
      out[static_cast<size_t>(j) * g.nx + i] = static_cast<float>(std::sqrt(d[i]));
  }
  return out;
}

std::string resolutionName(char r) {
  switch (r) {
    case 'f':
      return "full";
    case 'h':
      return "high";
    case 'i':
      return "intermediate";
    case 'l':
      return "low";
    case 'c':
      return "crude";
    default:
      return "unknown";
  }
}

}  // namespace

const char* toString(ObstacleKind k) {
  switch (k) {
    case ObstacleKind::Clear:
      return "clear";
    case ObstacleKind::Model:
      return "the model's land or no data";
    case ObstacleKind::Coast:
      return "land by the GSHHG shoreline";
    case ObstacleKind::Clearance:
      return "within the clearance";
    case ObstacleKind::NoGo:
      return "inside a no-go area";
    case ObstacleKind::Shallow:
      return "in water too shallow for the vehicle";
  }
  return "?";
}

ObstacleMap::ObstacleMap(const FlowField& field, const EnvironmentSettings& settings)
    : field_(&field),
      xMin_(field.xMin()),
      xMax_(field.xMax()),
      yMin_(field.yMin()),
      yMax_(field.yMax()),
      clearance_(settings.clearanceMetres) {
  bool coastOn = false;
  char resolution = 0;
  if (!parseCoast(settings.coast, &coastOn, &resolution))
    throw SettingsError("coast must be none, gshhg or gshhg:R with R one of f, h, i, l, c (got '" +
                        settings.coast + "')");
  if (!(clearance_ >= 0.0) || !std::isfinite(clearance_))
    throw SettingsError("clearance must be a distance >= 0 m");

  const double lx = xMax_ - xMin_, ly = yMax_ - yMin_;
  double cell = clearance_ > 0.0 ? clearance_ / 6.0 : std::min(field.dx(), field.dy()) / 4.0;
  cell = std::max({cell, 5.0, std::sqrt(lx * ly / kMaxCells)});
  grid_.x0 = xMin_;
  grid_.y0 = yMin_;
  grid_.cell = cell;
  grid_.nx = static_cast<int>(std::floor(lx / cell)) + 1;
  grid_.ny = static_cast<int>(std::floor(ly / cell)) + 1;
  invCell_ = 1.0 / cell;
  kind_.assign(grid_.size(), 0);

  // The model's land and no data: its cells are squares centred on the nodes.
  for (int j = 0; j < field.ny(); ++j)
    for (int i = 0; i < field.nx(); ++i) {
      if (field.waterNode(j, i)) continue;
      const double cx = field.x0() + i * field.dx(), cy = field.y0() + j * field.dy();
      // The raster cells that overlap the node's cell (more than along an edge).
      const int a0 =
          std::max(0, static_cast<int>(std::floor((cx - 0.5 * field.dx() - grid_.x0) * invCell_)));
      const int a1 =
          std::min(grid_.nx - 1,
                   static_cast<int>(std::ceil((cx + 0.5 * field.dx() - grid_.x0) * invCell_)) - 1);
      const int b0 =
          std::max(0, static_cast<int>(std::floor((cy - 0.5 * field.dy() - grid_.y0) * invCell_)));
      const int b1 =
          std::min(grid_.ny - 1,
                   static_cast<int>(std::ceil((cy + 0.5 * field.dy() - grid_.y0) * invCell_)) - 1);
      for (int b = b0; b <= b1; ++b)
        for (int a = a0; a <= a1; ++a)
          kind_[static_cast<size_t>(b) * grid_.nx + a] =
              static_cast<std::uint8_t>(ObstacleKind::Model);
    }

  // The real shoreline.
  if (coastOn) {
    coastFile_ = findGshhgLandFile(cell, resolution);
    if (coastFile_.empty() && resolution != 0)
      throw SettingsError("coast gshhg:" + std::string(1, resolution) + ": the GSHHG " +
                          resolutionName(resolution) + " resolution (binned_GSHHS_" +
                          std::string(1, resolution) +
                          ".nc) is not installed; install gmt-gshhg-full/high/low, set "
                          "OCEANRL_GSHHG_DIR, or use --coast gshhg or none");
    if (!coastFile_.empty()) {
      const std::string stem = std::filesystem::path(coastFile_).stem().string();
      coastResolution_ = stem.empty() ? 0 : stem.back();
      std::vector<std::uint8_t> land;
      rasterizeGshhgLand(coastFile_, field.projection(), grid_, &land);
      for (size_t k = 0; k < land.size(); ++k)
        if (land[k] && kind_[k] == 0) {
          kind_[k] = static_cast<std::uint8_t>(ObstacleKind::Coast);
          ++coastCells_;
        }
    }
  }
  // The no-go polygons: a cell is blocked when its centre is inside one (even-odd over its
  // rings, so holes stay open) or when a ring's edge passes through it.
  noGo_ = readNoGoFiles(settings.noGo);
  for (const NoGoArea& area : noGo_) {
    auto& rings = noGoXY_.emplace_back();
    for (const auto& ring : area.rings) {
      auto& xy = rings.emplace_back();
      for (const LonLat& p : ring) xy.push_back(field.projection().toXY(p));
    }
    rasterizePolygon(rings);
  }
  // Water too shallow: a cell whose centre is shallower than the vehicle's depth plus the
  // bottom clearance by the bathymetry (bilinear; where it has no value, nothing).
  if (!settings.bathymetry.empty()) {
    if (!(settings.bottomClearanceMetres >= 0.0) || !std::isfinite(settings.bottomClearanceMetres))
      throw SettingsError("bottom clearance must be a depth >= 0 m");
    bathymetry_ = std::make_shared<const Bathymetry>(readBathymetry(settings.bathymetry));
    const FieldOrigin& o = field.origin();
    shallowLimit_ = (o.surface ? 0.0 : o.depthMetres) + settings.bottomClearanceMetres;
    for (int j = 0; j < grid_.ny; ++j)
      for (int i = 0; i < grid_.nx; ++i) {
        std::uint8_t& k = kind_[static_cast<size_t>(j) * grid_.nx + i];
        if (k != 0) continue;
        const double d = bathymetry_->depthAt(field.projection().toLonLat(
            {grid_.x0 + (i + 0.5) * grid_.cell, grid_.y0 + (j + 0.5) * grid_.cell}));
        if (d < shallowLimit_) {
          k = static_cast<std::uint8_t>(ObstacleKind::Shallow);
          ++shallowCells_;
        }
      }
  }
  exactModel_ = coastFile_.empty() && clearance_ == 0.0 && noGo_.empty() && !bathymetry_;

  // The clearance band around the hard obstacles.
  std::vector<std::uint8_t> hard(kind_.size());
  for (size_t k = 0; k < kind_.size(); ++k) hard[k] = kind_[k] != 0;
  distance_ = distanceToHard(grid_, hard);
  if (clearance_ > 0.0) {
    // A point of a cell and a point of a blocked cell are at least (centre distance -
    // diagonal) apart.
    const double within = clearance_ * invCell_ + kSqrt2;
    for (size_t k = 0; k < kind_.size(); ++k)
      if (kind_[k] == 0 && distance_[k] < within)
        kind_[k] = static_cast<std::uint8_t>(ObstacleKind::Clearance);
  }

  // Blocks for the open-water test.
  blockCells_ = std::max(1, static_cast<int>(std::ceil(kMinBlockMetres * invCell_)));
  invBlock_ = 1.0 / blockCells_;
  blocksX_ = (grid_.nx + blockCells_ - 1) / blockCells_;
  blocksY_ = (grid_.ny + blockCells_ - 1) / blockCells_;
  std::vector<std::uint8_t> blocked(static_cast<size_t>(blocksX_) * blocksY_, 0);
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 0; i < grid_.nx; ++i)
      if (kind_[static_cast<size_t>(j) * grid_.nx + i])
        blocked[static_cast<size_t>(j / blockCells_) * blocksX_ + i / blockCells_] = 1;
  blockClear_.assign(blocked.size(), 0);
  for (int bj = 0; bj < blocksY_; ++bj)
    for (int bi = 0; bi < blocksX_; ++bi) {
      bool clear = true;
      for (int dj = -1; dj <= 1 && clear; ++dj)
        for (int di = -1; di <= 1 && clear; ++di) {
          const int a = bi + di, b = bj + dj;
          if (a < 0 || b < 0 || a >= blocksX_ || b >= blocksY_) continue;  // outside: ends
          clear = !blocked[static_cast<size_t>(b) * blocksX_ + a];
        }
      blockClear_[static_cast<size_t>(bj) * blocksX_ + bi] = clear;
    }
}

void ObstacleMap::rasterizePolygon(const std::vector<std::vector<Vec2>>& rings) {
  auto mark = [&](long i, long j) {
    if (i < 0 || j < 0 || i >= grid_.nx || j >= grid_.ny) return;
    std::uint8_t& k = kind_[static_cast<size_t>(j) * grid_.nx + i];
    if (k == 0) {
      k = static_cast<std::uint8_t>(ObstacleKind::NoGo);
      ++noGoCells_;
    }
  };
  double yLo = std::numeric_limits<double>::infinity(), yHi = -yLo;
  for (const auto& ring : rings)
    for (const Vec2& p : ring) {
      yLo = std::min(yLo, p.y);
      yHi = std::max(yHi, p.y);
    }
  const long j0 = std::max(0L, static_cast<long>(std::floor((yLo - grid_.y0) * invCell_)));
  const long j1 =
      std::min(long(grid_.ny) - 1, static_cast<long>(std::floor((yHi - grid_.y0) * invCell_)));
  std::vector<double> crossings;
  for (long j = j0; j <= j1; ++j) {
    const double y = grid_.y0 + (j + 0.5) * grid_.cell;
    crossings.clear();
    for (const auto& ring : rings)
      for (size_t k = 0, n = ring.size(); k < n; ++k) {
        const Vec2 a = ring[k], b = ring[(k + 1) % n];
        if ((a.y > y) != (b.y > y))
          crossings.push_back(a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x));
      }
    std::sort(crossings.begin(), crossings.end());
    for (size_t k = 0; k + 1 < crossings.size(); k += 2) {
      // Cells whose centre lies between the two crossings.
      const long i0 = static_cast<long>(std::ceil((crossings[k] - grid_.x0) * invCell_ - 0.5));
      const long i1 = static_cast<long>(std::floor((crossings[k + 1] - grid_.x0) * invCell_ - 0.5));
      for (long i = std::max(0L, i0); i <= std::min(long(grid_.nx) - 1, i1); ++i) mark(i, j);
    }
  }
  // Every cell an edge passes through (sampled at a quarter cell, with the cells either side
  // of each sample on a diagonal step).
  for (const auto& ring : rings)
    for (size_t k = 0, n = ring.size(); k < n; ++k) {
      const Vec2 a = ring[k], b = ring[(k + 1) % n];
      const double length = std::hypot(b.x - a.x, b.y - a.y);
      const int steps = static_cast<int>(std::min(1e7, std::ceil(4.0 * length * invCell_))) + 1;
      long pi = -1, pj = -1;
      for (int s = 0; s <= steps; ++s) {
        const double t = double(s) / steps;
        const long i = static_cast<long>(std::floor((a.x + t * (b.x - a.x) - grid_.x0) * invCell_));
        const long j = static_cast<long>(std::floor((a.y + t * (b.y - a.y) - grid_.y0) * invCell_));
        mark(i, j);
        if (pi >= 0 && i != pi && j != pj) {
          mark(pi, j);
          mark(i, pj);
        }
        pi = i;
        pj = j;
      }
    }
}

const NoGoArea* ObstacleMap::noGoAreaNear(double x, double y) const {
  const NoGoArea* best = nullptr;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (size_t a = 0; a < noGoXY_.size(); ++a) {
    bool inside = false;
    double d = std::numeric_limits<double>::infinity();
    for (const auto& ring : noGoXY_[a])
      for (size_t k = 0, n = ring.size(); k < n; ++k) {
        const Vec2 p = ring[k], q = ring[(k + 1) % n];
        if ((p.y > y) != (q.y > y) && x < p.x + (y - p.y) / (q.y - p.y) * (q.x - p.x))
          inside = !inside;
        const double ex = q.x - p.x, ey = q.y - p.y, l2 = ex * ex + ey * ey;
        const double t =
            l2 > 0 ? std::clamp(((x - p.x) * ex + (y - p.y) * ey) / l2, 0.0, 1.0) : 0.0;
        d = std::min(d, std::hypot(x - p.x - t * ex, y - p.y - t * ey));
      }
    if (inside) return &noGo_[a];
    if (d < bestDistance) {
      bestDistance = d;
      best = &noGo_[a];
    }
  }
  return best;
}

long ObstacleMap::cellOf(double x, double y) const {
  if (!(x >= xMin_ && x <= xMax_ && y >= yMin_ && y <= yMax_)) return -1;
  const int i = std::min(grid_.nx - 1, static_cast<int>((x - grid_.x0) * invCell_));
  const int j = std::min(grid_.ny - 1, static_cast<int>((y - grid_.y0) * invCell_));
  return static_cast<long>(j) * grid_.nx + i;
}

ObstacleKind ObstacleMap::kindAt(double x, double y) const {
  if (exactModel_) return field_->isWater(x, y) ? ObstacleKind::Clear : ObstacleKind::Model;
  const long c = cellOf(x, y);
  return c < 0 ? ObstacleKind::Model : static_cast<ObstacleKind>(kind_[static_cast<size_t>(c)]);
}

bool ObstacleMap::isClear(LonLat p) const {
  const Vec2 xy = field_->projection().toXY(p);
  return isClear(xy.x, xy.y);
}

double ObstacleMap::clearanceAt(double x, double y) const {
  const long c = cellOf(x, y);
  if (c < 0) return 0.0;
  const double d = distance_[static_cast<size_t>(c)];
  if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
  return std::max(0.0, (d - 0.5) * grid_.cell);
}

ObstacleKind ObstacleMap::nearestHard(double x, double y, double radius, double* distance) const {
  const long c = cellOf(x, y);
  *distance = std::numeric_limits<double>::infinity();
  if (c < 0) return ObstacleKind::Clear;
  const int ci = static_cast<int>(c % grid_.nx), cj = static_cast<int>(c / grid_.nx);
  const int r = static_cast<int>(std::ceil(radius * invCell_)) + 2;
  ObstacleKind best = ObstacleKind::Clear;
  for (int j = std::max(0, cj - r); j <= std::min(grid_.ny - 1, cj + r); ++j)
    for (int i = std::max(0, ci - r); i <= std::min(grid_.nx - 1, ci + r); ++i) {
      const auto k = static_cast<ObstacleKind>(kind_[static_cast<size_t>(j) * grid_.nx + i]);
      if (k != ObstacleKind::Model && k != ObstacleKind::Coast && k != ObstacleKind::NoGo) continue;
      const double d = std::hypot(i - ci, j - cj) * grid_.cell;
      if (d < *distance) {
        *distance = d;
        best = k;
      }
    }
  return best;
}

bool ObstacleMap::connected(Vec2 a, Vec2 b) const {
  if (!isClear(a.x, a.y) || !isClear(b.x, b.y)) return false;
  if (exactModel_)
    return field_->connectedThroughWater(field_->projection().toLonLat(a),
                                         field_->projection().toLonLat(b));
  std::call_once(componentsOnce_, [this] {
    component_.assign(kind_.size(), -1);
    std::vector<long> stack;
    int next = 0;
    for (size_t seed = 0; seed < kind_.size(); ++seed) {
      if (kind_[seed] || component_[seed] >= 0) continue;
      component_[seed] = next;
      stack.push_back(static_cast<long>(seed));
      while (!stack.empty()) {
        const long c = stack.back();
        stack.pop_back();
        const long i = c % grid_.nx, j = c / grid_.nx;
        const long around[4] = {i > 0 ? c - 1 : -1, i + 1 < grid_.nx ? c + 1 : -1,
                                j > 0 ? c - grid_.nx : -1, j + 1 < grid_.ny ? c + grid_.nx : -1};
        for (long n : around) {
          if (n < 0 || kind_[static_cast<size_t>(n)] || component_[static_cast<size_t>(n)] >= 0)
            continue;
          component_[static_cast<size_t>(n)] = next;
          stack.push_back(n);
        }
      }
      ++next;
    }
  });
  return component_[static_cast<size_t>(cellOf(a.x, a.y))] ==
         component_[static_cast<size_t>(cellOf(b.x, b.y))];
}

double ObstacleMap::minClearance(const std::vector<Vec2>& path, Vec2* where) const {
  double best = std::numeric_limits<double>::infinity();
  auto visit = [&](Vec2 p) {
    const double c = clearanceAt(p.x, p.y);
    if (c < best) {
      best = c;
      if (where) *where = p;
    }
  };
  for (size_t k = 0; k < path.size(); ++k) {
    if (k == 0) {
      visit(path[0]);
      continue;
    }
    const Vec2 a = path[k - 1], b = path[k];
    const int n = std::max(
        1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / (0.5 * grid_.cell))));
    for (int s = 1; s <= n; ++s) {
      const double w = static_cast<double>(s) / n;
      visit({a.x + w * (b.x - a.x), a.y + w * (b.y - a.y)});
    }
  }
  return best;
}

bool ObstacleMap::walk(double fax, double fay, double fbx, double fby) const {
  const int nx = grid_.nx, ny = grid_.ny;
  int i = std::min(nx - 1, static_cast<int>(fax)), j = std::min(ny - 1, static_cast<int>(fay));
  const int ib = std::min(nx - 1, static_cast<int>(fbx)),
            jb = std::min(ny - 1, static_cast<int>(fby));
  const std::uint8_t* kind = kind_.data();
  if (kind[static_cast<size_t>(j) * nx + i] || kind[static_cast<size_t>(jb) * nx + ib])
    return false;
  const double ddx = fbx - fax, ddy = fby - fay;
  const int stepI = ddx > 0 ? 1 : -1, stepJ = ddy > 0 ? 1 : -1;
  constexpr double kFar = 1e300;
  const double tDeltaX = ddx != 0 ? 1.0 / std::fabs(ddx) : kFar;
  const double tDeltaY = ddy != 0 ? 1.0 / std::fabs(ddy) : kFar;
  double tMaxX = ddx != 0 ? (stepI > 0 ? i + 1 - fax : fax - i) * tDeltaX : kFar;
  double tMaxY = ddy != 0 ? (stepJ > 0 ? j + 1 - fay : fay - j) * tDeltaY : kFar;
  for (int n = std::abs(ib - i) + std::abs(jb - j); n > 1; --n) {
    if (j == jb || (i != ib && tMaxX < tMaxY)) {
      i += stepI;
      tMaxX += tDeltaX;
    } else {
      j += stepJ;
      tMaxY += tDeltaY;
    }
    if (kind[static_cast<size_t>(j) * nx + i]) return false;
  }
  return true;
}

std::string ObstacleMap::describe() const {
  std::ostringstream s;
  if (coastFile_.empty())
    s << "no coast";
  else
    s << "GSHHG " << resolutionName(coastResolution_) << " resolution ("
      << std::filesystem::path(coastFile_).filename().string() << ")";
  if (!noGo_.empty()) {
    std::string files;
    for (const NoGoArea& a : noGo_) {
      const std::string name = std::filesystem::path(a.file).filename().string();
      if (files.find(name) == std::string::npos) files += (files.empty() ? "" : ", ") + name;
    }
    s << ", " << noGo_.size() << (noGo_.size() == 1 ? " no-go area (" : " no-go areas (") << files
      << ")";
  }
  if (bathymetry_)
    s << ", water under " << shallowLimit_ << " m deep ("
      << std::filesystem::path(bathymetry_->file).filename().string() << ")";
  s << ", clearance " << clearance_ << " m";
  if (!exactModel_) s << ", cells of " << std::lround(grid_.cell) << " m";
  return s.str();
}

std::shared_ptr<const ObstacleMap> ObstacleMap::forMission(
    const std::shared_ptr<const FlowField>& field, const EnvironmentSettings& settings) {
  static RecentCache<FlowField, std::pair<std::string, double>, ObstacleMap> cache;
  // A no-go or bathymetry file is part of the key with its size and time, so an edited file
  // is read anew; so is the bottom clearance.
  std::string noGo = settings.noGo + "\n" + settings.bathymetry + "\n" +
                     std::to_string(settings.bottomClearanceMetres);
  std::vector<std::string> files = noGoFileList(settings.noGo);
  if (!settings.bathymetry.empty()) files.push_back(settings.bathymetry);
  for (const std::string& file : files) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(file, ec);
    const auto time = std::filesystem::last_write_time(file, ec).time_since_epoch().count();
    noGo += "|" + std::to_string(size) + ":" + std::to_string(time);
  }
  return cache.get(field, {settings.coast + "\n" + noGo, settings.clearanceMetres},
                   [&] { return std::make_shared<const ObstacleMap>(*field, settings); });
}

}  // namespace oceanrl
