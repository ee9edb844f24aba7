// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/OgrSupport.h"

#include <cpl_error.h>
#include <gdal.h>

#include <mutex>

namespace oceanrl {

QuietGdal::QuietGdal() {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  CPLPushErrorHandler(CPLQuietErrorHandler);
}

QuietGdal::~QuietGdal() { CPLPopErrorHandler(); }

GDALDatasetUniquePtr openVectorFile(const std::string& path) {
  return GDALDatasetUniquePtr(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY,
                                                nullptr, nullptr, nullptr));
}

OGRSpatialReference wgs84LonLat() {
  OGRSpatialReference wgs84;
  wgs84.SetWellKnownGeogCS("WGS84");
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return wgs84;
}

std::unique_ptr<OGRCoordinateTransformation> toWgs84(OGRLayer& layer, bool* failed) {
  *failed = false;
  const OGRSpatialReference* srs = layer.GetSpatialRef();
  if (srs == nullptr) return nullptr;
  OGRSpatialReference from(*srs);
  from.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  const OGRSpatialReference wgs84 = wgs84LonLat();
  if (from.IsSame(&wgs84)) return nullptr;
  std::unique_ptr<OGRCoordinateTransformation> t(OGRCreateCoordinateTransformation(&from, &wgs84));
  *failed = !t;
  return t;
}

}  // namespace oceanrl
