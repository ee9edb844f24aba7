// SPDX-License-Identifier: GPL-3.0-or-later
// `oceanrl train`: headless training from the command line, writing a run folder.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <numeric>
#include <optional>
#include <thread>

#include "Commands.h"
#include "CommonOptions.h"
#include "Interrupts.h"
#include "Pictures.h"
#include "experiments/JobArray.h"
#include "io/ConfigJson.h"
#include "io/DataChecksums.h"
#include "io/PolicyFile.h"
#include "io/RunFolder.h"
#include "ocean/CfTime.h"
#include "ocean/OceanReader.h"
#include "rl/Trainer.h"
#include "run/Threads.h"
#include "run/TrainingRun.h"
#include "sim/ObstacleReport.h"

namespace oceanrl::cli {
namespace {

std::atomic<bool>& gInterrupted = interruptFlag();  // set by Ctrl-C and SIGTERM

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
      "  --allow-changed-data    with --config, train even when a data file changed since that\n"
      "                          config was written (config.json records each file's SHA-256)\n"
      "  --waypoint-spacing M    metres between the points of waypoints.csv (default 1000)\n"
      "  --plots                 also draw steps.png and return.png (and .svg, .pdf)\n"
      "  --json                  print summary.json on stdout (progress goes to stderr)\n"
      "  --timings               print the wall time of each phase (load, train, plan, write)\n"
      "  --seeds LIST            one run per seed (\"1-10\", \"1,3,5-7\") on all cores into\n"
      "                          DIR/seed-N, plus DIR/seeds.csv: success and gap across seeds\n"
      "%s",
      runOptionsHelp().c_str());
}

// The checksums of the files the run reads (config.json records them). With --config, a
// file that changed since that config was written is refused unless --allow-changed-data.
nlohmann::json checkDataFiles(const Args& args, const nlohmann::json& config,
                              const RunSettings& settings) {
  const nlohmann::json now =
      dataFileChecksums(dataFilesOfRun(settings.data.path, settings.data.grid));
  if (const auto recorded = config.find(kDataChecksumsKey);
      recorded != config.end() && !args.has("allow-changed-data"))
    requireUnchangedData(*recorded, now, *args.value("config"));
  return now;
}

// With --init-policy, once the policy is known to fit: one line when it was trained on other
// data than the run's (`checksums`, from checkDataFiles), as `evaluate` says.
void warnOfOtherData(const Args& args, const PolicyData& policy, const nlohmann::json& checksums,
                     const RunSettings& settings) {
  if (policy.sourceSha256.empty()) return;
  const bool oneFile = checksums.size() == 1 && settings.data.grid.empty();
  const std::string sha = oneFile ? checksums.begin()->get<std::string>() : "";
  if (sha != policy.sourceSha256)
    std::fprintf(stderr,
                 "oceanrl train: warning: %s was trained on %s (SHA-256 %s), not on the data "
                 "used now, %s (SHA-256 %s)\n",
                 args.value("init-policy")->c_str(), policy.sourceFile.c_str(),
                 policy.sourceSha256.c_str(), settings.data.path.c_str(),
                 sha.empty() ? "unknown" : sha.c_str());
}

constexpr int kMaxSeeds = 1000;

std::vector<std::uint64_t> parseSeeds(const std::string& text) {
  std::vector<int> list;
  try {
    list = parseIndexList(text, 1000000);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--seeds: ") + e.what());
  }
  if (list.size() > static_cast<size_t>(kMaxSeeds))
    throw SettingsError("--seeds lists " + std::to_string(list.size()) + " seeds; at most " +
                        std::to_string(kMaxSeeds) + " in one command");
  return {list.begin(), list.end()};
}

