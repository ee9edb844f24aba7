// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "ocean/Projection.h"

namespace oceanrl {

// A longitude/latitude box; lonMin < lonMax in the field's own longitude convention.
struct GeoBox {
  double lonMin = 0, lonMax = 0, latMin = 0, latMax = 0;
};

// The shoreline between land and sea (GSHHG level 1, Wessel & Smith) inside a box, as
// polylines in the box's longitude convention, from one GSHHG "binned" netCDF file
// (binned_GSHHS_<r>.nc, r = c, l, i, h or f, as GMT and Debian's gmt-gshhg packages
// install them). The file stores the world in square bins; each bin holds pieces of
// shoreline whose points are 16-bit offsets from the bin's south-west corner. Pieces are cut
// where they leave the box (plus `margin` degrees), so each polyline is one stretch of coast.
struct Shoreline {
  std::vector<std::vector<LonLat>> lines;
  std::string path;     // the file read
  char resolution = 0;  // c, l, i, h or f
};

// Reads `path`; DataError for a file that is not a binned GSHHG file or whose indices do not
// fit its own arrays.
Shoreline readGshhgShoreline(const std::string& path, const GeoBox& box, double margin = 0.05);

// The GSHHG file to draw `box` with: the finest resolution whose detail suits the box's size
// (full below 1 degree across, high below 4, intermediate below 20, low below 60, else
// crude), or the nearest coarser or finer one installed. Looks in $OCEANRL_GSHHG_DIR, then
// the folders Debian's packages use. Empty when none is installed.
std::string findGshhgFile(const GeoBox& box);

}  // namespace oceanrl
