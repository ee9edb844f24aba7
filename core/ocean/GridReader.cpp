// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/GridReader.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "ocean/NcVariable.h"
#include "ocean/ReaderSupport.h"
#include "ocean/Resample.h"

namespace oceanrl {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool unitsAre(const netCDF::NcVar& var, std::initializer_list<const char*> options) {
  const std::string u = lower(textAttribute(var, "units"));
  for (const char* o : options)
    if (u == o) return true;
  return false;
}

// A coordinate variable for longitude/latitude: by standard_name, degree units, or name.
std::optional<netCDF::NcVar> findCoordinate(const netCDF::NcFile& file, bool longitude) {
  const char* standardName = longitude ? "longitude" : "latitude";
  std::optional<netCDF::NcVar> byName;
  const std::vector<std::string> names =
      longitude
          ? std::vector<std::string>{"lon", "longitude", "Longitude", "LON", "nav_lon", "LONGITUDE"}
          : std::vector<std::string>{"lat", "latitude", "Latitude", "LAT", "nav_lat", "LATITUDE"};
  for (const auto& [name, var] : file.getVars()) {
    if (var.getDimCount() < 1 || var.getDimCount() > 2) continue;
    if (textAttribute(var, "standard_name") == standardName) return var;
    if (longitude ? unitsAre(var, {"degrees_east", "degree_east", "degrees_e", "degreee"})
                  : unitsAre(var, {"degrees_north", "degree_north", "degrees_n"}))
      return var;
  }
  for (const auto& name : names)
    if (auto var = variableNamed(file, name)) return var;
  // "x"/"y" only when they are in degrees (otherwise they are projection metres or km).
  return std::nullopt;
}

struct VelocityPair {
  std::string u, v;
  bool gridRelative = false;
};

std::optional<VelocityPair> findVelocities(const netCDF::NcFile& file) {
  static const std::pair<const char*, const char*> kStandardPairs[] = {
      {"eastward_sea_water_velocity", "northward_sea_water_velocity"},
      {"surface_eastward_sea_water_velocity", "surface_northward_sea_water_velocity"},
  };
  static const std::pair<const char*, const char*> kGridPairs[] = {
      {"x_sea_water_velocity", "y_sea_water_velocity"},
      {"sea_water_x_velocity", "sea_water_y_velocity"},
  };
  for (const auto& [su, sv] : kStandardPairs) {
    auto u = findVariable(file, {}, {su});
    auto v = findVariable(file, {}, {sv});
    if (u && v && u->getDimCount() >= 2) return VelocityPair{u->getName(), v->getName(), false};
  }
  for (const auto& [su, sv] : kGridPairs) {
    auto u = findVariable(file, {}, {su});
    auto v = findVariable(file, {}, {sv});
    if (u && v && u->getDimCount() >= 2) return VelocityPair{u->getName(), v->getName(), true};
  }
  static const std::pair<const char*, const char*> kNamePairs[] = {
      {"water_u", "water_v"},
      {"uo", "vo"},
      {"u_eastward", "v_northward"},
      {"u", "v"},
      {"U", "V"},
      {"eastward_velocity", "northward_velocity"},
      {"uvel", "vvel"},
      {"ucur", "vcur"},
  };
  for (const auto& [nu, nv] : kNamePairs) {
    auto u = variableNamed(file, nu);
    auto v = variableNamed(file, nv);
    if (u && v && u->getDimCount() >= 2) return VelocityPair{nu, nv, false};
  }
  return std::nullopt;
}

bool looksLikeTime(const netCDF::NcFile& file, const std::string& dimName) {
  const std::string n = lower(dimName);
  if (n == "time" || n == "ocean_time" || n == "t" || n == "mt") return true;
  if (auto var = variableNamed(file, dimName)) {
    if (textAttribute(*var, "standard_name") == "time" || textAttribute(*var, "axis") == "T")
      return true;
    if (lower(textAttribute(*var, "units")).find(" since ") != std::string::npos) return true;
  }
  return false;
}

}  // namespace

