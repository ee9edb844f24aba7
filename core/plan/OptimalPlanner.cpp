// SPDX-License-Identifier: GPL-3.0-or-later
#include "plan/OptimalPlanner.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <queue>
#include <utility>

namespace oceanrl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The obstacles: the mission's set when given, else the field's land.
struct Obstacles {
  const FlowField& field;
  const ObstacleMap* map = nullptr;
  bool isClear(double x, double y) const { return map ? map->isClear(x, y) : field.isWater(x, y); }
};

// What every segment evaluation needs: obstacles, currents and the sampling spacings.
struct Context {
  const Obstacles& obstacles;
  const CurrentAt& current;
  double vmax = 1.0;
  double timeSpacing = 1.0;  // travel-time quadrature along a segment, metres
};

// True when segment a-b stays clear inside the region: the one obstacle test the
// environment's steps use too, so a learned path and the optimum meet the same obstacles.
bool segmentClear(const Obstacles& obstacles, Vec2 a, Vec2 b) {
  return obstacles.map ? obstacles.map->segmentIsClear(a.x, a.y, b.x, b.y)
                       : obstacles.field.segmentIsClear(a.x, a.y, b.x, b.y);
}

bool segmentClear(const Context& ctx, Vec2 a, Vec2 b) { return segmentClear(ctx.obstacles, a, b); }

// Seconds to fly the straight ground track a-b leaving at elapsed time t0: midpoint rule
// in distance, the clock advancing sub-step by sub-step so time-varying currents are met
// when the vehicle is there. Infinite when some part of the track cannot be made good.
double segmentTime(const Context& ctx, Vec2 a, Vec2 b, double t0) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  if (len == 0.0) return 0.0;
  const double ex = (b.x - a.x) / len, ey = (b.y - a.y) / len;
  const int n = std::max(1, static_cast<int>(std::ceil(len / ctx.timeSpacing)));
  const double ds = len / n;
  double t = t0;
  double lastSpeed = ctx.vmax;
  for (int k = 0; k < n; ++k) {
    const double f = (k + 0.5) / n;
    // The current is taken half a sub-step ahead in time, estimated from the last speed.
    const Vec2 c =
        ctx.current(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), t + 0.5 * ds / lastSpeed);
    const double s = groundSpeed(ex, ey, c, ctx.vmax);
    if (s == 0.0) return kInf;
    t += ds / s;
    lastSpeed = s;
  }
  return t - t0;
}

double segmentCost(const Context& ctx, Vec2 a, Vec2 b, double t0) {
  if (!segmentClear(ctx, a, b)) return kInf;
  return segmentTime(ctx, a, b, t0);
}

// Arrival time at every vertex of the polyline; back() is the total (infinite if a leg
// cannot be flown).
std::vector<double> arrivalTimes(const Context& ctx, const std::vector<Vec2>& p) {
  std::vector<double> t(p.size(), 0.0);
  for (size_t k = 1; k < p.size(); ++k)
    t[k] = t[k - 1] + segmentTime(ctx, p[k - 1], p[k], t[k - 1]);
  return t;
}

struct Offset {
  int di = 0, dj = 0;
  double length = 0.0;  // metres
  double ex = 0.0, ey = 0.0;
};

// The planner's square grid over the field's region.
struct Grid {
  int nx = 0, ny = 0;
  double x0 = 0.0, y0 = 0.0, h = 1.0;
  std::vector<std::uint8_t> water;
  // Every node within stencilRadius + 1 is water, so (when h is no coarser than the
  // field's cells) no edge from here can touch land: the edge's land check is skipped.
  std::vector<std::uint8_t> clear;
  Vec2 node(int idx) const { return {x0 + (idx % nx) * h, y0 + (idx / nx) * h}; }
};

