// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>

#include "SyntheticFields.h"
#include "ocean/FlowField.h"
#include "ocean/GshhgLand.h"
#include "ocean/OceanReader.h"
#include "plan/OptimalPlanner.h"
#include "sim/Environment.h"

namespace oceanrl {
namespace {

constexpr double kNoTime = std::numeric_limits<double>::infinity();

// A square synthetic field of side `extent` metres centred on the origin, n x n nodes,
// one time, currents from `flow`.
FlowField makeField(int n, double extent, const std::function<Vec2(double, double)>& flow) {
  const double d = extent / (n - 1);
  FlowField f(n, n, 1, -0.5 * extent, -0.5 * extent, d, d, LocalProjection(-118.0, 33.0));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec2 c = flow(f.x0() + i * d, f.y0() + j * d);
      f.u(0, j, i) = static_cast<float>(c.x);
      f.v(0, j, i) = static_cast<float>(c.y);
    }
  return f;
}

MissionXY makeMission(Vec2 start, Vec2 goal, double radius) {
  MissionXY m;
  m.start = start;
  m.goal = goal;
  m.goalRadius = radius;
  m.distance = std::hypot(goal.x - start.x, goal.y - start.y);
  return m;
}

PlannerOptions atResolution(int resolution) {
  PlannerOptions o;
  o.resolution = resolution;
  return o;
}

// Zermelo in a uniform current c: the set reachable at time t is the disc of radius
// vmax*t about start + c*t, so the goal circle is first touched when
// |D - c t| = vmax t + R, D = goal - start: the least positive root of
// (|c|^2 - vmax^2) t^2 - 2 (D.c + vmax R) t + |D|^2 - R^2 = 0.
double uniformCurrentTime(Vec2 start, Vec2 goal, double radius, Vec2 c, double vmax) {
  const double dx = goal.x - start.x, dy = goal.y - start.y;
  const double a = c.x * c.x + c.y * c.y - vmax * vmax;
  const double b = -2.0 * (dx * c.x + dy * c.y + vmax * radius);
  const double k = dx * dx + dy * dy - radius * radius;
  if (std::fabs(a) < 1e-12) return -k / b;
  const double disc = b * b - 4.0 * a * k;
  if (disc < 0.0) return kNoTime;
  const double r1 = (-b - std::sqrt(disc)) / (2.0 * a), r2 = (-b + std::sqrt(disc)) / (2.0 * a);
  double best = kNoTime;
  for (double r : {r1, r2})
    if (r > 0.0) best = std::min(best, r);
  return best;
}

// Independent reference for the shear u = s*y, v = 0: every time-optimal path is an
// extremal of Zermelo's navigation formula, x' = V cos(th) + s y, y' = V sin(th),
// th' = -s cos^2(th). Shoot extremals from the start over all initial headings (RK4,
// fine steps) and take the least time at which one enters the goal circle.
double shearExactTime(Vec2 start, Vec2 goal, double radius, double shear, double vmax,
                      double tMax) {
  auto firstHit = [&](double th0) -> double {
    const double h = tMax / 10000.0;
    double x = start.x, y = start.y, th = th0, t = 0.0;
    auto dist = [&](double px, double py) { return std::hypot(px - goal.x, py - goal.y) - radius; };
    double dPrev = dist(x, y);
    auto rhs = [&](double, double py, double pth, double* dx, double* dy, double* dth) {
      *dx = vmax * std::cos(pth) + shear * py;
      *dy = vmax * std::sin(pth);
      *dth = -shear * std::cos(pth) * std::cos(pth);
    };
    while (t < tMax) {
      double k1x, k1y, k1t, k2x, k2y, k2t, k3x, k3y, k3t, k4x, k4y, k4t;
      rhs(x, y, th, &k1x, &k1y, &k1t);
      rhs(x + 0.5 * h * k1x, y + 0.5 * h * k1y, th + 0.5 * h * k1t, &k2x, &k2y, &k2t);
      rhs(x + 0.5 * h * k2x, y + 0.5 * h * k2y, th + 0.5 * h * k2t, &k3x, &k3y, &k3t);
      rhs(x + h * k3x, y + h * k3y, th + h * k3t, &k4x, &k4y, &k4t);
      x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
      y += h / 6.0 * (k1y + 2 * k2y + 2 * k3y + k4y);
      th += h / 6.0 * (k1t + 2 * k2t + 2 * k3t + k4t);
      const double d = dist(x, y);
      if (d <= 0.0) return t + h * dPrev / (dPrev - d);
      dPrev = d;
      t += h;
    }
    return kNoTime;
  };
  double bestTh = 0.0, best = kNoTime;
  const int scan = 240;
  for (int k = 0; k < scan; ++k) {
    const double th = -kPi + 2.0 * kPi * k / scan;
    const double t = firstHit(th);
    if (t < best) best = t, bestTh = th;
  }
  // Golden-section search around the best heading of the scan.
  double lo = bestTh - 2.0 * kPi / scan, hi = bestTh + 2.0 * kPi / scan;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  double fa = firstHit(a), fb = firstHit(b);
  for (int it = 0; it < 40; ++it) {
    if (fa < fb) {
      hi = b, b = a, fb = fa, a = hi - g * (hi - lo), fa = firstHit(a);
    } else {
      lo = a, a = b, fa = fb, b = lo + g * (hi - lo), fb = firstHit(b);
    }
  }
  return std::min({best, fa, fb});
}

double relativeError(double got, double exact) { return std::fabs(got - exact) / exact; }

// At resolutions 100, 200 and 400 the mission is reachable and the refined travel time is
// within 0.01 of `exact` (relative); `more` checks each plan further.
void expectRefinedTimeConverges(const FlowField& f, const MissionXY& m, double exact,
                                const char* what,
                                const std::function<void(const OptimalPath&)>& more = {}) {
  for (int res : {100, 200, 400}) {
    const OptimalPath p = planTimeOptimal(f, m, 1.0, atResolution(res));
    ASSERT_TRUE(p.reachable) << what << ", resolution " << res;
    const double err = relativeError(p.travelTime, exact);
    std::printf("%s, resolution %d: %.6f%% (grid only %.4f%%)\n", what, res, 100 * err,
                100 * relativeError(p.gridTravelTime, exact));
    EXPECT_LT(err, 0.01) << what << ", resolution " << res;
    if (more) more(p);
  }
}

constexpr double kExtent = 40000.0;  // 40 km square test region

TEST(PlannerStillWater, StraightLineTimeWithinOnePercent) {
  const FlowField f = makeField(41, kExtent, [](double, double) { return Vec2{0, 0}; });
  // An awkward direction for the stencil (between its 18.4 and 33.7 degree rays).
  const MissionXY m = makeMission({-14000, -9000}, {13000, 6000}, 800);
  const double exact = (m.distance - m.goalRadius) / 1.0;
  expectRefinedTimeConverges(f, m, exact, "still water", [&](const OptimalPath& p) {
    EXPECT_GE(p.travelTime, exact * (1 - 1e-9));  // no path beats the straight line
    EXPECT_NEAR(std::hypot(p.path.back().x - m.goal.x, p.path.back().y - m.goal.y), m.goalRadius,
                1e-6 * m.goalRadius);
  });
}

TEST(PlannerStillWater, GoalCircleSmallerThanACellAndSmallerStencils) {
  const FlowField f = makeField(41, kExtent, [](double, double) { return Vec2{0, 0}; });
  const MissionXY m = makeMission({-14000, -9000}, {13000, 6000}, 50);  // cells are 400 m
  for (int radius : {1, 2, 3}) {
    PlannerOptions o = atResolution(100);
    o.stencilRadius = radius;
    const OptimalPath p = planTimeOptimal(f, m, 1.0, o);
    ASSERT_TRUE(p.reachable);
    EXPECT_LT(relativeError(p.travelTime, m.distance - m.goalRadius), 0.01) << radius;
    EXPECT_NEAR(std::hypot(p.path.back().x - m.goal.x, p.path.back().y - m.goal.y), 50.0, 1e-6);
  }
}

TEST(PlannerUniformCurrent, MatchesZermeloDisc) {
  const Vec2 c{0.45, -0.3};
  const FlowField f = makeField(21, kExtent, [&](double, double) { return c; });
  const MissionXY m = makeMission({-12000, 10000}, {11000, -4000}, 600);
  expectRefinedTimeConverges(f, m, uniformCurrentTime(m.start, m.goal, m.goalRadius, c, 1.0),
                             "uniform current");
}

TEST(PlannerUniformCurrent, StrongerThanVehicle) {
  // |c| = 1.5 vmax: downstream goals are reachable in the Zermelo time, upstream ones not.
  const Vec2 c{1.5, 0.0};
  const FlowField f = makeField(21, kExtent, [&](double, double) { return c; });
  const MissionXY down = makeMission({-14000, -2000}, {12000, 9000}, 600);
  const OptimalPath p = planTimeOptimal(f, down, 1.0, atResolution(200));
  ASSERT_TRUE(p.reachable);
  EXPECT_LT(relativeError(p.travelTime,
                          uniformCurrentTime(down.start, down.goal, down.goalRadius, c, 1.0)),
            0.01);
  const MissionXY up = makeMission({12000, 0}, {-12000, 0}, 600);
  EXPECT_FALSE(planTimeOptimal(f, up, 1.0, atResolution(200)).reachable);
}

TEST(PlannerShearFlow, MatchesZermeloExtremalsAndConverges) {
  const double shear = 3e-5;  // u = s*y: 0.6 m/s at the region's north and south edges
  const FlowField f = makeField(41, kExtent, [&](double, double y) { return Vec2{shear * y, 0}; });
  const MissionXY m = makeMission({-13000, -7000}, {12000, 8000}, 500);
  const double exact = shearExactTime(m.start, m.goal, m.goalRadius, shear, 1.0, 40000.0);
  ASSERT_TRUE(std::isfinite(exact));
  std::printf("shear flow: exact %.3f s (straight-line still water %.3f s)\n", exact,
              m.distance - m.goalRadius);
  double coarsest = 0.0, finest = 0.0;
  for (int res : {50, 100, 200, 400}) {
    const OptimalPath p = planTimeOptimal(f, m, 1.0, atResolution(res));
    ASSERT_TRUE(p.reachable);
    const double err = relativeError(p.travelTime, exact);
    std::printf("shear flow, resolution %d: %.3f s, error %.6f%% (grid only %.4f%%)\n", res,
                p.travelTime, 100 * err, 100 * relativeError(p.gridTravelTime, exact));
    EXPECT_LT(err, 0.01);
    if (res == 50) coarsest = err;
    finest = err;
  }
  EXPECT_LT(finest, coarsest);
}

TEST(PlannerIsland, RoutesAroundLand) {
  FlowField f = makeField(201, kExtent, [](double, double) { return Vec2{0, 0}; });
  const double islandRadius = 4000.0;
  for (int j = 0; j < f.ny(); ++j)
    for (int i = 0; i < f.nx(); ++i)
      if (std::hypot(f.x0() + i * f.dx(), f.y0() + j * f.dy()) <= islandRadius)
        f.setWaterNode(j, i, false);
  const MissionXY m = makeMission({-12000, 0}, {12000, 0}, 500);
  const OptimalPath p = planTimeOptimal(f, m, 1.0, atResolution(300));
  ASSERT_TRUE(p.reachable);
  // Shortest way round a disc: two tangents and the arc between them.
  const double a = 12000.0, r = islandRadius;
  const double around = 2.0 * std::sqrt(a * a - r * r) + r * (kPi - 2.0 * std::acos(r / a));
  const double exact = around - m.goalRadius;
  std::printf("island: %.1f s, round-the-disc %.1f s, straight line %.1f s\n", p.travelTime, exact,
              m.distance - m.goalRadius);
  EXPECT_GT(p.travelTime, m.distance - m.goalRadius + 500.0);
  EXPECT_LT(relativeError(p.travelTime, exact), 0.02);
  for (size_t k = 0; k < p.path.size(); ++k) {
    EXPECT_TRUE(f.isWater(p.path[k].x, p.path[k].y));
    if (k == 0) continue;
    for (int s = 0; s <= 50; ++s) {
      const double w = s / 50.0;
      EXPECT_TRUE(f.isWater(p.path[k - 1].x + w * (p.path[k].x - p.path[k - 1].x),
                            p.path[k - 1].y + w * (p.path[k].y - p.path[k - 1].y)));
    }
  }
}

TEST(PlannerUnreachable, WalledOffGoal) {
  FlowField f = makeField(81, kExtent, [](double, double) { return Vec2{0.2, 0.1}; });
  for (int j = 0; j < f.ny(); ++j) f.setWaterNode(j, 40, false);  // a wall from coast to coast
  const MissionXY m = makeMission({-12000, 3000}, {12000, -2000}, 500);
  const OptimalPath p = planTimeOptimal(f, m, 1.0, atResolution(200));
  EXPECT_FALSE(p.reachable);
  EXPECT_TRUE(p.path.empty());
  EXPECT_FALSE(std::isfinite(p.travelTime));
  EXPECT_EQ(optimalSteps(p.travelTime, 300.0), -1);
}

TEST(PlannerTimeVarying, ReversingCurrentDiffersFromFrozen) {
  // Current east for the first hour, west from hour two: the frozen hour-0 plan is faster
  // eastward than the time-varying one, which in turn beats the frozen hour-1 plan.
  FlowField f(21, 21, 3, -0.5 * kExtent, -0.5 * kExtent, kExtent / 20, kExtent / 20,
              LocalProjection(-118.0, 33.0));
  const float east[3] = {0.5f, -0.5f, -0.5f};
  for (int t = 0; t < 3; ++t)
    for (int j = 0; j < 21; ++j)
      for (int i = 0; i < 21; ++i) f.u(t, j, i) = east[t];
  const MissionXY m = makeMission({-12000, 0}, {12000, 0}, 500);
  PlannerOptions o = atResolution(200);
  const double frozen0 = planTimeOptimal(f, m, 1.0, o).travelTime;
  o.timeIndex = 1;
  const double frozen1 = planTimeOptimal(f, m, 1.0, o).travelTime;
  o.timeIndex = 0;
  o.timeVarying = true;
  const OptimalPath varying = planTimeOptimal(f, m, 1.0, o);
  ASSERT_TRUE(varying.reachable);
  EXPECT_NEAR(frozen0, 23500.0 / 1.5, 1.0);
  EXPECT_NEAR(frozen1, 23500.0 / 0.5, 5.0);
  // Exact: u(t) = 0.5 - t/3600 for t < 3600 s, then -0.5. Along x at full speed the
  // drift gained in the first hour is 0, so after 3600 s the vehicle is 3600 m along and
  // the remaining 19900 m go at 0.5 m/s.
  EXPECT_NEAR(varying.travelTime, 3600.0 + 19900.0 / 0.5, 0.002 * 43400.0);
}

// A current uniform in space and linear in time, c(t) = c0 + a t: the drift after t is
// d(t) = c0 t + a t^2 / 2 whatever the vehicle does, so the set reachable at t is the disc
// of radius vmax t about start + d(t), the optimal heading is constant (towards the point
// of first contact) and the goal circle is first touched at the least t > 0 with
// |D - d(t)| = vmax t + R, D = goal - start. Found by scanning and bisection to 1e-9 s.
double linearInTimeExactTime(Vec2 start, Vec2 goal, double radius, Vec2 c0, Vec2 a, double vmax,
                             double tMax) {
  auto gap = [&](double t) {
    const double dx = goal.x - start.x - c0.x * t - 0.5 * a.x * t * t;
    const double dy = goal.y - start.y - c0.y * t - 0.5 * a.y * t * t;
    return std::hypot(dx, dy) - vmax * t - radius;
  };
  const double step = 10.0;
  for (double lo = 0.0; lo < tMax; lo += step) {
    double hi = lo + step;
    if (gap(hi) > 0.0) continue;
    double l = lo;
    while (hi - l > 1e-9) {
      const double mid = 0.5 * (l + hi);
      (gap(mid) > 0.0 ? l : hi) = mid;
    }
    return 0.5 * (l + hi);
  }
  return kNoTime;
}

TEST(PlannerTimeVarying, LinearInTimeUniformCurrentMatchesClosedFormToAThousandth) {
  // 0.36 m/s towards the south-east turning to 0.25 m/s north-west over the ~8 h crossing:
  // the best heading points well off the goal, and a planner that froze the current at
  // the start (or at the arrival) would be percent-level wrong.
  const Vec2 c0{0.3, -0.2}, a{-0.6 / 36000.0, 0.4 / 36000.0};
  auto field = testing::linearInTime(c0, a, 16);
  const MissionXY m = makeMission({-12000, -3000}, {12000, 6000}, 500);
  const double exact = linearInTimeExactTime(m.start, m.goal, m.goalRadius, c0, a, 1.0, 1e5);
  ASSERT_TRUE(std::isfinite(exact));
  ASSERT_LT(exact, 15 * 3600.0);  // inside the model hours: nothing is held
  const double frozen = uniformCurrentTime(m.start, m.goal, m.goalRadius, c0, 1.0);
  EXPECT_GT(relativeError(frozen, exact), 0.02);  // the test can tell the two apart
  PlannerOptions o = atResolution(200);
  o.timeVarying = true;
  const OptimalPath p = planTimeOptimal(*field, m, 1.0, o);
  ASSERT_TRUE(p.reachable);
  std::printf("linear in time: exact %.3f s, planner %.3f s (grid only %.3f s), frozen %.3f s\n",
              exact, p.travelTime, p.gridTravelTime, frozen);
  EXPECT_LT(relativeError(p.travelTime, exact), 1e-3);
  EXPECT_GE(p.travelTime, exact * (1 - 1e-4));  // no path beats the optimum (but quadrature)
}

TEST(PlannerSteps, RoundsUp) {
  EXPECT_EQ(optimalSteps(3000.0, 300.0), 10);
  EXPECT_EQ(optimalSteps(3000.5, 300.0), 11);
  EXPECT_EQ(optimalSteps(1.0, 300.0), 1);
}

TEST(PlannerScb, DefaultMissionRoutesAroundCatalina) {
  auto field = std::make_shared<const FlowField>(loadFlowField(
      OCEANRL_SOURCE_DIR "/data/caroms_scb_san_pedro_bay_surface_20220101.nc", SliceRequest{}));
  const RunSettings settings;
  const Environment env(field, settings);
  const OptimalPath p = planTimeOptimal(env);
  ASSERT_TRUE(p.reachable);
  const MissionXY& m = env.mission();
  const double stillWater = (m.distance - m.goalRadius) / settings.vehicle.vmax;
  // The optimum of the bundled default mission at the default resolution (400), with the
  // defaults' obstacles (GSHHG full resolution, 200 m clearance): 52406.3 s = 175 steps of
  // 300 s north of Catalina (49334.5 s = 165 steps with the model's land alone), against
  // 44264 s for the straight line in still water. A change of the planner, the obstacle
  // test or the reader that moves it shows here.
  if (findGshhgLandFile(0, 'f').empty()) GTEST_SKIP() << "gmt-gshhg-full is not installed";
  EXPECT_NEAR(p.travelTime, 52406.3, 0.001 * 52406.3);
  EXPECT_EQ(optimalSteps(p.travelTime, settings.vehicle.dt), 175);
  EXPECT_NEAR(stillWater, 44264.4, 1.0);
  EXPECT_LE(p.travelTime, p.gridTravelTime * (1 + 1e-9));
  // The straight line crosses Santa Catalina Island: the path must leave it.
  EXPECT_GT(p.length, m.distance - m.goalRadius + 1000.0);
  for (size_t k = 1; k < p.path.size(); ++k)
    for (int s = 0; s <= 40; ++s) {
      const double w = s / 40.0;
      ASSERT_TRUE(field->isWater(p.path[k - 1].x + w * (p.path[k].x - p.path[k - 1].x),
                                 p.path[k - 1].y + w * (p.path[k].y - p.path[k - 1].y)));
    }
  EXPECT_NEAR(std::hypot(p.path.back().x - m.goal.x, p.path.back().y - m.goal.y), m.goalRadius,
              1e-6 * m.goalRadius);
  // Refining the grid changes the answer by well under 1%.
  const OptimalPath fine = planTimeOptimal(env, atResolution(800));
  ASSERT_TRUE(fine.reachable);
  EXPECT_LT(relativeError(p.travelTime, fine.travelTime), 0.005);

  // Time-varying currents from the same hour (the 25 hourly fields, linear between them):
  // 58349.8 s, 11% more than the frozen first hour (52642.0 s with the model's land alone).
  RunSettings varying = settings;
  varying.data.timeVarying = true;
  const Environment envVarying(field, varying);
  const OptimalPath pv = planTimeOptimal(envVarying);
  ASSERT_TRUE(pv.reachable);
  EXPECT_NEAR(pv.travelTime, 58349.8, 0.001 * 58349.8);
}

}  // namespace
}  // namespace oceanrl
