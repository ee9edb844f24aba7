// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/Bathymetry.h"

#include <algorithm>
#include <cmath>
#include <netcdf>

#include "Errors.h"
#include "ocean/IsolatedRead.h"
#include "ocean/NcVariable.h"
#include "ocean/NetcdfErrors.h"

namespace oceanrl {
namespace {

// Ascending values; a descending axis is reversed (`*reversed` says so).
std::vector<double> ascendingAxis(std::vector<double> v, bool* reversed, const std::string& path,
                                  const std::string& name) {
  *reversed = v.size() > 1 && v.front() > v.back();
  if (*reversed) std::reverse(v.begin(), v.end());
  for (std::size_t k = 1; k < v.size(); ++k)
    if (!(v[k] > v[k - 1]))
      throw DataError(path + ": the " + name + " coordinate is not monotonic at index " +
                      std::to_string(k));
  if (v.size() < 2) throw DataError(path + ": the " + name + " coordinate has fewer than 2 values");
  return v;
}

Bathymetry readHere(const std::string& path) {
  const auto lock = lockNetcdf();
  const auto file = openNetcdf(path);
  const auto lonVar = findVariable(*file, {"lon", "longitude", "x", "nav_lon"}, {"longitude"});
  const auto latVar = findVariable(*file, {"lat", "latitude", "y", "nav_lat"}, {"latitude"});
  if (!lonVar || !latVar || lonVar->getDimCount() != 1 || latVar->getDimCount() != 1)
    throw DataError(path +
                    ": a bathymetry file needs 1-D longitude and latitude coordinates (lon, lat)");
  struct Candidate {
    const char* name;
    bool positiveUp;
  };
  const Candidate candidates[] = {{"elevation", true}, {"z", true},   {"Band1", true},
                                  {"depth", false},    {"h", false},  {"bathymetry", false},
                                  {"deptho", false},   {"topo", true}};
  Bathymetry out;
  out.file = path;
  std::optional<netCDF::NcVar> var;
  bool positiveUp = true;
  for (const Candidate& c : candidates)
    if (auto v = variableNamed(*file, c.name); v && v->getDimCount() == 2) {
      var = v;
      positiveUp = c.positiveUp;
      out.variable = c.name;
      break;
    }
  if (!var)
    throw DataError(path +
                    ": no bathymetry variable over longitude and latitude (elevation, z, Band1, "
                    "depth, h, bathymetry)");
  const std::string positive = textAttribute(*var, "positive");
  if (positive == "up") positiveUp = true;
  if (positive == "down") positiveUp = false;
  const auto dims = dimensionNames(*var);
  const std::string lonDim = dimensionNames(*lonVar).front(),
                    latDim = dimensionNames(*latVar).front();
  if (!(dims[0] == latDim && dims[1] == lonDim) && !(dims[0] == lonDim && dims[1] == latDim))
    throw DataError(path + ": variable '" + out.variable + "' is not over (" + latDim + ", " +
                    lonDim + ")");
  const bool lonFirst = dims[0] == lonDim;
  bool lonReversed = false, latReversed = false;
  out.lon = ascendingAxis(readUnpacked(*lonVar, path), &lonReversed, path, "longitude");
  out.lat = ascendingAxis(readUnpacked(*latVar, path), &latReversed, path, "latitude");
  const std::size_t nx = out.lon.size(), ny = out.lat.size();
  requireReadable(*var, path, dimensionSizes(*var), 8 + 4);
  const std::vector<double> raw = readUnpacked(*var, path);
  out.depth.assign(nx * ny, std::nanf(""));
  for (std::size_t a = 0; a < (lonFirst ? nx : ny); ++a)
    for (std::size_t b = 0; b < (lonFirst ? ny : nx); ++b) {
      std::size_t i = lonFirst ? a : b, j = lonFirst ? b : a;
      const double v = raw[a * (lonFirst ? ny : nx) + b];
      if (lonReversed) i = nx - 1 - i;
      if (latReversed) j = ny - 1 - j;
      if (std::isfinite(v)) out.depth[j * nx + i] = static_cast<float>(positiveUp ? -v : v);
    }
  return out;
}

}  // namespace

double Bathymetry::depthAt(LonLat p) const {
  double x = p.lon;
  // The grid's own longitude range (0..360 or -180..180).
  while (x < lon.front() && x + 360.0 <= lon.back() + 1e-9) x += 360.0;
  while (x > lon.back() && x - 360.0 >= lon.front() - 1e-9) x -= 360.0;
  const double y = p.lat;
  if (!(x >= lon.front() && x <= lon.back() && y >= lat.front() && y <= lat.back()))
    return std::nan("");
  const std::size_t i = std::min<std::size_t>(
      lon.size() - 2, std::upper_bound(lon.begin(), lon.end(), x) - lon.begin() - 1);
  const std::size_t j = std::min<std::size_t>(
      lat.size() - 2, std::upper_bound(lat.begin(), lat.end(), y) - lat.begin() - 1);
  const double fx = (x - lon[i]) / (lon[i + 1] - lon[i]), fy = (y - lat[j]) / (lat[j + 1] - lat[j]);
  const std::size_t nx = lon.size();
  const double d00 = depth[j * nx + i], d10 = depth[j * nx + i + 1];
  const double d01 = depth[(j + 1) * nx + i], d11 = depth[(j + 1) * nx + i + 1];
  return (1 - fy) * ((1 - fx) * d00 + fx * d10) + fy * ((1 - fx) * d01 + fx * d11);
}

Bathymetry readBathymetry(const std::string& path) {
  return isolatedRead<Bathymetry>(
      path, [&] { return readHere(path); },
      [](ResultWriter& w, const Bathymetry& b) {
        w.text(b.file);
        w.text(b.variable);
        w.array(b.lon);
        w.array(b.lat);
        w.array(b.depth);
      },
      [](ResultReader& r) {
        Bathymetry b;
        b.file = r.text();
        b.variable = r.text();
        b.lon = r.array<double>();
        b.lat = r.array<double>();
        b.depth = r.array<float>();
        if (b.depth.size() != b.lon.size() * b.lat.size())
          throw DataError(b.file + ": the reading process returned an incomplete result");
        return b;
      });
}

}  // namespace oceanrl
