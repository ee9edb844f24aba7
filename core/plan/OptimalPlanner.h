// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "ocean/FlowField.h"
#include "sim/Environment.h"

namespace oceanrl {

// The time-optimal baseline: at speed vmax through the water with a free heading, the
// least time from the mission start to the goal circle, and a path that achieves it.
//
// Method: Dijkstra on a fine square grid over the field's region with a large
// neighbourhood stencil (every primitive offset (di, dj) with |di|, |dj| <= stencilRadius:
// 32 directions for radius 3). An edge costs the exact travel time along its straight
// segment in the current: along a unit ground direction e with current c the vehicle
// makes good s = c.e + sqrt(vmax^2 - |c|^2 + (c.e)^2), and a segment where that is not
// positive somewhere cannot be flown (strong currents). Land (FlowField::isWater false)
// and the region's edge are obstacles; every segment is tested against land with
// FlowField::segmentIsClear, the test Environment::step applies to each step's chord. The grid path
// is then shortened (dynamic programming over shortcuts between its own vertices) and
// relaxed continuously, vertex by vertex and coarse to fine, with the end vertex sliding
// on the goal circle; that removes the stencil's angular error, which alone would be
// about 1% for 32 directions. Time-varying currents: edges use the current at the
// arrival time so far (valid for Dijkstra since the FIFO property holds: leaving later
// never arrives earlier), and the reported time integrates along the path in time.

struct PlannerOptions {
  int resolution = 400;   // planner cells along the longer side of the region
  int stencilRadius = 3;  // 1: 8 directions, 2: 16, 3: 32, 4: 48
  bool refine = true;     // shorten and relax the grid path; false = raw grid result
  // Used by the FlowField overload only (the Environment overload follows the
  // environment's own settings):
  int timeIndex = 0;         // the model hour of a fixed-time plan, or the start hour
  bool timeVarying = false;  // currents linear in time between model hours (held after)
  // The obstacles; nullptr: the field's land (FlowField::segmentIsClear). The Environment
  // overload uses the environment's own set.
  const ObstacleMap* obstacles = nullptr;
};

struct PlanPoint {
  double time = 0.0;        // seconds since the start
  double x = 0.0, y = 0.0;  // metres, the field's local plane
  double lon = 0.0, lat = 0.0;
  double heading = 0.0;  // radians counter-clockwise from east, steered on the leg from here
};

struct OptimalPath {
  bool reachable = false;
  double travelTime = std::numeric_limits<double>::infinity();      // s, start to goal circle
  double gridTravelTime = std::numeric_limits<double>::infinity();  // before refinement
  std::vector<PlanPoint> path;  // start first, last point on the goal circle
  double length = 0.0;          // metres along the path
  int gridNx = 0, gridNy = 0;   // planner grid nodes
  double cellSize = 0.0;        // planner grid spacing, metres
  int directions = 0;           // stencil directions
  long settledNodes = 0;        // grid nodes Dijkstra finished
};

// Current (east, north; m/s) at (x, y) metres, `elapsed` seconds after the start.
using CurrentAt = std::function<Vec2(double x, double y, double elapsed)>;

// The general form: obstacles and the region from `field`, currents from `current`.
OptimalPath planTimeOptimal(const FlowField& field, const MissionXY& mission, double vmax,
                            const PlannerOptions& options, const CurrentAt& current);

// Currents from `field` at options.timeIndex (fixed), or from that hour on, linear in
// time, when options.timeVarying.
OptimalPath planTimeOptimal(const FlowField& field, const MissionXY& mission, double vmax,
                            const PlannerOptions& options = {});

// The environment's mission, vmax and currents (its fixed hour or time-varying rule).
// The environment a plan is made in: the mission, the currents and the obstacles of
// `settings`. The vehicle's turning mode plays no part in a plan, so no water route is built
// for it (that search costs a tenth of a second, and a closing window waits for its planner).
Environment planningEnvironment(std::shared_ptr<const FlowField> field, RunSettings settings);

OptimalPath planTimeOptimal(const Environment& environment, const PlannerOptions& options = {});

// What `optimal` and `train` say when the planner finds no path: "the goal cannot be reached
// from the start at vmax 1 m/s: ...".
std::string unreachableGoalMessage(double vmax);

// The most decision steps a time-optimal path is counted in (the count is an int in every
// file and table).
inline constexpr int kMaxOptimalSteps = std::numeric_limits<int>::max();

// Decision steps of length dt needed to cover travelTime (rounded up; a step that only
// misses by rounding noise is not counted). -1 when travelTime is not finite, or when the
// count would be above kMaxOptimalSteps (it is checked as a double, never wrapped).
int optimalSteps(double travelTime, double dt);
// optimalSteps, but a count above kMaxOptimalSteps is a SettingsError naming dt, the count
// and the smallest dt that fits.
int requireOptimalSteps(double travelTime, double dt);

// Ground speed along unit direction (ex, ey) for a vehicle at vmax in current c, or 0 when
// that direction cannot be made good.
inline double groundSpeed(double ex, double ey, Vec2 c, double vmax) {
  const double along = c.x * ex + c.y * ey;
  const double across = c.x * ey - c.y * ex;
  const double disc = vmax * vmax - across * across;
  if (disc < 0.0) return 0.0;
  const double s = along + std::sqrt(disc);
  return s > 1e-9 ? s : 0.0;
}

}  // namespace oceanrl
