// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/Sweep.h"
#include "ocean/FlowField.h"
#include "rl/Trainer.h"

namespace oceanrl {

// What a view of a running study needs per run (sent while it trains and when it ends).
struct SweepProgress {
  int run = 0;  // index into SweepPlan::runs()
  int episodesDone = 0;
  int episodesTotal = 0;
  int lastSteps = 0;
  double lastReturn = 0.0;
  double meanStepsLast100 = 0.0;
  double successRateLast100 = 0.0;
  bool finished = false;  // trained, greedy rollout done, folder written
  bool cancelled = false;
};

// The outcome of one run, kept in memory for merging and for views.
struct SweepRunResult {
  SweepRunSpec spec;
  std::vector<EpisodeStats> episodes;
  RolloutResult greedy;
  nlohmann::json summary;  // TrainingRun::summary()
  bool completed = false;
};

// Runs the runs of a SweepPlan on a pool of std::threads, one Trainer per run and thread;
// the current fields are loaded once and shared read-only (shared_ptr<const FlowField>).
// Each run's result depends only on its settings and seed, so any thread count gives the
// same numbers.
//
// Threading: construct, configure and call run() on one thread; run() blocks until every
// run is done or cancelled. cancel() may be called from any thread (a view's Cancel
// button); the progress callback runs on the worker threads, concurrently, and must be
// thread-safe (a Qt view would post it to its own thread).
class SweepRunner {
 public:
  struct Options {
    int threads = 0;  // 0 = availableCpus() (affinity, SLURM_CPUS_PER_TASK)
    // Maps a config's data path to a readable file (the CLI finds bundled data here).
    std::function<std::string(const std::string&)> resolvePath;
    // With a folder: each run is written to <outDir>/runs/<run name>/ as a full run folder
    // (episodes.csv, greedy paths, policy.nc, config.json, summary.json, sweep_run.json).
    std::filesystem::path outDir;
    bool overwriteRuns = false;
    int progressUpdates = 50;  // progress calls per run while it trains (plus the last)
  };
  using ProgressCallback = std::function<void(const SweepProgress&)>;

  SweepRunner(SweepPlan plan, Options options);

  const SweepPlan& plan() const { return plan_; }
  void setProgressCallback(ProgressCallback callback) { progress_ = std::move(callback); }
  void cancel() { cancel_.store(true); }
  bool cancelled() const { return cancel_.load(); }

  // Loads the fields and checks every point's mission on them, so a bad study fails with
  // one message (DataError / SettingsError naming the point) before anything runs or is
  // written. run() calls it if needed.
  void prepare();

  // Runs the given runs (indices into plan().runs(); empty = all) and returns their results
  // in the order given. Cancelled runs come back with completed == false and write nothing.
  // Throws the first run's failure (after the other threads stop).
  std::vector<SweepRunResult> run(const std::vector<int>& runIndices = {});

 private:
  SweepRunResult runOne(const SweepRunSpec& spec);
  std::shared_ptr<const FlowField> fieldFor(const RunSettings& s) const;

  SweepPlan plan_;
  Options options_;
  ProgressCallback progress_;
  std::atomic<bool> cancel_{false};
  bool prepared_ = false;
  std::map<std::string, std::shared_ptr<const FlowField>> fields_;  // by slice key
};

// Writes <dir>/sweep.json (the study config, overrides applied) unless an identical one is
// there; creates <dir>/runs. Safe when several processes of one study start at once.
// Throws SettingsError if <dir>/sweep.json describes another study.
void prepareSweepFolder(const std::filesystem::path& dir, const SweepPlan& plan);

}  // namespace oceanrl
