// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/RomsReader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "ocean/NcVariable.h"
#include "ocean/ReaderSupport.h"
#include "ocean/Resample.h"

namespace oceanrl {
namespace {

// The history file's own variable, else the grid file's (ROMS history files often leave
// coordinates, masks and the vertical transform to the grid file).
struct StaticSource {
  const netCDF::NcFile* file = nullptr;
  const netCDF::NcFile* grid = nullptr;
  std::string path, gridPath;

  std::optional<netCDF::NcVar> find(const std::string& name) const {
    if (auto var = variableNamed(*file, name)) return var;
    if (grid) return variableNamed(*grid, name);
    return std::nullopt;
  }
  // The file a variable comes from, for error messages.
  const std::string& pathOf(const std::string& name) const {
    return grid && !variableNamed(*file, name) ? gridPath : path;
  }
  std::vector<double> read(const std::string& name) const {
    if (auto var = find(name)) return readUnpacked(*var, pathOf(name));
    return {};
  }
  size_t dimSize(const std::string& name) const {
    if (hasDimension(*file, name)) return file->getDim(name).getSize();
    if (grid && hasDimension(*grid, name)) return grid->getDim(name).getSize();
    throw DataError(path + ": no dimension '" + name + "'");
  }
};

}  // namespace

RomsReader::RomsReader(const std::string& path, const std::string& gridPath)
    : path_(path), gridPath_(gridPath) {
  const auto netcdfLock = lockNetcdf();
  auto file = openNetcdf(path);
  std::unique_ptr<netCDF::NcFile> gridFile;
  if (!gridPath.empty()) gridFile = openNetcdf(gridPath);
  const StaticSource src{file.get(), gridFile.get(), path, gridPath};
  info_.path = path;
  info_.family = "ROMS native (C-grid)";
  try {
    // Velocities: full 3-D u/v first, else the surface-file names.
    for (const auto& [nu, nv] :
         {std::pair{"u", "v"}, std::pair{"u_sur", "v_sur"}, std::pair{"u_surface", "v_surface"}}) {
      auto u = variableNamed(*file, nu);
      auto v = variableNamed(*file, nv);
      if (u && v) {
        const auto du = dimensionNames(*u), dv = dimensionNames(*v);
        if (du.size() >= 2 && du[du.size() - 1] == "xi_u" && dv[dv.size() - 1] == "xi_v") {
          uName_ = nu;
          vName_ = nv;
          break;
        }
      }
    }
    if (uName_.empty())
      throw DataError(path +
                      ": ROMS grid found but no velocity variables on it (looked for "
                      "u(…, eta_u, xi_u)/v(…, eta_v, xi_v) and u_sur/v_sur)");
    info_.uVariable = uName_;
    info_.vVariable = vName_;
    const netCDF::NcVar u = file->getVar(uName_);
    const auto dims = dimensionNames(u);

    nx_ = static_cast<int>(src.dimSize("xi_rho"));
    ny_ = static_cast<int>(src.dimSize("eta_rho"));
    xiU_ = static_cast<int>(src.dimSize("xi_u"));
    etaV_ = static_cast<int>(src.dimSize("eta_v"));
    const int etaU = static_cast<int>(src.dimSize("eta_u"));
    const int xiV = static_cast<int>(src.dimSize("xi_v"));
    if (gridFile) {
      const auto gridSize = [&](const char* name) {
        return hasDimension(*gridFile, name) ? static_cast<int>(gridFile->getDim(name).getSize())
                                             : -1;
      };
      if (gridSize("xi_rho") != nx_ || gridSize("eta_rho") != ny_)
        throw DataError(gridPath + ": grid file does not match " + path + " (xi_rho x eta_rho " +
                        std::to_string(gridSize("xi_rho")) + " x " +
                        std::to_string(gridSize("eta_rho")) + ", the data has " +
                        std::to_string(nx_) + " x " + std::to_string(ny_) + ")");
      if (!variableNamed(*gridFile, "lon_rho") || !variableNamed(*gridFile, "lat_rho"))
        throw DataError(gridPath + ": grid file has no lon_rho/lat_rho");
    }
    if (etaU != ny_ || xiV != nx_ || (xiU_ != nx_ - 1 && xiU_ != nx_) ||
        (etaV_ != ny_ - 1 && etaV_ != ny_))
      throw DataError(path + ": unexpected C-grid sizes (xi_rho " + std::to_string(nx_) +
                      ", xi_u " + std::to_string(xiU_) + ", eta_rho " + std::to_string(ny_) +
                      ", eta_v " + std::to_string(etaV_) + ")");
    info_.nativeNx = nx_;
    info_.nativeNy = ny_;
    if (xiU_ == nx_ || etaV_ == ny_)
      info_.notes.push_back(
          "index cut-out (xi_u == xi_rho): u[j,i] between rho(j,i) and rho(j,i+1); rho points "
          "without both faces are no data");
    else
      info_.notes.push_back("standard C-grid staggering (xi_u = xi_rho - 1)");

    for (size_t a = 0; a + 2 < dims.size(); ++a) {
      if (dims[a] == "s_rho")
        ns_ = static_cast<int>(src.dimSize("s_rho"));
      else if (timeAxis_ < 0)
        timeAxis_ = static_cast<int>(a);
    }

    // Positions from rho points only (lon_u etc. are degenerate in some cut-outs).
    if (!src.find("lon_rho") || !src.find("lat_rho"))
      throw DataError(path +
                      ": ROMS file without lon_rho/lat_rho; give the model's grid file with "
                      "--grid GRID.nc");
    lon_ = src.read("lon_rho");
    lat_ = src.read("lat_rho");
    if (lon_.size() != static_cast<size_t>(nx_) * ny_ || lat_.size() != lon_.size())
      throw DataError(src.pathOf("lon_rho") + ": lon_rho/lat_rho do not match the grid");
    detail::checkLatitudes(lat_, "lat_rho", src.pathOf("lat_rho"));
    normaliseLongitudes(lon_.data(), lon_.size());
    info_.lonMin = info_.latMin = std::numeric_limits<double>::infinity();
    info_.lonMax = info_.latMax = -std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < lon_.size(); ++k) {
      if (!std::isfinite(lon_[k]) || !std::isfinite(lat_[k])) continue;
      info_.lonMin = std::min(info_.lonMin, lon_[k]);
      info_.lonMax = std::max(info_.lonMax, lon_[k]);
      info_.latMin = std::min(info_.latMin, lat_[k]);
      info_.latMax = std::max(info_.latMax, lat_[k]);
    }
    info_.notes.push_back(variableNamed(*file, "lon_rho")
                              ? std::string("positions from lon_rho/lat_rho")
                              : "positions from lon_rho/lat_rho of the grid file " + gridPath);
    maskRho_ = src.read("mask_rho");
    maskU_ = src.read("mask_u");
    maskV_ = src.read("mask_v");
    if (!maskU_.empty() || !maskRho_.empty())
      info_.notes.push_back("masks applied as > 0.5; masked u/v faces count as walls (0 m/s)");

    // Packing and fill quirks of the velocity variable.
    const Packing pu = packingOf(u);
    if (pu.packed) {
      info_.notes.push_back(pu.rawTypeName + " packed" +
                            (pu.scale < 0 ? std::string(" (negative scale_factor)") : ""));
      for (double m : pu.missingRaw)
        if (std::fabs(m) > 32767)
          info_.notes.push_back("_FillValue not representable in " + pu.rawTypeName +
                                " (never matches); masks decide land");
    }
    if (u.getAtts().count("missing_value"))
      info_.notes.push_back("missing_value compared on the raw value");

    // Rotation to east/north.
    if (auto angleVar = src.find("angle")) {
      angle_ = readUnpacked(*angleVar, src.pathOf("angle"));
      const std::string units = textAttribute(*angleVar, "units");
      if (units.find("degree") != std::string::npos)
        for (double& a : angle_) a *= kDegToRad;
      info_.velocityFrame = "grid-relative, rotated by the file's angle";
    } else {
      angle_ = gridAngleFromLonLat(lon_, lat_, nx_, ny_);
      info_.velocityFrame = "grid-relative, rotated by the angle computed from lon/lat";
    }
    double sum = 0;
    int count = 0;
    for (double a : angle_)
      if (std::isfinite(a)) sum += a, ++count;
    info_.notes.push_back("grid rotated ~" + detail::formatDegrees(count ? sum / count : 0.0) +
                          (src.find("angle") ? std::string(", from 'angle'")
                                             : std::string(", angle computed from lon/lat")));

    // Time.
    if (timeAxis_ >= 0) {
      nt_ = static_cast<int>(dimensionSizes(u)[timeAxis_]);
      if (nt_ == 0)
        throw DataError(path + ": the time dimension '" + dims[timeAxis_] +
                        "' is empty (the file holds no model time)");
      auto tv = variableNamed(*file, dims[timeAxis_]);
      if (!tv) tv = variableNamed(*file, "ocean_time");
      if (!tv) throw DataError(path + ": no time variable for dimension '" + dims[timeAxis_] + "'");
      info_.times = detail::readTimeAxis(*tv, path, info_.timeUnits, info_.calendar);
      if (static_cast<int>(info_.times.size()) != nt_)
        throw DataError(path + ": time variable length does not match '" + uName_ + "'");
      detail::checkIncreasing(info_.times, path);
    } else {
      nt_ = 1;
      info_.times = {0.0};
    }
    if (info_.calendar.empty()) info_.calendar = "standard (default)";

    // Vertical.
    if (ns_ == 0) {
      info_.verticalKind = "surface only";
      info_.depthNote = "surface file ('" + uName_ + "'): no depth levels";
    } else {
      info_.verticalKind = "s-levels";
      sRho_ = src.read("s_rho");
      if (sRho_.size() != static_cast<size_t>(ns_)) {
        sRho_.clear();
        surfaceLevel_ = ns_ - 1;
      } else {
        surfaceLevel_ =
            static_cast<int>(std::max_element(sRho_.begin(), sRho_.end()) - sRho_.begin());
      }
      info_.levels = sRho_;
      std::vector<std::string> missing;
      auto csVar = src.find("Cs_r");
      auto hcVar = src.find("hc");
      auto hVar = src.find("h");
      if (!csVar) missing.push_back("Cs_r");
      if (!hcVar) missing.push_back("hc");
      if (!hVar) missing.push_back("h");
      if (sRho_.empty()) missing.push_back("s_rho");
      if (missing.empty()) {
        csR_ = readUnpacked(*csVar, src.pathOf("Cs_r"));
        h_ = readUnpacked(*hVar, src.pathOf("h"));
        hc_ = readScalar(*hcVar, src.pathOf("hc")).value_or(0.0);
        if (auto vt = src.find("Vtransform")) {
          vtransform_ = static_cast<int>(
              std::lround(readScalar(*vt, src.pathOf("Vtransform")).value_or(1.0)));
        } else {
          const std::string sn = textAttribute(*src.find("s_rho"), "standard_name");
          if (sn == "ocean_s_coordinate_g2") {
            vtransform_ = 2;
            info_.notes.push_back("Vtransform missing: 2 from s_rho standard_name");
          } else if (sn == "ocean_s_coordinate_g1") {
            vtransform_ = 1;
            info_.notes.push_back("Vtransform missing: 1 from s_rho standard_name");
          } else {
            vtransform_ = 1;
            info_.notes.push_back("Vtransform missing and s_rho has no standard_name: assumed 1");
          }
        }
        if (vtransform_ != 1 && vtransform_ != 2)
          throw DataError(path + ": unsupported Vtransform " + std::to_string(vtransform_));
        if (csR_.size() != static_cast<size_t>(ns_) || h_.size() != lon_.size())
          throw DataError(path + ": Cs_r or h does not match the grid");
        zetaName_ = variableNamed(*file, "zeta") ? "zeta" : "";
        fullColumn_ = *std::min_element(sRho_.begin(), sRho_.end()) < -1.0 + 1.5 / ns_;
        info_.depthInterpolation = true;
        info_.depthNote = "z from Vtransform " + std::to_string(vtransform_) +
                          (zetaName_.empty() ? " (no zeta: free surface 0)" : " with zeta") +
                          ", linear between s-levels below the free surface";
        // The deepest level held, as a depth below a free surface at 0, over the deepest
        // water: below it no point has data.
        const int deepestLevel =
            static_cast<int>(std::min_element(sRho_.begin(), sRho_.end()) - sRho_.begin());
        double deepest = 0.0;
        for (const double h : h_) {
          if (!(h > 0) || !std::isfinite(h)) continue;
          const double s = sRho_[deepestLevel], cs = csR_[deepestLevel];
          const double z =
              vtransform_ == 1 ? hc_ * s + (h - hc_) * cs : h * (hc_ * s + h * cs) / (hc_ + h);
          if (std::isfinite(z)) deepest = std::max(deepest, -z);
        }
        if (deepest > 0) info_.deepestMetres = deepest;
        if (!fullColumn_) {
          info_.depthNote += "; the file holds only the top " + std::to_string(ns_) + " s-levels";
          if (deepest > 0) {
            char text[64];
            std::snprintf(text, sizeof text, ": data down to %.1f m", deepest);
            info_.depthNote += text;
          }
          info_.depthNote += ", deeper is no data";
        }
      } else {
        std::string list;
        for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
        depthMissing_ = list;
        info_.depthInterpolation = false;
        info_.depthNote = "depth interpolation unavailable: the file lacks " + list +
                          " (s-level depths cannot be computed); surface works";
      }
    }
  } catch (...) {
    detail::rethrowNamingFile(path);
  }
}

