// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMetaType>
#include <QObject>
#include <QString>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "ocean/FlowField.h"
#include "rl/Trainer.h"
#include "sim/Settings.h"

namespace oceanrl::ui {

// What the window learns about a run, at most every snapshotInterval: the episodes finished
// since the previous snapshot and a copy of the most recent episode's path. Plain values,
// safe to hand across threads.
struct TrainingSnapshot {
  std::vector<EpisodeStats> newEpisodes;  // in order, since the previous snapshot
  std::vector<PathPoint> latestPath;      // the last recorded episode (may be empty)
  int latestPathEpisode = 0;              // 1-based episode of latestPath, 0 = none
  int episodesDone = 0;
  int episodesTotal = 0;
  std::int64_t totalSteps = 0;
  double stepsPerSecond = 0.0;  // over the time spent training (pauses excluded)
  double episodesPerSecond = 0.0;
  double trainingSeconds = 0.0;  // wall time spent training, pauses excluded
};

// One arrow of the greedy-policy overlay: the heading the policy commands at a point.
struct PolicyArrow {
  LonLat at;
  double east = 0.0, north = 0.0;  // unit direction scaled by commanded speed / vmax
};

// The learned policy sampled on a grid of the field (computed on the worker thread).
struct PolicyOverlay {
  int nx = 0, ny = 0;  // value raster size; node (i, j) at lon0 + i*dLon ...
  double lonMin = 0, lonMax = 0, latMin = 0, latMax = 0;  // centres of the corner cells
  std::vector<double> value;                              // ny*nx, row-major [j][i]; NaN over land
  std::vector<PolicyArrow> arrows;                        // water points only
  int episode = 0;                                        // episodes learned when sampled
};

// The flags a TrainingWorker reads while it trains, shared with whoever controls the run
// (TrainingController): set from any thread, read by the worker between episodes.
struct TrainingControl {
  std::atomic<bool> paused{false};
  std::atomic<bool> stop{false};
  // Set with stop when the run is abandoned (the window closing, another file or hour): its
  // end then skips the greedy rollout and the overlay nobody will see.
  std::atomic<bool> abandon{false};
  std::atomic<bool> overlaysWanted{false};
  std::atomic<int> inFlight{0};  // snapshots sent and not yet acknowledged
  std::atomic<bool> saveWanted{false};
  // Watch pace: episodes per second, each one's path sent alone, the worker sleeping
  // between episodes; 0 = full speed.
  std::atomic<int> watchRate{0};
  std::mutex saveMutex;
  QString savePath;  // guarded by saveMutex
  void requestPolicySave(const QString& path) {
    {
      std::lock_guard<std::mutex> lock(saveMutex);
      savePath = path;
    }
    saveWanted.store(true);
  }
};

// Runs a Trainer on its own thread.
//
// Threading contract: construct on the GUI thread, then moveToThread() a QThread and connect
// QThread::started to run(). run() creates the Trainer on the worker thread and loops
// runEpisode() without returning to the event loop, so the control methods requestPause(),
// requestResume(), requestStop(), setOverlaysWanted(), acknowledgeSnapshot() and
// requestPolicySave() are plain methods on std::atomic flags (and a mutex for the file
// name), callable from any thread, not slots. All signals carry value types and reach the
// GUI through queued connections. The FlowField is shared read-only.
//
// The flags live in a TrainingControl the worker shares (control()), so a controller can keep
// the flags and never hold a pointer to the worker once it runs.
//
// The Trainer belongs to the worker thread while run() runs (policy files asked for with
// requestPolicySave() are written there, between episodes or while paused). When run() ends
// it hands the Trainer over by trainerReleased() (ownership moves, the worker never touches
// it again), then sends finished().
class TrainingWorker : public QObject {
  Q_OBJECT
  using Clock = std::chrono::steady_clock;

 public:
  // `initialWeights` (empty = a fresh learner) seed the Trainer's learner, as
  // `oceanrl train --init-policy`; their count must match the settings' tile coder.
  TrainingWorker(std::shared_ptr<const FlowField> field, const RunSettings& settings,
                 std::vector<double> initialWeights = {}, QObject* parent = nullptr);
  ~TrainingWorker() override;

