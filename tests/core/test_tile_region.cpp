// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <memory>

#include "SyntheticFields.h"
#include "io/ConfigJson.h"
#include "io/PolicyFile.h"
#include "ocean/OceanReader.h"
#include "plan/OptimalPlanner.h"
#include "rl/TileRegion.h"
#include "rl/Trainer.h"

namespace oceanrl {
namespace {

namespace fs = std::filesystem;

const std::string kScb =
    std::string(OCEANRL_SOURCE_DIR) + "/data/caroms_scb_san_pedro_bay_surface_20220101.nc";

std::shared_ptr<const FlowField> scbField() {
  static const auto field = std::make_shared<const FlowField>(loadFlowField(kScb, SliceRequest{}));
  return field;
}

RunSettings missionTiled(double margin) {
  RunSettings s;
  s.data.path = kScb;
  s.learner.tileRegion = TileRegion::Mission;
  s.learner.tileMargin = margin;
  return s;
}

TEST(TileRegion, FieldRegionIsTheWholeField) {
  const auto field = scbField();
  RunSettings s;
  const TileBox b = tiledRegion(*field, s);
  EXPECT_EQ(b.xMin, field->xMin());
  EXPECT_EQ(b.xMax, field->xMax());
  EXPECT_EQ(b.yMin, field->yMin());
  EXPECT_EQ(b.yMax, field->yMax());
  const TileCoder coder = makeTileCoder(*field, s);
  EXPECT_EQ(coder.dimensions()[0].lo, field->xMin());
  EXPECT_EQ(coder.dimensions()[1].hi, field->yMax());
}

TEST(TileRegion, StillWaterMissionIsStartAndGoalWidenedByTheMargin) {
  // 80 km of still water: the optimal path is the straight line, so the box is the one
  // around start and goal, widened by 0.25 x 20 km on every side, well inside the field.
  const auto field = testing::makeField(81, 81, 1000.0, 1, testing::stillWater);
  RunSettings s;
  s.learner.tileRegion = TileRegion::Mission;
  s.learner.tileMargin = 0.25;
  const LocalProjection& proj = field->projection();
  s.mission.start = proj.toLonLat({-10000.0, -6000.0});
  s.mission.goal = proj.toLonLat({6000.0, 6000.0});
  const Environment env(field, s);
  const MissionXY& m = env.mission();
  ASSERT_NEAR(m.distance, 20000.0, 1.0);
  const TileBox b = tiledRegion(*field, s);
  EXPECT_NEAR(b.xMin, m.start.x - 5000.0, 1.0);
  EXPECT_NEAR(b.yMin, m.start.y - 5000.0, 1.0);
  // The grid path ends on a node near the goal circle, inside the start-goal box.
  EXPECT_NEAR(b.xMax, m.goal.x + 5000.0, 1.0);
  EXPECT_NEAR(b.yMax, m.goal.y + 5000.0, 1.0);
  // A margin larger than the field is clipped to it.
  s.learner.tileMargin = 10.0;
  const TileBox all = tiledRegion(*field, s);
  EXPECT_EQ(all.xMin, field->xMin());
  EXPECT_EQ(all.xMax, field->xMax());
  EXPECT_EQ(all.yMin, field->yMin());
  EXPECT_EQ(all.yMax, field->yMax());
}

TEST(TileRegion, ScbMissionHoldsTheDetourNorthOfCatalina) {
  // The default mission's start and goal differ by 2 km in latitude, but the optimal path
  // goes round the island: the box must hold it (and margin 0 must hold nothing more).
  const auto field = scbField();
  const RunSettings s = missionTiled(0.0);
  const TileBox b = tiledRegion(*field, s);
  const Environment env(field, s);
  const OptimalPath p = planTimeOptimal(env);
  ASSERT_TRUE(p.reachable);
  const double cell = p.cellSize * 2.0;  // the box comes from a coarser grid plan
  for (const PlanPoint& q : p.path) {
    EXPECT_GE(q.x, b.xMin - cell);
    EXPECT_LE(q.x, b.xMax + cell);
    EXPECT_GE(q.y, b.yMin - cell);
    EXPECT_LE(q.y, b.yMax + cell);
  }
  EXPECT_GT(b.yMax - b.yMin, 8000.0);  // the detour, not the 2 km between start and goal
  EXPECT_LT(b.xMax - b.xMin, field->xMax() - field->xMin());
  // With the default margin the tiles are finer than over the whole field.
  const TileBox wide = tiledRegion(*field, missionTiled(0.25));
  EXPECT_LT(wide.xMax - wide.xMin, field->xMax() - field->xMin());
  EXPECT_LT(wide.yMax - wide.yMin, field->yMax() - field->yMin());
  EXPECT_GT(wide.xMax - wide.xMin, b.xMax - b.xMin);
}

TEST(TileRegion, SettingsRoundTripThroughConfigJson) {
  const RunSettings s = missionTiled(0.4);
  const RunSettings back = settingsFromJson(settingsToJson(s));
  EXPECT_EQ(back.learner.tileRegion, TileRegion::Mission);
  EXPECT_EQ(back.learner.tileMargin, 0.4);
  EXPECT_THROW(settingsFromJson(nlohmann::json{{"learner", {{"tile_region", "tile"}}}}),
               SettingsError);
  RunSettings bad = s;
  bad.learner.tileMargin = -1.0;
  EXPECT_FALSE(bad.validate().empty());
}

TEST(TileRegion, PolicyFileKeepsTheMissionRegionAndReplaysBitForBit) {
  const fs::path dir =
      fs::temp_directory_path() / ("oceanrl_test_tile_region_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunSettings s = missionTiled(0.25);
  s.learner.episodes = 60;
  s.environment.maxSteps = 400;
  Trainer trainer(scbField(), s);
  trainer.run();
  const RolloutResult original = trainer.greedyRollout();
  writePolicyFile(dir / "policy.nc", trainer, "test");
  const PolicyData p = readPolicyFile((dir / "policy.nc").string());
  EXPECT_EQ(p.settings.learner.tileRegion, TileRegion::Mission);
  ASSERT_EQ(p.dimensions.size(), trainer.tileCoder().dimensions().size());
  for (size_t k = 0; k < p.dimensions.size(); ++k) {
    EXPECT_EQ(p.dimensions[k].lo, trainer.tileCoder().dimensions()[k].lo) << k;
    EXPECT_EQ(p.dimensions[k].hi, trainer.tileCoder().dimensions()[k].hi) << k;
  }
  EXPECT_LT(p.dimensions[1].hi, scbField()->yMax());  // the mission's box, not the field's
  const RolloutResult replay = greedyRolloutOfPolicy(p, scbField(), p.settings);
  EXPECT_EQ(replay.steps, original.steps);
  EXPECT_EQ(replay.travelTime, original.travelTime);
  ASSERT_EQ(replay.path.size(), original.path.size());
  for (size_t k = 0; k < replay.path.size(); ++k) {
    ASSERT_EQ(replay.path[k].x, original.path[k].x) << k;
    ASSERT_EQ(replay.path[k].y, original.path[k].y) << k;
  }
  // Rebuilding the coder from the stored settings gives the stored layout.
  EXPECT_NO_THROW(requireSameLayout(p, makeTileCoder(*scbField(), p.settings),
                                    scbField()->projection(), kNumActions, "policy.nc"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace oceanrl
