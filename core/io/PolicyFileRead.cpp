// SPDX-License-Identifier: GPL-3.0-or-later
// readPolicyFile: readPolicyFileHere in a child process, the PolicyData back through shared
// memory.
#include "Errors.h"
#include "io/ConfigJson.h"
#include "io/JsonText.h"
#include "io/PolicyFile.h"
#include "ocean/IsolatedRead.h"

namespace oceanrl {
namespace {

void writePolicy(ResultWriter& out, const PolicyData& p) {
  out.text(p.config.dump());
  out.value(p.tilings);
  out.array(p.dimensions);
  out.value(p.numFeatures);
  out.value(p.numActions);
  out.array(p.weights);
  out.value(p.projectionLon0);
  out.value(p.projectionLat0);
  out.value(p.episodesTrained);
  out.text(p.sourceFile);
  out.text(p.sourceSha256);
  out.text(p.history);
}

PolicyData readPolicy(ResultReader& in) {
  PolicyData p;
  p.config = parseJsonText(in.text(), "policy file's config_json");
  p.settings = settingsFromJson(p.config);  // as the child made them from the same JSON
  p.tilings = in.value<int>();
  p.dimensions = in.array<TileCoder::Dimension>();
  p.numFeatures = in.value<int>();
  p.numActions = in.value<int>();
  p.weights = in.array<double>();
  p.projectionLon0 = in.value<double>();
  p.projectionLat0 = in.value<double>();
  p.episodesTrained = in.value<int>();
  p.sourceFile = in.text();
  p.sourceSha256 = in.text();
  p.history = in.text();
  return p;
}

}  // namespace

PolicyData readPolicyFile(const std::string& path) {
  return isolatedRead<PolicyData>(
      path, [&] { return readPolicyFileHere(path); }, writePolicy, readPolicy);
}

}  // namespace oceanrl
