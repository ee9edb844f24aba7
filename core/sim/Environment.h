// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "Errors.h"
#include "ocean/FlowField.h"
#include "sim/ObstacleMap.h"
#include "sim/Settings.h"
#include "sim/WaterRoute.h"

namespace oceanrl {

// Mission in the field's metric plane.
struct MissionXY {
  Vec2 start;
  Vec2 goal;
  double goalRadius = 0.0;  // metres
  double distance = 0.0;    // start-goal, metres
};

// Resolves lon/lat to metres and checks that start and goal are in open water inside the
// region and that the goal radius is positive. Throws SettingsError.
MissionXY resolveMission(const FlowField& field, const MissionSettings& mission);
// The same against a mission's obstacle set: a start or goal in it is refused naming the
// part (the model's land, the coast, the clearance and the obstacle it keeps from).
MissionXY resolveMission(const ObstacleMap& obstacles, const MissionSettings& mission);
// Why `where` cannot be a mission's `what` ("start", "goal") in `obstacles`, as
// resolveMission says it: outside the region, on the model's land, where the data has no
// current, or in the part of the set it lies in (the GSHHG coast, the clearance and what it
// keeps from, shallow water, the no-go area and its file); empty when it can.
std::string missionPointProblem(const ObstacleMap& obstacles, LonLat where, const char* what);

// Refuses, before any planning or training, a mission whose start and goal lie in different
// bodies of water (FlowField::connectedThroughWater): `optimal`, `train`, `train --seeds` and
// `sweep` give this one message. Throws SettingsError "start and goal are not connected
// through water: ...".
void requireConnectedThroughWater(const FlowField& field, const MissionSettings& mission);

struct AgentState {
  double x = 0.0, y = 0.0;  // metres, local plane
  double heading = 0.0;     // radians, counter-clockwise from east
  double elapsed = 0.0;     // seconds since the episode started
};

struct StepOutcome {
  double reward = 0.0;
  bool terminal = false;  // goal reached, or blocked under ObstacleRule::EndEpisode
  bool reachedGoal = false;
  bool blocked = false;  // the step would have entered land or left the region
};

// The paper's seven actions (v, dphi) in their order.
inline constexpr int kNumActions = 7;

// The world of paper Eq. 1-2 and 7: a unicycle AUV in a current field. Hot path: step()
// is inline, allocation-free and non-virtual.
//
// Obstacles: a step is blocked when the straight chord of any RK4 sub-step, or of the
// whole step, meets the mission's obstacle set (ObstacleMap::segmentIsClear, the planner's
// own edge test: the model's land, the real coast, the clearance),
// so no step can jump over land thinner than a step and the learned path can never cut a
// corner the time-optimal planner has to go around.
//
// Threading: one Environment per thread; the FlowField it points to is shared read-only.
class Environment {
 public:
  Environment(std::shared_ptr<const FlowField> field, const RunSettings& settings);

  void reset();
  // Time-varying currents: episodes start at the field's model time `hour` (0 = its first).
  void setStartHour(int hour) {
    if (timeVarying_) startOffset_ = field_->times()[hour] - field_->times().front();
  }
  const AgentState& state() const { return state_; }
  void setState(const AgentState& s) { state_ = s; }
  const MissionXY& mission() const { return mission_; }
  const FlowField& field() const { return *field_; }
  const ObstacleMap& obstacles() const { return *obstacles_; }
  const std::shared_ptr<const ObstacleMap>& obstacleMap() const { return obstacles_; }
  // The shortest way through water to the goal (built for the route-relative heading, and on
  // demand for progress checks and shaping); never null after waterRoute().
  const WaterRoute& waterRoute() const;
  // The point the reference bearing of goal-relative and route-relative turns aims at from
  // (x, y): the goal, or the water route's next corner.
  Vec2 aimFrom(double x, double y) const { return route_ ? route_->target(x, y) : mission_.goal; }
  const VehicleSettings& vehicle() const { return vehicle_; }
  // The currents change during an episode.
  bool timeVarying() const { return timeVarying_; }
  double actionSpeed(int a) const { return speed_[a]; }
  double actionTurn(int a) const { return turn_[a]; }
  double distanceToGoal() const {
    return std::hypot(mission_.goal.x - state_.x, mission_.goal.y - state_.y);
  }

