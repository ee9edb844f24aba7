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

void requireOpenWater(const FlowField& field, LonLat where, Vec2 xy, const char* what) {
  if (!field.inside(xy.x, xy.y)) {
    const LonLat lo = field.projection().toLonLat({field.xMin(), field.yMin()});
    const LonLat hi = field.projection().toLonLat({field.xMax(), field.yMax()});
    std::ostringstream s;
    s.precision(6);
    s << what << " " << formatLonLat(where) << " is outside the region of the data (lon " << lo.lon
      << " to " << hi.lon << ", lat " << lo.lat << " to " << hi.lat << ")";
    throw SettingsError(s.str());
  }
  if (!field.isWater(xy.x, xy.y))
    throw SettingsError(
        std::string(what) + " " + formatLonLat(where) +
        " is on land or where the data has no current; choose a point in open water");
}

}  // namespace

MissionXY resolveMission(const FlowField& field, const MissionSettings& mission) {
  MissionXY m;
  m.start = field.projection().toXY(mission.start);
  m.goal = field.projection().toXY(mission.goal);
  requireOpenWater(field, mission.start, m.start, "start");
  requireOpenWater(field, mission.goal, m.goal, "goal");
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

Environment::Environment(std::shared_ptr<const FlowField> field, const RunSettings& settings)
    : field_(std::move(field)), vehicle_(settings.vehicle) {
  if (!field_) throw SettingsError("no current field loaded");
  const auto problems = settings.validate();
  if (!problems.empty()) throw SettingsError(problems.front());
  mission_ = resolveMission(*field_, settings.mission);
  goalRadius2_ = mission_.goalRadius * mission_.goalRadius;
  const double vmax = vehicle_.vmax;
  const double dphi = vehicle_.turnDegrees * kDegToRad;
  speed_ = {vmax, 0.5 * vmax, vmax, vmax, 0.5 * vmax, 0.5 * vmax, 0.0};
  turn_ = {0.0, 0.0, -dphi, dphi, -dphi, dphi, 0.0};
  for (int a = 0; a < kNumActions; ++a) {
    cosTurn_[a] = std::cos(turn_[a]);
    sinTurn_[a] = std::sin(turn_[a]);
  }
  goalRelative_ = vehicle_.headingMode == HeadingMode::GoalRelative;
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
  reset();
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