void RomsReader::facesToRho(const std::vector<double>& uFaces, const std::vector<double>& vFaces,
                            std::vector<double>& east, std::vector<double>& north) const {
  const size_t n = static_cast<size_t>(nx_) * ny_;
  east.assign(n, std::nan(""));
  north.assign(n, std::nan(""));
  // A masked face is a wall with zero normal flow; a water face without data is no data.
  auto uFace = [&](int j, int i) {
    if (i < 0 || i >= xiU_) return std::nan("");
    const size_t k = static_cast<size_t>(j) * xiU_ + i;
    if (!maskU_.empty() && !(maskU_[k] > 0.5)) return 0.0;
    return uFaces[k];
  };
  auto vFace = [&](int j, int i) {
    if (j < 0 || j >= etaV_) return std::nan("");
    const size_t k = static_cast<size_t>(j) * nx_ + i;
    if (!maskV_.empty() && !(maskV_[k] > 0.5)) return 0.0;
    return vFaces[k];
  };
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const size_t k = static_cast<size_t>(j) * nx_ + i;
      if (!maskRho_.empty() && !(maskRho_[k] > 0.5)) continue;
      const double uu = 0.5 * (uFace(j, i - 1) + uFace(j, i));
      const double vv = 0.5 * (vFace(j - 1, i) + vFace(j, i));
      if (!std::isfinite(uu) || !std::isfinite(vv) || !std::isfinite(angle_[k])) continue;
      const double c = std::cos(angle_[k]), s = std::sin(angle_[k]);
      const double e = uu * c - vv * s, nn = uu * s + vv * c;
      if (!(std::hypot(e, nn) < detail::kImplausibleSpeed)) continue;
      east[k] = e;
      north[k] = nn;
    }
}