GridReader::GridReader(const std::string& path) : path_(path) {
  const auto netcdfLock = lockNetcdf();
  auto file = openNetcdf(path);
  info_.path = path;
  info_.family = "regular grid";
  try {
    const auto pair = findVelocities(*file);
    if (!pair)
      throw DataError(path +
                      ": no velocity variables found (looked for u/v, water_u/water_v, uo/vo, "
                      "u_eastward/v_northward, u_sur/v_sur and standard_name "
                      "eastward_sea_water_velocity/northward_sea_water_velocity)");
    uName_ = pair->u;
    vName_ = pair->v;
    gridRelative_ = pair->gridRelative;
    info_.uVariable = uName_;
    info_.vVariable = vName_;
    const netCDF::NcVar u = file->getVar(uName_);
    const netCDF::NcVar v = file->getVar(vName_);
    const auto dims = dimensionNames(u);
    const auto sizes = dimensionSizes(u);
    if (dimensionSizes(v) != sizes)
      throw DataError(path + ": '" + uName_ + "' and '" + vName_ + "' have different shapes");
    rank_ = dims.size();
    if (rank_ < 2 || rank_ > 4)
      throw DataError(path + ": velocity '" + uName_ + "' has " + std::to_string(rank_) +
                      " dimensions; expected (time, depth, y, x) or a subset");
    const std::string yDim = dims[rank_ - 2], xDim = dims[rank_ - 1];
    ny_ = static_cast<int>(sizes[rank_ - 2]);
    nx_ = static_cast<int>(sizes[rank_ - 1]);
    for (size_t a = 0; a + 2 < rank_; ++a) {
      if (timeAxis_ < 0 && looksLikeTime(*file, dims[a]))
        timeAxis_ = static_cast<int>(a);
      else if (depthAxis_ < 0)
        depthAxis_ = static_cast<int>(a);
      else
        throw DataError(path + ": cannot tell the roles of the dimensions of '" + uName_ + "'");
    }
    info_.nativeNx = nx_;
    info_.nativeNy = ny_;

    // Longitude/latitude: 1-D along x/y, or 2-D (y, x).
    const auto lon = findCoordinate(*file, true);
    const auto lat = findCoordinate(*file, false);
    if (!lon || !lat)
      throw DataError(path + ": no longitude/latitude coordinates found for '" + uName_ + "'");
    lonName_ = lon->getName();
    latName_ = lat->getName();
    const auto lonDims = dimensionNames(*lon);
    const auto latDims = dimensionNames(*lat);
    lonLat2d_ = lonDims.size() == 2;
    const bool ok1d =
        lonDims == std::vector<std::string>{xDim} && latDims == std::vector<std::string>{yDim};
    const bool ok2d = lonDims == std::vector<std::string>{yDim, xDim} && latDims == lonDims;
    if (!ok1d && !ok2d)
      throw DataError(path + ": coordinates '" + lonName_ + "'/'" + latName_ +
                      "' do not match the horizontal dimensions of '" + uName_ + "'");
    auto lonValues = readUnpacked(*lon, path);
    const auto latValues = readUnpacked(*lat, path);
    detail::checkLatitudes(latValues, latName_, path);
    normaliseLongitudes(lonValues.data(), lonValues.size());
    if (!lonLat2d_) {
      lonOrder_ = detail::ascendingOrder(lonValues);
      if (!lonOrder_.empty())
        info_.notes.push_back("longitude columns reordered west to east (grid across 0/360)");
    }
    info_.lonMin = *std::min_element(lonValues.begin(), lonValues.end());
    info_.lonMax = *std::max_element(lonValues.begin(), lonValues.end());
    info_.latMin = *std::min_element(latValues.begin(), latValues.end());
    info_.latMax = *std::max_element(latValues.begin(), latValues.end());
    if (lonLat2d_) info_.notes.push_back("2-D longitude/latitude arrays");

    // Time.
    if (timeAxis_ >= 0) {
      nt_ = static_cast<int>(sizes[timeAxis_]);
      if (auto tv = variableNamed(*file, dims[timeAxis_])) {
        info_.times = detail::readTimeAxis(*tv, path, info_.timeUnits, info_.calendar);
        if (tv->getAtts().count("valid_max") && info_.times.size() > 1)
          info_.notes.push_back("time valid_min/valid_max ignored (they would hide later times)");
      } else {
        for (int t = 0; t < nt_; ++t) info_.times.push_back(3600.0 * t);
        info_.notes.push_back("no time coordinate: steps assumed hourly from 1970-01-01");
      }
    } else {
      nt_ = 1;
      if (auto tv = findVariable(*file, {"time"}, {"time"}); tv && tv->getDimCount() <= 1) {
        auto times = detail::readTimeAxis(*tv, path, info_.timeUnits, info_.calendar);
        info_.times = {times.empty() ? 0.0 : times.front()};
      } else {
        info_.times = {0.0};
        info_.notes.push_back("no time axis: a single steady field");
      }
    }
    if (timeAxis_ >= 0 && nt_ == 0)
      throw DataError(path + ": the time dimension '" + dims[timeAxis_] +
                      "' is empty (the file holds no model time)");
    detail::checkIncreasing(info_.times, path);
    if (info_.calendar.empty() && !info_.timeUnits.empty()) info_.calendar = "standard (default)";

    // Depth.
    if (depthAxis_ >= 0) {
      nz_ = static_cast<int>(sizes[depthAxis_]);
      std::vector<double> levels;
      if (auto dv = variableNamed(*file, dims[depthAxis_])) {
        levels = readUnpacked(*dv, path);
        if (lower(textAttribute(*dv, "positive")) == "up")
          for (double& d : levels) d = -d;  // heights to depths
      } else {
        for (int k = 0; k < nz_; ++k) levels.push_back(k);
        info_.notes.push_back("depth axis without coordinate values");
      }
      depthOrder_.resize(nz_);
      std::iota(depthOrder_.begin(), depthOrder_.end(), 0);
      std::sort(depthOrder_.begin(), depthOrder_.end(),
                [&](int a, int b) { return levels[a] < levels[b]; });
      for (int k : depthOrder_) depths_.push_back(levels[k]);
      info_.levels = depths_;
      if (!depths_.empty()) info_.deepestMetres = depths_.back();
      info_.verticalKind = "z-levels";
      info_.depthInterpolation = nz_ >= 1;
      info_.depthNote = "linear between levels; above the shallowest level its value is used";
    } else {
      info_.verticalKind = "surface only";
      info_.depthInterpolation = false;
      info_.depthNote = "the file has no depth axis (surface currents only)";
    }

    // Frame, packing, fill and mask notes.
    info_.velocityFrame =
        gridRelative_ ? "grid x/y, rotated to east/north by the grid angle" : "east/north";
    const Packing pu = packingOf(u);
    if (pu.packed) info_.notes.push_back(pu.rawTypeName + " packed (scale_factor/add_offset)");
    fillDeclared_ = !pu.missingRaw.empty();
    if (pu.missingRaw.empty())
      info_.notes.push_back("no _FillValue: NaN marks gaps/land");
    else
      info_.notes.push_back("fill compared on the raw value");
    if (gridRelative_) {
      if (!lonLat2d_)
        throw DataError(path + ": x/y velocities need 2-D longitude/latitude to find east");
      const auto angle = gridAngleFromLonLat(lonValues, latValues, nx_, ny_);
      double lo = 1e9, hi = -1e9;
      for (double a : angle)
        if (std::isfinite(a)) {
          lo = std::min(lo, a);
          hi = std::max(hi, a);
        }
      info_.notes.push_back("velocities along projection x/y; grid rotated " +
                            detail::formatDegrees(lo) + " .. " + detail::formatDegrees(hi) +
                            " from east, angle computed from lon/lat");
    }
    if (auto mask = variableNamed(*file, "mask");
        mask && dimensionNames(*mask) == std::vector<std::string>{yDim, xDim}) {
      maskName_ = "mask";
      info_.notes.push_back("land mask 'mask' applied (> 0.5 = water)");
    }
    if (lonLat2d_ && !isRegularLonLatGrid(lonValues, latValues, nx_, ny_))
      info_.notes.push_back("curvilinear lon/lat: resampled to a regular metric grid");
    if (info_.lonMax - info_.lonMin > 10 || info_.latMax - info_.latMin > 10)
      info_.notes.push_back(
          "region spans more than 10 degrees: the local tangent plane distorts distances");
  } catch (...) {
    detail::rethrowNamingFile(path);
  }
}

