// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "ocean/Projection.h"

namespace oceanrl {

// Water depth on a regular longitude/latitude grid (a GEBCO subset, a GMT or GDAL grid),
// metres positive down: land is negative, unknown NaN.
struct Bathymetry {
  std::string file;
  std::string variable;          // as found: "elevation", "depth", ...
  std::vector<double> lon, lat;  // ascending
  std::vector<float> depth;      // [j * lon.size() + i]
  // Bilinear depth at `p` (longitudes taken into the grid's range, e.g. 242 for -118);
  // NaN outside the grid or beside an unknown node.
  double depthAt(LonLat p) const;
};

// Reads `path` (CF netCDF): 1-D longitude and latitude coordinates (lon/longitude/x,
// lat/latitude/y, or by standard_name) and one 2-D variable over them: `elevation`, `z` or
// GDAL's `Band1` (positive up, as GEBCO writes it) or `depth`, `h`, `bathymetry`, `deptho`
// (positive down; a positive="up" attribute turns either round). Fill values are unknown.
// Read in a child process like every data file. DataError naming the file when it has none
// of these, when its coordinates are not ascending or descending, or when it needs more
// memory than the read limit.
Bathymetry readBathymetry(const std::string& path);

}  // namespace oceanrl
