// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "rl/Rng.h"
#include "rl/TileCoder.h"

namespace oceanrl {
namespace {

TileCoder paperCoder() {
  // The paper's 8 tilings of 8x8 over a 100 km x 60 km region.
  return TileCoder(8, {{0.0, 100000.0, 8, false}, {0.0, 60000.0, 8, false}});
}

TEST(TileCoder, ExactlyNDistinctActiveFeaturesInRange) {
  const TileCoder c = paperCoder();
  Rng rng(3);
  int f[8];
  for (int k = 0; k < 1000; ++k) {
    const double s[2] = {rng.uniform() * 100000.0, rng.uniform() * 60000.0};
    c.activeFeatures(s, f);
    std::set<int> distinct(f, f + 8);
    EXPECT_EQ(distinct.size(), 8u);
    for (int i : f) {
      EXPECT_GE(i, 0);
      EXPECT_LT(i, c.numFeatures());
    }
  }
}

int shared(const TileCoder& c, const double* a, const double* b) {
  int fa[8], fb[8];
  c.activeFeatures(a, fa);
  c.activeFeatures(b, fb);
  int n = 0;
  for (int t = 0; t < 8; ++t) n += fa[t] == fb[t];
  return n;
}

TEST(TileCoder, NeighbouringPointsShareMostFeaturesFarPointsNone) {
  const TileCoder c = paperCoder();
  Rng rng(5);
  const double tileX = 100000.0 / 8;
  for (int k = 0; k < 500; ++k) {
    const double a[2] = {20000 + rng.uniform() * 70000.0, 10000 + rng.uniform() * 40000.0};
    // A shift of 1/20 of a tile width in x crosses at most one tiling's boundary.
    const double near[2] = {a[0] + tileX / 20, a[1]};
    EXPECT_GE(shared(c, a, near), 7);
    // More than one tile width apart in x: no tiling can put both in one tile.
    const double far[2] = {a[0] - 1.2 * tileX, a[1]};
    EXPECT_EQ(shared(c, a, far), 0);
  }
}

TEST(TileCoder, GeneralisationFallsOffLinearlyWithDistance) {
  const TileCoder c = paperCoder();
  // Averaged over positions, points half a tile apart share about half the tilings.
  Rng rng(7);
  double sum = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const double a[2] = {10000 + rng.uniform() * 70000.0, 30000.0};
    const double b[2] = {a[0] + 0.5 * 100000.0 / 8, 30000.0};
    sum += shared(c, a, b);
  }
  EXPECT_NEAR(sum / n, 4.0, 0.25);
}

// Sutton's tiles3 `tiles(iht, numtilings, floats)`: q = floor(f * n); for tiling t the
// coordinates are (q_k + t * (1 + 2k)) // n. Two states share tiling t's tile exactly
// when their tiles3 coordinates in tiling t agree.
std::vector<long> tiles3Coords(int n, const std::vector<double>& scaled, int tiling) {
  std::vector<long> coords{tiling};
  long b = tiling;
  for (double f : scaled) {
    const long q = static_cast<long>(std::floor(f * n));
    coords.push_back(static_cast<long>(std::floor(static_cast<double>(q + b) / n)));
    b += 2 * tiling;
  }
  return coords;
}

TEST(TileCoder, TilingsMatchTiles3Offsets) {
  const int n = 8;
  const TileCoder c(n, {{0.0, 8.0, 8, false}, {0.0, 8.0, 8, false}, {0.0, 8.0, 8, false}});
  Rng rng(11);
  for (int k = 0; k < 3000; ++k) {
    std::vector<double> a{rng.uniform() * 8, rng.uniform() * 8, rng.uniform() * 8};
    std::vector<double> b = a;
    for (double& v : b) v = std::clamp(v + (rng.uniform() - 0.5) * 1.5, 0.0, 7.999);
    int fa[8], fb[8];
    c.activeFeatures(a.data(), fa);
    c.activeFeatures(b.data(), fb);
    for (int t = 0; t < n; ++t)
      EXPECT_EQ(fa[t] == fb[t], tiles3Coords(n, a, t) == tiles3Coords(n, b, t))
          << "tiling " << t << " at (" << a[0] << "," << a[1] << "," << a[2] << ")";
  }
}

TEST(TileCoder, WrappingDimensionJoinsTheEnds) {
  // Two headings 2e-6 rad apart across +-pi are neighbours: they differ in at most the one
  // tiling whose boundary sits at the seam, as any two neighbours do.
  const TileCoder c(4, {{-M_PI, M_PI, 8, true}});
  // A state buffer may be longer than the coder's dimensions (callers keep kMaxDims).
  const double a[TileCoder::kMaxDims] = {M_PI - 1e-6}, b[TileCoder::kMaxDims] = {-M_PI + 1e-6};
  int fa[4], fb[4];
  c.activeFeatures(a, fa);
  c.activeFeatures(b, fb);
  int same = 0;
  for (int t = 0; t < 4; ++t) same += fa[t] == fb[t];
  EXPECT_EQ(same, 3);
  // Without wrapping they would be a whole range apart and share nothing.
  const TileCoder open(4, {{-M_PI, M_PI, 8, false}});
  open.activeFeatures(a, fa);
  open.activeFeatures(b, fb);
  for (int t = 0; t < 4; ++t) EXPECT_NE(fa[t], fb[t]);
}

TEST(TileCoder, PointsOutsideTheRangeUseTheEdgeTiles) {
  const TileCoder c = paperCoder();
  const double inside[2] = {100000.0, 60000.0}, outside[2] = {150000.0, 90000.0};
  EXPECT_EQ(shared(c, inside, outside), 8);
}

}  // namespace
}  // namespace oceanrl
