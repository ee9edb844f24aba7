// SPDX-License-Identifier: GPL-3.0-or-later
// Training speed: environment steps per second of the whole SARSA(lambda) loop on the
// bundled Southern California Bight field with the paper's settings, on one core.
// Run: ./build/bench/bench_training   (items_per_second = environment steps per second of
// CPU time; BM_PaperSettings and BM_BestPreset give median, min and max of five runs)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "ocean/OceanReader.h"
#include "rl/Trainer.h"
#include "sim/Presets.h"

namespace {

using namespace oceanrl;

std::shared_ptr<const FlowField> scbField() {
  static const auto field = std::make_shared<const FlowField>(loadFlowField(
      OCEANRL_SOURCE_DIR "/data/caroms_scb_san_pedro_bay_surface_20220101.nc", SliceRequest{}));
  return field;
}

double minOf(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
double maxOf(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

// A whole paper run (2000 episodes) per iteration, or a whole `--preset best` run (30000
// episodes) with BM_BestPreset. Five repetitions: median, min and max of
// items_per_second are the training speeds `oceanrl bench` prints.
void trainingRuns(benchmark::State& state, RunSettings s) {
  const auto field = scbField();
  std::int64_t steps = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    s.learner.seed = seed++;
    Trainer trainer(field, s);
    trainer.run();
    steps += trainer.totalSteps();
  }
  state.SetItemsProcessed(steps);
  state.counters["steps_per_run"] =
      benchmark::Counter(static_cast<double>(steps) / state.iterations());
}

void BM_PaperSettings(benchmark::State& state) { trainingRuns(state, RunSettings{}); }
void BM_BestPreset(benchmark::State& state) {
  RunSettings s;
  applyPreset("best", &s);
  trainingRuns(state, s);
}
BENCHMARK(BM_PaperSettings)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ComputeStatistics("min", minOf)
    ->ComputeStatistics("max", maxOf)
    ->DisplayAggregatesOnly();
BENCHMARK(BM_BestPreset)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->ComputeStatistics("min", minOf)
    ->ComputeStatistics("max", maxOf)
    ->DisplayAggregatesOnly();

// The paper's settings at other lambdas (trace length changes the learner's cost).
void BM_PaperTrainingRun(benchmark::State& state) {
  RunSettings s;
  s.learner.lambda = state.range(0) / 100.0;
  trainingRuns(state, s);
}
BENCHMARK(BM_PaperTrainingRun)
    ->Arg(90)
    ->Arg(0)
    ->Arg(99)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

// The environment alone: RK4 step with four bilinear current lookups and the land test.
void BM_EnvironmentStep(benchmark::State& state) {
  const auto field = scbField();
  RunSettings s;
  Environment env(field, s);
  int a = 0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    const StepOutcome out = env.step(a);
    a = (a + 1) % 6;
    if (out.terminal || ++steps % 200 == 0) env.reset();
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EnvironmentStep);

// Episodes in the time-varying field (linear in time between model hours).
void BM_TimeVaryingTraining(benchmark::State& state) {
  const auto field = scbField();
  RunSettings s;
  s.data.timeVarying = true;
  s.learner.episodes = 500;
  std::int64_t steps = 0;
  for (auto _ : state) {
    Trainer trainer(field, s);
    trainer.run();
    steps += trainer.totalSteps();
  }
  state.SetItemsProcessed(steps);
}
BENCHMARK(BM_TimeVaryingTraining)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
