// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/RunData.h"

#include <algorithm>

#include "sim/Environment.h"

namespace oceanrl {

SliceRequest sliceRequestForRun(const RunSettings& s, const DatasetInfo& info) {
  SliceRequest request;
  request.surface = s.data.surface;
  request.depthMetres = s.data.depthMetres;
  const int nt = std::max<int>(1, static_cast<int>(info.times.size()));
  const int start = s.data.timeIndex;
  if (s.data.timeRangeFirst >= 0 || s.data.timeRangeLast >= 0) {
    const int first = s.data.timeRangeFirst, last = s.data.timeRangeLast;
    if (first < 0 || last < first || last >= nt)
      throw SettingsError("time range " + std::to_string(first) + "," + std::to_string(last) +
                          " is out of range: the file has " + std::to_string(nt) +
                          " time(s), 0 to " + std::to_string(nt - 1));
    if (start < first || start > last)
      throw SettingsError("time index " + std::to_string(start) + " is outside the time range " +
                          std::to_string(first) + "," + std::to_string(last));
    request.timeRange = {first, last};
    return request;
  }
  if (start < 0 || start >= nt)
    throw SettingsError("time index " + std::to_string(start) + " is out of range: the field has " +
                        std::to_string(nt) + " time(s), 0 to " + std::to_string(nt - 1));
  if (!s.data.timeVarying || nt == 1) {
    request.timeIndex = start;
    return request;
  }
  // Looping past the last time, time as a tile-coding dimension and random start hours
  // depend on the span of the whole file: those runs read every time.
  if (s.data.pastLastTime == PastLastTime::Loop || s.learner.tileTime ||
      s.learner.randomStartHour) {
    request.timeRange = {0, nt - 1};
    return request;
  }
  // An episode lasts at most maxSteps * dt: read from the start hour to the first model
  // time at or after its end (the currents between the last two are interpolated).
  const double end = info.times[start] + s.environment.maxSteps * s.vehicle.dt;
  int last = start;
  while (last + 1 < nt && info.times[last] < end) ++last;
  request.timeRange = {start, std::max(last, std::min(start + 1, nt - 1))};
  return request;
}

double estimatedLoadBytes(const DatasetInfo& info, int times) {
  const double n = static_cast<double>(info.nativeNx) * info.nativeNy;
  const bool roms = info.family.find("ROMS") != std::string::npos;
  const double perTime = n * (2 * 8.0 + 2 * 4.0);     // native east/north + FlowField u/v
  const double fixed = n * (2 * 8.0 + 2 * 8.0 + 1.0)  // lon/lat, one time's u/v read, water
                       + (roms ? n * 7 * 8.0 : 0.0)   // lon, lat, masks, angle, h, zeta
                       + 12e6;                        // program and netCDF library
  return fixed + perTime * std::max(times, 1);
}

std::shared_ptr<const FlowField> loadRunField(const RunSettings& s, const std::string& path,
                                              bool everyTime) {
  const auto reader = openOceanFile(path, s.data.grid);
  SliceRequest request = sliceRequestForRun(s, reader->info());
  if (everyTime) {
    request.timeIndex.reset();
    request.timeRange.reset();
  }
  return std::make_shared<const FlowField>(reader->read(request));
}

}  // namespace oceanrl
