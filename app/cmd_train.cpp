// SPDX-License-Identifier: GPL-3.0-or-later
// `oceanrl train`: headless training from the command line, writing a run folder.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <numeric>
#include <optional>

#include "Commands.h"
#include "CommonOptions.h"
#include "Pictures.h"
#include "io/ConfigJson.h"
#include "io/PolicyFile.h"
#include "io/RunFolder.h"
#include "ocean/CfTime.h"
#include "ocean/OceanReader.h"
#include "rl/Trainer.h"
#include "run/TrainingRun.h"

namespace oceanrl::cli {
namespace {

std::atomic<bool> gInterrupted{false};
void onInterrupt(int) { gInterrupted.store(true); }

void printHelp() {
  std::printf(
      "usage: oceanrl train [OPTIONS] --out DIR\n\n"
      "Trains a SARSA(lambda) agent with tile coding to reach the goal in the fewest steps and\n"
      "writes DIR/episodes.csv, greedy_path.csv, greedy_path.geojson, greedy_path.kml,\n"
      "greedy_path.gpx, waypoints.csv, mission.plan (QGroundControl), policy.nc (replay with\n"
      "`oceanrl evaluate --policy`), config.json (repeat the run exactly with --config\n"
      "DIR/config.json) and summary.json.\n\n"
      "  --out DIR               output folder (must not hold files, unless --overwrite)\n"
      "  --overwrite             replace the files of an existing output folder\n"
      "  --quiet                 no progress lines\n"
      "  --init-policy P.nc      start from a saved policy's weights (same tile coder shape)\n"
      "  --waypoint-spacing M    metres between the points of waypoints.csv (default 1000)\n"
      "  --plots                 also draw steps.png and return.png (and .svg, .pdf)\n"
      "  --json                  print summary.json on stdout (progress goes to stderr)\n"
      "%s",
      runOptionsHelp().c_str());
}

}  // namespace

int runTrain(int argc, char** argv) {
  try {
    std::set<std::string> values = runValueOptions();
    values.insert({"out", "init-policy", "waypoint-spacing"});
    std::set<std::string> switches = runSwitches();
    switches.insert({"overwrite", "quiet", "help", "plots", "json"});
    const Args args(argc, argv, 2, values, switches);
    if (args.has("help")) {
      printHelp();
      return 0;
    }
    if (!args.positional().empty())
      throw UsageError("unexpected argument '" + args.positional().front() + "'");
    if (args.has("plots") && !havePictures())
      throw SettingsError(withoutPicturesMessage("drop --plots (the curves are in episodes.csv)"));

    RunSettings settings;
    if (auto config = args.value("config")) settings = settingsFromJson(readJsonFile(*config));
    applyDataOptions(args, &settings);
    applyRunOptions(args, &settings);
    const auto problems = settings.validate();
    if (!problems.empty()) {
      for (const auto& p : problems) std::fprintf(stderr, "oceanrl train: %s\n", p.c_str());
      return 1;
    }
    RunExportOptions exportOptions;
    exportOptions.waypointSpacingMetres = args.number("waypoint-spacing", 1000.0);
    if (!(exportOptions.waypointSpacingMetres > 0))
      throw SettingsError("--waypoint-spacing must be > 0 metres, got " +
                          *args.value("waypoint-spacing"));
    std::optional<PolicyData> initPolicy;
    if (auto p = args.value("init-policy")) initPolicy = readPolicyFile(*p);
    OutputFolder out(args.require("out"), args.has("overwrite"));
    settings.data.path = resolveDataPath(settings.data.path);
    const auto field = loadField(settings);

    TrainingRun run(field, settings);
    if (initPolicy) {
      const std::string path = *args.value("init-policy");
      requireSameLayout(*initPolicy, run.trainer().tileCoder(), field->projection(), kNumActions,
                        path);
      run.trainer().learner().setWeights(initPolicy->weights);
    }
    const bool quiet = args.has("quiet");
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    auto lastPrint = std::chrono::steady_clock::now();
    run.train(
        [&](const TrainingRun& r) {
          if (quiet) return;
          const auto now = std::chrono::steady_clock::now();
          if (now - lastPrint < std::chrono::milliseconds(500) &&
              r.episodes().size() < static_cast<size_t>(settings.learner.episodes))
            return;
          lastPrint = now;
          std::fprintf(
              stderr,
              "episode %6zu/%d  %6.2f M steps/s  mean steps (last 100) %8.1f  goal %3.0f%%\n",
              r.episodes().size(), settings.learner.episodes, r.stepsPerSecond() / 1e6,
              r.meanStepsLast(100), 100.0 * r.successRateLast(100));
        },
        &gInterrupted);
    if (gInterrupted.load()) {
      std::fprintf(stderr, "oceanrl train: interrupted; nothing written to %s\n",
                   out.target().string().c_str());
      return 130;
    }
    run.writeRunFolder(out, exportOptions);
    if (args.has("plots")) {
      std::string error;
      if (!writeTrainingPictures(run.episodes(), out.file("").string(), &error))
        throw SettingsError("cannot draw the learning curves: " + error);
    }
    out.commit();
    if (args.has("json")) std::printf("%s\n", run.summary().dump(2).c_str());
    if (!quiet) {
      const RolloutResult& g = run.greedy();
      std::fprintf(stderr, "greedy policy: %s in %d steps (%.1f h)\n",
                   g.reachedGoal ? "reaches the goal" : "does not reach the goal", g.steps,
                   g.travelTime / 3600.0);
      if (run.optimalSteps() > 0)
        std::fprintf(stderr, "time-optimal path: %d steps (%.1f h); optimality gap %s\n",
                     run.optimalSteps(), run.optimal().travelTime / 3600.0,
                     g.reachedGoal ? std::to_string(run.optimalityGap()).c_str() : "n/a");
      std::fprintf(stderr, "wrote %s\n", out.target().string().c_str());
    }
    return 0;
  } catch (...) {
    return reportFailure("train");
  }
}

}  // namespace oceanrl::cli
