// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QPointer>
#include <QThread>
#include <memory>
#include <optional>
#include <vector>

#include "TrainingWorker.h"

namespace oceanrl::ui {

// One run to train: the field, every setting, the weights to start from (empty = a fresh
// learner) and the number of episodes already behind those weights (episode numbering).
struct TrainingRequest {
  std::shared_ptr<const FlowField> field;
  RunSettings settings;
  std::vector<double> initialWeights;
  int episodeOffset = 0;
};

// The training run of the app and its results: the worker's lifecycle, pause / resume /
// stop, the history of episodes, the last greedy rollout and the Trainer of the last run
// (for Save policy and Train more).
//
// Threading: GUI thread. A run is a parentless TrainingWorker moved to a QThread owned by
// this object: QThread::started runs the worker, the worker's finished() quits the thread,
// QThread::finished deletes both (deleteLater). The controller keeps no pointer to the
// worker, only the shared TrainingControl flags, and receives the Trainer by value
// (trainerReleased) when the run ends. The destructor stops the run and waits for its thread.
class TrainingController : public QObject {
  Q_OBJECT

 public:
  enum class State { Idle, Running, Paused, Stopping };

  explicit TrainingController(QObject* parent = nullptr);
  ~TrainingController() override;

  // False (nothing started) while a run is on.
  bool start(TrainingRequest request);
  void pause();
  void resume();
  void stop();
  // Stops a run and waits for its thread (window close, another file).
  void shutdown();
  State state() const { return state_; }
  bool isRunning() const { return state_ != State::Idle; }
  void setOverlaysWanted(bool on);
  // Watch pace: episodes per second, each one's path shown (TrainingWorker::setWatchRate);
  // 0 = full speed. Kept for the next runs; switches the run on at once.
  void setWatchRate(int episodesPerSecond);
  int watchRate() const { return watchRate_; }

  // Writes the learned policy: the last run's Trainer here, or the running one's on the
  // worker thread (policySaved() reports it). False with *error when there is nothing to save
  // or the file cannot be written.
  bool savePolicy(const QString& path, QString* error);
  // The Trainer of the last finished run (null before any).
  const std::shared_ptr<const Trainer>& trainer() const { return trainer_; }
  // What the run on (or the last one) trains with.
  const TrainingRequest& request() const { return request_; }
  // Continues the last run's Trainer with the same settings (Train more); null request
  // field when there is none.
  TrainingRequest trainMoreRequest() const;

  const std::vector<EpisodeStats>& history() const { return history_; }
  // The greedy rollout shown (end of a run, or a loaded policy's replay) and the data it was
  // rolled out on: the model hour it started in, and whether its clock met the currents of
  // the hours it passed through (data.timeVarying, with data.pastLastTime).
  const std::optional<RolloutResult>& greedy() const { return greedy_; }
  const DataSettings& greedyData() const { return greedyData_; }
  int greedyTimeIndex() const { return greedyData_.timeIndex; }
  bool greedyTimeVarying() const { return greedyData_.timeVarying; }
  void setGreedy(const RolloutResult& r, const DataSettings& data) {
    greedy_ = r;
    greedyData_ = data;
  }
  // Forgets history and greedy rollout (not the Trainer); refused while running.
  void clearResults();
  int snapshotsReceived() const { return snapshots_; }

 signals:
  void stateChanged(oceanrl::ui::TrainingController::State state);
  void snapshot(const oceanrl::ui::TrainingSnapshot& s);  // after the history grew
  void overlay(const oceanrl::ui::PolicyOverlay& o);
  void greedyReady();  // greedy() holds the rollout at the end of the run
  void failed(const QString& message);
  void paused(int episodesDone);
  void policySaved(const QString& path, const QString& error);
  void finished(bool completed);

 private:
  void setState(State s);
  void onFinished(bool completed);

  QPointer<QThread> thread_;
  std::shared_ptr<TrainingControl> control_;
  TrainingRequest request_;
  State state_ = State::Idle;
  std::vector<EpisodeStats> history_;
  std::optional<RolloutResult> greedy_;
  DataSettings greedyData_;
  std::shared_ptr<const Trainer> trainer_;
  int snapshots_ = 0;
  bool overlaysWanted_ = false;
  int watchRate_ = 0;
};

}  // namespace oceanrl::ui
