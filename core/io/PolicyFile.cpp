// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/PolicyFile.h"

#include <netcdf.h>
#include <netcdf_mem.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <netcdf>

#include "io/AtomicFile.h"
#include "io/ConfigJson.h"
#include "io/JsonText.h"
#include "io/MissionExport.h"
#include "io/PolicyText.h"
#include "io/Sha256.h"
#include "ocean/CfTime.h"
#include "ocean/NcVariable.h"
#include "ocean/OceanReader.h"

#ifndef OCEANRL_VERSION
#define OCEANRL_VERSION "0.1.0"
#endif

namespace oceanrl {
namespace fs = std::filesystem;
using netCDF::NcFile;
using netCDF::NcVar;

namespace {

std::string globalText(const NcFile& nc, const std::string& name, const std::string& path) {
  const std::optional<std::string> text = policyText(nc, name, path);
  if (!text) throw DataError(path + ": policy file lacks the global attribute " + name);
  return *text;
}

// One number from a global attribute, whose length is checked first: getValues writes as
// many values as the file holds.
template <typename T>
bool globalScalar(const NcFile& nc, const std::string& name, const std::string& path, T* out) {
  const auto atts = nc.getAtts();
  const auto it = atts.find(name);
  if (it == atts.end()) return false;
  if (it->second.getAttLength() != 1 || it->second.getType() == netCDF::ncChar ||
      it->second.getType() == netCDF::ncString)
    throw DataError(path + ": policy file's global attribute " + name + " must be one number");
  it->second.getValues(out);
  return true;
}

template <typename T>
std::vector<T> arrayAttribute(const NcVar& var, const std::string& name, const std::string& path) {
  const auto atts = var.getAtts();
  const auto it = atts.find(name);
  if (it == atts.end()) throw DataError(path + ": policy file lacks " + var.getName() + ":" + name);
  if (it->second.getType() == netCDF::ncChar || it->second.getType() == netCDF::ncString ||
      it->second.getAttLength() > 64)
    throw DataError(path + ": policy file's " + var.getName() + ":" + name +
                    " must be a short list of numbers");
  std::vector<T> values(it->second.getAttLength());
  it->second.getValues(values.data());
  return values;
}

NcVar requireVariable(const NcFile& nc, const std::string& name, const std::string& path) {
  const NcVar v = nc.getVar(name);
  if (v.isNull()) throw DataError(path + ": policy file lacks the variable " + name);
  return v;
}

}  // namespace

PolicyData readPolicyFileHere(const std::string& path) {
  const auto netcdfLock = lockNetcdf();
  std::unique_ptr<NcFile> nc = openNetcdf(path);
  PolicyData p;
  try {
    int v = 0;
    if (!globalScalar(*nc, "oceanrl_policy_version", path, &v))
      throw DataError(path + ": not an oceanrl policy file (no oceanrl_policy_version attribute)");
    if (v != kPolicyFileVersion)
      throw DataError(path + ": policy file version " + std::to_string(v) +
                      ", but this oceanrl reads version " + std::to_string(kPolicyFileVersion) +
                      " only; retrain or use the oceanrl that wrote it");
    const std::string configText = globalText(*nc, "config_json", path);
    try {
      p.config = parseJsonText(configText, path + ": policy file's config_json");
      p.settings = settingsFromJson(p.config);
    } catch (const nlohmann::json::exception&) {
      throw DataError(path + ": policy file's config_json is not valid JSON");
    } catch (const SettingsError& e) {
      if (std::string(e.what()).rfind(path + ": ", 0) == 0) throw DataError(e.what());
      throw DataError(path + ": policy file's config_json: " + e.what());
    }
    if (const auto problems = p.settings.validate(); !problems.empty())
      throw DataError(path + ": policy file's settings: " + problems.front());
    p.sourceFile = globalText(*nc, "source_data_file", path);
    p.sourceSha256 = globalText(*nc, "source_data_sha256", path);
    p.history = globalText(*nc, "history", path);
    globalScalar(*nc, "episodes_trained", path, &p.episodesTrained);

    const NcVar coderVar = requireVariable(*nc, "tile_coder", path);
    const auto tilings = arrayAttribute<int>(coderVar, "tilings", path);
    const auto lo = arrayAttribute<double>(coderVar, "lo", path);
    const auto hi = arrayAttribute<double>(coderVar, "hi", path);
    const auto tiles = arrayAttribute<int>(coderVar, "tiles", path);
    const auto wrap = arrayAttribute<int>(coderVar, "wrap", path);
    const auto lon0 = arrayAttribute<double>(coderVar, "projection_lon0", path);
    const auto lat0 = arrayAttribute<double>(coderVar, "projection_lat0", path);
    if (tilings.size() != 1 || lo.empty() || lo.size() > TileCoder::kMaxDims ||
        hi.size() != lo.size() || tiles.size() != lo.size() || wrap.size() != lo.size() ||
        lon0.size() != 1 || lat0.size() != 1)
      throw DataError(path +
                      ": policy file's tile coder is incomplete (tile_coder needs one tilings "
                      "value, one projection_lon0/lat0 and as many lo, hi, tiles and wrap "
                      "values as dimensions, 1 to " +
                      std::to_string(TileCoder::kMaxDims) + ")");
    p.tilings = tilings[0];
    if (p.tilings < 1 || p.tilings > Trainer::kMaxTilings)
      throw DataError(path + ": policy file's tile coder has " + std::to_string(p.tilings) +
                      " tilings; 1 to " + std::to_string(Trainer::kMaxTilings) + " are possible");
    for (size_t k = 0; k < lo.size(); ++k) {
      const std::string which = "dimension " + std::to_string(k + 1);
      if (!std::isfinite(lo[k]) || !std::isfinite(hi[k]) || !(hi[k] > lo[k]))
        throw DataError(path + ": policy file's tile coder " + which + " spans lo " +
                        std::to_string(lo[k]) + " to hi " + std::to_string(hi[k]) +
                        "; it needs finite lo < hi");
      if (tiles[k] < 1 || tiles[k] > SettingsLimits::kMaxTiles)
        throw DataError(path + ": policy file's tile coder " + which + " has " +
                        std::to_string(tiles[k]) + " tiles; 1 to " +
                        std::to_string(SettingsLimits::kMaxTiles) + " are possible");
      p.dimensions.push_back({lo[k], hi[k], tiles[k], wrap[k] != 0});
    }
    if (!std::isfinite(lon0[0]) || !std::isfinite(lat0[0]) || !(lat0[0] > -90 && lat0[0] < 90))
      throw DataError(path +
                      ": policy file's projection_lon0/lat0 is not a valid longitude, "
                      "latitude");
    p.projectionLon0 = lon0[0];
    p.projectionLat0 = lat0[0];
    // Every size in 64 bits and against the memory limit before anything is allocated.
    const std::uint64_t features = TileCoder::featureCount(p.tilings, p.dimensions);
    const double bytes = double(features) * double(SarsaLambda::kBytesPerFeature);
    if (bytes > double(SettingsLimits::kLearnerMemoryLimit))
      throw DataError(path + ": policy file's tile coder (" + std::to_string(p.tilings) +
                      " tilings, " + std::to_string(features) + " features) needs " +
                      formatBytes(bytes) + " for the weights; the limit is " +
                      formatBytes(double(SettingsLimits::kLearnerMemoryLimit)));
    TileCoder coder;
    try {
      coder = p.makeCoder();
    } catch (const std::invalid_argument& e) {
      throw DataError(path + ": policy file's tile coder is unusable: " + e.what());
    }

    const NcVar w = requireVariable(*nc, "weights", path);
    const auto sizes = dimensionSizes(w);
    if (sizes.size() != 2 || w.getType() != netCDF::ncDouble)
      throw DataError(path + ": policy file's weights must be double (feature, action)");
    if (sizes[0] != features || sizes[1] != static_cast<size_t>(kNumActions))
      throw DataError(path + ": policy file's weights are " + std::to_string(sizes[0]) + " x " +
                      std::to_string(sizes[1]) + ", but its tile coder needs " +
                      std::to_string(features) + " x " + std::to_string(kNumActions));
    p.numFeatures = coder.numFeatures();
    p.numActions = kNumActions;
    p.weights.resize(static_cast<size_t>(features) * static_cast<size_t>(kNumActions));
    w.getVar(p.weights.data());
    for (const double x : p.weights)
      if (!std::isfinite(x)) throw DataError(path + ": policy file's weights hold NaN or infinity");
  } catch (const netCDF::exceptions::NcException&) {
    throw DataError(path + ": cannot read the policy file; it may be truncated or damaged");
  } catch (const std::bad_alloc&) {
    throw DataError(path + ": the policy file is too large to read into memory");
  }
  return p;
}

void requireSameShape(const PolicyData& policy, const TileCoder& coder, int numActions,
                      const std::string& path) {
  auto describe = [](int tilings, const std::vector<TileCoder::Dimension>& dims) {
    std::string s = std::to_string(tilings) + " tilings of ";
    for (size_t k = 0; k < dims.size(); ++k)
      s += (k ? "x" : "") + std::to_string(dims[k].tiles) + (dims[k].wrap ? "(wrapping)" : "");
    return s;
  };
  bool same = policy.tilings == coder.numTilings() &&
              policy.dimensions.size() == coder.dimensions().size() &&
              policy.numActions == numActions;
  for (size_t k = 0; same && k < policy.dimensions.size(); ++k)
    same = policy.dimensions[k].tiles == coder.dimensions()[k].tiles &&
           policy.dimensions[k].wrap == coder.dimensions()[k].wrap;
  if (!same)
    throw SettingsError(
        path + ": the policy's tile coder (" + describe(policy.tilings, policy.dimensions) +
        ") does not match this run's (" + describe(coder.numTilings(), coder.dimensions()) +
        "); use the policy's --tilings/--tiles/--tile-heading/--tile-time");
}

void requireSameLayout(const PolicyData& policy, const TileCoder& coder,
                       const LocalProjection& fieldProjection, int numActions,
                       const std::string& path) {
  requireSameShape(policy, coder, numActions, path);
  const LocalProjection trained(policy.projectionLon0, policy.projectionLat0);
  auto region = [](const LocalProjection& proj, const std::vector<TileCoder::Dimension>& d) {
    const LonLat a = proj.toLonLat({d[0].lo, d[1].lo}), b = proj.toLonLat({d[0].hi, d[1].hi});
    char buf[160];
    std::snprintf(buf, sizeof buf, "lon %.4f to %.4f, lat %.4f to %.4f", a.lon, b.lon, a.lat,
                  b.lat);
    return std::string(buf);
  };
  const auto& pd = policy.dimensions;
  const auto& cd = coder.dimensions();
  if (pd.size() < 2 || cd.size() < 2) return;
  const LonLat pa = trained.toLonLat({pd[0].lo, pd[1].lo}),
               pb = trained.toLonLat({pd[0].hi, pd[1].hi});
  const LonLat ca = fieldProjection.toLonLat({cd[0].lo, cd[1].lo}),
               cb = fieldProjection.toLonLat({cd[0].hi, cd[1].hi});
  constexpr double kDegrees = 1e-6;  // about 0.1 m
  const bool sameRegion =
      std::fabs(pa.lon - ca.lon) <= kDegrees && std::fabs(pa.lat - ca.lat) <= kDegrees &&
      std::fabs(pb.lon - cb.lon) <= kDegrees && std::fabs(pb.lat - cb.lat) <= kDegrees;
  if (!sameRegion)
    throw SettingsError(path + ": the policy's tiles cover the region " + region(trained, pd) +
                        ", but this field's region is " + region(fieldProjection, cd) +
                        "; start from a policy trained on this region");
  for (size_t k = 2; k < pd.size(); ++k) {
    const double tol = 1e-9 * std::max(1.0, std::fabs(cd[k].hi - cd[k].lo));
    if (std::fabs(pd[k].lo - cd[k].lo) > tol || std::fabs(pd[k].hi - cd[k].hi) > tol) {
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    ": the policy's tile dimension %zu spans %g to %g, but this run's spans %g to "
                    "%g (another time span or step limit); start from a policy of the same "
                    "settings",
                    k + 1, pd[k].lo, pd[k].hi, cd[k].lo, cd[k].hi);
      throw SettingsError(path + buf);
    }
  }
}

GreedyPolicy greedyPolicyOf(const PolicyData& policy, const RunSettings& settings,
                            const LocalProjection& fieldProjection) {
  GreedyPolicy greedy(policy.makeCoder(), tiledStateOf(settings), policy.weights);
  greedy.setPlanes(LocalProjection(policy.projectionLon0, policy.projectionLat0), fieldProjection);
  return greedy;
}

RolloutResult greedyRolloutOfPolicy(const PolicyData& policy,
                                    std::shared_ptr<const FlowField> field,
                                    const RunSettings& settings) {
  const GreedyPolicy greedy = greedyPolicyOf(policy, settings, field->projection());
  return greedy.rollout(Environment(field, settings), settings.environment.maxSteps);
}

bool looksLikePolicyFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string head(1 << 20, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  return head.find("oceanrl_policy_version") != std::string::npos;
}

}  // namespace oceanrl
