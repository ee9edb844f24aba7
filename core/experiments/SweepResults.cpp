// SPDX-License-Identifier: GPL-3.0-or-later
#include "experiments/SweepResults.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "io/ConfigJson.h"
#include "io/JsonText.h"
#include "io/RunFolder.h"
#include "ocean/OceanReader.h"

namespace oceanrl {
namespace fs = std::filesystem;

namespace {

// The whole cell as a number, or nullopt ("12abc", "", "1e999" are not numbers).
template <typename T>
std::optional<T> parseCell(const std::string& text) {
  T value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

void readEpisodesCsv(const fs::path& file, SweepRecord* r) {
  for (const EpisodeStats& e : oceanrl::readEpisodesCsv(file)) {
    r->steps.push_back(e.steps);
    r->returns.push_back(e.ret);
    r->reached.push_back(static_cast<char>(e.reachedGoal));
  }
}

double meanOf(const std::vector<double>& v) {
  double s = 0;
  for (const double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double sampleSd(const std::vector<double>& v, double mean) {
  if (v.size() < 2) return 0.0;
  double s = 0;
  for (const double x : v) s += (x - mean) * (x - mean);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

namespace {

int optimalStepsOf(const nlohmann::json& summary) {
  const auto it = summary.find("optimal_steps");
  return it != summary.end() ? intOfJson(*it).value_or(-1) : -1;
}

}  // namespace

SweepRecord recordOf(const SweepRunResult& result, const SweepPlan& plan) {
  const SweepPoint& p = plan.points()[result.spec.point];
  SweepRecord r;
  r.run = result.spec.index;
  r.point = p.index;
  r.runName = result.spec.name;
  r.pointName = p.name;
  r.condition = p.condition;
  r.parameter = p.parameter;
  r.valueText = sweepValueText(p.value);
  r.depthMetres = depthOf(result.spec.settings);
  r.seed = result.spec.seed;
  for (const EpisodeStats& e : result.episodes) {
    r.steps.push_back(e.steps);
    // Through the same text form as episodes.csv, so memory and folder give equal tables.
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", e.ret);
    r.returns.push_back(std::stod(buf));
    r.reached.push_back(static_cast<char>(e.reachedGoal));
  }
  r.greedyReached = result.greedy.reachedGoal;
  r.greedySteps = result.greedy.steps;
  r.greedyTravelTime = result.greedy.travelTime;
  r.optimalSteps = optimalStepsOf(result.summary);
  return r;
}

SweepRecord readSweepRecord(const fs::path& dir, const SweepPlan& plan, const SweepRunSpec& spec) {
  const fs::path runDir = dir / "runs" / spec.name;
  SweepRunResult shell;
  shell.spec = spec;
  SweepRecord r = recordOf(shell, plan);
  readEpisodesCsv(runDir / "episodes.csv", &r);
  const fs::path file = runDir / "summary.json";
  nlohmann::json summary;
  try {
    summary = readJsonFile(file.string());
  } catch (const SettingsError& e) {
    throw DataError(e.what());  // names the file and what is wrong with it
  }
  // One message naming the file and the entry, not the JSON library's.
  auto entry = [&](const nlohmann::json& j, const char* key, const char* name) {
    const auto it = j.is_object() ? j.find(key) : j.end();
    if (it == j.end()) throw DataError(file.string() + ": no " + name);
    return *it;
  };
  const nlohmann::json g = entry(summary, "greedy", "greedy section");
  const nlohmann::json reached = entry(g, "reached_goal", "greedy.reached_goal");
  const nlohmann::json steps = entry(g, "steps", "greedy.steps");
  const nlohmann::json time = entry(g, "travel_time_s", "greedy.travel_time_s");
  if (!reached.is_boolean())
    throw DataError(file.string() + ": greedy.reached_goal is not true or false");
  if (!intOfJson(steps) || *intOfJson(steps) < 0)
    throw DataError(file.string() + ": greedy.steps " + steps.dump() +
                    " is not a whole number from 0 to " + std::to_string(INT_MAX));
  if (!time.is_number()) throw DataError(file.string() + ": greedy.travel_time_s is not a number");
  r.greedyReached = reached.get<bool>();
  r.greedySteps = *intOfJson(steps);
  r.greedyTravelTime = time.get<double>();
  r.optimalSteps = optimalStepsOf(summary);
  return r;
}

std::vector<SweepRecord> readSweepRecords(const fs::path& dir, const SweepPlan& plan,
                                          std::vector<std::string>* missing) {
  std::vector<SweepRecord> out;
  for (const SweepRunSpec& spec : plan.runs()) {
    const fs::path runDir = dir / "runs" / spec.name;
    std::error_code ec;
    if (!fs::exists(runDir / "sweep_run.json", ec) || !fs::exists(runDir / "summary.json", ec)) {
      if (missing) missing->push_back(spec.name);
      continue;
    }
    out.push_back(readSweepRecord(dir, plan, spec));
  }
  return out;
}

double finalMeanSteps(const SweepRecord& r, int window) {
  if (r.steps.empty()) return 0.0;
  const size_t k = std::min(r.steps.size(), static_cast<size_t>(window));
  double s = 0;
  for (size_t i = r.steps.size() - k; i < r.steps.size(); ++i) s += r.steps[i];
  return s / static_cast<double>(k);
}

double finalSuccessRate(const SweepRecord& r, int window) {
  if (r.reached.empty()) return 0.0;
  const size_t k = std::min(r.reached.size(), static_cast<size_t>(window));
  size_t hits = 0;
  for (size_t i = r.reached.size() - k; i < r.reached.size(); ++i) hits += r.reached[i] ? 1 : 0;
  return static_cast<double>(hits) / static_cast<double>(k);
}

std::vector<SweepCurve> aggregateCurves(const std::vector<SweepRecord>& records) {
  std::vector<SweepCurve> curves;
  std::vector<int> points;
  for (const SweepRecord& r : records)
    if (std::find(points.begin(), points.end(), r.point) == points.end()) points.push_back(r.point);
  std::sort(points.begin(), points.end());
  for (const int point : points) {
    std::vector<const SweepRecord*> group;
    for (const SweepRecord& r : records)
      if (r.point == point) group.push_back(&r);
    SweepCurve c;
    c.point = point;
    c.condition = group.front()->condition;
    c.parameter = group.front()->parameter;
    c.valueText = group.front()->valueText;
    c.depthMetres = group.front()->depthMetres;
    c.seeds = static_cast<int>(group.size());
    size_t episodes = group.front()->steps.size();
    for (const SweepRecord* r : group) episodes = std::min(episodes, r->steps.size());
    std::vector<double> steps(group.size()), returns(group.size());
    for (size_t e = 0; e < episodes; ++e) {
      for (size_t k = 0; k < group.size(); ++k) {
        steps[k] = group[k]->steps[e];
        returns[k] = group[k]->returns[e];
      }
      const double ms = meanOf(steps), mr = meanOf(returns);
      c.meanSteps.push_back(ms);
      c.sdSteps.push_back(sampleSd(steps, ms));
      c.meanReturn.push_back(mr);
      c.sdReturn.push_back(sampleSd(returns, mr));
    }
    curves.push_back(std::move(c));
  }
  return curves;
}

namespace {

// CSV cell: quoted when it holds a comma or quote (condition labels are free text).
std::string cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

void writeSummaryCsv(const fs::path& file, const std::vector<SweepRecord>& records) {
  std::string s =
      "run,point,condition,depth_m,parameter,value,seed,episodes,final_mean_steps,"
      "final_success_rate,greedy_reached_goal,greedy_steps,greedy_travel_time_s,optimal_steps,"
      "optimality_gap\n";
  char buf[512];
  for (const SweepRecord& r : records) {
    char gap[32] = "";
    if (r.optimalityGap() > 0) std::snprintf(gap, sizeof gap, "%.4f", r.optimalityGap());
    std::snprintf(buf, sizeof buf, "%s,%s,%s,%g,%s,%s,%llu,%zu,%.4f,%.4f,%d,%d,%.1f,%d,%s\n",
                  cell(r.runName).c_str(), cell(r.pointName).c_str(), cell(r.condition).c_str(),
                  r.depthMetres, cell(r.parameter).c_str(), cell(r.valueText).c_str(),
                  static_cast<unsigned long long>(r.seed), r.steps.size(), finalMeanSteps(r),
                  finalSuccessRate(r), r.greedyReached ? 1 : 0, r.greedySteps, r.greedyTravelTime,
                  r.optimalSteps, gap);
    s += buf;
  }
  writeTextFile(file, s);
}

void writeCurvesCsv(const fs::path& file, const std::vector<SweepCurve>& curves) {
  std::string s =
      "condition,depth_m,parameter,value,episode,seeds,mean_steps,sd_steps,mean_return,sd_return\n";
  char buf[512];
  for (const SweepCurve& c : curves) {
    const std::string prefix = cell(c.condition) + "," +
                               [&] {
                                 char d[32];
                                 std::snprintf(d, sizeof d, "%g", c.depthMetres);
                                 return std::string(d);
                               }() +
                               "," + cell(c.parameter) + "," + cell(c.valueText) + ",";
    for (size_t e = 0; e < c.meanSteps.size(); ++e) {
      std::snprintf(buf, sizeof buf, "%zu,%d,%.6g,%.6g,%.6g,%.6g\n", e + 1, c.seeds, c.meanSteps[e],
                    c.sdSteps[e], c.meanReturn[e], c.sdReturn[e]);
      s += prefix;
      s += buf;
    }
  }
  writeTextFile(file, s);
}

std::vector<double> movingAverage(const std::vector<double>& values, int window) {
  std::vector<double> out(values.size());
  if (values.empty()) return out;
  const int half = std::max(0, window / 2);
  std::vector<double> prefix(values.size() + 1, 0.0);
  for (size_t i = 0; i < values.size(); ++i) prefix[i + 1] = prefix[i] + values[i];
  const int n = static_cast<int>(values.size());
  for (int i = 0; i < n; ++i) {
    const int lo = std::max(0, i - half), hi = std::min(n - 1, i + half);
    out[i] = (prefix[hi + 1] - prefix[lo]) / (hi - lo + 1);
  }
  return out;
}

}  // namespace oceanrl
