// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sim/Settings.h"
#include "sim/SettingsSchema.h"

namespace oceanrl {

// Named starting points for the learner settings, applied before a config file and
// command-line flags (which override them). A preset is data over the settings schema: the
// values it gives by setting ("learner.tiles" -> 40); every other learner setting takes its
// default.
//   paper  the defaults: Padrao et al.'s settings, reproducible as published.
//   best   the settings of the learner-quality study in the README: finer tiles, a discount
//          below 1, optimistic initial values and annealed exploration and step size, which
//          bring the greedy path to within a few percent of the time-optimal one.
struct Preset {
  std::string name;
  std::string description;
  std::vector<std::pair<std::string, SettingValue>> values;  // setting path -> value
};
const std::vector<Preset>& presets();
// The preset called `name`; nullptr if there is none.
const Preset* presetNamed(const std::string& name);
// The learner settings of `s` become the defaults, then the preset's values.
void applyPreset(const Preset& p, RunSettings* s);
// Applies preset `name`; false if unknown.
bool applyPreset(const std::string& name, RunSettings* s);

}  // namespace oceanrl
