// SPDX-License-Identifier: GPL-3.0-or-later
// `train --seeds`: one ordinary run folder per seed, identical to a single-seed run, and a
// summary across seeds.
#include <gtest/gtest.h>

#include <algorithm>

#include "CliRunner.h"

namespace oceanrl {
namespace {

using testing::quick;
using testing::readFile;
using testing::runCli;
using testing::TempDir;

TEST(MultiSeedCli, OneRunFolderPerSeedEqualToASingleRunAndASummary) {
  TempDir dir("multi_seed");
  const auto r = runCli(quick("--seeds 1,3-4 --out " + dir / "seeds"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* seed : {"1", "3", "4"}) {
    const std::string run = dir / (std::string("seeds/seed-") + seed);
    EXPECT_TRUE(std::filesystem::exists(run + "/.oceanrl-run")) << run;
    EXPECT_TRUE(std::filesystem::exists(run + "/policy.nc")) << run;
    EXPECT_NE(readFile(run + "/config.json").find("\"seed\": " + std::string(seed)),
              std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "seeds/seed-2"));
  // Seed 3 trained alongside others gives exactly the episodes of `train --seed 3`.
  const auto single = runCli(quick("--seed 3 --out " + dir / "single"));
  ASSERT_EQ(single.exitCode, 0) << single.output;
  EXPECT_EQ(readFile(dir / "seeds/seed-3/episodes.csv"), readFile(dir / "single/episodes.csv"));

  const std::string csv = readFile(dir / "seeds/seeds.csv");
  EXPECT_EQ(csv.rfind("seed,reached_goal,greedy_steps,optimal_steps,optimality_gap,", 0), 0u)
      << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;
  EXPECT_NE(r.output.find("3 seeds: the greedy policy reaches the goal for"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("gap mean"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("worst"), std::string::npos) << r.output;

  // The whole folder is oceanrl's: --overwrite replaces it.
  const auto again = runCli(quick("--seeds 2 --overwrite --out " + dir / "seeds"));
  EXPECT_EQ(again.exitCode, 0) << again.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "seeds/seed-2/episodes.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "seeds/seed-1"));
}

TEST(MultiSeedCli, BadListsAreRefusedAndNothingIsWritten) {
  TempDir dir("multi_seed_bad");
  const struct {
    const char* options;
    int exitCode;
    const char* message;
  } cases[] = {{"--seeds 5-2", 2, "--seeds"},
               {"--seeds 1-2 --seed 4", 2, "either --seed or --seeds"},
               {"--seeds 0-5000", 1, "at most 1000"}};
  for (const auto& c : cases) {
    const auto r = runCli(quick(std::string(c.options) + " --out " + dir / "out"));
    EXPECT_EQ(r.exitCode, c.exitCode) << c.options << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.options << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << c.options;
  }
}

TEST(MultiSeedCli, JsonGivesTheSummaryAcrossSeeds) {
  TempDir dir("multi_seed_json");
  const auto r = runCli(quick("--seeds 1-2 --json --out " + dir / "s"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("\"seeds\": 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"gap_worst\""), std::string::npos) << r.output;
}

}  // namespace
}  // namespace oceanrl
