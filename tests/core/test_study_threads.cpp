// SPDX-License-Identifier: GPL-3.0-or-later
// The study's threads: folder claims on the writer thread, tables beside the figure, each
// data file hashed once, and the timings that account for them.
#include <gtest/gtest.h>
#include <unistd.h>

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

TEST(StudyThreads, TheFigureIsDrawnOnTheCallingThreadBesideTheTables) {
  const fs::path folder = tempDir("figure");
  StudyOptions options = optionsIn(folder, 2);
  std::thread::id drawnOn;
  size_t curves = 0;
  options.drawFigure = [&](const std::vector<SweepCurve>& c, const std::string& base,
                           const std::string&) {
    drawnOn = std::this_thread::get_id();
    curves = c.size();
    EXPECT_EQ(base, (folder / "plots" / "sweep").string());
  };
  Study study(tinyPlan(), options);
  study.run();
  const StudyTables t = study.finish(false);
  EXPECT_EQ(drawnOn, std::this_thread::get_id());
  EXPECT_EQ(curves, 2u);
  EXPECT_TRUE(t.written);
  EXPECT_TRUE(t.figure);
  EXPECT_TRUE(fs::exists(folder / "summary.csv"));
  EXPECT_TRUE(fs::exists(folder / "curves.csv"));
  fs::remove_all(folder);
}

TEST(StudyThreads, AFigureThatFailsIsReportedAfterTheTablesAreWritten) {
  const fs::path folder = tempDir("figurefails");
  StudyOptions options = optionsIn(folder, 2);
  options.drawFigure = [](const std::vector<SweepCurve>&, const std::string&, const std::string&) {
    throw std::runtime_error("no room for plots");
  };
  Study study(tinyPlan(), options);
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