Grid buildGrid(const Obstacles& obstacles, int resolution, int radius) {
  const FlowField& field = obstacles.field;
  Grid g;
  const double lx = field.xMax() - field.xMin(), ly = field.yMax() - field.yMin();
  g.h = std::max(lx, ly) / std::max(resolution, 2);
  g.nx = static_cast<int>(std::floor(lx / g.h + 1e-9)) + 1;
  g.ny = static_cast<int>(std::floor(ly / g.h + 1e-9)) + 1;
  g.x0 = field.xMin();
  g.y0 = field.yMin();
  const size_t n = static_cast<size_t>(g.nx) * g.ny;
  g.water.assign(n, 0);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      g.water[static_cast<size_t>(j) * g.nx + i] =
          obstacles.isClear(g.x0 + i * g.h, g.y0 + j * g.h);

  g.clear.assign(n, 0);
  if (obstacles.map) {
    // Clear when no blocked cell is within reach of any edge from the node (the edges are
    // at most radius * sqrt 2 cells long).
    const double reach = (radius + 1) * g.h * 1.4142135623730951 + 2.0 * obstacles.map->grid().cell;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        g.clear[static_cast<size_t>(j) * g.nx + i] =
            obstacles.map->clearanceAt(g.x0 + i * g.h, g.y0 + j * g.h) >
                reach + obstacles.map->clearance() &&
            g.water[static_cast<size_t>(j) * g.nx + i];
    return g;
  }
  if (g.h > std::min(field.dx(), field.dy())) return g;  // land cells could slip between nodes
  // Summed-area table of land nodes for the box test.
  std::vector<int> land(static_cast<size_t>(g.nx + 1) * (g.ny + 1), 0);
  auto at = [&](int j, int i) -> int& { return land[static_cast<size_t>(j) * (g.nx + 1) + i]; };
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      at(j + 1, i + 1) = at(j, i + 1) + at(j + 1, i) - at(j, i) +
                         (g.water[static_cast<size_t>(j) * g.nx + i] ? 0 : 1);
  const int b = radius + 1;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const int i0 = std::max(0, i - b), i1 = std::min(g.nx, i + b + 1);
      const int j0 = std::max(0, j - b), j1 = std::min(g.ny, j + b + 1);
      g.clear[static_cast<size_t>(j) * g.nx + i] =
          (at(j1, i1) - at(j0, i1) - at(j1, i0) + at(j0, i0)) == 0;
    }
  return g;
}

std::vector<Offset> buildStencil(int radius, double h) {
  std::vector<Offset> s;
  for (int dj = -radius; dj <= radius; ++dj)
    for (int di = -radius; di <= radius; ++di) {
      if ((di == 0 && dj == 0) || std::gcd(std::abs(di), std::abs(dj)) != 1) continue;
      Offset o;
      o.di = di;
      o.dj = dj;
      o.length = h * std::hypot(di, dj);
      o.ex = di * h / o.length;
      o.ey = dj * h / o.length;
      s.push_back(std::move(o));
    }
  return s;
}

// Where segment a-b (a outside, b inside the circle) first meets the goal circle.
Vec2 circleEntry(Vec2 a, Vec2 b, Vec2 goal, double radius) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double fx = a.x - goal.x, fy = a.y - goal.y;
  const double qa = dx * dx + dy * dy, qb = 2.0 * (fx * dx + fy * dy);
  const double qc = fx * fx + fy * fy - radius * radius;
  const double disc = std::max(0.0, qb * qb - 4.0 * qa * qc);
  double f = (-qb - std::sqrt(disc)) / (2.0 * qa);
  f = std::clamp(f, 0.0, 1.0);
  return {a.x + f * dx, a.y + f * dy};
}

// Shortest chain through the grid path's own vertices, allowing shortcuts of up to
// `window` vertices: removes the zig-zag between stencil directions.
std::vector<Vec2> shortcut(const Context& ctx, const std::vector<Vec2>& p, int window) {
  const int n = static_cast<int>(p.size());
  std::vector<double> best(n, kInf);
  std::vector<int> from(n, -1);
  best[0] = 0.0;
  for (int j = 1; j < n; ++j) {
    for (int i = std::max(0, j - window); i < j; ++i) {
      if (!std::isfinite(best[i])) continue;
      const double c = best[i] + segmentCost(ctx, p[i], p[j], best[i]);
      if (c < best[j]) {
        best[j] = c;
        from[j] = i;
      }
    }
    if (from[j] < 0) {  // keep the grid's own leg even if a sample disagrees at a corner
      from[j] = j - 1;
      best[j] = best[j - 1] + segmentTime(ctx, p[j - 1], p[j], best[j - 1]);
    }
  }
  std::vector<Vec2> out;
  for (int k = n - 1; k >= 0; k = from[k]) {
    out.push_back(p[k]);
    if (k == 0) break;
  }
  std::reverse(out.begin(), out.end());
  return out;
}

