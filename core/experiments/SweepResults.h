// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/Sweep.h"
#include "experiments/SweepRun.h"

namespace oceanrl {

// One finished run of a study, as the tables need it; built from memory (SweepRunResult)
// or from its run folder, with the same numbers either way.
struct SweepRecord {
  int run = 0;
  int point = 0;
  std::string runName, pointName, condition, parameter, valueText;
  double depthMetres = 0.0;
  std::uint64_t seed = 0;
  std::vector<int> steps;       // per episode
  std::vector<double> returns;  // per episode
  std::vector<char> reached;    // per episode
  bool greedyReached = false;
  int greedySteps = 0;
  double greedyTravelTime = 0.0;
  int optimalSteps = -1;  // time-optimal steps for the run's mission; -1 unknown/unreachable
  // Greedy steps / optimal steps; 0 when the greedy path misses the goal or no plan exists.
  double optimalityGap() const {
    return oceanrl::optimalityGap(greedySteps, greedyReached, optimalSteps);
  }
};

// Mean and spread over the seeds of one point, per episode.
struct SweepCurve {
  int point = 0;
  std::string condition, parameter, valueText;
  double depthMetres = 0.0;
  int seeds = 0;
  std::vector<double> meanSteps, sdSteps, meanReturn, sdReturn;  // sd: sample (n-1), 0 for n=1
};

SweepRecord recordOf(const SweepRunResult& result, const SweepPlan& plan);
// Reads <dir>/runs/<run>/ (episodes.csv, summary.json) of one finished run. Throws one
// DataError naming the file (and the line of episodes.csv) for anything it cannot read.
SweepRecord readSweepRecord(const std::filesystem::path& dir, const SweepPlan& plan,
                            const SweepRunSpec& spec);
// Reads <dir>/runs/<run>/ for every run of the plan; runs without results go to *missing.
// Throws DataError naming the file for an unreadable episodes.csv.
std::vector<SweepRecord> readSweepRecords(const std::filesystem::path& dir, const SweepPlan& plan,
                                          std::vector<std::string>* missing);

// "Final" = over the last `window` episodes (100, as summary.json), or all if fewer.
double finalMeanSteps(const SweepRecord& r, int window = 100);
double finalSuccessRate(const SweepRecord& r, int window = 100);

// One curve per point that has runs, in point order (episodes: the shortest run's count).
std::vector<SweepCurve> aggregateCurves(const std::vector<SweepRecord>& records);

// summary.csv, one row per run:
//   run,point,condition,depth_m,parameter,value,seed,episodes,final_mean_steps,
//   final_success_rate,greedy_reached_goal,greedy_steps,greedy_travel_time_s,optimal_steps,
//   optimality_gap (empty when the greedy path misses the goal)
// (timings are left out so the tables of a serial and a parallel study are identical).
void writeSummaryCsv(const std::filesystem::path& file, const std::vector<SweepRecord>& records);
// curves.csv, tidy long format, one row per point and episode:
//   condition,depth_m,parameter,value,episode,seeds,mean_steps,sd_steps,mean_return,sd_return
void writeCurvesCsv(const std::filesystem::path& file, const std::vector<SweepCurve>& curves);

// Moving average over `window` episodes, centred, shrinking at the ends (for the plots).
std::vector<double> movingAverage(const std::vector<double>& values, int window);

}  // namespace oceanrl
