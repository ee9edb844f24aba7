// SPDX-License-Identifier: GPL-3.0-or-later
// The mission's obstacle set (sim/ObstacleMap): the model's land, the real coast (GSHHG) and
// the clearance, one set for the environment's steps and the planner's edges. GSHHG land is
// checked against GMT (`gmt select`), an independent reader of the same files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "CoreTestSupport.h"
#include "SyntheticFields.h"
#include "ocean/GshhgLand.h"
#include "plan/OptimalPlanner.h"
#include "sim/Environment.h"
#include "sim/ObstacleMap.h"

namespace oceanrl {
namespace {

using testing::makeField;
using testing::missionOnField;
using testing::scbSurface;
using testing::Scratch;

// A field of still water in the open Pacific (no land within hundreds of km) with a
// straight land wall along x = 0 for y < 0, nodes every 500 m.
std::shared_ptr<FlowField> wallField() {
  return makeField(
      81, 81, 500.0, 1, testing::stillWater,
      [](double x, double y) { return std::fabs(x) < 1.0 && y < 0; }, -140.0, 30.0);
}

std::string runCommand(const std::string& command, int* status) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    *status = -1;
    return out;
  }
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  *status = pclose(pipe);
  return out;
}

bool haveGmt() {
  int status = 0;
  runCommand("command -v gmt >/dev/null 2>&1 && test -f /usr/share/gmt-gshhg/binned_GSHHS_f.nc",
             &status);
  return status == 0;
}

// The points of `points` that GMT puts on GSHHG land at full resolution.
std::vector<LonLat> onLandByGmt(const std::vector<LonLat>& points, const Scratch& dir) {
  const auto file = dir / "points.txt";
  {
    std::ofstream out(file);
    out.precision(10);
    for (const LonLat& p : points) out << p.lon << " " << p.lat << "\n";
  }
  int status = 0;
  const std::string text =
      runCommand("gmt select " + file.string() + " -Ns/k -Df -fg 2>/dev/null", &status);
  std::vector<LonLat> land;
  std::istringstream in(text);
  LonLat p;
  while (in >> p.lon >> p.lat) land.push_back(p);
  return land;
}

TEST(GshhgLand, ChoosesTheResolutionFromTheCellSize) {
  EXPECT_EQ(gshhgDetailMetres('f'), 40.0);
  if (findGshhgLandFile(0, 'f').empty()) GTEST_SKIP() << "gmt-gshhg-full is not installed";
  EXPECT_NE(findGshhgLandFile(50.0).find("binned_GSHHS_f.nc"), std::string::npos);
  if (!findGshhgLandFile(0, 'h').empty())
    EXPECT_NE(findGshhgLandFile(300.0).find("binned_GSHHS_h.nc"), std::string::npos);
  if (!findGshhgLandFile(0, 'i').empty())
    EXPECT_NE(findGshhgLandFile(2000.0).find("binned_GSHHS_i.nc"), std::string::npos);
}

TEST(GshhgLand, AgreesWithGmtSelectOnTheBundledField) {
  if (!haveGmt())
    GTEST_SKIP() << "gmt and gmt-gshhg-full are not installed (packaging/install-deps.sh "
                    "installs them); this test compares the coast with GMT's";
  const auto field = scbSurface();
  EnvironmentSettings s;
  s.clearanceMetres = 0.0;
  s.coast = "gshhg:f";
  const ObstacleMap map(*field, s);
  ASSERT_GT(map.coastCells(), 100);
  // Random points: those GMT puts on land must be blocked; of those it puts at sea, only
  // cells the shoreline passes through (or the model's land) may be blocked.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(field->xMin(), field->xMax());
  std::uniform_real_distribution<double> uy(field->yMin(), field->yMax());
  std::vector<LonLat> points;
  std::vector<Vec2> xy;
  for (int k = 0; k < 4000; ++k) {
    xy.push_back({ux(rng), uy(rng)});
    points.push_back(field->projection().toLonLat(xy.back()));
  }
  Scratch dir("gshhg_gmt");
  const auto land = onLandByGmt(points, dir);
  ASSERT_GT(land.size(), 100u) << "the region holds Catalina and the mainland";
  for (const LonLat& p : land)
    EXPECT_NE(map.kindAt(field->projection().toXY(p).x, field->projection().toXY(p).y),
              ObstacleKind::Clear)
        << "GMT land at " << p.lon << "," << p.lat << " is clear here";
  // Most sea points are clear: the coast is not everywhere.
  int blockedAtSea = 0;
  for (size_t k = 0; k < points.size(); ++k) {
    bool gmtLand = false;
    for (const LonLat& q : land)
      if (std::fabs(q.lon - points[k].lon) < 1e-7 && std::fabs(q.lat - points[k].lat) < 1e-7)
        gmtLand = true;
    if (!gmtLand && map.kindAt(xy[k].x, xy[k].y) == ObstacleKind::Coast) ++blockedAtSea;
  }
  EXPECT_LT(blockedAtSea, static_cast<int>(points.size() / 50))
      << "GSHHG land here is what GMT says is land, up to the cells the shoreline crosses";
}