NativeSlice GridReader::readNative(const SliceRequest& request) const {
  if (!request.surface && depthAxis_ < 0)
    throw DataError(path_ + ": cannot read at depth " + detail::verticalLabel(request) +
                    ": the file holds surface currents only");
  if (!request.surface && !(request.depthMetres >= 0))
    throw DataError(path_ + ": depth must be positive down (metres)");
  if (!request.surface && request.depthMetres > depths_.back())
    throw DataError(path_ + ": depth " + detail::verticalLabel(request) +
                    " is below the deepest level (" + std::to_string(depths_.back()) + " m)");
  const auto timeIndices = detail::selectTimes(request, nt_, path_);
  detail::requireSliceMemory(path_, timeIndices.size(), nx_, ny_);
  const auto netcdfLock = lockNetcdf();
  auto file = openNetcdf(path_);
  try {
    const netCDF::NcVar u = file->getVar(uName_), v = file->getVar(vName_);
    NativeSlice slice;
    slice.nx = nx_;
    slice.ny = ny_;
    const size_t n = static_cast<size_t>(nx_) * ny_;
    auto lon = readUnpacked(file->getVar(lonName_), path_);
    auto lat = readUnpacked(file->getVar(latName_), path_);
    normaliseLongitudes(lon.data(), lon.size());
    if (lonLat2d_) {
      slice.lon = std::move(lon);
      slice.lat = std::move(lat);
    } else {
      slice.lon.resize(n);
      slice.lat.resize(n);
      for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i) {
          slice.lon[static_cast<size_t>(j) * nx_ + i] = lon[i];
          slice.lat[static_cast<size_t>(j) * nx_ + i] = lat[j];
        }
    }
    std::vector<double> mask;
    if (!maskName_.empty()) mask = readUnpacked(file->getVar(maskName_), path_);
    std::vector<double> angle;
    if (gridRelative_) angle = gridAngleFromLonLat(slice.lon, slice.lat, nx_, ny_);
    // Land is what the mask calls land; without a mask, a declared fill value at every time
    // (models write it on land). NaN gaps of a file without a fill value are no data.
    slice.land.assign(n, mask.empty() && fillDeclared_ ? 1 : 0);
    for (size_t p = 0; p < n && !mask.empty(); ++p) slice.land[p] = !(mask[p] > 0.5);

    for (int t : timeIndices) {
      std::vector<size_t> start(rank_, 0), count(rank_, 1);
      count[rank_ - 2] = ny_;
      count[rank_ - 1] = nx_;
      if (timeAxis_ >= 0) start[timeAxis_] = t;
      std::vector<double> east, north;
      if (depthAxis_ < 0) {
        east = readUnpacked(u, path_, start, count);
        north = readUnpacked(v, path_, start, count);
      } else if (request.surface) {
        start[depthAxis_] = depthOrder_.front();
        east = readUnpacked(u, path_, start, count);
        north = readUnpacked(v, path_, start, count);
      } else {
        // Only the one or two levels around the depth are read.
        const detail::DepthBracket b =
            detail::bracketInDepth(depths_.data(), nz_, request.depthMetres);
        east.assign(n, std::nan(""));
        north.assign(n, std::nan(""));
        if (b.lower >= 0) {
          start[depthAxis_] = depthOrder_[b.lower];
          const auto uLow = readUnpacked(u, path_, start, count);
          const auto vLow = readUnpacked(v, path_, start, count);
          std::vector<double> uHigh, vHigh;
          if (b.upper >= 0) {
            start[depthAxis_] = depthOrder_[b.upper];
            uHigh = readUnpacked(u, path_, start, count);
            vHigh = readUnpacked(v, path_, start, count);
          }
          for (size_t p = 0; p < n; ++p) {
            east[p] = detail::valueInBracket(b, uLow[p], b.upper >= 0 ? uHigh[p] : 0.0);
            north[p] = detail::valueInBracket(b, vLow[p], b.upper >= 0 ? vHigh[p] : 0.0);
          }
        }
      }
      if (gridRelative_) rotateToEastNorth(east, north, angle);
      for (size_t p = 0; p < n; ++p) {
        const bool land = !mask.empty() && !(mask[p] > 0.5);
        if (mask.empty() && std::isfinite(east[p]) && std::isfinite(north[p])) slice.land[p] = 0;
        if (land || !(std::hypot(east[p], north[p]) < detail::kImplausibleSpeed))
          east[p] = north[p] = std::nan("");
      }
      slice.east.push_back(std::move(east));
      slice.north.push_back(std::move(north));
      slice.times.push_back(info_.times[t]);
    }
    detail::checkIncreasing(slice.times, path_);
    if (!lonOrder_.empty()) detail::reorderColumns(slice, lonOrder_);
    return slice;
  } catch (...) {
    detail::rethrowNamingFile(path_);
  }
}

}  // namespace oceanrl
