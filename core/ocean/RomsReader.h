// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "ocean/OceanReader.h"
#include "ocean/ReaderSupport.h"
#include "ocean/Resample.h"

namespace oceanrl {

// Native ROMS output on the Arakawa C-grid (history, averages and "2ds" surface files).
// u/v are averaged from their faces to rho points, masked, rotated from grid-relative to
// east/north and, for --depth, interpolated between s-levels whose depths come from the
// ROMS vertical transform. Positions are taken only from lon_rho/lat_rho.
class RomsReader : public OceanReader {
 public:
  // `gridPath`: the model's grid file, for the coordinates, masks, angle, h and s-coordinate
  // parameters the history file lacks (its own variables come first).
  explicit RomsReader(const std::string& path, const std::string& gridPath = "");
  DatasetInfo info() const override { return info_; }
  FlowField read(const SliceRequest& request) const override {
    return detail::flowFieldOfSlice(readNative(request), info_, request, path_);
  }
  // East/north at the file's own horizontal points (before resampling), for tests and tools.
  NativeSlice readNative(const SliceRequest& request) const;

 private:
  // East/north at rho points for one s-level (or the surface field) of one time.
  void facesToRho(const std::vector<double>& uFaces, const std::vector<double>& vFaces,
                  std::vector<double>& east, std::vector<double>& north) const;

  std::string path_, gridPath_;
  DatasetInfo info_;
  std::string uName_, vName_, zetaName_;
  int nx_ = 0, ny_ = 0;     // rho points
  int xiU_ = 0, etaV_ = 0;  // u columns, v rows (cut-outs keep xi_u == xi_rho)
  int nt_ = 1, ns_ = 0;     // ns_ == 0: surface-only variables (u_sur)
  int timeAxis_ = -1;
  int surfaceLevel_ = 0;
  std::vector<double> lon_, lat_, maskRho_, maskU_, maskV_, angle_;
  // Vertical transform (empty Cs_r when depth interpolation is unavailable).
  std::vector<double> sRho_, csR_, h_;
  double hc_ = 0.0;
  int vtransform_ = 1;
  bool fullColumn_ = false;  // the file holds every s-level down to the bottom
  std::string depthMissing_;
};

}  // namespace oceanrl