NativeSlice RomsReader::readNative(const SliceRequest& request) const {
  if (!request.surface) {
    if (ns_ == 0)
      throw DataError(path_ + ": cannot read at depth " + detail::verticalLabel(request) +
                      ": the file holds surface currents only ('" + uName_ + "')");
    if (!depthMissing_.empty())
      throw DataError(path_ + ": cannot read at depth " + detail::verticalLabel(request) +
                      ": depth interpolation needs " + depthMissing_ +
                      ", which the file lacks (only the surface can be read)");
    if (!(request.depthMetres >= 0))
      throw DataError(path_ + ": depth must be positive down (metres)");
  }
  const auto timeIndices = detail::selectTimes(request, nt_, path_);
  detail::requireSliceMemory(path_, timeIndices.size(), nx_, ny_);
  const auto netcdfLock = lockNetcdf();
  auto file = openNetcdf(path_);
  try {
    const netCDF::NcVar u = file->getVar(uName_), v = file->getVar(vName_);
    const size_t rank = dimensionNames(u).size();
    const size_t n = static_cast<size_t>(nx_) * ny_;
    const int sAxis = ns_ > 0 ? static_cast<int>(rank) - 3 : -1;
    NativeSlice slice;
    slice.nx = nx_;
    slice.ny = ny_;
    slice.lon = lon_;
    slice.lat = lat_;
    // Land: mask_rho, and at depth the points where the depth is below the seabed.
    slice.land.assign(n, 0);
    for (size_t p = 0; p < n && !maskRho_.empty(); ++p) slice.land[p] = !(maskRho_[p] > 0.5);
    double maxWaterColumn = 0.0;
    for (int t : timeIndices) {
      std::vector<size_t> start(rank, 0), countU(rank, 1), countV(rank, 1);
      if (timeAxis_ >= 0) start[timeAxis_] = t;
      countU[rank - 2] = ny_;
      countU[rank - 1] = xiU_;
      countV[rank - 2] = etaV_;
      countV[rank - 1] = nx_;
      std::vector<double> east, north;
      if (request.surface) {
        if (sAxis >= 0) start[sAxis] = surfaceLevel_;
        facesToRho(readUnpacked(u, path_, start, countU), readUnpacked(v, path_, start, countV),
                   east, north);
      } else {
        std::vector<double> zeta(n, 0.0);
        if (!zetaName_.empty()) {
          const netCDF::NcVar zv = file->getVar(zetaName_);
          std::vector<size_t> zs(zv.getDimCount(), 0), zc = dimensionSizes(zv);
          if (zc.size() == 3) {
            zs[0] = t;
            zc[0] = 1;
          }
          zeta = readUnpacked(zv, path_, zs, zc);
          for (double& z : zeta)
            if (!std::isfinite(z)) z = 0.0;
        }
        // Levels ordered from the free surface downwards, as depths below it.
        std::vector<int> order(ns_);
        for (int k = 0; k < ns_; ++k) order[k] = k;
        std::sort(order.begin(), order.end(), [&](int a, int b) { return sRho_[a] > sRho_[b]; });
        // First the levels each point needs (the one or two around the depth), from the
        // vertical transform alone; then only those levels are read, one at a time.
        std::vector<detail::DepthBracket> bracket(n);
        std::vector<char> levelNeeded(ns_, 0);
        std::vector<double> depth(ns_);
        const double target = request.depthMetres;
        for (size_t p = 0; p < n; ++p) {
          const double h = h_[p], eta = zeta[p];
          if (!(h > 0)) {  // no water column
            slice.land[p] = 1;
            continue;
          }
          maxWaterColumn = std::max(maxWaterColumn, h + eta);
          for (int q = 0; q < ns_; ++q) {
            const int k = order[q];
            double z;
            if (vtransform_ == 1) {
              const double z0 = hc_ * sRho_[k] + (h - hc_) * csR_[k];
              z = z0 + eta * (1.0 + z0 / h);
            } else {
              const double z0 = (hc_ * sRho_[k] + h * csR_[k]) / (hc_ + h);
              z = eta + (eta + h) * z0;
            }
            depth[q] = eta - z;
          }
          if (target > h + eta) {  // below the seabed
            slice.land[p] = 1;
            continue;
          }
          detail::DepthBracket& br = bracket[p];
          if (fullColumn_ && target > depth[ns_ - 1])
            br.lower = ns_ - 1;  // between the deepest rho level and the bottom: its value
          else
            br = detail::bracketInDepth(depth.data(), ns_, target);
          if (br.lower >= 0) levelNeeded[br.lower] = 1;
          if (br.upper >= 0) levelNeeded[br.upper] = 1;
        }
        std::vector<double> lowE(n, std::nan("")), lowN(n, std::nan(""));
        std::vector<double> highE(n, std::nan("")), highN(n, std::nan(""));
        for (int q = 0; q < ns_; ++q) {
          if (!levelNeeded[q]) continue;
          start[sAxis] = order[q];
          std::vector<double> e, nn;
          facesToRho(readUnpacked(u, path_, start, countU), readUnpacked(v, path_, start, countV),
                     e, nn);
          for (size_t p = 0; p < n; ++p) {
            if (bracket[p].lower == q) lowE[p] = e[p], lowN[p] = nn[p];
            if (bracket[p].upper == q) highE[p] = e[p], highN[p] = nn[p];
          }
        }
        east.assign(n, std::nan(""));
        north.assign(n, std::nan(""));
        for (size_t p = 0; p < n; ++p) {
          east[p] = detail::valueInBracket(bracket[p], lowE[p], highE[p]);
          north[p] = detail::valueInBracket(bracket[p], lowN[p], highN[p]);
        }
      }
      slice.east.push_back(std::move(east));
      slice.north.push_back(std::move(north));
      slice.times.push_back(info_.times[t]);
    }
    if (!request.surface && request.depthMetres > maxWaterColumn)
      throw DataError(path_ + ": depth " + detail::verticalLabel(request) +
                      " is below the seabed everywhere (deepest water " +
                      std::to_string(static_cast<int>(maxWaterColumn)) + " m)");
    detail::checkIncreasing(slice.times, path_);
    return slice;
  } catch (...) {
    detail::rethrowNamingFile(path_);
  }
}

}  // namespace oceanrl
