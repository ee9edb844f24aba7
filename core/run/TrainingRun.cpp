// SPDX-License-Identifier: GPL-3.0-or-later
#include "run/TrainingRun.h"

#include <algorithm>
#include <chrono>
#include <future>
#include <system_error>

#include "io/ConfigJson.h"
#include "io/DataChecksums.h"
#include "io/MissionExport.h"
#include "io/PolicyFile.h"
#include "ocean/CfTime.h"
#include "sim/ObstacleReport.h"

#ifndef OCEANRL_VERSION
#define OCEANRL_VERSION "0.1.0"
#endif

namespace oceanrl {

TrainingRun::TrainingRun(std::shared_ptr<const FlowField> field, const RunSettings& settings)
    : field_(field), trainer_(field, settings) {
  episodes_.reserve(settings.learner.episodes);
}

void TrainingRun::train(const std::function<void(const TrainingRun&)>& progress,
                        const std::atomic<bool>* cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  // The time-optimal plan depends on the field and the mission only: it is computed on
  // another core while the learner trains (on a copy of the environment, which training
  // moves), and waited for at the end.
  std::future<OptimalPath> planned;
  if (!haveOptimal_) {
    auto plan = [env = trainer_.environment(), this] {
      const auto start = std::chrono::steady_clock::now();
      OptimalPath path = planTimeOptimal(env);
      planSeconds_ =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return path;
    };
    try {
      planned = std::async(std::launch::async, plan);
    } catch (const std::system_error&) {
      // No thread to spare (a memory or thread limit): planned after the training instead.
      planned = std::async(std::launch::deferred, plan);
    }
  }
  const int total = trainer_.settings().learner.episodes;
  while (trainer_.episodesDone() < total) {
    if (cancel && cancel->load(std::memory_order_relaxed)) break;
    episodes_.push_back(trainer_.runEpisode());
    // A mission the planner finds no path for is refused as soon as the plan says so, as
    // `optimal` refuses it, rather than trained to the end.
    if (planned.valid() && planned.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
      setOptimal(planned.get());
      if (!optimal_.reachable) throw SettingsError(unreachableGoalMessage(settings().vehicle.vmax));
    }
    if (progress) {
      seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      progress(*this);
    }
  }
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (cancel && cancel->load()) return;
  const auto t1 = std::chrono::steady_clock::now();
  greedy_ = trainer_.greedyRollout();
  const auto t2 = std::chrono::steady_clock::now();
  rolloutSeconds_ = std::chrono::duration<double>(t2 - t1).count();
  if (planned.valid()) {
    setOptimal(planned.get());
    planWaitSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
    if (!optimal_.reachable) throw SettingsError(unreachableGoalMessage(settings().vehicle.vmax));
  }
}

int TrainingRun::optimalSteps() const {
  return optimal_.reachable ? oceanrl::optimalSteps(optimal_.travelTime, settings().vehicle.dt)
                            : -1;
}

double TrainingRun::optimalityGap() const {
  return oceanrl::optimalityGap(greedy_.steps, greedy_.reachedGoal, optimalSteps());
}

double TrainingRun::stepsPerSecond() const {
  return seconds_ > 0 ? static_cast<double>(trainer_.totalSteps()) / seconds_ : 0.0;
}

double TrainingRun::meanStepsLast(int n) const {
  if (episodes_.empty()) return 0.0;
  const size_t k = std::min(episodes_.size(), static_cast<size_t>(n));
  double sum = 0;
  for (size_t i = episodes_.size() - k; i < episodes_.size(); ++i) sum += episodes_[i].steps;
  return sum / static_cast<double>(k);
}

double TrainingRun::successRateLast(int n) const {
  if (episodes_.empty()) return 0.0;
  const size_t k = std::min(episodes_.size(), static_cast<size_t>(n));
  size_t hits = 0;
  for (size_t i = episodes_.size() - k; i < episodes_.size(); ++i) hits += episodes_[i].reachedGoal;
  return static_cast<double>(hits) / static_cast<double>(k);
}

nlohmann::json fieldToJson(const FlowField& f) {
  const FieldOrigin& o = f.origin();
  const LonLat lo = f.projection().toLonLat({f.xMin(), f.yMin()});
  const LonLat hi = f.projection().toLonLat({f.xMax(), f.yMax()});
  return {{"path", o.path},
          {"family", o.family},
          {"u_variable", o.uVariable},
          {"v_variable", o.vVariable},
          {"layer", o.verticalLabel},
          {"grid", {f.nx(), f.ny()}},
          {"spacing_m", {f.dx(), f.dy()}},
          {"lon_range", {lo.lon, hi.lon}},
          {"lat_range", {lo.lat, hi.lat}},
          {"times", f.nt()},
          {"first_time", isoUtc(f.times().front())},
          {"last_time", isoUtc(f.times().back())}};
}

nlohmann::json TrainingRun::summary() const {
  const MissionXY& m = trainer_.environment().mission();
  const RunSettings& s = settings();
  int reached = 0;
  std::int64_t steps = 0;
  for (const EpisodeStats& e : episodes_) {
    reached += e.reachedGoal;
    steps += e.steps;
  }
  nlohmann::json j;
  j["program"] = "oceanrl " OCEANRL_VERSION;
  j["episodes"] = episodes_.size();
  j["total_steps"] = steps;
  j["training_time_s"] = seconds_;
  j["steps_per_second"] = stepsPerSecond();
  j["episodes_reaching_goal"] = reached;
  j["mean_steps_last_100"] = meanStepsLast(100);
  j["success_rate_last_100"] = successRateLast(100);
  j["greedy"] = greedyJson(greedy_, s.environment.maxSteps);
  if (haveOptimal_) {
    j["optimal_reachable"] = optimal_.reachable;
    j["optimal_travel_time_s"] = optimal_.reachable ? nlohmann::json(optimal_.travelTime) : nullptr;
    j["optimal_steps"] = optimalSteps() > 0 ? nlohmann::json(optimalSteps()) : nullptr;
    // Greedy steps / optimal steps; null when the greedy policy does not reach the goal.
    j["optimality_gap"] = optimalityGap() > 0 ? nlohmann::json(optimalityGap()) : nullptr;
  }
  j["mission"] = {{"start", {s.mission.start.lon, s.mission.start.lat}},
                  {"goal", {s.mission.goal.lon, s.mission.goal.lat}},
                  {"distance_m", m.distance},
                  {"goal_radius_m", m.goalRadius}};
  j["field"] = fieldToJson(*field_);
  // The obstacles the paths kept out of, and how near each came to them.
  const ObstacleMap& obstacles = trainer_.environment().obstacles();
  j["obstacles"] = obstaclesToJson(obstacles, s.environment);
  std::vector<Vec2> line;
  for (const PathPoint& p : greedy_.path) line.push_back({p.x, p.y});
  j["greedy"]["clearance"] = pathClearanceJson(obstacles, line);
  if (haveOptimal_ && optimal_.reachable) {
    line.clear();
    for (const PlanPoint& p : optimal_.path) line.push_back({p.x, p.y});
    j["optimal_clearance"] = pathClearanceJson(obstacles, line);
  }
  return j;
}

void TrainingRun::writeRunFolder(const OutputFolder& out, const RunExportOptions& options) const {
  writeEpisodesCsv(out.file("episodes.csv"), episodes_, optimalSteps());
  const RunSettings& s = settings();
  // greedy_path.csv/.geojson/.kml/.gpx, waypoints.csv and mission.plan, written the same way
  // by `evaluate`.
  RunExportOptions exports = options;
  exports.obstacles = &trainer_.environment().obstacles();
  writePathExports(out.file(""), greedy_, *field_, s, exports);
  if (options.writePolicy)
    writePolicyFile(out.file("policy.nc"), trainer_,
                    "oceanrl " OCEANRL_VERSION " trained " + std::to_string(episodes_.size()) +
                        " episodes on " +
                        std::filesystem::path(field_->origin().path).filename().string(),
                    options.sourceSha256);
  nlohmann::json config = settingsToJson(s);
  config["version"] = 1;
  // The checksum of every file read, so `train --config` can tell when one changed.
  if (!options.dataSha256.is_null()) {
    config[kDataChecksumsKey] = options.dataSha256;
  } else {
    try {
      config[kDataChecksumsKey] = dataFileChecksums(dataFilesOfRun(s.data.path, s.data.grid));
    } catch (const DataError&) {
      // a series whose glob no longer matches: no checksums, nothing to check later
    }
  }
  writeJson(out.file("config.json"), config);
  writeJson(out.file("summary.json"), summary());
}

}  // namespace oceanrl
