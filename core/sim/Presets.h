// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "sim/Settings.h"

namespace oceanrl {

// Named starting points for the learner and vehicle settings, applied before a config file
// and command-line flags (which override them).
//   paper  the defaults: Padrao et al.'s settings, reproducible as published.
//   best   the settings of the learner-quality study in the README: finer tiles, a discount
//          below 1, optimistic initial values and annealed exploration and step size, which
//          bring the greedy path to within a few percent of the time-optimal one.
struct Preset {
  std::string name;
  std::string description;
};
const std::vector<Preset>& presets();
// Applies preset `name` to the learner (and vehicle) settings of `s`; false if unknown.
bool applyPreset(const std::string& name, RunSettings* s);

}  // namespace oceanrl
