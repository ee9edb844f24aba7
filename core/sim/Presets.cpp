// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/Presets.h"

#include <cstring>
#include <stdexcept>

namespace oceanrl {

const std::vector<Preset>& presets() {
  static const std::vector<Preset> k{
      {"paper",
       "Padrao et al.: 2000 episodes, epsilon 0.15, alpha 0.7, lambda 0.9, 8 tilings of 8x8",
       {}},
      {"best",
       "near time-optimal: 8 tilings of 70x70 over the mission's region, lambda 0.7, gamma 0.99, "
       "optimistic "
       "q = 100, epsilon 0.1 -> 0 and alpha 0.4 -> 0.02 over 30000 episodes",
       {{"learner.episodes", 30000},
        {"learner.tilings", 8},
        {"learner.tiles", 70},  // resources/sweeps/learner_hard_missions*.json
        {"learner.gamma", 0.99},
        // resources/sweeps/learner_suite_lambda.json: 0.5-0.8 beat 0.9 on the suite
        {"learner.lambda", 0.7},
        {"learner.initial_value", 100.0},
        {"learner.epsilon", 0.1},
        {"learner.epsilon_final", 0.0},
        {"learner.alpha", 0.4},
        {"learner.alpha_final", 0.02},
        // scripts/learner_suite.sh: better on 8 of 9 missions
        {"learner.tile_region", int(TileRegion::Mission)},
        // Turns relative to the water route's next corner: the goal bearing in open water,
        // and a way round an island or a headland the goal bearing cannot give.
        {"vehicle.heading_mode", int(HeadingMode::RouteRelative)}}}};
  return k;
}

const Preset* presetNamed(const std::string& name) {
  for (const Preset& p : presets())
    if (p.name == name) return &p;
  return nullptr;
}

void applyPreset(const Preset& p, RunSettings* s) {
  const RunSettings defaults;
  // Every learner setting, and every other setting a preset gives, starts from its default,
  // so switching presets leaves nothing of the last one behind.
  for (const SettingDescriptor& d : settingsSchema())
    if (std::strcmp(d.section, "learner") == 0) d.set(*s, d.get(defaults));
  for (const Preset& other : presets())
    for (const auto& [path, value] : other.values)
      if (const SettingDescriptor* d = findSetting(path)) d->set(*s, d->get(defaults));
  for (const auto& [path, value] : p.values) {
    const SettingDescriptor* d = findSetting(path);
    if (!d) throw std::logic_error("preset " + p.name + " names no setting " + path);
    d->set(*s, value);
  }
}

bool applyPreset(const std::string& name, RunSettings* s) {
  const Preset* p = presetNamed(name);
  if (p) applyPreset(*p, s);
  return p != nullptr;
}

}  // namespace oceanrl
