// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/ReaderSupport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <type_traits>

#include "ocean/CfTime.h"
#include "ocean/IsolatedRead.h"
#include "ocean/NcVariable.h"
#include "ocean/NetcdfErrors.h"

namespace oceanrl::detail {

std::vector<double> readTimeAxis(const netCDF::NcVar& timeVar, const std::string& path,
                                 std::string& units, std::string& calendar) {
  const std::string name = timeVar.getName();
  units = textAttribute(timeVar, "units");
  calendar = textAttribute(timeVar, "calendar");
  CfTimeUnits parsed;
  try {
    parsed = parseCfTimeUnits(units, calendar, name);
  } catch (const DataError& e) {
    throw DataError(path + ": " + e.what());
  }
  std::vector<double> out;
  // valid_min/valid_max are deliberately ignored: GLORYS declares valid_max equal to its
  // first time, which would hide every later time.
  if (timeVar.getType() == netCDF::ncInt64 || timeVar.getType() == netCDF::ncInt ||
      timeVar.getType() == netCDF::ncShort) {
    for (long long v : readInt64(timeVar, path))
      out.push_back(cfToUnixSeconds(parsed, static_cast<std::int64_t>(v)));
  } else {
    for (double v : readUnpacked(timeVar, path)) {
      if (!std::isfinite(v))
        throw DataError(path + ": time variable '" + name + "' holds a missing value");
      out.push_back(cfToUnixSeconds(parsed, v));
    }
  }
  for (const double t : out)
    if (std::isnan(t))
      throw DataError(path + ": time variable '" + name + "' holds a value too far from " + units +
                      " to be a date");
  return out;
}

std::vector<int> selectTimes(const SliceRequest& request, int timeCount, const std::string& path) {
  std::vector<int> out;
  if (request.timeIndex) {
    if (*request.timeIndex < 0 || *request.timeIndex >= timeCount)
      throw DataError(path + ": time index " + std::to_string(*request.timeIndex) +
                      " out of range (the file has " + std::to_string(timeCount) + " times)");
    out.push_back(*request.timeIndex);
  } else if (request.timeRange) {
    const auto [first, last] = *request.timeRange;
    if (first < 0 || last < first || last >= timeCount)
      throw DataError(path + ": time range " + std::to_string(first) + "," + std::to_string(last) +
                      " out of range (the file has " + std::to_string(timeCount) + " times, 0 to " +
                      std::to_string(timeCount - 1) + ")");
    for (int t = first; t <= last; ++t) out.push_back(t);
  } else {
    for (int t = 0; t < timeCount; ++t) out.push_back(t);
  }
  return out;
}

void checkIncreasing(const std::vector<double>& times, const std::string& path) {
  for (size_t k = 1; k < times.size(); ++k)
    if (!(times[k] > times[k - 1]))
      throw DataError(path + ": model times are not strictly increasing (time " +
                      std::to_string(k) + ")");
}

void checkLatitudes(const std::vector<double>& lat, const std::string& name,
                    const std::string& path) {
  for (double v : lat)
    if (std::isfinite(v) && (v > 90.0 || v < -90.0)) {
      char text[64];
      std::snprintf(text, sizeof text, "%g", v);
      throw DataError(path + ": latitude '" + name + "' holds " + text +
                      ", outside -90..90 degrees (not a latitude in degrees north?)");
    }
}

std::vector<int> ascendingOrder(const std::vector<double>& axis) {
  bool up = true, down = true;
  for (size_t k = 1; k < axis.size(); ++k) {
    up = up && axis[k] >= axis[k - 1];
    down = down && axis[k] <= axis[k - 1];
  }
  if (up || down) return {};
  std::vector<int> order(axis.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return axis[a] < axis[b]; });
  return order;
}

