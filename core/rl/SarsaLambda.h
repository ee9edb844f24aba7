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
  int numWeights() const { return static_cast<int>(cells_.size()); }
  int activePerState() const { return active_; }

  double weight(int i) const {
    const Cell& c = cells_[i];
    return c.base + (acc_ - c.mark) * c.zhat;
  }

  // q[a] for every action of the state whose active features are `features`.
  void actionValues(const int* features, double* q) const {
    for (int a = 0; a < numActions_; ++a) q[a] = 0.0;
    for (int k = 0; k < active_; ++k) {
      const Cell* c = &cells_[static_cast<size_t>(features[k]) * numActions_];
      for (int a = 0; a < numActions_; ++a) q[a] += c[a].base + (acc_ - c[a].mark) * c[a].zhat;
    }
  }

  double value(const int* features, int action) const {
    double q = 0.0;
    for (int k = 0; k < active_; ++k) q += weight(features[k] * numActions_ + action);
    return q;
  }

  // Algorithm 1, lines 7-18, for one transition (s, a, r, s', a'). `nextValue` is
  // q(s', a') computed with the weights as they are now (before this update).
  void update(const int* features, int action, double reward, double nextValue) {
    const double delta = reward - value(features, action) + gamma_ * nextValue;
    setTraces(features, action);
    acc_ += stepPerWeight_ * delta * scale_;
    scale_ *= gammaLambda_;
    if (scale_ < kRenormalise) renormalise();
  }

  // Lines 7-13: the transition into a terminal state.
  void updateTerminal(const int* features, int action, double reward) {
    const double delta = reward - value(features, action);
    setTraces(features, action);
    acc_ += stepPerWeight_ * delta * scale_;
  }

  // z <- 0 (line 4). Call between episodes.
  void resetTraces();

  std::vector<double> weights() const;
  void setWeights(const std::vector<double>& w);

  static constexpr double kRenormalise = 1e-4;
  static constexpr double kNegligibleTrace = 1e-16;

 private:
  struct Cell {
    double base = 0.0;
    double mark = 0.0;
    double zhat = 0.0;  // trace / scale_; 0 = no trace
  };

  void setTraces(const int* features, int action) {
    const double zhat = 1.0 / scale_;
    for (int k = 0; k < active_; ++k) {
      const int i = features[k] * numActions_ + action;
      Cell& c = cells_[i];
      if (c.zhat == 0.0) live_.push_back(i);
      c.base += (acc_ - c.mark) * c.zhat;
      c.mark = acc_;
      c.zhat = zhat;  // replacing trace: z_i = 1
    }
  }
  void renormalise();

  int numActions_;
  int active_;
  double stepPerWeight_;
  double gamma_;
  double gammaLambda_;
  double scale_ = 1.0;
  double acc_ = 0.0;
  std::vector<Cell> cells_;
  std::vector<int> live_;  // weights with a trace; capacity reserved for all weights
};

}  // namespace oceanrl
