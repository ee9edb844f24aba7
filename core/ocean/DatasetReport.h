// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>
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

// The same report as JSON (`oceanrl info FILE.nc --json`): path, family, u/v variables,
// velocity_frame, native_grid [nx, ny], lon_range, lat_range, field_grid [nx, ny],
// spacing_m [dx, dy], vertical {kind, levels, depth_interpolation, note}, times {count,
// first, last, step_s, units, calendar, values (ISO)}, land_fraction, speed_mps [min, max]
// (null without water), layer, notes.
nlohmann::json datasetReportJson(const DatasetInfo& info, const FlowField& field);

// `--at LON,LAT --json`: lon, lat, status ("water", "land", "outside"), and for water
// u_mps, v_mps, speed_mps and time.
nlohmann::json pointReportJson(const FlowField& field, LonLat where);

}  // namespace oceanrl
