// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "ocean/OceanReader.h"
#include "ocean/ReaderSupport.h"
#include "ocean/Resample.h"

namespace oceanrl {

// Regular-grid family: 1-D or 2-D lon/lat, optional depth axis (positive down), optional time.
// Covers CF-style products (GLORYS, HYCOM/RTOFS, regridded CA ROMS, HF radar, SFBOFS
// regulargrid) and post-processed z-level files on projected grids (Arctic-20km), whose
// x/y velocities are rotated to east/north with the grid angle taken from lon/lat.
class GridReader : public OceanReader {
 public:
  // Throws DataError when the file has no recognisable velocities or coordinates.
  explicit GridReader(const std::string& path);
  DatasetInfo info() const override { return info_; }
  FlowField read(const SliceRequest& request) const override {
    return detail::flowFieldOfSlice(readNative(request), info_, request, path_);
  }
  // East/north at the file's own horizontal points (before resampling), for tests and tools.
  NativeSlice readNative(const SliceRequest& request) const;

 private:
  std::string path_;
  DatasetInfo info_;
  std::string uName_, vName_, lonName_, latName_, maskName_;
  bool fillDeclared_ = false;  // u has a _FillValue/missing_value: without a mask it marks land
  bool gridRelative_ = false;  // velocities along the grid's x/y axes, not east/north
  bool lonLat2d_ = false;
  int nx_ = 0, ny_ = 0, nt_ = 1, nz_ = 0;
  // Position of each role in the velocity variable's dimensions (-1 = absent).
  int timeAxis_ = -1, depthAxis_ = -1;
  size_t rank_ = 0;
  std::vector<double> depths_;   // positive down, ascending
  std::vector<int> depthOrder_;  // file level index for each entry of depths_
  // 1-D longitudes that are not monotonic once read as -180..180 (a 0..360 file cut
  // across the prime meridian): file column of each column west to east; empty = as stored.
  std::vector<int> lonOrder_;
};

}  // namespace oceanrl
