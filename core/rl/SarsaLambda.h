// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace oceanrl {

// SARSA(lambda) with linear function approximation over binary features and replacing
// traces (paper Algorithm 1; Sutton and Barto 12.7). Each state has exactly
// `activePerState` active features (one per tiling); weight index = feature * actions + a.
// The step size alpha is shared across tilings: each weight moves alpha / activePerState.
//
// The traces are lazy, so a step costs O(active features), however long the trace:
// z = c * zhat with a global scale c that decays by gamma*lambda each step, and
// w = base + (A - mark) * zhat with a global accumulator A += (alpha/n) * delta * c. The
// sweep w += alpha*delta*z over all traced weights then happens implicitly. When c falls
// below kRenormalise the live traces are folded back (amortised O(1) per step); a trace
// below kNegligibleTrace is dropped, where its effect is below double rounding.
//
// Threading: not thread-safe; owned by one Trainer on one thread.
class SarsaLambda {
 public:
  // Every q starts at initialValue (each weight at initialValue / activePerState).
  SarsaLambda(int numFeatures, int numActions, int activePerState, double alpha, double gamma,
              double lambda, double initialValue = 0.0);

  int numActions() const { return numActions_; }
  std::size_t numWeights() const { return blocks_.size() * static_cast<std::size_t>(numActions_); }
  int activePerState() const { return active_; }
  // Changes alpha from the next update on (annealing between episodes).
  void setAlpha(double alpha) {
    alpha_ = alpha;
    stepPerWeight_ = alpha / active_;
  }
  double alpha() const { return alpha_; }

  double weight(std::size_t i) const {
    const Block& b = blocks_[i / static_cast<std::size_t>(numActions_)];
    const int a = static_cast<int>(i % static_cast<std::size_t>(numActions_));
    return b.base[a] + (acc_ - b.mark[a]) * b.zhat[a];
  }

  // q[a] for every action of the state whose active features are `features`. The eight
  // lanes of a block are summed together, which the compiler turns into vector code.
  void actionValues(const int* features, double* q) const {
    double sum[kLanes] = {};
    const double acc = acc_;
    for (int k = 0; k < active_; ++k) {
      const Block& b = blocks_[features[k]];
      for (int a = 0; a < kLanes; ++a) sum[a] += b.base[a] + (acc - b.mark[a]) * b.zhat[a];
    }
    for (int a = 0; a < numActions_; ++a) q[a] = sum[a];
  }

  double value(const int* features, int action) const {
    double q = 0.0;
    const double acc = acc_;
    for (int k = 0; k < active_; ++k) {
      const Block& b = blocks_[features[k]];
      q += b.base[action] + (acc - b.mark[action]) * b.zhat[action];
    }
    return q;
  }

  // Algorithm 1, lines 7-18, for one transition (s, a, r, s', a'). `nextValue` is
  // q(s', a') computed with the weights as they are now (before this update).
  void update(const int* features, int action, double reward, double nextValue) {
    const double delta = reward - valueSettingTraces(features, action) + gamma_ * nextValue;
    acc_ += stepPerWeight_ * delta * scale_;
    scale_ *= gammaLambda_;
    if (scale_ < kRenormalise) renormalise();
  }

  // Lines 7-13: the transition into a terminal state.
  void updateTerminal(const int* features, int action, double reward) {
    const double delta = reward - valueSettingTraces(features, action);
    acc_ += stepPerWeight_ * delta * scale_;
  }

  // z <- 0 (line 4). Call between episodes.
  void resetTraces();

  std::vector<double> weights() const;
  void setWeights(const std::vector<double>& w);

  static constexpr int kLanes = 8;  // most actions a learner takes
  // Memory per feature (weights, marks, traces and the live-trace list's reserve).
  static constexpr std::size_t kBytesPerFeature =
      3 * kLanes * sizeof(double) + kLanes * sizeof(int);
  // Features a learner can index: live_ holds block * kLanes + action as int.
  static constexpr int kMaxFeatures = 0x7fffffff / kLanes;
  static constexpr double kRenormalise = 1e-4;
  static constexpr double kNegligibleTrace = 1e-16;

 private:
  // All actions of one feature side by side: base weight, accumulator mark and scaled
  // trace (0 = no trace). w = base + (acc - mark) * zhat.
  struct alignas(64) Block {
    double base[kLanes] = {};
    double mark[kLanes] = {};
    double zhat[kLanes] = {};
  };
  static_assert(sizeof(Block) + kLanes * sizeof(int) == kBytesPerFeature);

  // value(features, action), then z_i = 1 for its weights (replacing traces), in one pass:
  // folding a weight's trace into its base gives exactly the weight value() adds up.
  double valueSettingTraces(const int* features, int action) {
    const double zhat = 1.0 / scale_;
    const double acc = acc_;
    double q = 0.0;
    for (int k = 0; k < active_; ++k) {
      Block& b = blocks_[features[k]];
      const double w = b.base[action] + (acc - b.mark[action]) * b.zhat[action];
      q += w;
      // Appended without a branch: the slot is always written, and kept when it is new.
      live_[liveCount_] = features[k] * kLanes + action;
      liveCount_ += b.zhat[action] == 0.0;
      b.base[action] = w;
      b.mark[action] = acc;
      b.zhat[action] = zhat;
    }
    return q;
  }
  void renormalise();
  // Moves live weight i's pending share (acc_ since its mark) into its base and clears the
  // mark; returns its scaled trace, for the caller to rescale or clear.
  double& settle(int i);

  int numActions_;
  int active_;
  double alpha_;
  double stepPerWeight_;
  double gamma_;
  double gammaLambda_;
  double scale_ = 1.0;
  double acc_ = 0.0;
  std::vector<Block> blocks_;
  // block * kLanes + action of every traced weight, in live_[0, liveCount_); sized for every
  // weight plus one spare slot, so an append never reallocates or checks.
  std::vector<int> live_;
  std::size_t liveCount_ = 0;
};

}  // namespace oceanrl