// Coordinate descent on the vertices: each interior vertex moves across its chord, the
// last one slides on the goal circle, while that lowers the travel time of its two legs.
void relax(const Context& ctx, std::vector<Vec2>& p, Vec2 goal, double radius, double step0,
           double minStep, int maxSweeps) {
  const int m = static_cast<int>(p.size()) - 1;
  if (m < 1) return;
  std::vector<double> step(p.size(), step0);
  for (int sweep = 0; sweep < maxSweeps; ++sweep) {
    std::vector<double> t = arrivalTimes(ctx, p);
    const double before = t.back();
    bool moved = false;
    for (int k = 1; k <= m; ++k) {
      if (step[k] < minStep) {
        if (k < m) t[k] = t[k - 1] + segmentTime(ctx, p[k - 1], p[k], t[k - 1]);
        continue;
      }
      const Vec2 a = p[k - 1];
      const double ta = t[k - 1];
      auto legs = [&](Vec2 q) {
        const double first = segmentCost(ctx, a, q, ta);
        if (k == m || !std::isfinite(first)) return first;
        return first + segmentCost(ctx, q, p[k + 1], ta + first);
      };
      // Try one move of the point each way (candidate(+1), candidate(-1)); keep the first
      // that lowers the two legs' time.
      auto tryBothWays = [&](auto candidate) {
        const double fNow = legs(p[k]);
        for (double sign : {1.0, -1.0}) {
          const Vec2 q = candidate(sign);
          if (legs(q) < fNow) {
            p[k] = q;
            return true;
          }
        }
        return false;
      };
      bool improved = false;
      if (k < m) {
        const Vec2 b = p[k + 1];
        const double dx = -(b.y - a.y), dy = b.x - a.x;
        const double len = std::hypot(dx, dy);
        if (len > 0.0) {
          const double nx = dx / len, ny = dy / len;
          improved = tryBothWays([&](double sign) {
            return Vec2{p[k].x + sign * step[k] * nx, p[k].y + sign * step[k] * ny};
          });
        }
      } else {
        const double angle = std::atan2(p[k].y - goal.y, p[k].x - goal.x);
        const double dAngle = step[k] / radius;
        improved = tryBothWays([&](double sign) {
          return Vec2{goal.x + radius * std::cos(angle + sign * dAngle),
                      goal.y + radius * std::sin(angle + sign * dAngle)};
        });
      }
      step[k] *= improved ? 1.5 : 0.5;
      moved = moved || improved;
      if (k < m) t[k] = t[k - 1] + segmentTime(ctx, p[k - 1], p[k], t[k - 1]);
    }
    if (!moved) {
      // Every step still above the floor failed at this size; keep halving until all are
      // below it.
      if (*std::max_element(step.begin() + 1, step.end()) < minStep) break;
      continue;
    }
    const double after = arrivalTimes(ctx, p).back();
    if (before - after < 1e-12 * after && *std::max_element(step.begin() + 1, step.end()) < minStep)
      break;
  }
}

double polylineLength(const std::vector<Vec2>& p) {
  double len = 0.0;
  for (size_t k = 1; k < p.size(); ++k) len += std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
  return len;
}

// Coarse to fine: relax, split every leg longer than the target, relax again.
void refine(const Context& ctx, std::vector<Vec2>& p, Vec2 goal, double radius, double h) {
  const double target = std::max(polylineLength(p) / 64.0, 2.0 * h);
  double step0 = h;
  for (int level = 0; level < 12; ++level) {
    // A vertex whose step fell below the floor freezes while its neighbours still move;
    // restarting with fresh steps lets it follow them.
    double previous = arrivalTimes(ctx, p).back();
    for (int restart = 0; restart < 4; ++restart) {
      relax(ctx, p, goal, radius, restart == 0 ? step0 : 0.125 * h, 1e-3 * h, 200);
      const double now = arrivalTimes(ctx, p).back();
      if (!(previous - now > 1e-9 * now)) break;
      previous = now;
    }
    double longest = 0.0;
    for (size_t k = 1; k < p.size(); ++k)
      longest = std::max(longest, std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y));
    if (longest <= target) break;
    std::vector<Vec2> finer{p.front()};
    for (size_t k = 1; k < p.size(); ++k) {
      const double len = std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
      if (len > target) finer.push_back({0.5 * (p[k - 1].x + p[k].x), 0.5 * (p[k - 1].y + p[k].y)});
      finer.push_back(p[k]);
    }
    p = std::move(finer);
    step0 = std::min(h, 0.25 * longest);
  }
}

}  // namespace

