// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/SweepResults.h"
#include "experiments/SweepRunner.h"
#include "io/ConfigJson.h"
#include "sim/Environment.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;

const std::string kScb =
    std::string(OCEANRL_SOURCE_DIR) + "/data/caroms_scb_san_pedro_bay_surface_20220101.nc";

nlohmann::json smallStudy() {
  return {{"name", "tiny"},
          {"seeds", 2},
          {"base",
           {{"data", {{"path", kScb}}},
            {"learner", {{"episodes", 25}}},
            {"environment", {{"max_steps", 200}}}}},
          {"parameters",
           {{{"name", "epsilon"}, {"values", {0.1, 0.3}}},
            {{"name", "vehicle.vmax_mps"}, {"values", {0.8}}}}}};
}

fs::path tempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("oceanrl_test_sweep_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SweepPlan, PointsAreConditionsTimesValuesAndRunsTimesSeeds) {
  const SweepPlan plan = SweepPlan::fromJson(smallStudy());
  ASSERT_EQ(plan.points().size(), 3u);
  EXPECT_EQ(plan.runs().size(), 6u);
  EXPECT_EQ(plan.points()[0].name, "base_epsilon_0.1");
  EXPECT_EQ(plan.points()[2].name, "base_vmax_mps_0.8");
  EXPECT_DOUBLE_EQ(plan.points()[1].settings.learner.epsilon, 0.3);
  EXPECT_DOUBLE_EQ(plan.points()[2].settings.vehicle.vmax, 0.8);
  EXPECT_DOUBLE_EQ(plan.points()[2].settings.learner.epsilon, 0.15);  // others at base
  EXPECT_EQ(plan.runs()[1].name, "base_epsilon_0.1_seed2");
  EXPECT_EQ(plan.runs()[1].settings.learner.seed, 2u);
}

