#include "rl/TileCoder.h"

#include <string>

namespace oceanrl {

TileCoder::TileCoder(int tilings, std::vector<Dimension> dims)
    : tilings_(tilings), dims_(std::move(dims)) {
  if (tilings < 1) throw std::invalid_argument("tile coder needs at least one tiling");
  if (dims_.empty() || dims_.size() > kMaxDims)
    throw std::invalid_argument("tile coder takes 1 to " + std::to_string(kMaxDims) +
                                " dimensions");
  tilesPerTiling_ = 1;
  for (const Dimension& d : dims_) {
    if (d.tiles < 1 || !(d.hi > d.lo))
      throw std::invalid_argument("tile coder dimension needs tiles >= 1 and hi > lo");
    scale_.push_back(d.tiles / (d.hi - d.lo));
    // Just inside the range, so hi itself falls in the last tile of the undisplaced tiling.
    maxU_.push_back(static_cast<double>(d.tiles) * (1.0 - 1e-12));
    period_.push_back(static_cast<double>(d.tiles));
    // A non-wrapping dimension needs one extra tile for the displaced tilings.
    const int size = d.wrap ? d.tiles : d.tiles + 1;
    stride_.push_back(tilesPerTiling_);
    tilesPerTiling_ *= size;
  }
  offset_.assign(static_cast<size_t>(tilings_) * kMaxDims, 0.0);
  for (int t = 0; t < tilings_; ++t)
    for (int k = 0; k < kMaxDims; ++k)
      offset_[t * kMaxDims + k] = static_cast<double>((t * (2 * k + 1)) % tilings_) / tilings_;
}

}  // namespace oceanrl
