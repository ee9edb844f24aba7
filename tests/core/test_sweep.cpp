// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

#include "experiments/Study.h"
#include "experiments/SweepResults.h"
#include "io/ConfigJson.h"
#include "ocean/OceanReader.h"
#include "plan/OptimalPlanner.h"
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

StudyOptions optionsIn(const fs::path& folder, int threads) {
  StudyOptions o;
  o.threads = threads;
  o.folder = folder;
  return o;
}

TEST(Study, ParallelAndSerialGiveIdenticalNumbersAndTables) {
  const SweepPlan plan = SweepPlan::fromJson(smallStudy());
  std::vector<std::vector<SweepRunResult>> results;
  std::vector<fs::path> dirs;
  for (int threads : {1, 3}) {
    Study study(plan, optionsIn(tempDir("t" + std::to_string(threads)), threads));
    std::atomic<int> finished{0};
    study.setProgressCallback(
        [&](const SweepProgress& p) { finished += p.state == RunState::Done; });
    results.push_back(study.run());
    EXPECT_EQ(finished.load(), 6);
    dirs.push_back(study.options().folder);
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

TEST(Study, EveryRunOfAMissionGetsTheMissionsOneTimeOptimalPlan) {
  const SweepPlan plan = SweepPlan::fromJson(smallStudy());
  Study study(plan, optionsIn({}, 2));
  const auto results = study.run();
  // The mission of the vmax point differs (another speed), so it has its own plan.
  const auto field = std::make_shared<const FlowField>(loadFlowField(kScb, {}));
  for (const SweepRunResult& r : results) {
    const OptimalPath alone = planTimeOptimal(Environment(field, r.spec.settings));
    EXPECT_EQ(r.summary["optimal_travel_time_s"].get<double>(), alone.travelTime) << r.spec.name;
  }
}

TEST(Study, SummaryMatchesTheIndividualRuns) {
  const SweepPlan plan = SweepPlan::fromJson(smallStudy());
  const fs::path folder = tempDir("summary");
  Study(plan, optionsIn(folder, 2)).run();
  std::vector<std::string> missing;
  const auto records = readSweepRecords(folder, plan, &missing);
  ASSERT_EQ(records.size(), plan.runs().size());
  writeSummaryCsv(folder / "summary.csv", records);
  std::istringstream csv(readText(folder / "summary.csv"));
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
    const auto run = readJsonFile((folder / "runs" / spec.name / "summary.json").string());
    const auto info = readJsonFile((folder / "runs" / spec.name / "sweep_run.json").string());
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
  fs::remove_all(folder);
}

TEST(Study, CancelStopsTheRunTrainingAndKeepsTheRunsTrainedBeforeIt) {
  const SweepPlan plan = SweepPlan::fromJson(smallStudy());
  const fs::path folder = tempDir("cancel");
  Study study(plan, optionsIn(folder, 1));
  study.setProgressCallback([&](const SweepProgress& p) {
    if (p.state == RunState::Training && p.run == 1) study.cancel();
  });
  const auto results = study.run();
  EXPECT_TRUE(results[0].completed);
  EXPECT_FALSE(results[1].completed);
  std::vector<std::string> missing;
  EXPECT_EQ(readSweepRecords(folder, plan, &missing).size(), 1u);
  EXPECT_EQ(missing.size(), 5u);
  fs::remove_all(folder);
}

TEST(Study, CancelDuringARunStopsThatRunAndStartsNoOther) {
  nlohmann::json config = smallStudy();
  config["base"]["learner"]["episodes"] = 1000000;
  const SweepPlan plan = SweepPlan::fromJson(config);
  const fs::path folder = tempDir("cancel_mid");
  std::atomic<bool> flag{false};
  StudyOptions o = optionsIn(folder, 2);
  o.cancelFlag = &flag;  // an outside flag, as a signal handler sets it
  Study study(plan, o);
  std::mutex m;
  std::set<int> started;
  std::vector<RunState> last(plan.runs().size(), RunState::Waiting);
  study.setProgressCallback([&](const SweepProgress& p) {
    std::lock_guard<std::mutex> lock(m);
    started.insert(p.run);
    last[p.run] = p.state;
    if (p.episodesDone >= 100) flag.store(true);
  });
  const auto results = study.run();
  EXPECT_TRUE(study.cancelled());
  EXPECT_EQ(started, (std::set<int>{0, 1}));  // one run per thread, none started after
  for (const auto& r : results) EXPECT_FALSE(r.completed) << r.spec.name;
  EXPECT_EQ(last[0], RunState::Cancelled);
  EXPECT_EQ(last[1], RunState::Cancelled);
  EXPECT_TRUE(study.finishedRuns().empty());
  EXPECT_FALSE(fs::exists(folder / "runs" / plan.runs()[0].name));
  fs::remove_all(folder);
}

TEST(Study, ResumeKeepsFinishedRunsAndTrainsOnlyTheMissingOnes) {
  const SweepPlan plan = SweepPlan::fromJson(smallStudy());
  const fs::path folder = tempDir("resume");
  std::set<int> kept, rest;
  {
    Study first(plan, optionsIn(folder, 1));
    first.setProgressCallback([&](const SweepProgress& p) {
      if (p.state == RunState::Done && p.run == 1) first.cancel();
    });
    first.run();
    // Runs 0 and 1, and any run trained before the cancel (it is still written).
    for (const int k : first.finishedRuns()) kept.insert(k);
    ASSERT_TRUE(kept.count(0) && kept.count(1));
    ASSERT_LT(kept.size(), plan.runs().size());
    for (const SweepRunSpec& r : plan.runs())
      if (!kept.count(r.index)) rest.insert(r.index);
  }
  const std::string keptEpisodes = readText(folder / "runs" / plan.runs()[0].name / "episodes.csv");
  const auto keptTime = fs::last_write_time(folder / "runs" / plan.runs()[0].name / "summary.json");
  Study again(plan, optionsIn(folder, 2));
  std::mutex m;
  std::set<int> trained;
  again.setProgressCallback([&](const SweepProgress& p) {
    std::lock_guard<std::mutex> lock(m);
    trained.insert(p.run);
  });
  const auto results = again.run();
  EXPECT_EQ(trained, rest);
  EXPECT_FALSE(results[0].completed);  // kept, not trained again
  EXPECT_TRUE(results[5].completed);
  EXPECT_EQ(readText(folder / "runs" / plan.runs()[0].name / "episodes.csv"), keptEpisodes);
  EXPECT_EQ(fs::last_write_time(folder / "runs" / plan.runs()[0].name / "summary.json"), keptTime);
  const StudyTables tables = again.finish(false);
  EXPECT_TRUE(tables.written);
  EXPECT_TRUE(tables.missing.empty());
  // The same tables as a study run in one go.
  const fs::path whole = tempDir("resume_whole");
  Study once(plan, optionsIn(whole, 2));
  once.run();
  once.finish(false);
  EXPECT_EQ(readText(folder / "summary.csv"), readText(whole / "summary.csv"));
  EXPECT_EQ(readText(folder / "curves.csv"), readText(whole / "curves.csv"));
  fs::remove_all(folder);
  fs::remove_all(whole);
}

TEST(Study, MergeOfTheFolderWritesTheSameSummaryAsTheStudyItself) {
  const SweepPlan plan = SweepPlan::fromJson(smallStudy());
  const fs::path folder = tempDir("merge");
  Study study(plan, optionsIn(folder, 2));
  study.run();
  study.finish(false);
  const std::string fromMemory = readText(folder / "summary.csv");
  const std::string curves = readText(folder / "curves.csv");
  fs::remove(folder / "summary.csv");
  fs::remove(folder / "curves.csv");
  Study merged = Study::open(folder, {});
  EXPECT_TRUE(merged.finish(false).written);
  EXPECT_EQ(readText(folder / "summary.csv"), fromMemory);
  EXPECT_EQ(readText(folder / "curves.csv"), curves);
  fs::remove_all(folder);
}

TEST(Study, PartialFinishWritesTheFinishedRunsOnlyWhenAsked) {
  const SweepPlan plan = SweepPlan::fromJson(smallStudy());
  const fs::path folder = tempDir("partial");
  Study study(plan, optionsIn(folder, 1));
  study.run({0, 1});
  const StudyTables whole = study.finish(false);
  EXPECT_FALSE(whole.written);
  EXPECT_EQ(whole.missing.size(), 4u);
  EXPECT_FALSE(fs::exists(folder / "summary.csv"));
  const StudyTables partial = study.finish(true);
  EXPECT_TRUE(partial.written);
  EXPECT_EQ(partial.records.size(), 2u);
  std::istringstream csv(readText(folder / "summary.csv"));
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 3);
  fs::remove_all(folder);
}

// A damaged episodes.csv of a finished run: one DataError naming the file and the line.
struct DamagedRow {
  const char* name;
  const char* row;
  const char* says;
};

class StudyDamagedEpisodes : public ::testing::TestWithParam<DamagedRow> {
 protected:
  static void SetUpTestSuite() {
    folder = tempDir("damaged");
    Study(SweepPlan::fromJson(smallStudy()), optionsIn(folder, 2)).run();
  }
  static void TearDownTestSuite() { fs::remove_all(folder); }
  static inline fs::path folder;
};

TEST_P(StudyDamagedEpisodes, IsOneDataErrorNamingTheFileAndLine) {
  const SweepPlan plan = SweepPlan::fromJson(smallStudy());
  const fs::path file = folder / "runs" / plan.runs()[0].name / "episodes.csv";
  const std::string good = readText(file);
  std::string text = good;
  const size_t third = text.find('\n', text.find('\n') + 1) + 1;  // after line 2
  text.insert(third, std::string(GetParam().row) + "\n");
  std::ofstream(file, std::ios::trunc) << text;
  try {
    Study::open(folder, {}).finish(false);
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file.string() + ": line 3 is not a valid episode row"), std::string::npos)
        << m;
    EXPECT_NE(m.find(GetParam().says), std::string::npos) << m;
  }
  std::ofstream(file, std::ios::trunc) << good;
}

INSTANTIATE_TEST_SUITE_P(
    Rows, StudyDamagedEpisodes,
    ::testing::Values(DamagedRow{"StepsNotANumber", "2,abc,-1.5,0,0,0,", "steps 'abc'"},
                      DamagedRow{"StepsWithTrailingText", "2,12x,-1.5,0,0,0,", "steps '12x'"},
                      DamagedRow{"StepsTooLarge", "2,99999999999,-1.5,0,0,0,",
                                 "steps '99999999999'"},
                      DamagedRow{"ReturnEmpty", "2,12,,0,0,0,", "return ''"},
                      DamagedRow{"ReachedNotZeroOrOne", "2,12,-1.5,7,0,0,", "reached_goal '7'"},
                      DamagedRow{"ShortRow", "2,12", "cells"}),
    [](const ::testing::TestParamInfo<DamagedRow>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace oceanrl
