// SPDX-License-Identifier: GPL-3.0-or-later
// FlowField's lon/lat water queries: water at a point, the nearest water node (anywhere, or
// connected to a point) and whether two points are connected through water.
#include <gtest/gtest.h>

#include "SyntheticFields.h"

namespace oceanrl {
namespace {

// 41 x 21 nodes of 100 m; a land wall along x = 0 that closes the whole height when
// `closed`, else leaves a gap of water at the north edge.
std::shared_ptr<FlowField> walled(bool closed) {
  return testing::makeField(41, 21, 100.0, 1, testing::stillWater, [closed](double x, double y) {
    return std::abs(x) < 1.0 && (closed || y < 900.0);
  });
}

LonLat at(const FlowField& f, double x, double y) { return f.projection().toLonLat({x, y}); }

TEST(WaterQueries, IsWaterInLonLatIsTheCellTest) {
  const auto f = walled(true);
  EXPECT_TRUE(f->isWater(at(*f, -500, 0)));
  EXPECT_FALSE(f->isWater(at(*f, 0, 0)));      // the wall
  EXPECT_FALSE(f->isWater(at(*f, -5000, 0)));  // outside the region
  EXPECT_TRUE(f->isWater(at(*f, 60, 0)));      // the cell of the water node east of the wall
}

TEST(WaterQueries, NearestWaterIsTheClosestWaterNode) {
  const auto f = walled(true);
  const auto p = f->nearestWater(at(*f, 30, 200));  // on the wall, nearer the east side
  ASSERT_TRUE(p);
  const Vec2 xy = f->projection().toXY(*p);
  EXPECT_NEAR(xy.x, 100.0, 1e-6);
  EXPECT_NEAR(xy.y, 200.0, 1e-6);
  // Restricted to the water connected to the west side: the node west of the wall.
  const auto west = f->nearestWater(at(*f, 30, 200), at(*f, -1500, 0));
  ASSERT_TRUE(west);
  EXPECT_NEAR(f->projection().toXY(*west).x, -100.0, 1e-6);
  // Connected to a point on land: none.
  EXPECT_FALSE(f->nearestWater(at(*f, 30, 200), at(*f, 0, 0)));
  const auto dry =
      testing::makeField(5, 5, 100.0, 1, testing::stillWater, [](double, double) { return true; });
  EXPECT_FALSE(dry->nearestWater(at(*dry, 0, 0)));
}

TEST(WaterQueries, ConnectedThroughWaterFollowsGapsAndStopsAtWalls) {
  const auto closed = walled(true), open = walled(false);
  EXPECT_FALSE(closed->connectedThroughWater(at(*closed, -1500, 0), at(*closed, 1500, 0)));
  EXPECT_TRUE(closed->connectedThroughWater(at(*closed, -1500, 0), at(*closed, -200, 800)));
  EXPECT_TRUE(open->connectedThroughWater(at(*open, -1500, 0), at(*open, 1500, 0)));
  EXPECT_FALSE(open->connectedThroughWater(at(*open, 0, 0), at(*open, 1500, 0)));  // on land
}

TEST(WaterQueries, CellsTouchingOnlyAtACornerAreNotConnected) {
  // Two water cells meeting diagonally in land: segmentIsClear never passes a corner.
  auto f =
      testing::makeField(4, 4, 100.0, 1, testing::stillWater, [](double, double) { return true; });
  f->setWaterNode(1, 1, true);
  f->setWaterNode(2, 2, true);
  const LonLat a = at(*f, f->x0() + 100, f->y0() + 100), b = at(*f, f->x0() + 200, f->y0() + 200);
  EXPECT_FALSE(f->connectedThroughWater(a, b));
  f->setWaterNode(1, 2, true);
  EXPECT_TRUE(f->connectedThroughWater(a, b));
}

}  // namespace
}  // namespace oceanrl