OptimalPath planTimeOptimal(const FlowField& field, const MissionXY& mission, double vmax,
                            const PlannerOptions& options, const CurrentAt& current) {
  OptimalPath out;
  const int radius = std::clamp(options.stencilRadius, 1, 6);
  const Obstacles obstacles{field, options.obstacles};
  const Grid grid = buildGrid(obstacles, options.resolution, radius);
  out.gridNx = grid.nx;
  out.gridNy = grid.ny;
  out.cellSize = grid.h;
  if (!(vmax > 0.0)) return out;

  const double fieldCell = std::min(field.dx(), field.dy());
  Context ctx{obstacles, current, vmax, std::min(grid.h, 0.5 * fieldCell)};
  const std::vector<Offset> stencil = buildStencil(radius, grid.h);
  out.directions = static_cast<int>(stencil.size());

  // A goal circle finer than the grid still has to contain nodes to stop the search; such
  // a node is then joined to the nearest point of the real circle.
  const double reach = std::max(mission.goalRadius, 1.5 * grid.h);
  const Vec2 goal = mission.goal;
  auto circlePoint = [&](Vec2 q) {
    const double d = std::hypot(q.x - goal.x, q.y - goal.y);
    return Vec2{goal.x + mission.goalRadius * (q.x - goal.x) / d,
                goal.y + mission.goalRadius * (q.y - goal.y) / d};
  };
  auto inGoal = [&](Vec2 q) {
    const double d2 = (q.x - goal.x) * (q.x - goal.x) + (q.y - goal.y) * (q.y - goal.y);
    if (d2 <= mission.goalRadius * mission.goalRadius) return true;
    return d2 <= reach * reach && segmentClear(obstacles, q, circlePoint(q));
  };

  const size_t n = static_cast<size_t>(grid.nx) * grid.ny;
  std::vector<double> arrival(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<std::uint8_t> done(n, 0);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;

  // The start is not a node: seed the nodes around it it can fly to directly.
  const Vec2 start = mission.start;
  const int si = static_cast<int>(std::lround((start.x - grid.x0) / grid.h));
  const int sj = static_cast<int>(std::lround((start.y - grid.y0) / grid.h));
  for (int j = sj - radius - 1; j <= sj + radius + 1; ++j)
    for (int i = si - radius - 1; i <= si + radius + 1; ++i) {
      if (i < 0 || j < 0 || i >= grid.nx || j >= grid.ny) continue;
      const int idx = j * grid.nx + i;
      if (!grid.water[idx]) continue;
      const double t = segmentCost(ctx, start, grid.node(idx), 0.0);
      if (t < arrival[idx]) {
        arrival[idx] = t;
        heap.push({t, idx});
      }
    }

  int goalNode = -1;
  while (!heap.empty()) {
    const auto [t, u] = heap.top();
    heap.pop();
    if (done[u] || t > arrival[u]) continue;
    done[u] = 1;
    ++out.settledNodes;
    const Vec2 pu = grid.node(u);
    if (inGoal(pu)) {
      goalNode = u;
      break;
    }
    const int ui = u % grid.nx, uj = u / grid.nx;
    const Vec2 c0 = current(pu.x, pu.y, t);
    const bool clear = grid.clear[u];
    for (const Offset& o : stencil) {
      const int i = ui + o.di, j = uj + o.dj;
      if (i < 0 || j < 0 || i >= grid.nx || j >= grid.ny) continue;
      const int v = j * grid.nx + i;
      if (done[v] || !grid.water[v]) continue;
      const double sx = o.di * grid.h, sy = o.dj * grid.h;
      if (!clear && !segmentClear(obstacles, pu, {pu.x + sx, pu.y + sy})) continue;
      // Simpson's rule on 1 / ground speed; the refinement recomputes times precisely.
      const double s0 = groundSpeed(o.ex, o.ey, c0, vmax);
      if (s0 == 0.0) continue;
      const double sm = groundSpeed(o.ex, o.ey, current(pu.x + 0.5 * sx, pu.y + 0.5 * sy, t), vmax);
      if (sm == 0.0) continue;
      const double s1 = groundSpeed(o.ex, o.ey, current(pu.x + sx, pu.y + sy, t), vmax);
      if (s1 == 0.0) continue;
      const double arrive = t + o.length / 6.0 * (1.0 / s0 + 4.0 / sm + 1.0 / s1);
      if (arrive < arrival[v]) {
        arrival[v] = arrive;
        parent[v] = u;
        heap.push({arrive, v});
      }
    }
  }
  if (goalNode < 0) return out;

  std::vector<Vec2> pts;
  for (int k = goalNode; k >= 0; k = parent[k]) pts.push_back(grid.node(k));
  pts.push_back(start);
  std::reverse(pts.begin(), pts.end());
  // End exactly on the goal circle.
  const Vec2 last = pts.back();
  const double lastDist = std::hypot(last.x - goal.x, last.y - goal.y);
  if (lastDist <= mission.goalRadius) {
    pts.back() = circleEntry(pts[pts.size() - 2], last, goal, mission.goalRadius);
  } else {
    pts.push_back(circlePoint(last));
  }
  out.gridTravelTime = arrivalTimes(ctx, pts).back();

  if (options.refine) {
    pts = shortcut(ctx, pts, 64);
    refine(ctx, pts, goal, mission.goalRadius, grid.h);
  }
  const std::vector<double> times = arrivalTimes(ctx, pts);
  out.travelTime = times.back();
  out.reachable = std::isfinite(out.travelTime);
  out.length = polylineLength(pts);
  const LocalProjection& proj = field.projection();
  for (size_t k = 0; k < pts.size(); ++k) {
    PlanPoint q;
    q.time = times[k];
    q.x = pts[k].x;
    q.y = pts[k].y;
    const LonLat ll = proj.toLonLat(pts[k]);
    q.lon = ll.lon;
    q.lat = ll.lat;
    const size_t a = k + 1 < pts.size() ? k : k - 1;  // the last point keeps the last leg's
    const double len = std::hypot(pts[a + 1].x - pts[a].x, pts[a + 1].y - pts[a].y);
    if (len > 0.0) {
      const double ex = (pts[a + 1].x - pts[a].x) / len, ey = (pts[a + 1].y - pts[a].y) / len;
      const Vec2 c = current(0.5 * (pts[a].x + pts[a + 1].x), 0.5 * (pts[a].y + pts[a + 1].y),
                             0.5 * (times[a] + times[a + 1]));
      const double s = groundSpeed(ex, ey, c, vmax);
      q.heading = std::atan2(s * ey - c.y, s * ex - c.x);
    }
    out.path.push_back(q);
  }
  return out;
}

OptimalPath planTimeOptimal(const FlowField& field, const MissionXY& mission, double vmax,
                            const PlannerOptions& options) {
  const int hour = std::clamp(options.timeIndex, 0, std::max(field.nt() - 1, 0));
  if (!options.timeVarying || field.nt() < 2) {
    const CurrentAt fixed = [&field, hour](double x, double y, double) {
      return field.velocity(x, y, hour);
    };
    return planTimeOptimal(field, mission, vmax, options, fixed);
  }
  const double offset = field.times()[hour] - field.times().front();
  const CurrentAt varying = [&field, offset](double x, double y, double elapsed) {
    return field.velocityAtElapsed(x, y, offset + elapsed);
  };
  return planTimeOptimal(field, mission, vmax, options, varying);
}

Environment planningEnvironment(std::shared_ptr<const FlowField> field, RunSettings settings) {
  if (settings.vehicle.headingMode == HeadingMode::RouteRelative)
    settings.vehicle.headingMode = HeadingMode::GoalRelative;
  return Environment(std::move(field), settings);
}

OptimalPath planTimeOptimal(const Environment& environment, const PlannerOptions& options) {
  const CurrentAt fromEnvironment = [&environment](double x, double y, double elapsed) {
    return environment.current(x, y, elapsed);
  };
  PlannerOptions withObstacles = options;
  withObstacles.obstacles = &environment.obstacles();
  return planTimeOptimal(environment.field(), environment.mission(), environment.vehicle().vmax,
                         withObstacles, fromEnvironment);
}

namespace {

// The step count as a double: every dt > 0 gives a finite or infinite number, never a
// wrapped int.
double stepCount(double travelTime, double dt) { return std::ceil(travelTime / dt - 1e-9); }

}  // namespace

int optimalSteps(double travelTime, double dt) {
  if (!std::isfinite(travelTime) || !(dt > 0.0)) return -1;
  const double steps = stepCount(travelTime, dt);
  return steps <= kMaxOptimalSteps ? static_cast<int>(steps) : -1;
}

std::string unreachableGoalMessage(double vmax) {
  char text[48];
  std::snprintf(text, sizeof text, "%g", vmax);
  return std::string("the goal cannot be reached from the start at vmax ") + text +
         " m/s: land, the region's edge or currents stronger than the vehicle cut it off";
}

int requireOptimalSteps(double travelTime, double dt) {
  if (std::isfinite(travelTime) && dt > 0.0 && !(stepCount(travelTime, dt) <= kMaxOptimalSteps)) {
    char text[320];
    std::snprintf(text, sizeof text,
                  "dt %g s cuts the optimal travel time of %.1f s into %.4g decision steps; at "
                  "most %d steps can be counted: give a dt of at least %.3g s",
                  dt, travelTime, stepCount(travelTime, dt), kMaxOptimalSteps,
                  travelTime / kMaxOptimalSteps * 1.001);
    throw SettingsError(text);
  }
  return optimalSteps(travelTime, dt);
}

}  // namespace oceanrl
