// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "ocean/Projection.h"

namespace oceanrl {

// A path read from a file another tool (or oceanrl) wrote: its points in order, lon/lat.
struct PathFile {
  std::vector<LonLat> points;
  std::string format;  // "GPX track", "GeoJSON line", "QGroundControl plan", ...
};

// Reads the path of `path`, whichever tool wrote it:
// - a QGroundControl plan (.plan, JSON): the mission's waypoint items (NAV_WAYPOINT and the
//   other commands whose params 5 and 6 are latitude and longitude), in order;
// - a waypoint CSV (.csv, .txt): a header naming the longitude and latitude columns (lon,
//   lng, longitude, x / lat, latitude, y), one point per row;
// - anything GDAL/OGR reads (GPX, GeoJSON, KML, GeoPackage, Shapefile ...): the first line
//   (a GPX track or route, a LineString; the parts of a multi-line joined), else its points
//   in order (GPX waypoints), in WGS 84.
// Read in a child process like every other untrusted file. DataError naming the file when it
// cannot be read, holds fewer than two points, or a point that is not a longitude and
// latitude.
PathFile readPathFile(const std::string& path);

}  // namespace oceanrl
