// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "../support/FreshDir.h"
#include "ocean/OceanReader.h"
#include "sim/Settings.h"

namespace oceanrl::testing {

// The bundled Southern California Bight field, the default of every command.
inline const std::string kScbPath =
    std::string(OCEANRL_SOURCE_DIR) + "/data/caroms_scb_san_pedro_bay_surface_20220101.nc";

// The bundled field's surface at its first hour, loaded once per test program.
inline std::shared_ptr<const FlowField> scbSurface() {
  static const auto field =
      std::make_shared<const FlowField>(loadFlowField(kScbPath, SliceRequest{}));
  return field;
}

// Default settings on the bundled field with a short run.
inline RunSettings shortRun(int episodes, int maxSteps) {
  RunSettings s;
  s.data.path = kScbPath;
  s.learner.episodes = episodes;
  s.environment.maxSteps = maxSteps;
  return s;
}

// A fresh empty folder, removed with everything in it when the test ends.
class Scratch : public FreshDir {
 public:
  explicit Scratch(const std::string& name) : FreshDir("test_" + name) {}
  std::filesystem::path operator/(const std::string& name) const { return path() / name; }
};

// A whole file's bytes; empty when it cannot be read.
inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace oceanrl::testing
