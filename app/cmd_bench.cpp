// SPDX-License-Identifier: GPL-3.0-or-later
// `oceanrl bench`: training speed in environment steps per second, on one core.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "Commands.h"
#include "CommonOptions.h"
#include "io/ConfigJson.h"
#include "rl/Trainer.h"
#include "sim/Presets.h"

namespace oceanrl::cli {
namespace {

constexpr int kMaxRepeat = 100;

// Seconds this thread has run on a core: on a shared machine the wall clock also counts
// the time other processes had the core.
double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Trains `repeat` times (seeds seed, seed + 1, ...) and prints each run and the median
// with its spread.
void benchSettings(const char* label, const RunSettings& settings,
                   const std::shared_ptr<const FlowField>& field, int repeat) {
  std::printf("%s: %d episodes, epsilon %g alpha %g lambda %g gamma %g, %d tilings of %dx%d\n",
              label, settings.learner.episodes, settings.learner.epsilon, settings.learner.alpha,
              settings.learner.lambda, settings.learner.gamma, settings.learner.tilings,
              settings.learner.tiles, settings.learner.tiles);
  std::vector<double> cpuRates, wallRates;
  for (int r = 0; r < repeat; ++r) {
    RunSettings s = settings;
    s.learner.seed = settings.learner.seed + r;
    Trainer trainer(field, s);
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = threadSeconds();
    trainer.run();
    const double cpu = threadSeconds() - c0;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    const double steps = static_cast<double>(trainer.totalSteps());
    cpuRates.push_back(steps / std::max(cpu, 1e-9));
    wallRates.push_back(steps / std::max(wall, 1e-9));
    std::printf("  run %d: %lld steps in %.3f s on the core (%.3f s wall) = %.2f M steps/s\n",
                r + 1, static_cast<long long>(trainer.totalSteps()), cpu, wall,
                cpuRates.back() / 1e6);
  }
  const auto [lo, hi] = std::minmax_element(cpuRates.begin(), cpuRates.end());
  std::printf(
      "%s: median %.2f M environment steps/s (min %.2f, max %.2f) over %d runs on one core; "
      "wall clock median %.2f M\n",
      label, median(cpuRates) / 1e6, *lo / 1e6, *hi / 1e6, repeat, median(wallRates) / 1e6);
}

}  // namespace

int runBench(int argc, char** argv) {
  try {
    std::set<std::string> switches = runSwitches();
    switches.insert("help");
    std::set<std::string> values = runValueOptions();
    values.insert("repeat");
    const Args args(argc, argv, 2, values, switches);
    if (args.has("help")) {
      std::printf(
          "usage: oceanrl bench [--repeat N] [run options]\n\n"
          "Trains N times (default 5, at most %d; seeds --seed, --seed + 1, ...) on one thread\n"
          "and prints environment steps per second of the whole SARSA(lambda) loop (environment\n"
          "step, tile coding, action values, traces): each run, then the median, min and max.\n"
          "The rate counts the time the thread ran on a core (the wall clock is shown too).\n"
          "Without --preset or --config both the paper's settings and --preset best are timed,\n"
          "with any other run options applied to each.\n\n%s",
          kMaxRepeat, runOptionsHelp().c_str());
      return 0;
    }
    const int repeat = args.integer("repeat", 5);
    if (repeat < 1 || repeat > kMaxRepeat)
      throw SettingsError("--repeat must be 1 to " + std::to_string(kMaxRepeat) + ", got " +
                          std::to_string(repeat));
    std::vector<std::pair<std::string, RunSettings>> runs;
    if (args.has("preset") || args.has("config")) {
      RunSettings settings;
      if (auto config = args.value("config")) settings = settingsFromJson(readJsonFile(*config));
      applyDataOptions(args, &settings);
      applyRunOptions(args, &settings);
      runs.emplace_back(args.value("preset").value_or("config"), settings);
    } else {
      for (const char* name : {"paper", "best"}) {
        RunSettings settings;
        applyPreset(name, &settings);
        applyDataOptions(args, &settings);
        applyRunOptions(args, &settings);
        runs.emplace_back(name, settings);
      }
    }
    for (const auto& [name, settings] : runs) {
      const auto problems = settings.validate();
      if (!problems.empty()) throw SettingsError(problems.front());
    }
    const auto field = loadField(runs.front().second);
    std::printf("field %s (%dx%d nodes, %d times)\n", field->origin().path.c_str(), field->nx(),
                field->ny(), field->nt());
    for (const auto& [name, settings] : runs) benchSettings(name.c_str(), settings, field, repeat);
    return 0;
  } catch (...) {
    return reportFailure("bench");
  }
}

}  // namespace oceanrl::cli
