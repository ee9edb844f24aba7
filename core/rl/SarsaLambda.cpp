// SPDX-License-Identifier: GPL-3.0-or-later
#include "rl/SarsaLambda.h"

#include <algorithm>
#include <stdexcept>

#include "sim/Settings.h"

namespace oceanrl {

static_assert(SarsaLambda::kBytesPerFeature == SettingsLimits::kLearnerBytesPerFeature,
              "the settings' memory limit must count what the learner allocates");

SarsaLambda::SarsaLambda(int numFeatures, int numActions, int activePerState, double alpha,
                         double gamma, double lambda, double initialValue)
    : numActions_(numActions),
      active_(activePerState),
      alpha_(alpha),
      stepPerWeight_(alpha / activePerState),
      gamma_(gamma),
      gammaLambda_(gamma * lambda),
      blocks_() {
  if (numFeatures < 1 || numFeatures > kMaxFeatures || numActions < 1 || numActions > kLanes ||
      activePerState < 1)
    throw std::invalid_argument("SarsaLambda needs 1 to " + std::to_string(kMaxFeatures) +
                                " features, 1 to 8 actions and active features");
  blocks_.resize(static_cast<size_t>(numFeatures));
  live_.assign(blocks_.size() * kLanes + 1, 0);
  for (Block& b : blocks_)
    for (int a = 0; a < numActions_; ++a) b.base[a] = initialValue / activePerState;
}

double& SarsaLambda::settle(int i) {
  Block& b = blocks_[i / kLanes];
  const int a = i % kLanes;
  b.base[a] += (acc_ - b.mark[a]) * b.zhat[a];
  b.mark[a] = 0.0;
  return b.zhat[a];
}

void SarsaLambda::renormalise() {
  size_t kept = 0;
  for (size_t k = 0; k < liveCount_; ++k) {
    const int i = live_[k];
    double& z = settle(i);
    z *= scale_;
    if (z < kNegligibleTrace) {
      z = 0.0;
    } else {
      live_[kept++] = i;
    }
  }
  liveCount_ = kept;
  acc_ = 0.0;
  scale_ = 1.0;
}

void SarsaLambda::resetTraces() {
  for (size_t k = 0; k < liveCount_; ++k) {
    settle(live_[k]) = 0.0;
  }
  liveCount_ = 0;
  acc_ = 0.0;
  scale_ = 1.0;
}

std::vector<double> SarsaLambda::weights() const {
  std::vector<double> w(numWeights());
  for (size_t i = 0; i < w.size(); ++i) w[i] = weight(i);
  return w;
}

void SarsaLambda::setWeights(const std::vector<double>& w) {
  if (w.size() != numWeights())
    throw std::invalid_argument("weight vector has " + std::to_string(w.size()) +
                                " entries, the learner needs " + std::to_string(numWeights()));
  resetTraces();
  for (size_t i = 0; i < w.size(); ++i) {
    Block& b = blocks_[i / numActions_];
    const int a = static_cast<int>(i % numActions_);
    b.base[a] = w[i];
    b.mark[a] = 0.0;
    b.zhat[a] = 0.0;
  }
}

}  // namespace oceanrl
