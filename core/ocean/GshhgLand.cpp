// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/GshhgLand.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <utility>

#include "Errors.h"
#include "ocean/NcVariable.h"

namespace oceanrl {
namespace {

// A 1-D variable of the file, `count` values from `start`, as `T`.
template <class T>
std::vector<T> readSpan(const netCDF::NcFile& file, const std::string& path, const char* name,
                        size_t start, size_t count) {
  const auto var = variableNamed(file, name);
  if (!var) throw DataError(path + ": not a GSHHG binned file (no variable " + name + ")");
  const std::vector<size_t> sizes = dimensionSizes(*var);
  if (sizes.size() != 1 || start + count > sizes[0])
    throw DataError(path + ": GSHHG variable " + name + " is shorter than its indices say");
  std::vector<T> out(count);
  if (count == 0) return out;
  try {
    var->getVar({start}, {count}, out.data());
  } catch (const netCDF::exceptions::NcException&) {
    throw DataError(path + ": cannot read GSHHG variable " + name);
  }
  return out;
}

template <class T>
std::vector<T> readWhole(const netCDF::NcFile& file, const std::string& path, const char* name) {
  const auto var = variableNamed(file, name);
  if (!var) throw DataError(path + ": not a GSHHG binned file (no variable " + name + ")");
  const std::vector<size_t> sizes = dimensionSizes(*var);
  if (sizes.size() != 1) throw DataError(path + ": GSHHG variable " + name + " is not 1-D");
  return readSpan<T>(file, path, name, 0, sizes[0]);
}

int scalarOf(const netCDF::NcFile& file, const std::string& path, const char* name) {
  const std::vector<int> v = readWhole<int>(file, path, name);
  if (v.empty()) throw DataError(path + ": GSHHG variable " + name + " is empty");
  return v[0];
}

// One shoreline piece of a bin, in the plane.
struct Piece {
  std::vector<Vec2> points;
  int level = 1;
  int entry = 4, exit = 4;  // bin sides 0 south, 1 east, 2 north, 3 west; 4 none
};

// Marks every cell of `grid` that the segment a-b passes through (an exact traversal).
void markCells(const RasterGrid& g, Vec2 a, Vec2 b, std::vector<std::uint8_t>* land, long* n) {
  const double fax = (a.x - g.x0) / g.cell, fay = (a.y - g.y0) / g.cell;
  const double fbx = (b.x - g.x0) / g.cell, fby = (b.y - g.y0) / g.cell;
  if (std::max(fax, fbx) < 0 || std::min(fax, fbx) >= g.nx || std::max(fay, fby) < 0 ||
      std::min(fay, fby) >= g.ny)
    return;
  int i = static_cast<int>(std::floor(fax)), j = static_cast<int>(std::floor(fay));
  const int ib = static_cast<int>(std::floor(fbx)), jb = static_cast<int>(std::floor(fby));
  auto mark = [&](int ci, int cj) {
    if (ci < 0 || cj < 0 || ci >= g.nx || cj >= g.ny) return;
    std::uint8_t& c = (*land)[static_cast<size_t>(cj) * g.nx + ci];
    if (!c) ++*n;
    c = 1;
  };
  mark(i, j);
  const double ddx = fbx - fax, ddy = fby - fay;
  const int stepI = ddx > 0 ? 1 : -1, stepJ = ddy > 0 ? 1 : -1;
  const double tDeltaX = ddx != 0 ? 1.0 / std::fabs(ddx) : 1e300;
  const double tDeltaY = ddy != 0 ? 1.0 / std::fabs(ddy) : 1e300;
  double tMaxX = ddx != 0 ? (stepI > 0 ? i + 1 - fax : fax - i) * tDeltaX : 1e300;
  double tMaxY = ddy != 0 ? (stepJ > 0 ? j + 1 - fay : fay - j) * tDeltaY : 1e300;
  for (int moves = std::abs(ib - i) + std::abs(jb - j); moves > 0; --moves) {
    if (j == jb || (i != ib && tMaxX < tMaxY)) {
      i += stepI;
      tMaxX += tDeltaX;
    } else {
      j += stepJ;
      tMaxY += tDeltaY;
    }
    mark(i, j);
  }
}

int crossLevel(int level, int line) { return level >= line ? line - 1 : line; }

// The land of one bin: its shorelines as walls, then the levels row by row.
void fillBin(const RasterGrid& g, double xWest, double xEast, double ySouth, double yNorth,
             int southWestLevel, const std::vector<Piece>& pieces, std::vector<std::uint8_t>* land,
             long* n) {
  for (const Piece& p : pieces)
    for (size_t k = 1; k < p.points.size(); ++k)
      markCells(g, p.points[k - 1], p.points[k], land, n);

  const int j0 = std::max(0, static_cast<int>(std::ceil((ySouth - g.y0) / g.cell - 0.5)));
  const int j1 =
      std::min(g.ny - 1, static_cast<int>(std::ceil((yNorth - g.y0) / g.cell - 0.5)) - 1);
  const int i0 = std::max(0, static_cast<int>(std::ceil((xWest - g.x0) / g.cell - 0.5)));
  const int i1 = std::min(g.nx - 1, static_cast<int>(std::ceil((xEast - g.x0) / g.cell - 0.5)) - 1);
  if (j0 > j1 || i0 > i1) return;
  // Shorelines meeting the west edge, by latitude.
  std::vector<std::pair<double, int>> west;
  for (const Piece& p : pieces) {
    if (p.entry == 3) west.emplace_back(p.points.front().y, p.level);
    if (p.exit == 3) west.emplace_back(p.points.back().y, p.level);
  }
  std::sort(west.begin(), west.end());
  // Every crossing of a row's centre line, bucketed by row.
  std::vector<std::vector<std::pair<double, int>>> rows(static_cast<size_t>(j1 - j0 + 1));
  for (const Piece& p : pieces)
    for (size_t k = 1; k < p.points.size(); ++k) {
      const Vec2 a = p.points[k - 1], b = p.points[k];
      const double lo = std::min(a.y, b.y), hi = std::max(a.y, b.y);
      // Rows whose centre y satisfies lo <= y < hi (half open: a vertex counts once).
      const int r0 = std::max(j0, static_cast<int>(std::ceil((lo - g.y0) / g.cell - 0.5)));
      const int r1 = std::min(j1, static_cast<int>(std::ceil((hi - g.y0) / g.cell - 0.5)) - 1);
      for (int r = r0; r <= r1; ++r) {
        const double y = g.y0 + (r + 0.5) * g.cell;
        if (!(y >= lo && y < hi)) continue;
        const double x = a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x);
        rows[static_cast<size_t>(r - j0)].emplace_back(x, p.level);
      }
    }
  for (int r = j0; r <= j1; ++r) {
    const double y = g.y0 + (r + 0.5) * g.cell;
    int level = southWestLevel;
    for (const auto& [wy, wl] : west)
      if (wy <= y) level = crossLevel(level, wl);
    auto& cross = rows[static_cast<size_t>(r - j0)];
    std::sort(cross.begin(), cross.end());
    size_t next = 0;
    for (int i = i0; i <= i1; ++i) {
      const double x = g.x0 + (i + 0.5) * g.cell;
      while (next < cross.size() && cross[next].first <= x)
        level = crossLevel(level, cross[next++].second);
      if (level % 2 == 1) {
        std::uint8_t& c = (*land)[static_cast<size_t>(r) * g.nx + i];
        if (!c) ++*n;
        c = 1;
      }
    }
  }
}

}  // namespace

