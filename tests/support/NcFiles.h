// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// NetCDF files made by tests: copies of real files with a variable altered, and small
// regular grids with currents from a function.
#include <netcdf.h>

#include <functional>
#include <netcdf>
#include <string>
#include <vector>

namespace oceanrl::testing {

// Copies one attribute through `put` (a putAtt of a file or variable): text as text, other
// types as their raw values.
template <typename Put>
void copyAtt(const netCDF::NcAtt& att, Put put) {
  if (att.getType() == netCDF::ncChar || att.getType() == netCDF::ncString) {
    std::string text;
    att.getValues(text);
    put(att.getName(), text);
    return;
  }
  std::vector<char> raw(att.getAttLength() * att.getType().getSize());
  if (!raw.empty()) att.getValues(static_cast<void*>(raw.data()));
  put(att.getName(), att.getType(), att.getAttLength(), static_cast<const void*>(raw.data()));
}

// Called for each variable copied with its values read as double; return true to write the
// (changed) values instead of the raw ones.
using ValueEdit = std::function<bool(const std::string& name, std::vector<double>& values)>;

// Copies every dimension (unlimited ones stay unlimited), attribute and variable of `from`
// into a new file `to` of `format`, raw values of any type, through `edit` if given.
inline void copyNetcdf(const std::string& from, const std::string& to,
                       netCDF::NcFile::FileFormat format, const ValueEdit& edit = {}) {
  netCDF::NcFile in(from, netCDF::NcFile::read);
  netCDF::NcFile out(to, netCDF::NcFile::replace, format);
  for (const auto& [name, dim] : in.getDims())
    out.addDim(name, dim.isUnlimited() ? 0 : dim.getSize());
  for (const auto& [name, att] : in.getAtts()) copyAtt(att, [&](auto&&... a) { out.putAtt(a...); });
  for (const auto& [name, var] : in.getVars()) {
    std::vector<netCDF::NcDim> dims;
    std::vector<size_t> start, counts;
    size_t count = 1;
    for (const auto& d : var.getDims()) {
      dims.push_back(out.getDim(d.getName()));
      start.push_back(0);
      counts.push_back(d.getSize());
      count *= d.getSize();
    }
    netCDF::NcVar v = out.addVar(name, var.getType(), dims);
    for (const auto& [an, att] : var.getAtts()) copyAtt(att, [&](auto&&... a) { v.putAtt(a...); });
    if (count == 0) continue;
    std::vector<double> values;
    if (edit && var.getType() != netCDF::ncChar && var.getType() != netCDF::ncString) {
      values.resize(count);
      var.getVar(values.data());
      if (edit(name, values)) {
        v.putVar(start, counts, values.data());
        continue;
      }
    }
    // Raw values, whatever the type (the C++ API converts, and refuses text).
    std::vector<char> data(count * var.getType().getSize());
    nc_get_var(in.getId(), var.getId(), data.data());
    nc_put_vara(out.getId(), v.getId(), start.data(), counts.data(), data.data());
  }
}

// A regular grid with 1-D lon/lat and u(time, lat, lon) = east(lon, lat), v = 0.1 m/s.
inline void writeGrid(const std::string& path, const std::vector<double>& lon,
                      const std::vector<double>& lat, const std::vector<double>& times,
                      const std::function<double(double lon, double lat)>& east,
                      const std::string& timeUnits = "hours since 2020-01-01 00:00:00",
                      bool unlimitedTime = false) {
  netCDF::NcFile out(path, netCDF::NcFile::replace);
  auto t = out.addDim("time", unlimitedTime ? 0 : times.size());
  auto y = out.addDim("lat", lat.size());
  auto x = out.addDim("lon", lon.size());
  auto tv = out.addVar("time", netCDF::ncDouble, {t});
  tv.putAtt("units", timeUnits);
  auto yv = out.addVar("lat", netCDF::ncDouble, {y});
  yv.putAtt("units", "degrees_north");
  auto xv = out.addVar("lon", netCDF::ncDouble, {x});
  xv.putAtt("units", "degrees_east");
  auto u = out.addVar("u", netCDF::ncFloat, {t, y, x});
  auto v = out.addVar("v", netCDF::ncFloat, {t, y, x});
  yv.putVar(lat.data());
  xv.putVar(lon.data());
  if (times.empty()) return;
  std::vector<float> uu, vv;
  for (size_t k = 0; k < times.size(); ++k)
    for (double la : lat)
      for (double lo : lon) {
        uu.push_back(static_cast<float>(east(lo, la)));
        vv.push_back(0.1f);
      }
  const std::vector<size_t> start{0, 0, 0}, count{times.size(), lat.size(), lon.size()};
  tv.putVar({0}, {times.size()}, times.data());
  u.putVar(start, count, uu.data());
  v.putVar(start, count, vv.data());
}

}  // namespace oceanrl::testing
