// SPDX-License-Identifier: GPL-3.0-or-later
// learner.randomStartHour: with time-varying currents every training episode starts at a model
// hour drawn at random, while the greedy path still starts at data.timeIndex.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "SyntheticFields.h"
#include "rl/Trainer.h"
#include "sim/Environment.h"

namespace oceanrl {
namespace {

using testing::makeField;
using testing::missionOnField;

// No current at hour 0, 0.5 m/s east from hour 1 on (held after the last of 3 hours). The
// vehicle barely moves through the water, so one step's drift tells the hour it started at:
// 6.25 m from hour 0 (the current ramps up over the first 300 s), 150 m from hours 1 and 2.
struct HourProbe {
  std::shared_ptr<FlowField> field = makeField(101, 11, 100.0, 3, [](double, double, int t) {
    return Vec2{t ? 0.5 : 0.0, 0.0};
  });
  RunSettings settings() const {
    RunSettings s = missionOnField(*field, {-4900, 0}, {4900, 0});
    s.data.timeVarying = true;
    s.vehicle.vmax = 1e-6;
    s.environment.maxSteps = 1;
    s.learner.seed = 5;
    return s;
  }
  static bool startedLate(double drift) { return drift > 100.0; }
};

// Per episode: did it start after hour 0?
std::vector<bool> startHoursOfEpisodes(Trainer& t, int episodes) {
  std::vector<bool> late;
  for (int k = 0; k < episodes; ++k)
    late.push_back(HourProbe::startedLate(t.runEpisode().endXY.x + 4900.0));
  return late;
}
long lateCount(const std::vector<bool>& v) { return std::count(v.begin(), v.end(), true); }

TEST(RandomStartHour, EnvironmentStartsAtTheHourItIsGiven) {
  HourProbe p;
  Environment env(p.field, p.settings());
  env.setStartHour(1);
  env.reset();
  env.step(6);  // drift
  EXPECT_NEAR(env.state().x, -4900.0 + 150.0, 1e-3);
  env.setStartHour(0);
  env.reset();
  env.step(6);
  EXPECT_NEAR(env.state().x, -4900.0 + 6.25, 1e-3);
}

TEST(RandomStartHour, OffEveryEpisodeStartsAtTheTimeIndex) {
  HourProbe p;
  Trainer t(p.field, p.settings());
  EXPECT_EQ(lateCount(startHoursOfEpisodes(t, 40)), 0);
}

TEST(RandomStartHour, OnEpisodesStartAtEveryHourAndTheGreedyPathAtTheTimeIndex) {
  HourProbe p;
  RunSettings s = p.settings();
  s.learner.randomStartHour = true;
  Trainer t(p.field, s);
  const std::vector<bool> late = startHoursOfEpisodes(t, 60);
  // Hours 1 and 2 of 3: about 40 of 60 episodes start late; both kinds occur.
  EXPECT_GT(lateCount(late), 25);
  EXPECT_LT(lateCount(late), 52);
  const RolloutResult r = t.greedyRollout();
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_FALSE(HourProbe::startedLate(r.path[1].x + 4900.0)) << r.path[1].x;
  // Seeded: the same seed draws the same hours.
  Trainer again(p.field, s);
  EXPECT_EQ(startHoursOfEpisodes(again, 60), late);
}

}  // namespace
}  // namespace oceanrl