  // Current at (x, y) at elapsed time t of the episode (fixed hour or time-varying).
  Vec2 current(double x, double y, double elapsed) const {
    if (!timeVarying_) return field_->velocity(x, y, timeIndex_);
    return field_->velocityAtElapsed(x, y, modelElapsed(elapsed));
  }

  // Inlined into the training loop (and its vector versions), whose hot path it is.
  [[gnu::always_inline]] StepOutcome step(int action) {
    double x = state_.x, y = state_.y, phi = state_.heading;
    bool blocked;
    if (goalRelative_) [[likely]] {
      blocked = timeVarying_ ? moveGoalRelative<true>(action, &x, &y)
                             : moveGoalRelative<false>(action, &x, &y);
      // The angle is needed only when heading is a tile-coding dimension; heading() below
      // gives it on demand otherwise.
      if (trackHeading_) phi = std::atan2(dirY_, dirX_);
    } else {
      blocked = moveIncremental(action, &x, &y, &phi);
    }

    // The path drawn and compared with the optimum joins the step ends: with sub-steps its
    // chord is tested too (each sub-step's chord was tested above).
    if (!blocked && vehicle_.rk4Substeps > 1)
      blocked = !obs_->segmentIsClear(state_.x, state_.y, x, y);

    StepOutcome out;
    state_.elapsed += vehicle_.dt;
    state_.heading = phi;
    if (blocked) {
      out.blocked = true;
      out.reward = kStepReward;
      out.terminal = obstacleEnds_;
      return out;
    }
    state_.x = x;
    state_.y = y;
    const double gx = mission_.goal.x - x, gy = mission_.goal.y - y;
    if (gx * gx + gy * gy <= goalRadius2_) {
      out.reward = kGoalReward;
      out.terminal = true;
      out.reachedGoal = true;
    } else {
      out.reward = kStepReward;
    }
    return out;
  }

  // Heading of the last step (radians, counter-clockwise from east).
  double heading() const {
    return goalRelative_ && !trackHeading_ ? std::atan2(dirY_, dirX_) : state_.heading;
  }
  // Keep AgentState::heading current in goal-relative mode (costs an atan2 per step).
  void setTrackHeading(bool on) { trackHeading_ = on; }

  static constexpr double kGoalReward = 100.0;
  static constexpr double kStepReward = -0.1;

 private:
  // Seconds from the field's first time at elapsed time t of the episode.
  double modelElapsed(double elapsed) const {
    double t = startOffset_ + elapsed;
    if (loop_ && span_ > 0.0) t = std::fmod(t, span_);
    return t;
  }

  // Current in the hot loop at grid point (gx, gy) (FlowField::gridX): the fixed hour's
  // nodes are looked up once (slice_) and the cell of the last lookup is kept (cell_).
  template <bool kTimeVarying>
  Vec2 currentAt(double gx, double gy, double elapsed) {
    if constexpr (kTimeVarying)
      return field_->velocityAtElapsedGrid(gx, gy, modelElapsed(elapsed), &cell_);
    return field_->velocityAtGrid(slice_, gx, gy, &cell_);
  }