void reorderColumns(NativeSlice& s, const std::vector<int>& columns) {
  auto apply = [&](auto& a) {
    std::vector<typename std::decay_t<decltype(a)>::value_type> row(s.nx);
    for (int j = 0; j < s.ny; ++j) {
      auto* p = a.data() + static_cast<size_t>(j) * s.nx;
      for (int i = 0; i < s.nx; ++i) row[i] = p[columns[i]];
      std::copy(row.begin(), row.end(), p);
    }
  };
  apply(s.lon);
  apply(s.lat);
  for (auto& e : s.east) apply(e);
  for (auto& n : s.north) apply(n);
  if (!s.land.empty()) apply(s.land);
}

std::string verticalLabel(const SliceRequest& request) {
  if (request.surface) return "surface";
  char text[32];
  std::snprintf(text, sizeof text, "%g m", request.depthMetres);
  return text;
}

void rethrowNamingFile(const std::string& path) {
  try {
    throw;
  } catch (const DataError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;  // the memory limit's message (ocean/IsolatedRead)
  } catch (const std::exception& e) {
    const std::string problem = netcdfProblemOf(e);
    throw DataError(path + ": " + (problem.empty() ? std::string(e.what()) : problem));
  }
}

void requireSliceMemory(const std::string& path, std::size_t times, int nx, int ny) {
  const double bytes = double(times) * double(nx) * double(ny) * (2 * 8 + 2 * 4);
  requireReadMemory(path, bytes,
                    "the slice (" + std::to_string(times) + (times == 1 ? " time" : " times") +
                        " of " + std::to_string(nx) + " x " + std::to_string(ny) + " points)");
}

FieldOrigin makeOrigin(const DatasetInfo& info, const SliceRequest& request) {
  FieldOrigin o;
  o.path = info.path;
  o.family = info.family;
  o.uVariable = info.uVariable;
  o.vVariable = info.vVariable;
  o.surface = request.surface;
  o.depthMetres = request.surface ? 0.0 : request.depthMetres;
  o.verticalLabel = verticalLabel(request);
  return o;
}

FlowField flowFieldOfSlice(const NativeSlice& slice, const DatasetInfo& info,
                           const SliceRequest& request, const std::string& path) {
  try {
    FlowField field = buildFlowField(slice);
    field.setOrigin(makeOrigin(info, request));
    if (request.timeIndex)
      field.setFirstTimeIndex(*request.timeIndex);
    else if (request.timeRange)
      field.setFirstTimeIndex(request.timeRange->first);
    return field;
  } catch (const DataError& e) {
    throw DataError(path + ": " + e.what());
  }
}

DepthBracket bracketInDepth(const double* depths, int n, double target) {
  DepthBracket b;
  if (n <= 0) return b;
  if (target <= depths[0]) {
    b.lower = 0;
    return b;
  }
  for (int k = 0; k + 1 < n; ++k) {
    if (target > depths[k + 1]) continue;
    if (target == depths[k + 1]) {
      b.lower = k + 1;
      return b;
    }
    b.lower = k;
    b.upper = k + 1;
    b.weight = (target - depths[k]) / (depths[k + 1] - depths[k]);
    return b;
  }
  return b;
}

double valueInBracket(const DepthBracket& b, double lowerValue, double upperValue) {
  if (b.lower < 0) return std::nan("");
  if (b.upper < 0) return lowerValue;
  if (!std::isfinite(lowerValue) || !std::isfinite(upperValue)) return std::nan("");
  return lowerValue + b.weight * (upperValue - lowerValue);
}

double interpolateInDepth(const double* depths, const double* values, int n, double target) {
  const DepthBracket b = bracketInDepth(depths, n, target);
  if (b.lower < 0) return std::nan("");
  return valueInBracket(b, values[b.lower], b.upper < 0 ? 0.0 : values[b.upper]);
}

std::string formatDegrees(double angleRadians) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f deg", angleRadians * 180.0 / kPi);
  return text;
}

}  // namespace oceanrl::detail
