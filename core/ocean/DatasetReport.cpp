// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/DatasetReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "ocean/CfTime.h"

namespace oceanrl {
namespace {

std::string fmt(const char* format, double a) {
  char text[64];
  std::snprintf(text, sizeof text, format, a);
  return text;
}

std::string lonText(double lon) { return fmt("%.3f", std::fabs(lon)) + (lon < 0 ? "W" : "E"); }
std::string latText(double lat) { return fmt("%.3f", std::fabs(lat)) + (lat < 0 ? "S" : "N"); }

// Lowest and highest current speed over the water nodes of every time; lo < 0 without water.
void speedRange(const FlowField& field, double* lo, double* hi) {
  *lo = -1;
  *hi = 0;
  for (int t = 0; t < field.nt(); ++t)
    for (int j = 0; j < field.ny(); ++j)
      for (int i = 0; i < field.nx(); ++i)
        if (field.waterNode(j, i)) {
          const double s = std::hypot(field.u(t, j, i), field.v(t, j, i));
          *lo = *lo < 0 ? s : std::min(*lo, s);
          *hi = std::max(*hi, s);
        }
}

std::string durationText(double seconds) {
  if (std::fabs(seconds - std::round(seconds / 86400) * 86400) < 1 && seconds >= 86400)
    return fmt("%g day(s)", std::round(seconds / 86400));
  if (seconds >= 3600) return fmt("%.4g h", seconds / 3600.0);
  return fmt("%.4g s", seconds);
}

}  // namespace

std::string describeDataset(const DatasetInfo& info, const FlowField& field) {
  std::ostringstream out;
  out << "File:        " << info.path << "\n";
  out << "Data family: " << info.family << "\n";
  out << "Velocities:  " << info.uVariable << " / " << info.vVariable << " (" << info.velocityFrame
      << ")\n";
  out << "Native grid: " << info.nativeNx << " x " << info.nativeNy << " points\n";
  out << "Region:      lon " << lonText(info.lonMin) << " .. " << lonText(info.lonMax) << ", lat "
      << latText(info.latMin) << " .. " << latText(info.latMax) << "\n";
  out << "Field grid:  " << field.nx() << " x " << field.ny() << " nodes, "
      << fmt("%.0f", field.dx()) << " x " << fmt("%.0f", field.dy()) << " m ("
      << fmt("%.1f", (field.xMax() - field.xMin()) / 1000) << " x "
      << fmt("%.1f", (field.yMax() - field.yMin()) / 1000) << " km)\n";
  out << "Vertical:    " << info.verticalKind;
  if (!info.levels.empty()) {
    out << ", " << info.levels.size() << (info.verticalKind == "s-levels" ? " s-levels" : " levels")
        << ":";
    const size_t shown = std::min<size_t>(info.levels.size(), 12);
    for (size_t k = 0; k < shown; ++k) out << " " << fmt("%g", info.levels[k]);
    if (shown < info.levels.size()) out << " ...";
    if (info.verticalKind != "s-levels") out << " m";
  }
  out << "\n";
  out << "Depth:       " << (info.depthInterpolation ? "--depth M available" : "surface only")
      << (info.depthNote.empty() ? "" : " (" + info.depthNote + ")") << "\n";
  out << "Times:       " << info.times.size();
  if (!info.times.empty()) {
    out << ", first " << isoUtc(info.times.front()) << ", last " << isoUtc(info.times.back());
    if (info.times.size() > 1)
      out << ", step "
          << durationText((info.times.back() - info.times.front()) /
                          static_cast<double>(info.times.size() - 1));
  }
  out << "\n";
  if (!info.timeUnits.empty())
    out << "Time units:  \"" << info.timeUnits << "\", calendar " << info.calendar << "\n";
  out << "Land/no data: " << fmt("%.1f", 100.0 * field.landFraction()) << "% of nodes\n";
  double lo = -1, hi = 0;
  speedRange(field, &lo, &hi);
  out << "Speed:       ";
  if (lo < 0)
    out << "no water nodes\n";
  else
    out << fmt("%.3f", lo) << " .. " << fmt("%.3f", hi) << " m/s (" << field.origin().verticalLabel
        << ")\n";
  if (!info.notes.empty()) {
    out << "Notes:\n";
    for (const auto& note : info.notes) out << "  - " << note << "\n";
  }
  return out.str();
}

nlohmann::json datasetReportJson(const DatasetInfo& info, const FlowField& field) {
  using nlohmann::json;
  json times = json::array();
  for (const double t : info.times) times.push_back(isoUtc(t));
  double lo = -1, hi = 0;
  speedRange(field, &lo, &hi);
  json j;
  j["path"] = info.path;
  j["family"] = info.family;
  j["u_variable"] = info.uVariable;
  j["v_variable"] = info.vVariable;
  j["velocity_frame"] = info.velocityFrame;
  j["native_grid"] = {info.nativeNx, info.nativeNy};
  j["lon_range"] = {info.lonMin, info.lonMax};
  j["lat_range"] = {info.latMin, info.latMax};
  j["field_grid"] = {field.nx(), field.ny()};
  j["spacing_m"] = {field.dx(), field.dy()};
  j["vertical"] = {{"kind", info.verticalKind},
                   {"levels", info.levels},
                   {"depth_interpolation", info.depthInterpolation},
                   {"note", info.depthNote}};
  j["times"] = {{"count", info.times.size()},
                {"first", info.times.empty() ? json(nullptr) : json(isoUtc(info.times.front()))},
                {"last", info.times.empty() ? json(nullptr) : json(isoUtc(info.times.back()))},
                {"step_s", info.times.size() > 1 ? json((info.times.back() - info.times.front()) /
                                                        static_cast<double>(info.times.size() - 1))
                                                 : json(nullptr)},
                {"units", info.timeUnits},
                {"calendar", info.calendar},
                {"values", times}};
  j["land_fraction"] = field.landFraction();
  j["speed_mps"] = lo < 0 ? json(nullptr) : json({lo, hi});
  j["layer"] = field.origin().verticalLabel;
  j["notes"] = info.notes;
  return j;
}

nlohmann::json pointReportJson(const FlowField& field, LonLat where) {
  nlohmann::json j = {{"lon", where.lon}, {"lat", where.lat}};
  const Vec2 p = field.projection().toXY(where);
  if (!field.inside(p.x, p.y)) {
    j["status"] = "outside";
  } else if (!field.isWater(p.x, p.y)) {
    j["status"] = "land";
  } else {
    const Vec2 c = field.velocity(p.x, p.y, 0);
    j["status"] = "water";
    j["u_mps"] = c.x;
    j["v_mps"] = c.y;
    j["speed_mps"] = std::hypot(c.x, c.y);
    j["time"] = field.times().empty() ? nlohmann::json(nullptr)
                                      : nlohmann::json(isoUtc(field.times().front()));
  }
  return j;
}

std::string describePoint(const FlowField& field, LonLat where) {
  // Shown in the field's longitude convention, whichever the user typed.
  const double lon0 = field.projection().lon0();
  where.lon = lon0 + std::remainder(where.lon - lon0, 360.0);
  const std::string at = lonText(where.lon) + " " + latText(where.lat);
  const Vec2 p = field.projection().toXY(where);
  if (!field.inside(p.x, p.y)) return "outside the region: " + at;
  if (!field.isWater(p.x, p.y)) return "land / no data at " + at;
  const Vec2 c = field.velocity(p.x, p.y, 0);
  return "u = " + fmt("%.3f", c.x) + " m/s east, v = " + fmt("%.3f", c.y) + " m/s north, speed " +
         fmt("%.3f", std::hypot(c.x, c.y)) + " m/s at " + at +
         (field.times().empty() ? "" : " (" + isoUtc(field.times().front()) + ")");
}

}  // namespace oceanrl
