// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "Errors.h"
#include "ocean/FlowField.h"

namespace oceanrl {

// What a file holds, as the reader understood it (printed by `oceanrl info`).
struct DatasetInfo {
  std::string path;
  std::string family;  // "ROMS native (C-grid)" or "regular grid"
  std::string uVariable, vVariable;
  std::string velocityFrame;       // "east/north" or "grid-relative, rotated by angle" ...
  int nativeNx = 0, nativeNy = 0;  // size of the file's own horizontal grid
  double lonMin = 0, lonMax = 0, latMin = 0, latMax = 0;
  std::string verticalKind;    // "surface only", "z-levels", "s-levels", ...
  std::vector<double> levels;  // depths in m (positive down) for z-levels; s values for s-levels
  bool depthInterpolation = false;  // --depth M works for this file
  std::string depthNote;            // why not, when it does not
  // The greatest depth below the surface (m) at which the file has data anywhere: the
  // deepest z-level, or the deepest s-level held over the deepest water (free surface at 0).
  // NaN when not known.
  double deepestMetres = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> times;  // seconds since 1970-01-01T00:00:00Z
  std::string timeUnits, calendar;
  std::vector<std::string> notes;  // quirks detected and handled
};

// Which slice of the file to turn into a FlowField.
struct SliceRequest {
  bool surface = true;
  double depthMetres = 0.0;      // used when !surface; positive down
  std::optional<int> timeIndex;  // one model time; nullopt = every time (time-varying)
  // With timeIndex nullopt: only the model times first..last (indices, both inclusive).
  std::optional<std::pair<int, int>> timeRange;
};

// One reader per data family; the rest of the program only sees FlowField.
class OceanReader {
 public:
  virtual ~OceanReader() = default;
  virtual DatasetInfo info() const = 0;
  // Throws DataError for an impossible request (time index out of range, depth below the
  // deepest level or not computable for this file).
  virtual FlowField read(const SliceRequest& request) const = 0;
};

// Opens a NetCDF file and picks the reader for its family. Throws DataError for a missing
// file, a non-NetCDF or damaged file, or a file without recognisable velocities.
// `gridPath`: a ROMS grid file for a history file without coordinates (--grid). A list or
// glob of files ("a.nc,b.nc", "his_*.nc") opens as one series (ocean/FileSeries.h).
std::unique_ptr<OceanReader> openOceanFile(const std::string& path,
                                           const std::string& gridPath = "");

// Convenience: open and read in one go.
FlowField loadFlowField(const std::string& path, const SliceRequest& request);

// loadFlowField for a NetCDF file held in memory (`bytes`: the whole file), with the same
// readers and checks; messages name it `displayName`.
FlowField loadFlowFieldFromMemory(std::string_view bytes, const SliceRequest& request,
                                  const std::string& displayName);

}  // namespace oceanrl
