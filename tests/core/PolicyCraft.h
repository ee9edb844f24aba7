// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Tests alter policy files as a crafted or damaged file would be. The program writes them
// from memory, and such a file cannot be reopened for writing; a plain on-disk copy can.
#include <cstdio>
#include <netcdf>
#include <string>
#include <vector>

#include "../support/NcFiles.h"

namespace oceanrl::testing {

// Rewrites `path` as an ordinary NetCDF-4 file with the same dimensions, variables,
// attributes and values (double, int, byte and float variables, as policy.nc holds).
inline void makeEditablePolicy(const std::string& path) {
  const std::string tmp = path + ".editable";
  copyNetcdf(path, tmp, netCDF::NcFile::nc4);
  std::rename(tmp.c_str(), path.c_str());
}

}  // namespace oceanrl::testing
