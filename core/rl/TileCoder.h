// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace oceanrl {

// Tile coding as in Sutton's tiles3: n tilings over d dimensions, each dimension scaled
// so one unit is one tile width; tiling t is displaced by t*(1, 3, 5, ...)/n of a tile
// width (asymmetric offsets), so exactly n features are active for any state. Instead of
// tiles3's hash table the tiles are indexed directly, which is collision-free and fast
// for the few thousand tiles a region needs. The displacement is taken modulo one tile
// width (as tiles3's tileswrap does), which gives the same tilings with smaller indices.
//
// Threading: immutable after construction; activeFeatures() is const and re-entrant.
class TileCoder {
 public:
  struct Dimension {
    double lo = 0.0;
    double hi = 1.0;
    int tiles = 8;      // tiles across [lo, hi]
    bool wrap = false;  // periodic (heading): tile tiles-1 neighbours tile 0
  };

  TileCoder() = default;
  TileCoder(int tilings, std::vector<Dimension> dims);

  int numTilings() const { return tilings_; }
  int numDimensions() const { return static_cast<int>(dims_.size()); }
  const std::vector<Dimension>& dimensions() const { return dims_; }
  // Features per action: tilings * tiles per tiling (at most kMaxFeatures, so per-step
  // indices stay int).
  int numFeatures() const { return tilings_ * tilesPerTiling_; }
  // The feature count `tilings` over `dims` would give, in 64 bits, saturating at
  // UINT64_MAX: for checking a shape before building (and allocating for) it.
  static std::uint64_t featureCount(int tilings, const std::vector<Dimension>& dims);

  // Writes the numTilings() active feature indices for `state` (numDimensions() values).
  // Values outside [lo, hi] are clamped to the edge tiles (non-wrapping dimensions).
  void activeFeatures(const double* state, int* out) const {
    if (plainXY_) {
      // The common case, (x, y) without wrapping: activeFeaturesGeneric() for two plain
      // dimensions, the same arithmetic, over arrays the compiler turns into vector code.
      const double u0 = clampedU(state[0], 0), u1 = clampedU(state[1], 1);
      const double* ox = offsetX_.data();
      const double* oy = offsetY_.data();
      const int* base = tilingBase_.data();
      const int rowStride = stride_[1];
      for (int t = 0; t < tilings_; ++t)
        out[t] = base[t] + static_cast<int>(u0 + ox[t]) + static_cast<int>(u1 + oy[t]) * rowStride;
      return;
    }
    activeFeaturesGeneric(state, out);
  }

  static constexpr int kMaxDims = 6;
  static constexpr std::int64_t kMaxFeatures = std::numeric_limits<int>::max();

 private:
  void activeFeaturesGeneric(const double* state, int* out) const;
  // Position in tile widths along non-wrapping dimension k, clamped to the range.
  double clampedU(double value, int k) const {
    const double s = (value - lo_[k]) * scale_[k];
    return s < 0.0 ? 0.0 : (s > maxU_[k] ? maxU_[k] : s);
  }

  int tilings_ = 0;
  int tilesPerTiling_ = 0;
  std::vector<Dimension> dims_;
  // Per dimension, in fixed arrays so the per-step code reads them without indirection.
  int numDims_ = 0;
  bool plainXY_ = false;  // exactly two dimensions, neither wrapping
  std::array<double, kMaxDims> lo_{}, scale_{}, maxU_{}, period_{};
  std::array<int, kMaxDims> stride_{}, tiles_{};
  std::array<bool, kMaxDims> wrap_{};
  std::vector<double> offset_;  // [t * kMaxDims + k] = (t * (2k + 1) mod n) / n tile widths
  std::vector<double> offsetX_, offsetY_;  // offset_ of dimensions 0 and 1, by tiling
  std::vector<int> tilingBase_;            // t * tilesPerTiling_
};

}  // namespace oceanrl