// `train --seeds`: the same run once per seed, on all cores, each into DIR/seed-N as an
// ordinary run folder; DIR/seeds.csv and a table give success and gap across the seeds.
// The field and the time-optimal plan are computed once and shared by every run.
int trainSeeds(const Args& args, const RunSettings& settings, const RunExportOptions& options,
               const std::optional<PolicyData>& initPolicy) {
  const std::vector<std::uint64_t> seeds = parseSeeds(args.require("seeds"));
  if (args.has("seed")) throw UsageError("give either --seed or --seeds");
  if (args.has("plots"))
    throw SettingsError(
        "--plots draws the curves of one run; with --seeds drop it (each run's "
        "curves are in DIR/seed-N/episodes.csv)");
  OutputFolder out(args.require("out"), args.has("overwrite"));
  const auto field = loadField(settings);
  if (initPolicy) {
    requireSameLayout(*initPolicy, makeTileCoder(*field, settings), field->projection(),
                      kNumActions, *args.value("init-policy"));
    warnOfOtherData(args, *initPolicy, options.dataSha256, settings);
  }
  // The mission is the same for every seed: one time-optimal plan (Environment checks it),
  // and no seed trains on a mission no path can fly.
  const Environment environment(field, settings);
  requireConnectedThroughWater(*field, settings.mission);
  requireConnected(environment);
  const OptimalPath plan = planTimeOptimal(environment);
  if (!plan.reachable) throw SettingsError(unreachableGoalMessage(settings.vehicle.vmax));

  struct Row {
    std::uint64_t seed = 0;
    bool reached = false;
    int steps = 0, optimalSteps = -1, episodesReaching = 0;
    double gap = 0.0, seconds = 0.0;
    nlohmann::json summary;
  };
  std::vector<Row> rows(seeds.size());
  const bool quiet = args.has("quiet");
  std::atomic<size_t> next{0};
  std::exception_ptr failure;
  // One run folder written at a time; the first failure kept, and it stops the workers as a
  // signal does (gInterrupted).
  std::mutex mutex;
  auto worker = [&] {
    for (size_t k = next++; k < seeds.size() && !gInterrupted.load(); k = next++) {
      try {
        RunSettings s = settings;
        s.learner.seed = seeds[k];
        TrainingRun run(field, s);
        if (initPolicy) {
          run.trainer().learner().setWeights(initPolicy->weights);
          run.trainer().setEpisodesBefore(initPolicy->episodesTrained);
        }
        run.setOptimal(plan);
        run.train({}, &gInterrupted);
        if (gInterrupted.load()) return;
        const std::lock_guard<std::mutex> lock(mutex);
        OutputFolder folder(out.file("seed-" + std::to_string(seeds[k])), false);
        run.writeRunFolder(folder, options);
        folder.commit();
        Row& r = rows[k];
        r.seed = seeds[k];
        r.reached = run.greedy().reachedGoal;
        r.steps = run.greedy().steps;
        r.optimalSteps = run.optimalSteps();
        r.gap = run.optimalityGap();
        r.seconds = run.trainingSeconds();
        r.summary = run.summary();
        r.episodesReaching = r.summary["episodes_reaching_goal"].get<int>();
        if (!quiet)
          std::fprintf(stderr, "seed %llu: trained in %.2f s, greedy policy %s\n",
                       static_cast<unsigned long long>(r.seed), r.seconds,
                       greedyOutcome(run.greedy(), settings.environment.maxSteps).c_str());
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        gInterrupted.store(true);
      }
    }
  };
  const int threads = std::min<int>(availableCpus(), static_cast<int>(seeds.size()));
  {
    const PollingInterrupts polling;  // the workers stop at the next episode on a signal
    JoinedThreads pool;
    try {
      for (int t = 1; t < threads; ++t) pool.start(worker);
    } catch (...) {
      // A thread that cannot start: the started ones stop after their episode, one message.
      const std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
      gInterrupted.store(true);
    }
    worker();
    pool.join();
  }
  if (failure) std::rethrow_exception(failure);
  if (gInterrupted.load()) {
    std::fprintf(stderr, "oceanrl train: interrupted; nothing written to %s\n",
                 out.target().string().c_str());
    return interruptExitCode();
  }

  std::string csv =
      "seed,reached_goal,greedy_steps,optimal_steps,optimality_gap,episodes_reaching_goal,"
      "training_time_s\n";
  std::string table = "  seed  goal  greedy steps  gap\n";
  int reached = 0;
  double gapSum = 0.0, gapWorst = 0.0;
  nlohmann::json summaries = nlohmann::json::array();
  for (const Row& r : rows) {
    if (r.gap > 0) {
      ++reached;
      gapSum += r.gap;
      gapWorst = std::max(gapWorst, r.gap);
    }
    csv += std::to_string(r.seed) + "," + (r.reached ? "1" : "0") + "," + std::to_string(r.steps) +
           "," + std::to_string(r.optimalSteps) + "," + (r.gap > 0 ? std::to_string(r.gap) : "") +
           "," + std::to_string(r.episodesReaching) + "," + std::to_string(r.seconds) + "\n";
    char line[96];
    std::snprintf(line, sizeof line, "  %4llu  %4s  %12d  %s\n",
                  static_cast<unsigned long long>(r.seed), r.reached ? "yes" : "no", r.steps,
                  r.gap > 0 ? std::to_string(r.gap).substr(0, 5).c_str() : "-");
    table += line;
    summaries.push_back(r.summary);
  }
  writeTextFile(out.file("seeds.csv"), csv);
  out.commit();
  const int n = static_cast<int>(rows.size());
  const bool allReach = reached == n;
  const nlohmann::json mean = reached ? nlohmann::json(gapSum / reached) : nlohmann::json();
  const nlohmann::json worst = allReach ? nlohmann::json(gapWorst) : nlohmann::json();
  if (args.has("json")) {
    const nlohmann::json j = {{"seeds", n},
                              {"greedy_reaching_goal", reached},
                              {"gap_mean", mean},
                              {"gap_worst", worst},
                              {"runs", summaries}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    char meanText[32] = "n/a", worstText[32] = "fails";
    if (reached) std::snprintf(meanText, sizeof meanText, "%.3f", gapSum / reached);
    if (allReach) std::snprintf(worstText, sizeof worstText, "%.3f", gapWorst);
    std::printf("%s%d %s: the greedy policy reaches the goal for %d; gap mean %s, worst %s\n",
                table.c_str(), n, n == 1 ? "seed" : "seeds", reached, meanText, worstText);
  }
  if (!quiet) std::fprintf(stderr, "wrote %s\n", out.target().string().c_str());
  return 0;
}

}  // namespace

