// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Tests alter policy files as a crafted or damaged file would be. The program writes them
// from memory, and such a file cannot be reopened for writing; a plain on-disk copy can.
#include <netcdf.h>

#include <cstdio>
#include <netcdf>
#include <string>
#include <vector>

namespace oceanrl::testing {

// Copies one attribute through `put` (a putAtt of a file or variable): text as text.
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

// Rewrites `path` as an ordinary NetCDF-4 file with the same dimensions, variables,
// attributes and values (double, int, byte and float variables, as policy.nc holds).
inline void makeEditablePolicy(const std::string& path) {
  const std::string tmp = path + ".editable";
  {
    netCDF::NcFile in(path, netCDF::NcFile::read);
    netCDF::NcFile out(tmp, netCDF::NcFile::replace, netCDF::NcFile::nc4);
    for (const auto& [name, att] : in.getAtts())
      copyAtt(att, [&](auto&&... a) { out.putAtt(a...); });
    for (const auto& [name, dim] : in.getDims()) out.addDim(name, dim.getSize());
    for (const auto& [name, var] : in.getVars()) {
      std::vector<netCDF::NcDim> dims;
      size_t count = 1;
      for (const auto& d : var.getDims()) {
        dims.push_back(out.getDim(d.getName()));
        count *= d.getSize();
      }
      netCDF::NcVar v = out.addVar(name, var.getType(), dims);
      for (const auto& [an, att] : var.getAtts())
        copyAtt(att, [&](auto&&... a) { v.putAtt(a...); });
      std::vector<char> data(count * var.getType().getSize());
      if (!data.empty()) {
        // Raw values, whatever the type (the C++ API converts, and refuses text).
        nc_get_var(in.getId(), var.getId(), data.data());
        nc_put_var(out.getId(), v.getId(), data.data());
      }
    }
  }
  std::rename(tmp.c_str(), path.c_str());
}

}  // namespace oceanrl::testing
