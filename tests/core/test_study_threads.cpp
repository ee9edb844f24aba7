// SPDX-License-Identifier: GPL-3.0-or-later
// The study's threads: folder claims on the writer thread, tables beside the figure, each
// data file hashed once, and the timings that account for them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "experiments/Study.h"
#include "io/PolicyFile.h"
#include "io/RunFolder.h"
#include "io/Sha256.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;

const std::string kScb =
    std::string(OCEANRL_SOURCE_DIR) + "/data/caroms_scb_san_pedro_bay_surface_20220101.nc";

SweepPlan tinyPlan() {
  return SweepPlan::fromJson({{"name", "tiny_threads"},
                              {"seeds", 2},
                              {"base",
                               {{"data", {{"path", kScb}}},
                                {"learner", {{"episodes", 20}}},
                                {"environment", {{"max_steps", 150}}}}},
                              {"parameters", {{{"name", "epsilon"}, {"values", {0.1, 0.3}}}}}});
}

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("oceanrl_test_study_threads_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

StudyOptions optionsIn(const fs::path& folder, int threads) {
  StudyOptions o;
  o.threads = threads;
  o.folder = folder;
  return o;
}

TEST(StudyThreads, TimingsAccountForTheRunsTrainingTimes) {
  const fs::path folder = tempDir("timings");
  Study study(tinyPlan(), optionsIn(folder, 2));
  const std::vector<SweepRunResult> results = study.run();
  study.finish(false, false);
  const StudyTimings t = study.timings();
  double sum = 0;
  for (const SweepRunResult& r : results) {
    ASSERT_TRUE(r.completed);
    sum += r.summary["training_time_s"].get<double>();
  }
  EXPECT_NEAR(t.train, sum, 1e-9);  // the same seconds as summary.json's training_time_s
  EXPECT_EQ(t.threads, 2);
  EXPECT_GT(t.prepare, 0.0);
  EXPECT_GT(t.plan, 0.0);
  EXPECT_GT(t.write, 0.0);
  EXPECT_GE(t.run, t.train / t.threads);
  EXPECT_GE(t.finish, t.records);
  fs::remove_all(folder);
}

TEST(StudyThreads, PolicyFilesCarryTheChecksumOfTheDataFile) {
  const fs::path folder = tempDir("sha");
  Study study(tinyPlan(), optionsIn(folder, 2));
  study.run();
  const std::string expected = sha256OfFile(kScb);
  for (const SweepRunSpec& r : study.plan().runs())
    EXPECT_EQ(readPolicyFile((folder / "runs" / r.name / "policy.nc").string()).sourceSha256,
              expected)
        << r.name;
  fs::remove_all(folder);
}

TEST(StudyThreads, ARunFolderBeingWrittenElsewhereStopsTheStudyWithTheReason) {
  const fs::path folder = tempDir("claim");
  Study study(tinyPlan(), optionsIn(folder, 2));
  study.prepare();
  const SweepRunSpec& held = study.plan().runs()[1];
  {
    const FolderClaim other(folder / "runs" / held.name);  // as another process would
    try {
      study.run();
      ADD_FAILURE() << "the study ran into a folder being written";
    } catch (const SettingsError& e) {
      EXPECT_NE(std::string(e.what()).find("is being written by another oceanrl run"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(folder / "runs" / held.name / "summary.json"));
  // Nothing half-written is left: claimed folders of runs that did not finish are removed.
  for (const auto& e : fs::directory_iterator(folder / "runs")) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".partial-"), std::string::npos) << name;
  }
  fs::remove_all(folder);
}

// A figure that keeps what it was given, and on which thread.
struct FigureLog {
  std::vector<std::pair<int, int>> panels;      // (condition, parameter), in order
  std::vector<std::vector<SweepCurve>> curves;  // of each
  std::vector<std::thread::id> threads;         // of each call, write() last
  int writes = 0;
  std::vector<StudyFigureLayout> layouts;  // of each figure made
  std::string base;
  bool failWrite = false;
};

class LoggedFigure final : public StudyFigure {
 public:
  explicit LoggedFigure(FigureLog* log) : log_(log) {}
  void addPanel(int condition, int parameter, const std::vector<SweepCurve>& curves) override {
    log_->panels.emplace_back(condition, parameter);
    log_->curves.push_back(curves);
    log_->threads.push_back(std::this_thread::get_id());
  }
  void write() override {
    log_->threads.push_back(std::this_thread::get_id());
    if (log_->failWrite) throw std::runtime_error("no room for plots");
    ++log_->writes;
  }

 private:
  FigureLog* log_;
};

StudyOptions loggedFigureIn(const fs::path& folder, FigureLog* log, bool whileRunning) {
  StudyOptions options = optionsIn(folder, 2);
  options.drawWhileRunning = whileRunning;
  options.makeFigure = [log](const StudyFigureLayout& layout, const std::string& base,
                             const std::string&) {
    log->layouts.push_back(layout);
    log->base = base;
    return std::make_unique<LoggedFigure>(log);
  };
  return options;
}

// Two parameters under one condition: two panels of two points (values) each.
SweepPlan twoPanelPlan() {
  return SweepPlan::fromJson({{"name", "tiny_panels"},
                              {"seeds", 2},
                              {"base",
                               {{"data", {{"path", kScb}}},
                                {"learner", {{"episodes", 20}}},
                                {"environment", {{"max_steps", 150}}}}},
                              {"parameters",
                               {{{"name", "epsilon"}, {"values", {0.1, 0.3}}},
                                {{"name", "alpha"}, {"values", {0.2, 0.5}}}}}});
}

TEST(StudyThreads, TheFigureIsDrawnOnTheCallingThreadBesideTheTables) {
  const fs::path folder = tempDir("figure");
  FigureLog log;
  Study study(tinyPlan(), loggedFigureIn(folder, &log, false));
  study.run();
  EXPECT_TRUE(log.layouts.empty());  // not while running unless asked
  const StudyTables t = study.finish(false);
  ASSERT_EQ(log.layouts.size(), 1u);
  EXPECT_EQ(log.base, (folder / "plots" / "sweep").string());
  ASSERT_EQ(log.panels.size(), 1u);
  EXPECT_EQ(log.curves[0].size(), 2u);  // two values of epsilon
  EXPECT_EQ(log.writes, 1);
  for (const std::thread::id id : log.threads) EXPECT_EQ(id, std::this_thread::get_id());
  EXPECT_TRUE(t.written);
  EXPECT_TRUE(t.figure);
  EXPECT_TRUE(fs::exists(folder / "summary.csv"));
  EXPECT_TRUE(fs::exists(folder / "curves.csv"));
  fs::remove_all(folder);
}

TEST(StudyThreads, WhileRunningEachPanelIsDrawnOnceWithAllItsSeedsOnTheCallingThread) {
  const fs::path folder = tempDir("panels");
  const SweepPlan plan = twoPanelPlan();
  // The epsilon panel's runs are trained first, by another study object: when the second
  // one starts, that panel is complete and is drawn while the alpha runs train.
  std::vector<int> epsilonRuns, alphaRuns;
  for (const SweepPoint& p : plan.points())
    for (const int r : plan.runsOfPoint(p.index))
      (p.parameter == "epsilon" ? epsilonRuns : alphaRuns).push_back(r);
  ASSERT_EQ(epsilonRuns.size(), 4u);
  {
    Study first(plan, optionsIn(folder, 2));
    first.run(epsilonRuns);
  }
  FigureLog log;
  StudyOptions options = loggedFigureIn(folder, &log, true);
  options.finishedRuns = StudyOptions::FinishedRuns::Keep;
  Study study(plan, options);
  study.run();
  const StudyTimings during = study.timings();
  ASSERT_EQ(log.layouts.size(), 1u);
  EXPECT_EQ(log.layouts[0].conditions.size(), 1u);
  EXPECT_EQ(log.layouts[0].parameters, (std::vector<std::string>{"epsilon", "alpha"}));
  EXPECT_GE(during.panelsRunning, 1);
  ASSERT_GE(log.panels.size(), 1u);
  EXPECT_EQ(log.panels[0], std::make_pair(0, 0));  // epsilon, ready at the start
  const StudyTables t = study.finish(false);
  EXPECT_TRUE(t.figure);
  EXPECT_EQ(log.layouts.size(), 1u);  // the same figure, finished
  // Each panel once, with every seed of each of its points, as the tables have them.
  ASSERT_EQ(log.panels.size(), 2u);
  EXPECT_NE(log.panels[0], log.panels[1]);
  for (size_t k = 0; k < log.panels.size(); ++k) {
    ASSERT_EQ(log.curves[k].size(), 2u);
    for (const SweepCurve& c : log.curves[k]) {
      EXPECT_EQ(c.seeds, 2);
      EXPECT_EQ(c.parameter, log.layouts[0].parameters[log.panels[k].second]);
      const auto same = std::find_if(t.curves.begin(), t.curves.end(),
                                     [&](const SweepCurve& x) { return x.point == c.point; });
      ASSERT_NE(same, t.curves.end());
      EXPECT_EQ(same->meanSteps, c.meanSteps);
      EXPECT_EQ(same->sdReturn, c.sdReturn);
    }
  }
  EXPECT_EQ(log.writes, 1);
  for (const std::thread::id id : log.threads) EXPECT_EQ(id, std::this_thread::get_id());
  fs::remove_all(folder);
}

TEST(StudyThreads, APartialMergeDrawsTheGridOfTheRunsItHas) {
  const fs::path folder = tempDir("partialfigure");
  const SweepPlan plan = twoPanelPlan();
  std::vector<int> epsilonRuns;
  for (const SweepPoint& p : plan.points())
    if (p.parameter == "epsilon")
      for (const int r : plan.runsOfPoint(p.index)) epsilonRuns.push_back(r);
  FigureLog log;
  Study study(plan, loggedFigureIn(folder, &log, true));
  study.run(epsilonRuns);  // the alpha panel can never be complete in this call
  const StudyTables t = study.finish(true);
  EXPECT_TRUE(t.figure);
  EXPECT_EQ(t.missing.size(), 4u);
  // Drawn while running for the plan's two columns; finished for the one the runs fill.
  ASSERT_FALSE(log.layouts.empty());
  EXPECT_EQ(log.layouts.back().parameters, std::vector<std::string>{"epsilon"});
  EXPECT_EQ(log.panels.back(), std::make_pair(0, 0));
  EXPECT_EQ(log.writes, 1);
  fs::remove_all(folder);
}

TEST(StudyThreads, AFigureThatFailsIsReportedAfterTheTablesAreWritten) {
  const fs::path folder = tempDir("figurefails");
  FigureLog log;
  log.failWrite = true;
  Study study(tinyPlan(), loggedFigureIn(folder, &log, true));
  study.run();
  try {
    study.finish(false);
    ADD_FAILURE() << "a failed figure was not reported";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "no room for plots");
  }
  EXPECT_TRUE(fs::exists(folder / "summary.csv"));
  EXPECT_TRUE(fs::exists(folder / "curves.csv"));
  fs::remove_all(folder);
}

}  // namespace
}  // namespace oceanrl
