// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/Environment.h"

#include <sstream>

namespace oceanrl {
namespace {

std::string formatLonLat(LonLat p) {
  std::ostringstream s;
  s.precision(6);
  s << p.lon << "," << p.lat;
  return s.str();
}

std::string openWaterProblem(const FlowField& field, LonLat where, Vec2 xy, const char* what) {
  std::ostringstream s;
  s.precision(6);
  s << what << " " << formatLonLat(where);
  if (!field.inside(xy.x, xy.y)) {
    const LonLat lo = field.projection().toLonLat({field.xMin(), field.yMin()});
    const LonLat hi = field.projection().toLonLat({field.xMax(), field.yMax()});
    s << " is outside the region of the data (lon " << lo.lon << " to " << hi.lon << ", lat "
      << lo.lat << " to " << hi.lat << ")";
    return s.str();
  }
  if (field.isWater(xy.x, xy.y)) return std::string();
  if (field.kindAt(xy.x, xy.y) == FlowField::NodeKind::NoData)
    s << " is where the data has no current (no data); choose a point in open water";
  else
    s << " is on land (the model's land mask); choose a point in open water";
  return s.str();
}

void requireOpenWater(const FlowField& field, LonLat where, Vec2 xy, const char* what) {
  if (std::string problem = openWaterProblem(field, where, xy, what); !problem.empty())
    throw SettingsError(problem);
}

}  // namespace

std::string missionPointProblem(const ObstacleMap& obstacles, LonLat where, const char* what) {
  const Vec2 xy = obstacles.field().projection().toXY(where);
  if (std::string problem = openWaterProblem(obstacles.field(), where, xy, what); !problem.empty())
    return problem;
  const ObstacleKind kind = obstacles.kindAt(xy.x, xy.y);
  if (kind == ObstacleKind::Clear) return std::string();
  std::ostringstream s;
  s.precision(6);
  s << what << " " << formatLonLat(where);
  if (kind == ObstacleKind::Model) {
    s << " is next to the model's land or no data (within one obstacle cell of "
      << std::lround(obstacles.grid().cell) << " m); choose a point in open water";
  } else if (kind == ObstacleKind::Coast) {
    s << " is on land by the GSHHG shoreline (" << obstacles.coastFile()
      << "); choose a point in open water, or --coast none";
  } else if (kind == ObstacleKind::Shallow) {
    const Bathymetry* b = obstacles.bathymetry();
    s << " is in water " << std::lround(b ? b->depthAt(where) : 0.0) << " m deep by "
      << (b ? b->file : "?") << ", shallower than the " << obstacles.shallowLimit()
      << " m the vehicle needs (its depth plus the bottom clearance); choose deeper water or a "
      << "smaller --bottom-clearance";
  } else if (kind == ObstacleKind::NoGo) {
    const NoGoArea* area = obstacles.noGoAreaNear(xy.x, xy.y);
    s << " is inside the no-go area '" << (area ? area->name : "?") << "' ("
      << (area ? area->file : "?") << "); choose a point outside it";
  } else {
    double d = 0.0;
    const ObstacleKind near = obstacles.nearestHard(xy.x, xy.y, obstacles.clearance(), &d);
    s << " is within the clearance of " << obstacles.clearance() << " m of ";
    if (near == ObstacleKind::Shallow) {
      s << "water shallower than " << obstacles.shallowLimit() << " m ("
        << (obstacles.bathymetry() ? obstacles.bathymetry()->file : "?") << ")";
    } else if (near == ObstacleKind::NoGo) {
      const NoGoArea* area = obstacles.noGoAreaNear(xy.x, xy.y);
      s << "the no-go area '" << (area ? area->name : "?") << "' (" << (area ? area->file : "?")
        << ")";
    } else {
      s << (near == ObstacleKind::Coast ? "the coast (GSHHG)" : "the model's land or no data");
    }
    s << " (about " << std::lround(d) << " m away); choose a point farther out or a smaller "
      << "--clearance";
  }
  return s.str();
}

namespace {

void requireClear(const ObstacleMap& obstacles, LonLat where, const char* what) {
  if (std::string problem = missionPointProblem(obstacles, where, what); !problem.empty())
    throw SettingsError(problem);
}

MissionXY finishMission(MissionXY m, const MissionSettings& mission) {
  m.distance = std::hypot(m.goal.x - m.start.x, m.goal.y - m.start.y);
  m.goalRadius = mission.goalRadiusMetres > 0.0 ? mission.goalRadiusMetres
                                                : mission.goalRadiusFraction * m.distance;
  if (!(m.goalRadius > 0.0))
    throw SettingsError("goal radius must be positive (start and goal coincide?)");
  if (m.distance <= m.goalRadius)
    throw SettingsError("start " + formatLonLat(mission.start) +
                        " is already inside the goal circle; move the goal or shrink the radius");
  return m;
}

}  // namespace

MissionXY resolveMission(const FlowField& field, const MissionSettings& mission) {
  MissionXY m;
  m.start = field.projection().toXY(mission.start);
  m.goal = field.projection().toXY(mission.goal);
  requireOpenWater(field, mission.start, m.start, "start");
  requireOpenWater(field, mission.goal, m.goal, "goal");
  return finishMission(m, mission);
}

MissionXY resolveMission(const ObstacleMap& obstacles, const MissionSettings& mission) {
  MissionXY m;
  m.start = obstacles.field().projection().toXY(mission.start);
  m.goal = obstacles.field().projection().toXY(mission.goal);
  requireClear(obstacles, mission.start, "start");
  requireClear(obstacles, mission.goal, "goal");
  return finishMission(m, mission);
}

void requireConnectedThroughWater(const FlowField& field, const MissionSettings& mission) {
  if (!field.connectedThroughWater(mission.start, mission.goal))
    throw SettingsError(
        "start and goal are not connected through water: land or the edge of the "
        "data cuts the goal " +
        formatLonLat(mission.goal) + " off from the start " + formatLonLat(mission.start) +
        ", so no path can reach it; choose both in the same body of water");
}

Environment::Environment(std::shared_ptr<const FlowField> field, const RunSettings& settings)
    : field_(std::move(field)), vehicle_(settings.vehicle) {
  if (!field_) throw SettingsError("no current field loaded");
  const auto problems = settings.validate();
  if (!problems.empty()) throw SettingsError(problems.front());
  obstacles_ = ObstacleMap::forMission(field_, settings.environment);
  obs_ = obstacles_.get();
  mission_ = resolveMission(*obstacles_, settings.mission);
  goalRadius2_ = mission_.goalRadius * mission_.goalRadius;
  const double vmax = vehicle_.vmax;
  const double dphi = vehicle_.turnDegrees * kDegToRad;
  speed_ = {vmax, 0.5 * vmax, vmax, vmax, 0.5 * vmax, 0.5 * vmax, 0.0};
  turn_ = {0.0, 0.0, -dphi, dphi, -dphi, dphi, 0.0};
  for (int a = 0; a < kNumActions; ++a) {
    cosTurn_[a] = std::cos(turn_[a]);
    sinTurn_[a] = std::sin(turn_[a]);
  }
  goalRelative_ = vehicle_.headingMode != HeadingMode::Incremental;
  if (vehicle_.headingMode == HeadingMode::RouteRelative) {
    routeOwner_ = WaterRoute::forMission(obstacles_, mission_.goal);
    route_ = routeOwner_.get();
  }
  obstacleEnds_ = settings.environment.obstacleRule == ObstacleRule::EndEpisode;
  timeVarying_ = settings.data.timeVarying && field_->nt() > 1;
  loop_ = settings.data.pastLastTime == PastLastTime::Loop;
  const int nt = field_->nt();
  // settings.data.timeIndex counts in the file; the field may hold only some of its times.
  const int first = field_->firstTimeIndex();
  const int hour = settings.data.timeIndex - first;
  timeIndex_ = settings.data.timeVarying ? 0 : std::min(hour, nt - 1);
  if (hour < 0 || hour >= nt)
    throw SettingsError("time index " + std::to_string(settings.data.timeIndex) +
                        " is out of range: the field has " + std::to_string(nt) + " time(s), " +
                        std::to_string(first) + " to " + std::to_string(first + nt - 1));
  if (nt == 1 && !settings.data.timeVarying) timeIndex_ = 0;
  const auto& times = field_->times();
  startOffset_ = timeVarying_ ? times[hour] - times.front() : 0.0;
  span_ = times.back() - times.front();
  substeps_ = vehicle_.rk4Substeps;
  substep_ = vehicle_.dt / vehicle_.rk4Substeps;
  halfSubstep_ = 0.5 * substep_;
  sixthSubstep_ = substep_ / 6.0;
  gridHalfX_ = halfSubstep_ * field_->gridPerMetreX();
  gridHalfY_ = halfSubstep_ * field_->gridPerMetreY();
  gridFullX_ = substep_ * field_->gridPerMetreX();
  gridFullY_ = substep_ * field_->gridPerMetreY();
  slice_ = field_->timeSlice(timeIndex_);
  reset();
}

const WaterRoute& Environment::waterRoute() const {
  if (!routeOwner_) routeOwner_ = WaterRoute::forMission(obstacles_, mission_.goal);
  return *routeOwner_;
}

bool Environment::moveIncremental(int action, double* px, double* py, double* pphi) const {
  const double v = speed_[action];
  const double h = substep_;
  double x = *px, y = *py, t = state_.elapsed, phi = *pphi;
  const double omega = turn_[action] / vehicle_.dt;
  bool blocked = false;
  for (int s = 0; s < substeps_ && !blocked; ++s) {
    const double c0 = std::cos(phi), s0 = std::sin(phi);
    const double cm = std::cos(phi + 0.5 * h * omega), sm = std::sin(phi + 0.5 * h * omega);
    const double c1 = std::cos(phi + h * omega), s1 = std::sin(phi + h * omega);
    const Vec2 k1 = current(x, y, t);
    const Vec2 k2 =
        current(x + 0.5 * h * (v * c0 + k1.x), y + 0.5 * h * (v * s0 + k1.y), t + 0.5 * h);
    const Vec2 k3 =
        current(x + 0.5 * h * (v * cm + k2.x), y + 0.5 * h * (v * sm + k2.y), t + 0.5 * h);
    const Vec2 k4 = current(x + h * (v * cm + k3.x), y + h * (v * sm + k3.y), t + h);
    const double nx =
        x + h * (v * (c0 + 4.0 * cm + c1) + k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x) / 6.0;
    const double ny =
        y + h * (v * (s0 + 4.0 * sm + s1) + k1.y + 2.0 * k2.y + 2.0 * k3.y + k4.y) / 6.0;
    blocked = !obs_->segmentIsClear(x, y, nx, ny);
    x = nx;
    y = ny;
    t += h;
    phi += h * omega;
  }
  *px = x;
  *py = y;
  *pphi = std::remainder(phi, 2.0 * kPi);
  return blocked;
}

void Environment::reset() {
  state_ = AgentState{};
  state_.x = mission_.start.x;
  state_.y = mission_.start.y;
  state_.heading =
      std::atan2(mission_.goal.y - mission_.start.y, mission_.goal.x - mission_.start.x);
  dirX_ = std::cos(state_.heading);
  dirY_ = std::sin(state_.heading);
}

}  // namespace oceanrl
