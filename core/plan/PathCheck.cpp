// SPDX-License-Identifier: GPL-3.0-or-later
#include "plan/PathCheck.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "Errors.h"
#include "plan/OptimalPlanner.h"

namespace oceanrl {
namespace {

std::string lonLatText(LonLat p) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6f,%.6f", p.lon, p.lat);
  return text;
}

bool isHard(ObstacleKind k) { return k != ObstacleKind::Clear && k != ObstacleKind::Clearance; }

std::string whatOf(const ObstacleMap& map, ObstacleKind kind, double x, double y) {
  switch (kind) {
    case ObstacleKind::Model:
      return "the model's land or no data (or outside the field)";
    case ObstacleKind::Coast:
      return "land by the GSHHG shoreline";
    case ObstacleKind::NoGo: {
      const NoGoArea* a = map.noGoAreaNear(x, y);
      return a ? "the no-go area '" + a->name + "' (" + a->file + ")" : "a no-go area";
    }
    case ObstacleKind::Shallow: {
      std::ostringstream s;
      s << "water shallower than " << map.shallowLimit() << " m ("
        << (map.bathymetry() ? map.bathymetry()->file : "?") << ")";
      return s.str();
    }
    case ObstacleKind::Clearance: {
      std::ostringstream s;
      s << "the clearance of " << map.clearance() << " m";
      return s.str();
    }
    case ObstacleKind::Clear:
      break;
  }
  return "clear water";
}

// The currents the field gives at `settings.data`'s hour, or from it on in time: the rule
// the environment follows (sim/Environment), for a path that has no mission.
struct Currents {
  Currents(const FlowField& f, const DataSettings& data) : field(f) {
    const int nt = f.nt();
    const int hour = data.timeIndex - f.firstTimeIndex();
    if (hour < 0 || hour >= nt)
      throw SettingsError("time index " + std::to_string(data.timeIndex) +
                          " is out of range: the field has " + std::to_string(nt) + " time(s), " +
                          std::to_string(f.firstTimeIndex()) + " to " +
                          std::to_string(f.firstTimeIndex() + nt - 1));
    timeVarying = data.timeVarying && nt > 1;
    index = timeVarying ? 0 : hour;
    loop = data.pastLastTime == PastLastTime::Loop;
    start = timeVarying ? f.times()[hour] - f.times().front() : 0.0;
    span = f.times().back() - f.times().front();
  }
  Vec2 at(double x, double y, double elapsed) const {
    if (!timeVarying) return field.velocity(x, y, index);
    double t = start + elapsed;
    if (loop && span > 0.0) t = std::fmod(t, span);
    return field.velocityAtElapsed(x, y, t);
  }
  const FlowField& field;
  bool timeVarying = false, loop = false;
  int index = 0;
  double start = 0.0, span = 0.0;
};

}  // namespace

