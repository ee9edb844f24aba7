// SPDX-License-Identifier: GPL-3.0-or-later
// `oceanrl bench`: training speed in environment steps per second, on one core.
#include <chrono>
#include <cstdio>

#include "Commands.h"
#include "CommonOptions.h"
#include "rl/Trainer.h"

namespace oceanrl::cli {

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
          "Trains with the given settings (default: the paper's, on the bundled SCB field)\n"
          "N times (default 3) on one thread and prints environment steps per second: the\n"
          "whole SARSA(lambda) loop (environment step, tile coding, action values, traces).\n\n%s",
          runOptionsHelp().c_str());
      return 0;
    }
    RunSettings settings;
    applyDataOptions(args, &settings);
    applyRunOptions(args, &settings);
    const auto problems = settings.validate();
    if (!problems.empty()) throw SettingsError(problems.front());
    const int repeat = args.integer("repeat", 3);
    if (repeat < 1) throw UsageError("--repeat must be >= 1");
    const auto field = loadField(settings);
    std::printf(
        "field %s (%dx%d nodes, %d times), %d episodes, epsilon %g alpha %g lambda %g, "
        "%d tilings of %dx%d\n",
        field->origin().path.c_str(), field->nx(), field->ny(), field->nt(),
        settings.learner.episodes, settings.learner.epsilon, settings.learner.alpha,
        settings.learner.lambda, settings.learner.tilings, settings.learner.tiles,
        settings.learner.tiles);
    double best = 0.0;
    for (int r = 0; r < repeat; ++r) {
      RunSettings s = settings;
      s.learner.seed = settings.learner.seed + r;
      Trainer trainer(field, s);
      const auto t0 = std::chrono::steady_clock::now();
      trainer.run();
      const double sec =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double rate = static_cast<double>(trainer.totalSteps()) / sec;
      best = std::max(best, rate);
      std::printf("run %d: %lld steps in %.3f s = %.2f M steps/s\n", r + 1,
                  static_cast<long long>(trainer.totalSteps()), sec, rate / 1e6);
    }
    std::printf("best: %.2f M environment steps per second (one core)\n", best / 1e6);
    return 0;
  } catch (...) {
    return reportFailure("bench");
  }
}

}  // namespace oceanrl::cli
