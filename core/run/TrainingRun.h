// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "io/MissionExport.h"
#include "io/RunFolder.h"
#include "plan/OptimalPlanner.h"
#include "rl/Trainer.h"

namespace oceanrl {

// One training run as a user sees it: the trainer, the per-episode history, the timing,
// the greedy path at the end, and the run folder it writes. Shared by `train`, sweeps and
// the app's exports.
//
// Threading: single-threaded; progress callbacks run on the training thread.
class TrainingRun {
 public:
  TrainingRun(std::shared_ptr<const FlowField> field, const RunSettings& settings);

  // Runs the remaining episodes (progress after each), then the greedy rollout and, unless
  // given by setOptimal(), the time-optimal plan for the same mission. Returns early,
  // without the rollout, when `cancel` becomes true. A plan of its own (not given by
  // setOptimal) that finds no path ends the training with a SettingsError
  // (unreachableGoalMessage), as soon as the plan is known.
  void train(const std::function<void(const TrainingRun&)>& progress = {},
             const std::atomic<bool>* cancel = nullptr);

  Trainer& trainer() { return trainer_; }
  const Trainer& trainer() const { return trainer_; }
  const RunSettings& settings() const { return trainer_.settings(); }
  const FlowField& field() const { return *field_; }
  const std::vector<EpisodeStats>& episodes() const { return episodes_; }
  const RolloutResult& greedy() const { return greedy_; }
  // The time-optimal baseline; runs that share a field and mission can share one plan.
  void setOptimal(const OptimalPath& plan) {
    optimal_ = plan;
    haveOptimal_ = true;
  }
  const OptimalPath& optimal() const { return optimal_; }
  int optimalSteps() const;
  // Greedy steps / optimal steps; 0 when either did not reach the goal.
  double optimalityGap() const;
  double trainingSeconds() const { return seconds_; }
  // Wall seconds of the greedy rollout at the end of train(), of the time-optimal plan
  // (computed beside the training; 0 for a plan given by setOptimal) and of the wait for it
  // after the training.
  double rolloutSeconds() const { return rolloutSeconds_; }
  double planSeconds() const { return planSeconds_; }
  double planWaitSeconds() const { return planWaitSeconds_; }
  double stepsPerSecond() const;
  double meanStepsLast(int n) const;
  double successRateLast(int n) const;

  nlohmann::json summary() const;
  // episodes.csv, greedy_path.csv/.geojson/.kml/.gpx, waypoints.csv, mission.plan,
  // policy.nc (unless options.writePolicy is false), config.json, summary.json.
  void writeRunFolder(const OutputFolder& out, const RunExportOptions& options = {}) const;

 private:
  std::shared_ptr<const FlowField> field_;
  Trainer trainer_;
  std::vector<EpisodeStats> episodes_;
  RolloutResult greedy_;
  OptimalPath optimal_;
  bool haveOptimal_ = false;
  double seconds_ = 0.0;
  double rolloutSeconds_ = 0.0, planSeconds_ = 0.0, planWaitSeconds_ = 0.0;
};

// Facts about the field for config/summary files: source, variables, layer, times.
nlohmann::json fieldToJson(const FlowField& field);

}  // namespace oceanrl