PathCheck checkPath(const std::shared_ptr<const FlowField>& field, const RunSettings& settings,
                    const std::vector<LonLat>& points) {
  const auto map = ObstacleMap::forMission(field, settings.environment);
  const LocalProjection& projection = field->projection();
  PathCheck out;
  out.points = points.size();
  std::vector<Vec2> xy;
  for (const LonLat& p : points) xy.push_back(projection.toXY(p));
  Vec2 where{};
  out.minClearance = map->minClearance(xy, &where);
  out.minClearanceAt = projection.toLonLat(where);

  // Crossings: runs of samples (every half raster cell) that are not clear water.
  const double h = 0.5 * map->grid().cell;
  std::optional<PathCrossing> open;
  std::vector<std::string> named;  // the hard obstacles the open run met
  Vec2 last = xy.front();
  double lastAlong = 0.0;
  auto close = [&] {
    if (!open) return;
    open->to = projection.toLonLat(last);
    open->toAlong = lastAlong;
    out.crossings.push_back(*open);
    open.reset();
  };
  for (std::size_t leg = 0; leg + 1 < xy.size(); ++leg) {
    const Vec2 a = xy[leg], b = xy[leg + 1];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    const long samples = std::max(1L, static_cast<long>(std::ceil(length / h)));
    for (long k = leg == 0 ? 0 : 1; k <= samples; ++k) {
      const double t = double(k) / samples;
      const Vec2 p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      const double along = out.lengthMetres + t * length;
      ObstacleKind kind = map->kindAt(p.x, p.y);
      // The set's clearance band errs on the safe side by up to 1.5 cells; a path is told it
      // is inside the clearance only where its measured distance is less.
      if (kind == ObstacleKind::Clearance && map->clearanceAt(p.x, p.y) >= map->clearance())
        kind = ObstacleKind::Clear;
      if (kind == ObstacleKind::Clear) {
        close();
      } else {
        if (!open) {
          open = PathCrossing{kind,
                              whatOf(*map, kind, p.x, p.y),
                              projection.toLonLat(p),
                              {},
                              static_cast<int>(leg),
                              0.0,
                              along,
                              along};
          named.clear();
        } else {
          open->metres += along - lastAlong;
        }
        // A run that reaches land, the model's or a no-go area is named by every one it
        // meets, not by the clearance around them.
        if (isHard(kind)) {
          const std::string what = whatOf(*map, kind, p.x, p.y);
          if (std::find(named.begin(), named.end(), what) == named.end()) {
            named.push_back(what);
            if (!isHard(open->kind)) open->kind = kind;
            open->what.clear();
            for (const std::string& n : named)
              open->what += (open->what.empty() ? "" : " and ") + n;
          }
        }
      }
      last = p;
      lastAlong = along;
    }
    out.lengthMetres += length;
  }
  close();

  // The time along the path: on each leg the vehicle heads so that its track stays on the
  // leg, at ground speed groundSpeed() of the current where it is, when it is.
  const Currents currents(*field, settings.data);
  const double vmax = settings.vehicle.vmax;
  const double ds = std::min(100.0, std::max(h, 1.0));
  double elapsed = 0.0;
  for (std::size_t leg = 0; leg + 1 < xy.size() && out.travelProblem.empty(); ++leg) {
    const Vec2 a = xy[leg], b = xy[leg + 1];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    if (length == 0.0) continue;
    const double ex = (b.x - a.x) / length, ey = (b.y - a.y) / length;
    const long n = std::max(1L, static_cast<long>(std::ceil(length / ds)));
    const double piece = length / n;
    for (long k = 0; k < n; ++k) {
      const double mid = (k + 0.5) * piece;
      const double x = a.x + ex * mid, y = a.y + ey * mid;
      const double speed = groundSpeed(ex, ey, currents.at(x, y, elapsed), vmax);
      if (!(speed > 0.0)) {
        std::ostringstream s;
        s << "the current across leg " << leg + 1 << " near "
          << lonLatText(projection.toLonLat({x, y})) << " is stronger than the vehicle (" << vmax
          << " m/s): the leg cannot be followed";
        out.travelProblem = s.str();
        break;
      }
      elapsed += piece / speed;
    }
  }
  if (out.travelProblem.empty()) out.travelSeconds = elapsed;
  return out;
}

nlohmann::json pathCheckJson(const PathCheck& c) {
  nlohmann::json j;
  j["points"] = c.points;
  j["length_m"] = c.lengthMetres;
  j["min_clearance_m"] = std::isfinite(c.minClearance) ? nlohmann::json(c.minClearance) : nullptr;
  j["min_clearance_at"] = {c.minClearanceAt.lon, c.minClearanceAt.lat};
  nlohmann::json crossings = nlohmann::json::array();
  for (const PathCrossing& x : c.crossings)
    crossings.push_back({{"kind", toString(x.kind)},
                         {"what", x.what},
                         {"from", {x.from.lon, x.from.lat}},
                         {"to", {x.to.lon, x.to.lat}},
                         {"leg", x.leg + 1},
                         {"from_along_m", x.fromAlong},
                         {"to_along_m", x.toAlong},
                         {"length_m", x.metres}});
  j["crossings"] = crossings;
  j["clear"] = c.clear();
  j["travel_time_s"] = c.travelSeconds ? nlohmann::json(*c.travelSeconds) : nullptr;
  j["travel_time_h"] = c.travelSeconds ? nlohmann::json(*c.travelSeconds / 3600.0) : nullptr;
  if (!c.travelProblem.empty()) j["travel_problem"] = c.travelProblem;
  return j;
}

std::string pathCheckText(const PathCheck& c) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << "path: " << c.points << " points, " << c.lengthMetres / 1000.0 << " km\n";
  if (std::isfinite(c.minClearance))
    s << "least clearance: " << std::lround(c.minClearance) << " m at "
      << lonLatText(c.minClearanceAt) << "\n";
  else
    s << "least clearance: no obstacle in the field\n";
  if (c.crossings.empty()) {
    s << "crossings: none\n";
  } else {
    s << "crossings: " << c.crossings.size() << "\n";
    for (std::size_t k = 0; k < c.crossings.size(); ++k) {
      const PathCrossing& x = c.crossings[k];
      s << "  " << k + 1 << ". " << x.what << " from " << lonLatText(x.from) << " to "
        << lonLatText(x.to) << " (" << std::lround(x.metres) << " m, leg " << x.leg + 1 << ")\n";
    }
  }
  if (c.travelSeconds)
    s << "travel time in the currents: " << *c.travelSeconds / 3600.0 << " h ("
      << std::lround(*c.travelSeconds) << " s)\n";
  else
    s << "travel time in the currents: none: " << c.travelProblem << "\n";
  s << (c.clear() ? "result: the path keeps out of every obstacle\n"
                  : "result: the path crosses " + std::to_string(c.crossings.size()) +
                        (c.crossings.size() == 1 ? " obstacle\n" : " obstacles\n"));
  return s.str();
}

}  // namespace oceanrl
