// SPDX-License-Identifier: GPL-3.0-or-later
// Time-optimal planner speed: one full solve (grid search, shortcut, relaxation) on a
// 500 x 500 planner grid. The target is under one second on the 2-core build machine.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "ocean/OceanReader.h"
#include "plan/OptimalPlanner.h"
#include "sim/Environment.h"

namespace oceanrl {
namespace {

// 100 km square, a double gyre of 0.6 m/s peak with a round island in the middle: the
// path has to curve through the current and round the coast, and the search settles
// most of the grid before it reaches the far corner.
FlowField gyreWithIsland() {
  const int n = 101;
  const double extent = 100000.0, d = extent / (n - 1);
  FlowField f(n, n, 1, -0.5 * extent, -0.5 * extent, d, d, LocalProjection(-118.0, 33.0));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = f.x0() + i * d, y = f.y0() + j * d;
      const double a = kPi * x / (0.5 * extent), b = kPi * y / (0.5 * extent);
      f.u(0, j, i) = static_cast<float>(-0.6 * std::sin(a) * std::cos(b));
      f.v(0, j, i) = static_cast<float>(0.6 * std::cos(a) * std::sin(b));
      if (std::hypot(x, y) < 12000.0) f.setWaterNode(j, i, false);
    }
  return f;
}

void BM_PlannerSynthetic500(benchmark::State& state) {
  const FlowField field = gyreWithIsland();
  MissionXY m;
  m.start = {-45000.0, -40000.0};
  m.goal = {44000.0, 42000.0};
  m.distance = std::hypot(m.goal.x - m.start.x, m.goal.y - m.start.y);
  m.goalRadius = 0.02 * m.distance;
  PlannerOptions options;
  options.resolution = 500;
  OptimalPath p;
  for (auto _ : state) {
    p = planTimeOptimal(field, m, 1.0, options);
    benchmark::DoNotOptimize(p.travelTime);
  }
  state.counters["grid_nodes"] = static_cast<double>(p.gridNx) * p.gridNy;
  state.counters["settled"] = static_cast<double>(p.settledNodes);
  state.counters["travel_h"] = p.travelTime / 3600.0;
  std::printf("synthetic: grid %d x %d, %d directions, settled %ld, travel time %.1f s\n", p.gridNx,
              p.gridNy, p.directions, p.settledNodes, p.travelTime);
}
BENCHMARK(BM_PlannerSynthetic500)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The bundled Southern California Bight field and the default mission at resolution 500
// (500 cells along the region's longer side).
void BM_PlannerScb500(benchmark::State& state) {
  auto field = std::make_shared<const FlowField>(loadFlowField(
      OCEANRL_SOURCE_DIR "/data/caroms_scb_san_pedro_bay_surface_20220101.nc", SliceRequest{}));
  const RunSettings settings;
  const Environment env(field, settings);
  PlannerOptions options;
  options.resolution = 500;
  OptimalPath p;
  for (auto _ : state) {
    p = planTimeOptimal(env, options);
    benchmark::DoNotOptimize(p.travelTime);
  }
  state.counters["grid_nodes"] = static_cast<double>(p.gridNx) * p.gridNy;
  state.counters["settled"] = static_cast<double>(p.settledNodes);
  state.counters["travel_h"] = p.travelTime / 3600.0;
  std::printf("SCB: grid %d x %d, settled %ld, travel time %.1f s = %d steps of %g s\n", p.gridNx,
              p.gridNy, p.settledNodes, p.travelTime,
              optimalSteps(p.travelTime, settings.vehicle.dt), settings.vehicle.dt);
}
BENCHMARK(BM_PlannerScb500)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace oceanrl

BENCHMARK_MAIN();
