// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <memory>
#include <string>

namespace oceanrl {

// GDAL/OGR as oceanrl's vector readers use it (ocean/NoGoAreas, io/PathFile): drivers
// registered once, GDAL's own messages silenced while a reader lives (they name GDAL's
// files and lines, not the user's problem).
class QuietGdal {
 public:
  QuietGdal();
  ~QuietGdal();
  QuietGdal(const QuietGdal&) = delete;
  QuietGdal& operator=(const QuietGdal&) = delete;
};

// `path` opened read-only as a vector dataset; null when GDAL cannot read it.
GDALDatasetUniquePtr openVectorFile(const std::string& path);

// WGS 84 longitude/latitude in that order (OAMS_TRADITIONAL_GIS_ORDER).
OGRSpatialReference wgs84LonLat();

// The transform from `layer`'s coordinate system to WGS 84 lon/lat; null when the layer has
// none or is already in it. `*failed` is set when one is needed but cannot be made.
std::unique_ptr<OGRCoordinateTransformation> toWgs84(OGRLayer& layer, bool* failed);

}  // namespace oceanrl
