#pragma once

#include <string>

#include "ocean/FlowField.h"
#include "ocean/OceanReader.h"

namespace oceanrl {

// Human text of `oceanrl info FILE.nc`: family, velocity variables, grid, region, vertical
// levels, times, and (from `field`, usually the surface slice over all times) land fraction
// and current speed range.
std::string describeDataset(const DatasetInfo& info, const FlowField& field);

// One line for `oceanrl info FILE.nc --at LON,LAT`, at the field's first time:
// "u = 0.123 m/s east, v = -0.045 m/s north, speed 0.131 m/s at ...",
// "land / no data at ..." or "outside the region ...".
std::string describePoint(const FlowField& field, LonLat where);

}  // namespace oceanrl
