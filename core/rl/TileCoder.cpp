#include "rl/TileCoder.h"

#include <string>

namespace oceanrl {

TileCoder::TileCoder(int tilings, std::vector<Dimension> dims)
    : tilings_(tilings), dims_(std::move(dims)) {
  if (tilings < 1) throw std::invalid_argument("tile coder needs at least one tiling");
  if (dims_.empty() || dims_.size() > kMaxDims)
    throw std::invalid_argument("tile coder takes 1 to " + std::to_string(kMaxDims) + " dimensions");
  tilesPerTiling_ = 1;
  for (const Dimension& d : dims_) {
    if (d.tiles < 1 || !(d.hi > d.lo))
      throw std::invalid_argument("tile coder dimension needs tiles >= 1 and hi > lo");
    scale_.push_back(d.tiles * tilings_ / (d.hi - d.lo));
    // Largest quantised value inside the range, so hi itself falls in the last tile.
    maxQ_.push_back(static_cast<double>(d.tiles * tilings_) - 1e-9);
    period_.push_back(static_cast<double>(d.tiles * tilings_));
    // A non-wrapping dimension needs one extra tile for the displaced tilings.
    const int size = d.wrap ? d.tiles : d.tiles + 1;
    stride_.push_back(tilesPerTiling_);
    tilesPerTiling_ *= size;
  }
  offset_.assign(static_cast<size_t>(tilings_) * kMaxDims, 0);
  for (int t = 0; t < tilings_; ++t)
    for (int k = 0; k < kMaxDims; ++k) offset_[t * kMaxDims + k] = (t * (2 * k + 1)) % tilings_;
}

}  // namespace oceanrl