int runTrain(int argc, char** argv) {
  try {
    std::set<std::string> values = runValueOptions();
    values.insert({"out", "init-policy", "waypoint-spacing", "seeds"});
    std::set<std::string> switches = runSwitches();
    switches.insert(
        {"overwrite", "quiet", "help", "plots", "json", "timings", "allow-changed-data"});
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
    nlohmann::json config;
    if (auto file = args.value("config")) settings = settingsFromJson(config = readJsonFile(*file));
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
    settings.data.path = resolveDataPath(settings.data.path);
    exportOptions.dataSha256 = checkDataFiles(args, config, settings);
    if (exportOptions.dataSha256.size() == 1 && settings.data.grid.empty())
      exportOptions.sourceSha256 = exportOptions.dataSha256.begin()->get<std::string>();
    if (args.has("seeds")) return trainSeeds(args, settings, exportOptions, initPolicy);
    const auto tStart = std::chrono::steady_clock::now();
    auto secondsSince = [](std::chrono::steady_clock::time_point t) {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    };
    OutputFolder out(args.require("out"), args.has("overwrite"));
    const auto field = loadField(settings);
    const double loadSeconds = secondsSince(tStart);

    TrainingRun run(field, settings);  // Environment checks start, goal and hour
    requireConnectedThroughWater(*field, settings.mission);
    requireConnected(run.trainer().environment());
    if (initPolicy) {
      const std::string path = *args.value("init-policy");
      requireSameLayout(*initPolicy, run.trainer().tileCoder(), field->projection(), kNumActions,
                        path);
      warnOfOtherData(args, *initPolicy, exportOptions.dataSha256, settings);
      run.trainer().learner().setWeights(initPolicy->weights);
      run.trainer().setEpisodesBefore(initPolicy->episodesTrained);
    }
    const bool quiet = args.has("quiet");
    const double setupSeconds = secondsSince(tStart) - loadSeconds;
    auto lastPrint = std::chrono::steady_clock::now();
    std::optional<PollingInterrupts> polling(std::in_place);  // training stops on a signal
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
    polling.reset();
    if (gInterrupted.load()) {
      std::fprintf(stderr, "oceanrl train: interrupted; nothing written to %s\n",
                   out.target().string().c_str());
      return interruptExitCode();
    }
    const auto tWrite = std::chrono::steady_clock::now();
    run.writeRunFolder(out, exportOptions);
    if (args.has("plots")) {
      std::string error;
      if (!writeTrainingPictures(run.episodes(), out.file("").string(), &error))
        throw SettingsError("cannot draw the learning curves: " + error);
    }
    out.commit();
    if (args.has("timings"))
      std::fprintf(stderr,
                   "timings: load %.3f s, set up %.3f s, train %.3f s, greedy rollout %.3f s, "
                   "optimal plan %.3f s beside the training (%.3f s waited after it), write "
                   "%.3f s; total %.3f s\n",
                   loadSeconds, setupSeconds, run.trainingSeconds(), run.rolloutSeconds(),
                   run.planSeconds(), run.planWaitSeconds(), secondsSince(tWrite),
                   secondsSince(tStart));
    if (args.has("json")) std::printf("%s\n", run.summary().dump(2).c_str());
    if (!quiet) {
      const RolloutResult& g = run.greedy();
      std::fprintf(stderr, "greedy policy: %s\n",
                   greedyOutcome(g, settings.environment.maxSteps).c_str());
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