TEST(SweepPlan, MistakesAreNamed) {
  auto message = [](nlohmann::json j) {
    try {
      SweepPlan::fromJson(j);
    } catch (const SettingsError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  nlohmann::json j = smallStudy();
  j["parameters"][0]["name"] = "epsilom";
  EXPECT_NE(message(j).find("unknown parameter 'epsilom'"), std::string::npos);
  j = smallStudy();
  j["parameters"][0]["values"] = {1.5};
  EXPECT_NE(message(j).find("point base_epsilon_1.5: epsilon must be in [0, 1]"), std::string::npos)
      << message(j);
  j = smallStudy();
  j["seedz"] = 3;
  EXPECT_NE(message(j).find("unknown key 'seedz'"), std::string::npos);
}

TEST(SweepRunner, ParallelAndSerialGiveIdenticalNumbersAndTables) {
  const SweepPlan plan = SweepPlan::fromJson(smallStudy());
  std::vector<std::vector<SweepRunResult>> results;
  std::vector<fs::path> dirs;
  for (int threads : {1, 3}) {
    SweepRunner::Options o;
    o.threads = threads;
    o.outDir = tempDir("t" + std::to_string(threads));
    prepareSweepFolder(o.outDir, plan);
    SweepRunner runner(plan, o);
    std::atomic<int> finished{0};
    runner.setProgressCallback([&](const SweepProgress& p) { finished += p.finished; });
    results.push_back(runner.run());
    EXPECT_EQ(finished.load(), 6);
    dirs.push_back(o.outDir);
  }
  ASSERT_EQ(results[0].size(), results[1].size());
  for (size_t k = 0; k < results[0].size(); ++k) {
    const auto& a = results[0][k];
    const auto& b = results[1][k];
    ASSERT_TRUE(a.completed && b.completed);
    ASSERT_EQ(a.episodes.size(), 25u);
    for (size_t e = 0; e < a.episodes.size(); ++e) {
      EXPECT_EQ(a.episodes[e].steps, b.episodes[e].steps);
      EXPECT_EQ(a.episodes[e].ret, b.episodes[e].ret);
    }
    EXPECT_EQ(a.greedy.steps, b.greedy.steps);
  }
  // Tables from the folders of the two studies, byte for byte.
  for (const fs::path& d : dirs) {
    std::vector<std::string> missing;
    const auto records = readSweepRecords(d, plan, &missing);
    EXPECT_TRUE(missing.empty());
    writeSummaryCsv(d / "summary.csv", records);
    writeCurvesCsv(d / "curves.csv", aggregateCurves(records));
  }
  EXPECT_EQ(readText(dirs[0] / "summary.csv"), readText(dirs[1] / "summary.csv"));
  EXPECT_EQ(readText(dirs[0] / "curves.csv"), readText(dirs[1] / "curves.csv"));
  // And the same tables straight from memory.
  std::vector<SweepRecord> fromMemory;
  for (const auto& r : results[0]) fromMemory.push_back(recordOf(r, plan));
  writeSummaryCsv(dirs[0] / "memory.csv", fromMemory);
  EXPECT_EQ(readText(dirs[0] / "summary.csv"), readText(dirs[0] / "memory.csv"));
  for (const fs::path& d : dirs) fs::remove_all(d);
}

TEST(SweepRunner, SummaryMatchesTheIndividualRuns) {
  const SweepPlan plan = SweepPlan::fromJson(smallStudy());
  SweepRunner::Options o;
  o.threads = 2;
  o.outDir = tempDir("summary");
  prepareSweepFolder(o.outDir, plan);
  SweepRunner(plan, o).run();
  std::vector<std::string> missing;
  const auto records = readSweepRecords(o.outDir, plan, &missing);
  ASSERT_EQ(records.size(), plan.runs().size());
  writeSummaryCsv(o.outDir / "summary.csv", records);
  std::istringstream csv(readText(o.outDir / "summary.csv"));
  std::string line;
  std::getline(csv, line);
  for (const SweepRunSpec& spec : plan.runs()) {
    ASSERT_TRUE(std::getline(csv, line));
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");  // empty optimality_gap
    ASSERT_EQ(cells.size(), 15u) << line;
    EXPECT_EQ(cells[0], spec.name);
    const auto run = readJsonFile((o.outDir / "runs" / spec.name / "summary.json").string());
    const auto info = readJsonFile((o.outDir / "runs" / spec.name / "sweep_run.json").string());
    EXPECT_EQ(cells[4], info["parameter"].get<std::string>());
    EXPECT_EQ(cells[6], std::to_string(info["seed"].get<int>()));
    EXPECT_NEAR(std::stod(cells[8]), run["mean_steps_last_100"].get<double>(), 1e-4);
    EXPECT_NEAR(std::stod(cells[9]), run["success_rate_last_100"].get<double>(), 1e-4);
    EXPECT_EQ(std::stoi(cells[10]), run["greedy"]["reached_goal"].get<bool>() ? 1 : 0);
    EXPECT_EQ(std::stoi(cells[11]), run["greedy"]["steps"].get<int>());
    EXPECT_EQ(std::stoi(cells[13]), run["optimal_steps"].get<int>());
    if (run["optimality_gap"].is_null())
      EXPECT_EQ(cells[14], "");
    else
      EXPECT_NEAR(std::stod(cells[14]), run["optimality_gap"].get<double>(), 1e-4);
  }
  // Curves: the mean over seeds of each episode.
  const auto curves = aggregateCurves(records);
  ASSERT_EQ(curves.size(), 3u);
  EXPECT_EQ(curves[0].seeds, 2);
  EXPECT_DOUBLE_EQ(curves[0].meanSteps[0], 0.5 * (records[0].steps[0] + records[1].steps[0]));
  fs::remove_all(o.outDir);
}

TEST(SweepRunner, CancelStopsWithoutWritingUnfinishedRuns) {
  const SweepPlan plan = SweepPlan::fromJson(smallStudy());
  SweepRunner::Options o;
  o.threads = 1;
  o.outDir = tempDir("cancel");
  prepareSweepFolder(o.outDir, plan);
  SweepRunner runner(plan, o);
  runner.setProgressCallback([&](const SweepProgress& p) {
    if (p.finished && p.run == 0) runner.cancel();
  });
  const auto results = runner.run();
  EXPECT_TRUE(results[0].completed);
  EXPECT_FALSE(results[1].completed);
  std::vector<std::string> missing;
  EXPECT_EQ(readSweepRecords(o.outDir, plan, &missing).size(), 1u);
  EXPECT_EQ(missing.size(), 5u);
  fs::remove_all(o.outDir);
}

}  // namespace
}  // namespace oceanrl
