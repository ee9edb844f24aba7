// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/Settings.h"

namespace oceanrl {

// A parameter study as the paper's Fig. 7 runs it: one setting varied at a time over a list
// of values, the others at the base values, under one or more conditions (surface and 5 m,
// another file, ...), every point repeated over several seeds.
//
// Config file (JSON):
//   {
//     "name": "paper_fig7",
//     "base": { RunSettings JSON, as config.json },          // optional
//     "seeds": [1, 2, 3]  or  "seeds": 3 (= 1, 2, 3),         // default 1 seed (base's)
//     "conditions": [ {"label": "surface", "settings": { RunSettings JSON over base }}, ...],
//     "parameters": [ {"name": "learner.epsilon", "values": [0.05, 0.15, 0.25]}, ...]
//   }
// A parameter name is "section.key" of config.json, or a key alone when only one section
// has it ("epsilon", "vmax_mps"). No parameters = one point per condition (seeds only).

// The most runs (points x seeds) a study may expand to; more is refused at parse time.
inline constexpr int kMaxSweepRuns = 100000;

// One point of the study: a condition and one value of one parameter.
struct SweepPoint {
  int index = 0;
  std::string name;       // file-system safe: "surface_epsilon_0.05"
  std::string condition;  // label, e.g. "5 m"
  std::string parameter;  // key part, e.g. "epsilon" ("" when the study has no parameters)
  std::string section;    // e.g. "learner"
  nlohmann::json value;   // as in the config (null when no parameters)
  RunSettings settings;   // seed of the first seed
};

// One training run: a point with one seed.
struct SweepRunSpec {
  int index = 0;
  int point = 0;
  std::uint64_t seed = 1;
  std::string name;  // "<point name>_seed<seed>", the folder under runs/
  RunSettings settings;
};

class SweepPlan {
 public:
  // Throws SettingsError naming the key (and the point, for values that do not validate).
  static SweepPlan fromJson(const nlohmann::json& config);

  const std::string& name() const { return name_; }
  const nlohmann::json& config() const { return config_; }
  const std::vector<SweepPoint>& points() const { return points_; }
  const std::vector<SweepRunSpec>& runs() const { return runs_; }
  const std::vector<std::uint64_t>& seeds() const { return seeds_; }
  // The runs of point `point`, in seed order.
  std::vector<int> runsOfPoint(int point) const;

  // Study-wide overrides for quick looks: episodes per run, number of seeds (1..n).
  void overrideEpisodes(int episodes);
  void overrideSeeds(int count);

 private:
  void buildRuns();

  std::string name_;
  nlohmann::json config_;  // as given, with the overrides applied
  std::vector<SweepPoint> points_;
  std::vector<std::uint64_t> seeds_;
  std::vector<SweepRunSpec> runs_;
};

// "0.05" for 0.05, "incremental" for a string: the value as it appears in names and CSVs.
std::string sweepValueText(const nlohmann::json& value);
// Depth in metres of a setting (0 at the surface).
inline double depthOf(const RunSettings& s) { return s.data.surface ? 0.0 : s.data.depthMetres; }

}  // namespace oceanrl