  // Snapshot period in milliseconds (default 33, i.e. ~30 updates per second).
  void setSnapshotIntervalMs(int ms) { intervalMs_.store(ms); }
  // Record and send the latest path with each snapshot (on by default).
  void setPathsWanted(bool on) { pathsWanted_.store(on); }
  // Sample the greedy policy and value function every overlayIntervalMs while training.
  void setOverlaysWanted(bool on) { control_->overlaysWanted.store(on); }
  void setOverlayIntervalMs(int ms) { overlayIntervalMs_.store(ms); }
  // Added to the 1-based episode numbers of the snapshots: a run that continues training
  // from a policy of N episodes numbers its episodes N + 1, N + 2, ...
  void setEpisodeOffset(int offset) { episodeOffset_ = offset; }
  // Watch pace (episodes per second, at most kMaxWatchRate) or full speed (0), any time.
  void setWatchRate(int episodesPerSecond) { control_->watchRate.store(episodesPerSecond); }
  static constexpr int kMaxWatchRate = 30;

  void requestPause() { control_->paused.store(true); }
  void requestResume() { control_->paused.store(false); }
  void requestStop() { control_->stop.store(true); }
  bool isPaused() const { return control_->paused.load(); }
  const std::shared_ptr<TrainingControl>& control() const { return control_; }
  // Writes the learner as it is now to `path` (policy.nc, io/PolicyFile.h) on the worker
  // thread before the next episode (or while paused); policySaved() reports the outcome.
  void requestPolicySave(const QString& path) { control_->requestPolicySave(path); }

  // The GUI calls this after handling a snapshot; at most two are in flight, the worker
  // keeps accumulating episodes meanwhile, so a slow GUI never slows training.
  void acknowledgeSnapshot() { control_->inFlight.fetch_sub(1); }

  // Samples the policy overlay from a trainer (any thread that owns the trainer).
  static PolicyOverlay sampleOverlay(const Trainer& trainer, int maxCells = 160,
                                     int arrowsAcross = 28);
  // The same from a greedy policy (a loaded policy file's) acting in `env`, labelled with the
  // episodes it learned.
  static PolicyOverlay sampleOverlay(const GreedyPolicy& policy, const Environment& env,
                                     int episodes, int maxCells = 160, int arrowsAcross = 28);

 public slots:
  // The training loop; returns when all episodes are done or a stop was requested.
  void run();

 signals:
  void snapshot(const oceanrl::ui::TrainingSnapshot& s);
  void overlay(const oceanrl::ui::PolicyOverlay& o);
  void paused(int episodesDone);
  // After the last episode (or a stop): the greedy rollout of the learned policy.
  void greedyPath(const oceanrl::RolloutResult& r);
  void failed(const QString& message);
  // A requestPolicySave() was handled: `error` is empty on success.
  void policySaved(const QString& path, const QString& error);
  // At the end of run(), before finished(), when the Trainer was built: the trained Trainer.
  void trainerReleased(std::shared_ptr<const oceanrl::Trainer> trainer);
  void finished(bool completed);  // completed = all episodes ran

 private:
  void emitOverlay(const Trainer& trainer);
  std::shared_ptr<const FlowField> field_;
  RunSettings settings_;
  std::vector<double> initialWeights_;
  std::unique_ptr<Trainer> trainer_;
  void savePolicyIfAsked();
  // In Watch pace: sleeps until 1/rate after `from`, or until a stop, pause or full speed.
  void waitForPace(Clock::time_point from);
  std::shared_ptr<TrainingControl> control_ = std::make_shared<TrainingControl>();
  int episodeOffset_ = 0;
  std::atomic<int> intervalMs_{33};
  std::atomic<int> overlayIntervalMs_{400};
  std::atomic<bool> pathsWanted_{true};
};

}  // namespace oceanrl::ui

Q_DECLARE_METATYPE(oceanrl::ui::TrainingSnapshot)
Q_DECLARE_METATYPE(oceanrl::ui::PolicyOverlay)
Q_DECLARE_METATYPE(oceanrl::RolloutResult)
Q_DECLARE_METATYPE(std::shared_ptr<const oceanrl::Trainer>)
