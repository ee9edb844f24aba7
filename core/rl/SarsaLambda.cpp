#include "rl/SarsaLambda.h"

#include <stdexcept>

namespace oceanrl {

SarsaLambda::SarsaLambda(int numFeatures, int numActions, int activePerState, double alpha,
                         double gamma, double lambda, double initialValue)
    : numActions_(numActions),
      active_(activePerState),
      stepPerWeight_(alpha / activePerState),
      gamma_(gamma),
      gammaLambda_(gamma * lambda),
      cells_(static_cast<size_t>(numFeatures) * numActions) {
  if (numFeatures < 1 || numActions < 1 || activePerState < 1)
    throw std::invalid_argument("SarsaLambda needs features, actions and active features");
  live_.reserve(cells_.size());
  for (Cell& c : cells_) c.base = initialValue / activePerState;
}

void SarsaLambda::renormalise() {
  size_t kept = 0;
  for (const int i : live_) {
    Cell& c = cells_[i];
    c.base += (acc_ - c.mark) * c.zhat;
    c.mark = 0.0;
    c.zhat *= scale_;
    if (c.zhat < kNegligibleTrace) {
      c.zhat = 0.0;
    } else {
      live_[kept++] = i;
    }
  }
  live_.resize(kept);
  acc_ = 0.0;
  scale_ = 1.0;
}

void SarsaLambda::resetTraces() {
  for (const int i : live_) {
    Cell& c = cells_[i];
    c.base += (acc_ - c.mark) * c.zhat;
    c.mark = 0.0;
    c.zhat = 0.0;
  }
  live_.clear();
  acc_ = 0.0;
  scale_ = 1.0;
}

std::vector<double> SarsaLambda::weights() const {
  std::vector<double> w(cells_.size());
  for (size_t i = 0; i < cells_.size(); ++i) w[i] = weight(static_cast<int>(i));
  return w;
}

void SarsaLambda::setWeights(const std::vector<double>& w) {
  if (w.size() != cells_.size())
    throw std::invalid_argument("weight vector has " + std::to_string(w.size()) +
                                " entries, the learner needs " + std::to_string(cells_.size()));
  resetTraces();
  for (size_t i = 0; i < w.size(); ++i) cells_[i] = Cell{w[i], 0.0, 0.0};
}

}  // namespace oceanrl