TEST(GshhgLand, CatalinaIsLandWhereTheModelHasWater) {
  if (findGshhgLandFile(0, 'f').empty()) GTEST_SKIP() << "gmt-gshhg-full is not installed";
  const auto field = scbSurface();
  EnvironmentSettings s;
  s.coast = "gshhg:f";
  s.clearanceMetres = 0.0;
  const ObstacleMap map(*field, s);
  // The west end of Santa Catalina Island: water in the model's 2.8 km cells.
  const Vec2 westEnd = field->projection().toXY({-118.58, 33.46});
  EXPECT_EQ(map.kindAt(westEnd.x, westEnd.y), ObstacleKind::Coast);
  const Vec2 channel = field->projection().toXY({-118.25, 33.55});
  EXPECT_EQ(map.kindAt(channel.x, channel.y), ObstacleKind::Clear);
}

TEST(Clearance, KeepsTheDistanceFromAHandMadeWall) {
  auto f = wallField();
  EnvironmentSettings s;
  s.coast = "none";
  s.clearanceMetres = 1000.0;
  const ObstacleMap map(*f, s);
  // The wall's cells span |x| <= 250 m (one node): 1000 m beyond is x = 1250.
  EXPECT_EQ(map.kindAt(0.0, -5000.0), ObstacleKind::Model);
  EXPECT_EQ(map.kindAt(900.0, -5000.0), ObstacleKind::Clearance);
  EXPECT_EQ(map.kindAt(-900.0, -5000.0), ObstacleKind::Clearance);
  EXPECT_EQ(map.kindAt(1700.0, -5000.0), ObstacleKind::Clear);
  // Round the wall's end (y < 0 ends at the node y = -500, cells to y = -250).
  EXPECT_EQ(map.kindAt(0.0, 500.0), ObstacleKind::Clearance);
  EXPECT_EQ(map.kindAt(0.0, 1500.0), ObstacleKind::Clear);
  // A segment through the band is blocked; one beside it is clear.
  EXPECT_FALSE(map.segmentIsClear(-3000, -5000, 3000, -5000));
  EXPECT_FALSE(map.segmentIsClear(-3000, 200, 3000, 200));
  EXPECT_TRUE(map.segmentIsClear(-3000, 1800, 3000, 1800));
  EXPECT_NEAR(map.clearanceAt(3000.0, -5000.0), 2750.0, map.grid().cell);
}

