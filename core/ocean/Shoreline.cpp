// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/Shoreline.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>

#include "Errors.h"
#include "ocean/NcVariable.h"

namespace oceanrl {
namespace {

// A named variable of the file, read whole or in part as `T`.
template <class T>
std::vector<T> readRange(const netCDF::NcFile& file, const std::string& path, const char* name,
                         size_t start, size_t count) {
  const auto var = variableNamed(file, name);
  if (!var) throw DataError(path + ": not a GSHHG binned file (no variable " + name + ")");
  const std::vector<size_t> sizes = dimensionSizes(*var);
  if (sizes.size() != 1 || start + count > sizes[0])
    throw DataError(path + ": GSHHG variable " + name + " is shorter than its indices say");
  std::vector<T> out(count);
  if (count > 0) {
    try {
      var->getVar({start}, {count}, out.data());
    } catch (const netCDF::exceptions::NcException& e) {
      throw DataError(path + ": cannot read GSHHG variable " + name + " (" + e.what() + ")");
    }
  }
  return out;
}

template <class T>
std::vector<T> readAll(const netCDF::NcFile& file, const std::string& path, const char* name) {
  const auto var = variableNamed(file, name);
  if (!var) throw DataError(path + ": not a GSHHG binned file (no variable " + name + ")");
  const std::vector<size_t> sizes = dimensionSizes(*var);
  if (sizes.size() != 1) throw DataError(path + ": GSHHG variable " + name + " is not 1-D");
  return readRange<T>(file, path, name, 0, sizes[0]);
}

int scalar(const netCDF::NcFile& file, const std::string& path, const char* name) {
  const std::vector<int> v = readAll<int>(file, path, name);
  if (v.empty()) throw DataError(path + ": GSHHG variable " + name + " is empty");
  return v[0];
}

// Appends the points of one shoreline piece to `out`, cut into stretches inside `box`.
void clipInto(const std::vector<LonLat>& piece, const GeoBox& box,
              std::vector<std::vector<LonLat>>* out) {
  std::vector<LonLat> run;
  auto inside = [&](const LonLat& p) {
    return p.lon >= box.lonMin && p.lon <= box.lonMax && p.lat >= box.latMin && p.lat <= box.latMax;
  };
  for (const LonLat& p : piece) {
    if (inside(p)) {
      run.push_back(p);
      continue;
    }
    if (run.size() >= 2) out->push_back(std::move(run));
    run.clear();
  }
  if (run.size() >= 2) out->push_back(std::move(run));
}

}  // namespace

Shoreline readGshhgShoreline(const std::string& path, const GeoBox& box, double margin) {
  const GeoBox clip{box.lonMin - margin, box.lonMax + margin, box.latMin - margin,
                    box.latMax + margin};
  Shoreline result;
  result.path = path;
  const std::string stem = std::filesystem::path(path).stem().string();
  if (!stem.empty()) result.resolution = stem.back();
  const auto lock = lockNetcdf();
  const std::unique_ptr<netCDF::NcFile> file = openNetcdf(path);
  const int binMinutes = scalar(*file, path, "Bin_size_in_minutes");
  const int binsAcross = scalar(*file, path, "N_bins_in_360_longitude_range");
  const int binsDown = scalar(*file, path, "N_bins_in_180_degree_latitude_range");
  if (binMinutes <= 0 || binsAcross <= 0 || binsDown <= 0 ||
      static_cast<long>(binMinutes) * binsAcross != 360L * 60 ||
      static_cast<long>(binMinutes) * binsDown != 180L * 60)
    throw DataError(path + ": GSHHG bins of " + std::to_string(binMinutes) +
                    " minutes do not tile the world");
  const double binDegrees = binMinutes / 60.0;
  const std::vector<int> firstSegment = readAll<int>(*file, path, "Id_of_first_segment_in_a_bin");
  const std::vector<short> segmentsInBin = readAll<short>(*file, path, "N_segments_in_a_bin");
  if (firstSegment.size() != static_cast<size_t>(binsAcross) * binsDown ||
      segmentsInBin.size() != firstSegment.size())
    throw DataError(path + ": GSHHG bin arrays do not match the bin count");

  // The box's longitudes relative to a bin's south-west corner are compared modulo 360.
  const double span = std::min(360.0, clip.lonMax - clip.lonMin);
  auto lonIntoBox = [&](double lon) {
    double d = std::fmod(lon - clip.lonMin, 360.0);
    if (d < 0) d += 360.0;
    return clip.lonMin + d;
  };
  const int rowFirst = std::max(0, static_cast<int>(std::floor((90.0 - clip.latMax) / binDegrees)));
  const int rowLast =
      std::min(binsDown - 1, static_cast<int>(std::floor((90.0 - clip.latMin) / binDegrees)));
  for (int row = rowFirst; row <= rowLast; ++row) {
    const double latSouth = 90.0 - (row + 1) * binDegrees;
    for (int column = 0; column < binsAcross; ++column) {
      const double lonWest = column * binDegrees;
      // Does [lonWest, lonWest + binDegrees] overlap the box (modulo 360)?
      const double start = lonIntoBox(lonWest);
      const bool overlaps =
          start - clip.lonMin <= span || start + binDegrees - 360.0 >= clip.lonMin;
      if (!overlaps) continue;
      const size_t bin = static_cast<size_t>(row) * binsAcross + column;
      const int count = segmentsInBin[bin];
      if (count <= 0) continue;
      if (firstSegment[bin] < 0) throw DataError(path + ": GSHHG bin with a negative index");
      const auto info = readRange<int>(*file, path, "Embedded_npts_levels_exit_entry_for_a_segment",
                                       static_cast<size_t>(firstSegment[bin]), count);
      const auto firstPoint = readRange<int>(*file, path, "Id_of_first_point_in_a_segment",
                                             static_cast<size_t>(firstSegment[bin]), count);
      for (int s = 0; s < count; ++s) {
        const int level = (info[s] >> 6) & 7;
        const int points = static_cast<int>(static_cast<unsigned>(info[s]) >> 9);
        if (level != 1 || points < 2)
          continue;  // 1: land against sea (2+: lakes and islands in them)
        if (firstPoint[s] < 0) throw DataError(path + ": GSHHG segment with a negative index");
        const auto dx = readRange<short>(*file, path, "Relative_longitude_from_SW_corner_of_bin",
                                         static_cast<size_t>(firstPoint[s]), points);
        const auto dy = readRange<short>(*file, path, "Relative_latitude_from_SW_corner_of_bin",
                                         static_cast<size_t>(firstPoint[s]), points);
        const double unit = binDegrees / 65535.0;
        // The bin's west edge in the box's convention; its points follow it without wrapping.
        const double west = start - clip.lonMin <= span ? start : start - 360.0;
        std::vector<LonLat> piece(points);
        for (int k = 0; k < points; ++k)
          piece[k] = {west + static_cast<std::uint16_t>(dx[k]) * unit,
                      latSouth + static_cast<std::uint16_t>(dy[k]) * unit};
        clipInto(piece, clip, &result.lines);
      }
    }
  }
  return result;
}

std::string findGshhgFile(const GeoBox& box) {
  std::vector<std::filesystem::path> folders;
  if (const char* dir = std::getenv("OCEANRL_GSHHG_DIR"); dir && *dir) folders.emplace_back(dir);
  folders.emplace_back("/usr/share/gmt-gshhg");
  folders.emplace_back("/usr/share/gshhg-gmt-nc4");
  const double across = std::max(box.lonMax - box.lonMin, box.latMax - box.latMin);
  const std::string order = "fhilc";  // finest first
  const int wanted = across < 1 ? 0 : across < 4 ? 1 : across < 20 ? 2 : across < 60 ? 3 : 4;
  // The wanted resolution, then coarser ones (less to draw), then finer ones.
  std::vector<char> tries;
  for (int k = wanted; k < 5; ++k) tries.push_back(order[k]);
  for (int k = wanted - 1; k >= 0; --k) tries.push_back(order[k]);
  for (const char r : tries)
    for (const auto& folder : folders) {
      const auto file = folder / (std::string("binned_GSHHS_") + r + ".nc");
      std::error_code ec;
      if (std::filesystem::is_regular_file(file, ec)) return file.string();
    }
  return {};
}

}  // namespace oceanrl