long rasterizeGshhgLand(const std::string& path, const LocalProjection& projection,
                        const RasterGrid& grid, std::vector<std::uint8_t>* land) {
  land->resize(grid.size(), 0);
  const double mx = projection.metresPerDegLon(), my = projection.metresPerDegLat();
  const double lonMin = projection.lon0() + grid.x0 / mx;
  const double lonMax = projection.lon0() + (grid.x0 + grid.nx * grid.cell) / mx;
  const double latMin = projection.lat0() + grid.y0 / my;
  const double latMax = projection.lat0() + (grid.y0 + grid.ny * grid.cell) / my;

  const auto lock = lockNetcdf();
  const std::unique_ptr<netCDF::NcFile> file = openNetcdf(path);
  const int binMinutes = scalarOf(*file, path, "Bin_size_in_minutes");
  const int binsAcross = scalarOf(*file, path, "N_bins_in_360_longitude_range");
  const int binsDown = scalarOf(*file, path, "N_bins_in_180_degree_latitude_range");
  if (binMinutes <= 0 || binsAcross <= 0 || binsDown <= 0 ||
      static_cast<long>(binMinutes) * binsAcross != 360L * 60 ||
      static_cast<long>(binMinutes) * binsDown != 180L * 60)
    throw DataError(path + ": GSHHG bins of " + std::to_string(binMinutes) +
                    " minutes do not tile the world");
  const double binDeg = binMinutes / 60.0;
  const auto firstSegment = readWhole<int>(*file, path, "Id_of_first_segment_in_a_bin");
  const auto segmentsInBin = readWhole<short>(*file, path, "N_segments_in_a_bin");
  const auto nodeLevels = readWhole<short>(*file, path, "Embedded_node_levels_in_a_bin");
  const size_t bins = static_cast<size_t>(binsAcross) * binsDown;
  if (firstSegment.size() != bins || segmentsInBin.size() != bins || nodeLevels.size() != bins)
    throw DataError(path + ": GSHHG bin arrays do not match the bin count");
  const double unit = binDeg / 65535.0;

  long marked = 0;
  const int rowFirst = std::max(0, static_cast<int>(std::floor((90.0 - latMax) / binDeg)));
  const int rowLast =
      std::min(binsDown - 1, static_cast<int>(std::floor((90.0 - latMin) / binDeg)));
  for (int row = rowFirst; row <= rowLast; ++row) {
    const double latSouth = 90.0 - (row + 1) * binDeg;
    for (int column = 0; column < binsAcross; ++column) {
      // The bin's west edge in the projection's longitudes, if the bin overlaps the raster.
      double d = std::fmod(column * binDeg - lonMin, 360.0);
      if (d < 0) d += 360.0;
      double west = lonMin + d;
      if (west - 360.0 + binDeg > lonMin)
        west -= 360.0;
      else if (west >= lonMax)
        continue;
      const size_t bin = static_cast<size_t>(row) * binsAcross + column;
      // The corners' levels: south-west, south-east, north-east, north-west.
      const int southWest = (static_cast<std::uint16_t>(nodeLevels[bin]) >> 9) & 7;
      const int count = segmentsInBin[bin];
      std::vector<Piece> pieces;
      if (count > 0) {
        if (firstSegment[bin] < 0) throw DataError(path + ": GSHHG bin with a negative index");
        const size_t first = static_cast<size_t>(firstSegment[bin]);
        const auto info =
            readSpan<int>(*file, path, "Embedded_npts_levels_exit_entry_for_a_segment", first,
                          static_cast<size_t>(count));
        const auto start = readSpan<int>(*file, path, "Id_of_first_point_in_a_segment", first,
                                         static_cast<size_t>(count));
        for (int s = 0; s < count; ++s) {
          Piece p;
          const int points = static_cast<int>(static_cast<unsigned>(info[s]) >> 9);
          p.level = (info[s] >> 6) & 7;
          p.entry = (info[s] >> 3) & 7;
          p.exit = info[s] & 7;
          if (points < 1 || p.level < 1) continue;
          if (start[s] < 0) throw DataError(path + ": GSHHG segment with a negative index");
          const auto dx = readSpan<short>(*file, path, "Relative_longitude_from_SW_corner_of_bin",
                                          static_cast<size_t>(start[s]), points);
          const auto dy = readSpan<short>(*file, path, "Relative_latitude_from_SW_corner_of_bin",
                                          static_cast<size_t>(start[s]), points);
          p.points.resize(points);
          for (int k = 0; k < points; ++k)
            p.points[k] = {
                (west + static_cast<std::uint16_t>(dx[k]) * unit - projection.lon0()) * mx,
                (latSouth + static_cast<std::uint16_t>(dy[k]) * unit - projection.lat0()) * my};
          pieces.push_back(std::move(p));
        }
      }
      if (pieces.empty() && southWest % 2 == 0) continue;  // all sea (or lake)
      fillBin(grid, (west - projection.lon0()) * mx, (west + binDeg - projection.lon0()) * mx,
              (latSouth - projection.lat0()) * my, (latSouth + binDeg - projection.lat0()) * my,
              southWest, pieces, land, &marked);
    }
  }
  return marked;
}