TEST(Clearance, RefusesAStartWithinItAndThePlanKeepsIt) {
  auto f = wallField();
  RunSettings s = missionOnField(*f, {-3000.0, -8000.0}, {3000.0, -8000.0});
  s.environment.coast = "none";
  s.environment.clearanceMetres = 1000.0;
  {
    RunSettings near = missionOnField(*f, {-600.0, -8000.0}, {3000.0, -8000.0});
    near.environment = s.environment;
    try {
      Environment env(f, near);
      FAIL() << "a start 350 m from the wall is inside a 1000 m clearance";
    } catch (const SettingsError& e) {
      EXPECT_NE(std::string(e.what()).find("within the clearance of 1000 m"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("the model's land"), std::string::npos) << e.what();
    }
  }
  const Environment env(f, s);
  const OptimalPath plan = planTimeOptimal(env);
  ASSERT_TRUE(plan.reachable);
  std::vector<Vec2> path;
  for (const PlanPoint& p : plan.path) path.push_back({p.x, p.y});
  // Round the end of the wall, never nearer than the clearance (to within a cell).
  EXPECT_GE(env.obstacles().minClearance(path), 1000.0 - env.obstacles().grid().cell);
  double highest = -1e9;
  for (const Vec2& p : path) highest = std::max(highest, p.y);
  EXPECT_GE(highest, 750.0);  // the wall ends at y = -250
  // Without the clearance the plan passes closer to the wall's end.
  RunSettings bare = s;
  bare.environment.clearanceMetres = 0.0;
  const Environment envBare(f, bare);
  const OptimalPath shorter = planTimeOptimal(envBare);
  EXPECT_LT(shorter.travelTime, plan.travelTime);
}

TEST(Clearance, NotConnectedWhenOnlyAnObstacleJoinsStartAndGoal) {
  // A wall all the way across: start and goal each in open water, no way between.
  auto f = makeField(
      41, 41, 500.0, 1, testing::stillWater, [](double x, double) { return std::fabs(x) < 1.0; },
      -140.0, 30.0);
  EnvironmentSettings s;
  s.coast = "none";
  s.clearanceMetres = 200.0;
  const ObstacleMap map(*f, s);
  EXPECT_FALSE(map.connected({-4000, 0}, {4000, 0}));
  EXPECT_TRUE(map.connected({-4000, 0}, {-4000, 6000}));
}

TEST(ObstacleMap, WithoutCoastAndClearanceIsTheModelsLandExactly) {
  auto f = testing::oneCellWall();
  EnvironmentSettings s;
  s.coast = "none";
  s.clearanceMetres = 0.0;
  const ObstacleMap map(*f, s);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(f->xMin(), f->xMax()), uy(f->yMin(), f->yMax());
  for (int k = 0; k < 2000; ++k) {
    const double ax = ux(rng), ay = uy(rng), bx = ux(rng), by = uy(rng);
    EXPECT_EQ(map.segmentIsClear(ax, ay, bx, by), f->segmentIsClear(ax, ay, bx, by));
  }
}

TEST(ObstacleMap, RandomChordsAgreeWithFineSampling) {
  const auto field = scbSurface();
  EnvironmentSettings s;  // the defaults: GSHHG where installed, 200 m clearance
  const ObstacleMap map(*field, s);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(field->xMin(), field->xMax());
  std::uniform_real_distribution<double> uy(field->yMin(), field->yMax());
  std::uniform_real_distribution<double> step(-600.0, 600.0);
  int blocked = 0;
  for (int k = 0; k < 20000; ++k) {
    const double ax = ux(rng), ay = uy(rng);
    const double bx = std::clamp(ax + step(rng), field->xMin(), field->xMax());
    const double by = std::clamp(ay + step(rng), field->yMin(), field->yMax());
    bool sampledClear = true;
    for (int n = 0; n <= 400 && sampledClear; ++n) {
      const double w = n / 400.0;
      sampledClear = map.isClear(ax + w * (bx - ax), ay + w * (by - ay));
    }
    const bool clear = map.segmentIsClear(ax, ay, bx, by);
    blocked += !clear;
    // Sampling can miss a corner the exact walk sees, never the other way round.
    if (clear) EXPECT_TRUE(sampledClear) << ax << "," << ay << " to " << bx << "," << by;
  }
  EXPECT_GT(blocked, 1000);
}

TEST(ObstacleMap, TheDefaultMissionIsRefusedNowhereAndItsPlanAvoidsGmtLand) {
  const auto field = scbSurface();
  RunSettings s;
  const Environment env(field, s);
  const OptimalPath plan = planTimeOptimal(env);
  ASSERT_TRUE(plan.reachable);
  if (!haveGmt())
    GTEST_SKIP() << "gmt and gmt-gshhg-full are not installed (packaging/install-deps.sh "
                    "installs them); this test checks the path with GMT";
  std::vector<LonLat> points;
  for (size_t k = 0; k < plan.path.size(); ++k) {
    points.push_back({plan.path[k].lon, plan.path[k].lat});
    if (k == 0) continue;
    // Every 20 m along each leg.
    const PlanPoint &a = plan.path[k - 1], &b = plan.path[k];
    const int n = static_cast<int>(std::hypot(b.x - a.x, b.y - a.y) / 20.0) + 1;
    for (int m = 1; m < n; ++m) {
      const double w = static_cast<double>(m) / n;
      points.push_back(
          field->projection().toLonLat({a.x + w * (b.x - a.x), a.y + w * (b.y - a.y)}));
    }
  }
  Scratch dir("plan_gmt");
  const auto land = onLandByGmt(points, dir);
  EXPECT_TRUE(land.empty()) << land.size() << " points of the time-optimal path are on land, first "
                            << (land.empty() ? 0.0 : land[0].lon) << ","
                            << (land.empty() ? 0.0 : land[0].lat);
}

}  // namespace
}  // namespace oceanrl
