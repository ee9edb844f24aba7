// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Pieces shared by the grid and ROMS readers (not part of the public interface).

#include <netcdf>
#include <string>
#include <vector>

#include "ocean/FlowField.h"
#include "ocean/OceanReader.h"
#include "ocean/Resample.h"

namespace oceanrl::detail {

// Decoded time axis of `timeVar` (int64 read as int64). Fills units/calendar.
std::vector<double> readTimeAxis(const netCDF::NcVar& timeVar, const std::string& path,
                                 std::string& units, std::string& calendar);

// Time indices a request asks for; DataError when out of range.
std::vector<int> selectTimes(const SliceRequest& request, int timeCount, const std::string& path);
// Before a slice is read: DataError naming `path` when `times` hours of nx x ny points
// (east and north as double, then the field's float pairs) would need more than the read
// memory limit (ocean/IsolatedRead.h), with the size they would need.
void requireSliceMemory(const std::string& path, std::size_t times, int nx, int ny);

// Throws DataError unless times are strictly increasing (FlowField's contract).
void checkIncreasing(const std::vector<double>& times, const std::string& path);

// Throws DataError when a latitude of `name` lies outside -90..90 degrees.
void checkLatitudes(const std::vector<double>& lat, const std::string& name,
                    const std::string& path);

// The permutation that sorts a 1-D coordinate ascending, or empty when it is already
// monotonic (either way round; the field builder flips a descending axis itself).
std::vector<int> ascendingOrder(const std::vector<double>& axis);

// Puts the columns of every row of a slice (positions and currents) in the order `columns`
// (file column of each new column).
void reorderColumns(NativeSlice& slice, const std::vector<int>& columns);

// "surface" or "5 m".
std::string verticalLabel(const SliceRequest& request);

FieldOrigin makeOrigin(const DatasetInfo& info, const SliceRequest& request);

// Called in a catch (...) block: rethrows a DataError as it is and any other library
// exception as a DataError prefixed with the file's path.
[[noreturn]] void rethrowNamingFile(const std::string& path);

// The FlowField of a native slice (regular or resampled), with its origin; DataError messages
// are prefixed with the file's path. Both readers' read() end here.
FlowField flowFieldOfSlice(const NativeSlice& slice, const DatasetInfo& info,
                           const SliceRequest& request, const std::string& path);

// Value at depth `target` (m, positive down) from values at increasing depths. Shallower than
// the first level: the first level's value. Deeper than the last level, or next to a level
// without data: NaN ("below the deepest valid value").
double interpolateInDepth(const double* depths, const double* values, int levelCount,
                          double target);

// The levels interpolateInDepth uses for `target`: lower < 0 = none (NaN); upper < 0 = the
// value at lower as is; else values[lower] + weight * (values[upper] - values[lower]), NaN
// when either is missing. Lets readers read only those levels.
struct DepthBracket {
  int lower = -1, upper = -1;
  double weight = 0.0;
};
DepthBracket bracketInDepth(const double* depths, int levelCount, double target);
double valueInBracket(const DepthBracket& b, double lowerValue, double upperValue);

// Currents faster than this are treated as undeclared fill (HYCOM-style 1e30, netCDF default
// fill 9.97e36): no real ocean current comes near it.
inline constexpr double kImplausibleSpeed = 100.0;

std::string formatDegrees(double angleRadians);

}  // namespace oceanrl::detail