double gshhgDetailMetres(char resolution) {
  switch (resolution) {
    case 'f':
      return 40.0;
    case 'h':
      return 200.0;
    case 'i':
      return 1000.0;
    case 'l':
      return 5000.0;
    case 'c':
      return 25000.0;
    default:
      return 0.0;
  }
}

std::string findGshhgLandFile(double cellMetres, char resolution) {
  std::vector<std::filesystem::path> folders;
  if (const char* dir = std::getenv("OCEANRL_GSHHG_DIR"); dir && *dir) folders.emplace_back(dir);
  folders.emplace_back("/usr/share/gmt-gshhg");
  folders.emplace_back("/usr/share/gshhg-gmt-nc4");
  auto installed = [&](char r) -> std::string {
    for (const auto& folder : folders) {
      const auto file = folder / (std::string("binned_GSHHS_") + r + ".nc");
      std::error_code ec;
      if (std::filesystem::is_regular_file(file, ec)) return file.string();
    }
    return {};
  };
  if (resolution != 0) return installed(resolution);
  const std::string order = "fhilc";  // finest first
  // The coarsest resolution whose detail is no coarser than a cell (full below that).
  int wanted = 0;
  for (int k = 4; k >= 0; --k)
    if (gshhgDetailMetres(order[k]) <= cellMetres) {
      wanted = k;
      break;
    }
  for (int k = wanted; k >= 0; --k)
    if (auto f = installed(order[k]); !f.empty()) return f;
  for (int k = wanted + 1; k < 5; ++k)
    if (auto f = installed(order[k]); !f.empty()) return f;
  return {};
}

}  // namespace oceanrl
