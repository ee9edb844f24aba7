// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/Presets.h"

namespace oceanrl {

const std::vector<Preset>& presets() {
  static const std::vector<Preset> k{
      {"paper",
       "Padrao et al.: 2000 episodes, epsilon 0.15, alpha 0.7, lambda 0.9, 8 tilings of 8x8"},
      {"best",
       "near time-optimal: 8 tilings of 40x40 over the mission's region, gamma 0.99, optimistic "
       "q = 100, epsilon 0.1 -> 0 and alpha 0.4 -> 0.02 over 30000 episodes"}};
  return k;
}

bool applyPreset(const std::string& name, RunSettings* s) {
  if (name == "paper") {
    s->learner = LearnerSettings{};
    return true;
  }
  if (name == "best") {
    LearnerSettings& l = s->learner;
    l = LearnerSettings{};
    l.episodes = 30000;
    l.tilings = 8;
    l.tiles = 40;
    l.gamma = 0.99;
    l.lambda = 0.9;
    l.initialValue = 100.0;
    l.epsilon = 0.1;
    l.epsilonFinal = 0.0;
    l.alpha = 0.4;
    l.alphaFinal = 0.02;
    l.tileRegion = TileRegion::Mission;  // scripts/learner_suite.sh: mean gap 1.066 against 1.107
    return true;
  }
  return false;
}

}  // namespace oceanrl