  // Goal-relative heading: the commanded heading is the goal bearing (Eq. 2) + dphi, held
  // (route-relative: the bearing of the water route's next corner, WaterRoute::target),
  // for the step; rotation by precomputed cos/sin keeps trigonometry out of the loop.
  // Integrates from (*x, *y) and says whether a sub-step's chord left the water.
  //
  // The stages' points are taken in grid units, and what the vehicle's own motion adds
  // to them is computed first: after each stage's current only one multiply and add lead
  // to the next lookup (the four lookups depend on each other and set the step's time).
  template <bool kTimeVarying>
  [[gnu::always_inline]] bool moveGoalRelative(int action, double* px, double* py) {
    const double v = speed_[action];
    const double h = substep_, hh = halfSubstep_;
    double x = *px, y = *py, t = state_.elapsed;
    // Route-relative: the reference is the route's next corner (the goal where in sight).
    const Vec2 aim = route_ ? route_->target(x, y) : mission_.goal;
    const double ex = aim.x - x, ey = aim.y - y;
    const double inv = 1.0 / std::max(std::sqrt(ex * ex + ey * ey), 1e-9);
    const double bx = ex * inv, by = ey * inv;
    const double hx = bx * cosTurn_[action] - by * sinTurn_[action];
    const double hy = bx * sinTurn_[action] + by * cosTurn_[action];
    const double tx = v * hx, ty = v * hy;
    bool blocked = false;
    for (int s = 0; s < substeps_ && !blocked; ++s) {
      const double gx = field_->gridX(x), gy = field_->gridY(y);
      const double halfX = gx + gridHalfX_ * tx, halfY = gy + gridHalfY_ * ty;
      const double fullX = gx + gridFullX_ * tx, fullY = gy + gridFullY_ * ty;
      const Vec2 k1 = currentAt<kTimeVarying>(gx, gy, t);
      const Vec2 k2 =
          currentAt<kTimeVarying>(halfX + gridHalfX_ * k1.x, halfY + gridHalfY_ * k1.y, t + hh);
      const Vec2 k3 =
          currentAt<kTimeVarying>(halfX + gridHalfX_ * k2.x, halfY + gridHalfY_ * k2.y, t + hh);
      const Vec2 k4 =
          currentAt<kTimeVarying>(fullX + gridFullX_ * k3.x, fullY + gridFullY_ * k3.y, t + h);
      const double nx = (x + h * tx) + sixthSubstep_ * ((k1.x + 2.0 * k2.x) + (2.0 * k3.x + k4.x));
      const double ny = (y + h * ty) + sixthSubstep_ * ((k1.y + 2.0 * k2.y) + (2.0 * k3.y + k4.y));
      blocked = !obs_->segmentIsClear(x, y, nx, ny);
      x = nx;
      y = ny;
      t += h;
    }
    dirX_ = hx;
    dirY_ = hy;
    *px = x;
    *py = y;
    return blocked;
  }

  // Incremental heading: the turn dphi is spread over the step (omega = dphi / dt) and
  // integrated with the position (Environment.cpp).
  bool moveIncremental(int action, double* px, double* py, double* pphi) const;

  std::shared_ptr<const FlowField> field_;
  std::shared_ptr<const ObstacleMap> obstacles_;
  const ObstacleMap* obs_ = nullptr;  // obstacles_.get(), for the hot loop
  VehicleSettings vehicle_;
  MissionXY mission_;
  AgentState state_;
  double goalRadius2_ = 0.0;
  std::array<double, kNumActions> speed_{}, turn_{}, cosTurn_{}, sinTurn_{};
  int substeps_ = 1;
  double substep_ = 0.0, halfSubstep_ = 0.0;  // h = dt / substeps and 0.5 * h, seconds
  double sixthSubstep_ = 0.0;                 // h / 6
  // h / 2 and h in grid units per m/s, along x and y.
  double gridHalfX_ = 0.0, gridHalfY_ = 0.0, gridFullX_ = 0.0, gridFullY_ = 0.0;
  const float* slice_ = nullptr;       // the fixed hour's nodes (field_->timeSlice)
  FlowField::CellHint cell_;           // the cell of the last lookup in slice_
  bool goalRelative_ = true;           // goal- or route-relative turns
  const WaterRoute* route_ = nullptr;  // route-relative: the route's corners are the reference
  mutable std::shared_ptr<const WaterRoute> routeOwner_;
  bool trackHeading_ = false;
  double dirX_ = 1.0, dirY_ = 0.0;
  bool obstacleEnds_ = false;
  bool timeVarying_ = false;
  bool loop_ = false;
  int timeIndex_ = 0;
  double startOffset_ = 0.0;  // seconds from the field's first time to the start hour
  double span_ = 0.0;         // seconds from the first to the last model time
};

}  // namespace oceanrl
