// SPDX-License-Identifier: GPL-3.0-or-later
// Annealed exploration and step size: the first episode runs at the start values, the last
// at the final values, and the episodes between on the straight line joining them.
#include <gtest/gtest.h>

#include "SyntheticFields.h"
#include "rl/Trainer.h"

namespace oceanrl {
namespace {

struct Schedule {
  std::vector<double> epsilon, alpha;  // per episode, as the trainer ran it
};

Schedule runSchedule(const RunSettings& s) {
  auto f = testing::makeField(21, 21, 500.0, 1, testing::stillWater);
  RunSettings settings = s;
  settings.mission.start = f->projection().toLonLat({-3000, 0});
  settings.mission.goal = f->projection().toLonLat({3000, 0});
  settings.environment.maxSteps = 50;
  Trainer trainer(f, settings);
  Schedule out;
  while (trainer.episodesDone() < settings.learner.episodes) {
    trainer.runEpisode();
    out.epsilon.push_back(trainer.epsilon());
    out.alpha.push_back(trainer.learner().alpha());
  }
  return out;
}

RunSettings annealed(int episodes) {
  RunSettings s;
  s.learner.episodes = episodes;
  s.learner.epsilon = 0.3;
  s.learner.epsilonFinal = 0.05;
  s.learner.alpha = 0.6;
  s.learner.alphaFinal = 0.1;
  return s;
}

TEST(Annealing, FirstEpisodeAtStartLastAtFinalLinearBetween) {
  const int n = 9;
  const Schedule got = runSchedule(annealed(n));
  ASSERT_EQ(got.epsilon.size(), static_cast<size_t>(n));
  EXPECT_DOUBLE_EQ(got.epsilon.front(), 0.3);
  EXPECT_DOUBLE_EQ(got.alpha.front(), 0.6);
  EXPECT_DOUBLE_EQ(got.epsilon.back(), 0.05);
  EXPECT_DOUBLE_EQ(got.alpha.back(), 0.1);
  for (int k = 0; k < n; ++k) {
    const double progress = k / (n - 1.0);
    EXPECT_NEAR(got.epsilon[k], 0.3 + (0.05 - 0.3) * progress, 1e-12) << "episode " << k + 1;
    EXPECT_NEAR(got.alpha[k], 0.6 + (0.1 - 0.6) * progress, 1e-12) << "episode " << k + 1;
  }
  // Linear: equal decrements between consecutive episodes.
  for (int k = 1; k + 1 < n; ++k) {
    EXPECT_NEAR(got.epsilon[k] - got.epsilon[k - 1], got.epsilon[k + 1] - got.epsilon[k], 1e-12);
    EXPECT_NEAR(got.alpha[k] - got.alpha[k - 1], got.alpha[k + 1] - got.alpha[k], 1e-12);
  }
}

TEST(Annealing, WithoutFinalValuesEveryEpisodeUsesTheStartValues) {
  RunSettings s;
  s.learner.episodes = 4;
  s.learner.epsilon = 0.2;
  s.learner.alpha = 0.5;
  const Schedule got = runSchedule(s);
  for (size_t k = 0; k < got.epsilon.size(); ++k) {
    EXPECT_DOUBLE_EQ(got.epsilon[k], 0.2);
    EXPECT_DOUBLE_EQ(got.alpha[k], 0.5);
  }
}

TEST(Annealing, OneEpisodeRunsAtTheFinalValues) {
  const Schedule got = runSchedule(annealed(1));
  ASSERT_EQ(got.epsilon.size(), 1u);
  EXPECT_DOUBLE_EQ(got.epsilon[0], 0.05);
  EXPECT_DOUBLE_EQ(got.alpha[0], 0.1);
}

}  // namespace
}  // namespace oceanrl
