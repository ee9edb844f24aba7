// SPDX-License-Identifier: GPL-3.0-or-later
#include "rl/TileCoder.h"

#include <string>

namespace oceanrl {

std::uint64_t TileCoder::featureCount(int tilings, const std::vector<Dimension>& dims) {
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  if (tilings < 1) return 0;
  std::uint64_t n = static_cast<std::uint64_t>(tilings);
  for (const Dimension& d : dims) {
    if (d.tiles < 1) return 0;
    const std::uint64_t size = static_cast<std::uint64_t>(d.tiles) + (d.wrap ? 0 : 1);
    n = n > kMax / size ? kMax : n * size;
  }
  return n;
}

TileCoder::TileCoder(int tilings, std::vector<Dimension> dims)
    : tilings_(tilings), dims_(std::move(dims)) {
  if (tilings < 1) throw std::invalid_argument("tile coder needs at least one tiling");
  if (dims_.empty() || dims_.size() > kMaxDims)
    throw std::invalid_argument("tile coder takes 1 to " + std::to_string(kMaxDims) +
                                " dimensions");
  for (const Dimension& d : dims_) {
    if (d.tiles < 1 || !std::isfinite(d.lo) || !std::isfinite(d.hi) || !(d.hi > d.lo) ||
        !std::isfinite(d.tiles / (d.hi - d.lo)))
      throw std::invalid_argument("tile coder dimension needs tiles >= 1 and finite lo < hi");
  }
  const std::uint64_t features = featureCount(tilings, dims_);
  if (features > static_cast<std::uint64_t>(kMaxFeatures))
    throw std::invalid_argument("tile coder would have " + std::to_string(features) +
                                " features; at most " + std::to_string(kMaxFeatures) +
                                " are possible");
  tilesPerTiling_ = 1;
  numDims_ = static_cast<int>(dims_.size());
  for (int k = 0; k < numDims_; ++k) {
    const Dimension& d = dims_[k];
    lo_[k] = d.lo;
    scale_[k] = d.tiles / (d.hi - d.lo);
    // Just inside the range, so hi itself falls in the last tile of the undisplaced tiling.
    maxU_[k] = static_cast<double>(d.tiles) * (1.0 - 1e-12);
    period_[k] = static_cast<double>(d.tiles);
    tiles_[k] = d.tiles;
    wrap_[k] = d.wrap;
    // A non-wrapping dimension needs one extra tile for the displaced tilings.
    const int size = d.wrap ? d.tiles : d.tiles + 1;
    stride_[k] = tilesPerTiling_;
    tilesPerTiling_ *= size;
  }
  plainXY_ = numDims_ == 2 && !wrap_[0] && !wrap_[1];
  offset_.assign(static_cast<size_t>(tilings_) * kMaxDims, 0.0);
  for (int t = 0; t < tilings_; ++t)
    for (int k = 0; k < kMaxDims; ++k)
      offset_[t * kMaxDims + k] = static_cast<double>((t * (2 * k + 1)) % tilings_) / tilings_;
  for (int t = 0; t < tilings_; ++t) {
    offsetX_.push_back(offset_[t * kMaxDims]);
    offsetY_.push_back(offset_[t * kMaxDims + 1]);
    tilingBase_.push_back(t * tilesPerTiling_);
  }
}

void TileCoder::activeFeaturesGeneric(const double* state, int* out) const {
  const int nd = numDims_;
  double u[kMaxDims];  // position in tile widths
  for (int k = 0; k < nd; ++k) {
    if (wrap_[k]) {
      double s = std::fmod((state[k] - lo_[k]) * scale_[k], period_[k]);
      if (s < 0) s += period_[k];
      u[k] = s;
    } else {
      u[k] = clampedU(state[k], k);
    }
  }
  // floor((floor(u*n) + o) / n) == floor(u + o/n) for integer o: tiles3's integer
  // arithmetic without an integer division per tiling and dimension.
  for (int t = 0; t < tilings_; ++t) {
    int index = t * tilesPerTiling_;
    const double* off = &offset_[t * kMaxDims];
    for (int k = 0; k < nd; ++k) {
      int c = static_cast<int>(u[k] + off[k]);
      if (wrap_[k] && c >= tiles_[k]) c -= tiles_[k];
      index += c * stride_[k];
    }
    out[t] = index;
  }
}

}  // namespace oceanrl
