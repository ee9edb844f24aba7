// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "ocean/Projection.h"

namespace oceanrl {

// One polygon a vehicle must not enter: its outer ring, then its holes, in longitude and
// latitude (WGS 84); `name` is the feature's name field, else "feature FID".
struct NoGoArea {
  std::string file;
  std::string name;
  std::vector<std::vector<LonLat>> rings;
};

// The polygons of a vector file GDAL/OGR reads (GeoJSON, KML, GeoPackage, Shapefile and the
// other OGR formats), every layer, transformed from the layer's CRS to WGS 84 longitude and
// latitude. Multipolygons and collections give one area per polygon; curves are made
// linear. Read in a child process like every other untrusted file (ocean/IsolatedRead).
// DataError, naming the file (and the feature), for a file that is missing or not a vector
// file, one that holds no polygon, a feature that is not a polygon (a line, a point), a
// point that is not a longitude and latitude, a CRS that cannot be turned into WGS 84, or
// more than 10 million points.
std::vector<NoGoArea> readNoGoAreas(const std::string& path);

// Several files, "A.geojson,B.kml" (the setting's form); empty for "".
std::vector<NoGoArea> readNoGoFiles(const std::string& list);
std::vector<std::string> noGoFileList(const std::string& list);

}  // namespace oceanrl
