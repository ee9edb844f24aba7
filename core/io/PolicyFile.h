// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rl/GreedyPolicy.h"
#include "rl/Trainer.h"

namespace oceanrl {

// The policy file format this program writes and reads. A file with another version is
// refused rather than guessed at.
inline constexpr int kPolicyFileVersion = 1;

// A learned policy as stored in policy.nc: everything needed to act greedily again (the
// tile coder, the weights, the settings it was trained with) plus where it came from.
struct PolicyData {
  RunSettings settings;   // as trained (config_json)
  nlohmann::json config;  // the stored config JSON itself
  int tilings = 0;
  std::vector<TileCoder::Dimension> dimensions;  // x, y [, heading] [, time]
  int numFeatures = 0;
  int numActions = 0;
  std::vector<double> weights;  // weight(feature, action) at feature * numActions + action
  double projectionLon0 = 0.0;  // the training field's local plane (x, y are metres in it)
  double projectionLat0 = 0.0;
  int episodesTrained = 0;
  std::string sourceFile;    // file name of the training data
  std::string sourceSha256;  // checksum of that file ("" if it could not be read)
  std::string history;

  TileCoder makeCoder() const { return TileCoder(tilings, dimensions); }
};

// Writes a CF-1.8 NetCDF-4 policy file: weights(feature, action), the tile coder, learner,
// mission and vehicle settings (attributes of scalar variables, and the whole config as the
// global attribute config_json) and, on the training field's lon/lat grid, greedy_action and
// value (max over actions) rasters with fill over land, so map viewers show the policy.
// Greedy action and value are evaluated at elapsed time 0 heading for the goal.
// sourceSha256 = "" computes it from the field's file. Throws SettingsError naming the file.
void writePolicyFile(const std::filesystem::path& file, const Trainer& trainer,
                     const std::string& history, std::string sourceSha256 = "");

// Reads a policy file; throws DataError naming the file for a missing, non-NetCDF, damaged
// or incomplete file, or one of another oceanrl_policy_version. The file is opened and
// decoded in a child process (ocean/IsolatedRead.h, io/PolicyFileRead.cpp), so a hostile
// file that crashes or hangs netCDF-C/HDF5 is one DataError too.
PolicyData readPolicyFile(const std::string& path);
// Whether `path` looks like a policy file oceanrl wrote (its first MiB holds the attribute
// name oceanrl_policy_version, as the headers of the files it writes do), without any
// library reading it: for telling a policy from a current field (`oceanrl FILE`, a drop).
bool looksLikePolicyFile(const std::string& path);
// The same read in this process (what the child runs).
PolicyData readPolicyFileHere(const std::string& path);

// Throws SettingsError naming `path` unless the policy's tile coder has the shape of `coder`
// (tilings, dimensions, tiles per dimension, wrapping) and action count `numActions`, so its
// weights can seed a learner built with `coder`.
void requireSameShape(const PolicyData& policy, const TileCoder& coder, int numActions,
                      const std::string& path);
// As above, and the tiles must cover the same places: the policy's tile layout (its region,
// in lon/lat through its own plane, and its time span) must be that of `coder` on a field
// with `fieldProjection`. Throws SettingsError naming both regions otherwise.
void requireSameLayout(const PolicyData& policy, const TileCoder& coder,
                       const LocalProjection& fieldProjection, int numActions,
                       const std::string& path);

// A stored policy acting on a field with `settings` (the policy's own settings, possibly
// with another data slice or file) whose plane is `fieldProjection`. Throws SettingsError
// when the settings do not give the policy's tile dimensions.
GreedyPolicy greedyPolicyOf(const PolicyData& policy, const RunSettings& settings,
                            const LocalProjection& fieldProjection);

// The greedy path of a stored policy on `field` with `settings` (the policy's own settings,
// possibly with another data slice or file): no exploration, ties to the lowest action,
// exactly as Trainer::greedyRollout (GreedyPolicy::rollout). On a field with another local plane
// the positions are mapped through lon/lat into the training plane before tile coding.
RolloutResult greedyRolloutOfPolicy(const PolicyData& policy,
                                    std::shared_ptr<const FlowField> field,
                                    const RunSettings& settings);

}  // namespace oceanrl
