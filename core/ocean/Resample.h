// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ocean/FlowField.h"

namespace oceanrl {

// East/north currents on the file's own horizontal points, before they become a FlowField.
// Arrays are row-major [j][i] with size ny*nx; NaN means "no data" (land, fill, gap, below
// the seabed). One east/north array per model time of the slice.
struct NativeSlice {
  int nx = 0, ny = 0;
  std::vector<double> lon, lat;
  std::vector<std::vector<double>> east, north;
  std::vector<double> times;  // Unix seconds, one per east/north array
  // ny*nx, 1 where the file says the point is land (its mask, a declared fill value at every
  // time, the seabed); a point without data that is not land is no data. Empty: every point
  // without data is land.
  std::vector<std::uint8_t> land;
};

// How the native points were put onto the FlowField grid (for DatasetInfo notes).
struct GridMapping {
  bool resampled = false;  // false: the native grid was regular in lon/lat and used as is
  double spacingMetres = 0.0;
  std::string description;
};

// True when lon depends only on i, lat only on j, and both are evenly spaced to within 5% of
// a step everywhere, so nodes can be used directly without interpolation.
bool isRegularLonLatGrid(const std::vector<double>& lon, const std::vector<double>& lat, int nx,
                         int ny);

// Builds the FlowField: direct copy for a regular lon/lat grid (flipped to ascending order if
// needed), else the curvilinear resampler. The projection is centred on the middle of the
// lon/lat bounding box. A node is water when it has data at every time of the slice.
FlowField buildFlowField(const NativeSlice& slice, GridMapping* mapping = nullptr);

// Curvilinear resampler. Target nodes cover the bounding box of the source points in the local
// metric plane with a spacing equal to the median distance between neighbouring source
// points. A node takes the bilinear value of the source quad that contains it (quad found by
// rasterising each quad's bounding box, position inside it by Newton inverse bilinear).
// It is no-data when it lies outside every quad or when any of that quad's four corners
// lacks data at any time: coasts erode by at most one native cell, never invent water.
FlowField resampleCurvilinear(const NativeSlice& slice, GridMapping* mapping = nullptr);

// Angle (radians, counter-clockwise from east) of the grid's +i direction at every point,
// from neighbouring lon/lat points (centred difference inside, one-sided at the edges).
std::vector<double> gridAngleFromLonLat(const std::vector<double>& lon,
                                        const std::vector<double>& lat, int nx, int ny);

// Rotates grid-relative (along +i, along +j) components to east/north in place, given the
// angle of +i from east. NaN stays NaN.
void rotateToEastNorth(std::vector<double>& u, std::vector<double>& v,
                       const std::vector<double>& angle);

}  // namespace oceanrl
