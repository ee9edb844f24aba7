// SPDX-License-Identifier: GPL-3.0-or-later
// Nothing a user owns is ever lost, as a user sees it: the real executable on real folders,
// killed, run twice at once, on a full disk.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "../support/SmallDisk.h"
#include "CliRunner.h"

namespace oceanrl {
namespace {

using namespace testing;  // CliRunner.h
namespace fs = std::filesystem;

// A training run long enough to act on while it runs (it is interrupted or killed).
std::string slow(const std::string& extra) {
  return "train --data " + dataFile(kScb) + " --episodes 2000000 --quiet " + extra;
}

// A study of `seeds` runs of lambda 0.5 on the bundled field.
void writeStudy(const std::string& path, const std::string& name, int seeds, int episodes,
                int maxSteps) {
  std::ofstream(path) << R"({"name": ")" << name << R"(", "seeds": )" << seeds
                      << R"(, "base": {"data": {"path": ")" << dataFile(kScb)
                      << R"("}, "learner": {"episodes": )" << episodes
                      << R"(}, "environment": {"max_steps": )" << maxSteps
                      << R"(}}, "parameters": [{"name": "lambda", "values": [0.5]}]})";
}

// The executable started in the background (its own PID), output to `log`.
struct Background {
  pid_t pid = -1;
  int wait() {
    int status = 0;
    ::waitpid(pid, &status, 0);
    pid = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  }
  ~Background() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      wait();
    }
  }
};

void start(Background& b, const std::string& args, const std::string& log) {
  const std::string command =
      std::string("exec \"") + OCEANRL_EXE + "\" " + args + " >" + log + " 2>&1";
  b.pid = ::fork();
  if (b.pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
}

// Waits (up to a minute) for `path` to appear.
bool waitFor(const fs::path& path) {
  for (int k = 0; k < 6000; ++k) {
    if (fs::exists(path)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

std::vector<std::string> hiddenEntries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string()[0] == '.') out.push_back(e.path().filename().string());
  return out;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(CliOverwrite, NeverDeletesAFolderOceanrlDidNotWrite) {
  TempDir tmp("own");
  const fs::path d = tmp.path() / "d";
  fs::create_directories(d / "sub");
  fs::copy_file(dataFile(kScb), d / "scb.nc");
  std::ofstream(d / "notes.txt") << "my notes";
  std::ofstream(d / "sub" / "more.txt") << "more";
  const auto r = runCli("train --data " + (d / "scb.nc").string() +
                        " --episodes 30 --max-steps 400 --quiet --overwrite --out " + d.string());
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find(d.string() + " was not"), std::string::npos) << r.output;
  EXPECT_EQ(readFile((d / "scb.nc").string()), readFile(dataFile(kScb)));
  EXPECT_EQ(readFile((d / "notes.txt").string()), "my notes");
  EXPECT_EQ(readFile((d / "sub" / "more.txt").string()), "more");
  EXPECT_TRUE(hiddenEntries(tmp.path()).empty());
  // The same for the other commands that write run folders.
  const auto opt =
      runCli("optimal --data " + (d / "scb.nc").string() + " --overwrite --out " + d.string());
  EXPECT_EQ(opt.exitCode, 1) << opt.output;
  EXPECT_TRUE(fs::exists(d / "notes.txt"));
}

TEST(CliOverwrite, ReplacesItsOwnRunFolderButNotOneHoldingAUserFile) {
  TempDir tmp("ownrun");
  const std::string out = tmp / "run";
  ASSERT_EQ(runCli(quick("--out " + out)).exitCode, 0);
  ASSERT_EQ(runCli(quick("--seed 3 --overwrite --out " + out)).exitCode, 0);
  std::ofstream(out + "/notes.txt") << "mine";
  const std::string summary = readFile(out + "/summary.json");
  const auto r = runCli(quick("--seed 4 --overwrite --out " + out));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("holds notes.txt, which oceanrl did not write"), std::string::npos)
      << r.output;
  EXPECT_EQ(readFile(out + "/notes.txt"), "mine");
  EXPECT_EQ(readFile(out + "/summary.json"), summary);
}

TEST(CliOverwrite, SweepReplacesOnlyRunFoldersItWroteAndNeverWritesAmongUserFiles) {
  TempDir tmp("sweep");
  writeStudy(tmp / "study.json", "safe", 1, 10, 100);
  const std::string cfg = "sweep --config " + tmp / "study.json" + " --no-plots --quiet";
  ASSERT_EQ(runCli(cfg + " --out " + tmp / "study").exitCode, 0);
  ASSERT_EQ(runCli(cfg + " --overwrite --out " + tmp / "study").exitCode, 0);
  const fs::path run = tmp.path() / "study" / "runs" / "base_lambda_0.5_seed1";
  ASSERT_TRUE(fs::exists(run / "summary.json"));
  std::ofstream(run / "notes.txt") << "mine";
  const auto r = runCli(cfg + " --overwrite --out " + tmp / "study");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("notes.txt, which oceanrl did not write"), std::string::npos) << r.output;
  EXPECT_EQ(readFile((run / "notes.txt").string()), "mine");
  // A folder of the user's files is not a study folder.
  fs::create_directories(tmp.path() / "home");
  std::ofstream(tmp / "home/notes.txt") << "mine";
  const auto home = runCli(cfg + " --out " + tmp / "home");
  EXPECT_EQ(home.exitCode, 1) << home.output;
  EXPECT_NE(home.output.find("not an oceanrl study folder"), std::string::npos) << home.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "home" / "runs"));
}

TEST(CliClaim, ASecondRunIntoTheSameFolderIsRefusedAtOnce) {
  TempDir tmp("claim");
  const std::string out = tmp / "run";
  Background first;
  start(first, slow("--out " + out), tmp / "first.log");
  ASSERT_TRUE(waitFor(tmp.path() / (".run.partial-" + std::to_string(first.pid))));
  const auto second = runCli(quick("--out " + out));
  EXPECT_EQ(second.exitCode, 1) << second.output;
  EXPECT_NE(second.output.find(out + " is being written by another oceanrl run (pid " +
                               std::to_string(first.pid) + ")"),
            std::string::npos)
      << second.output;
  const auto third = runCli(quick("--overwrite --out " + out + "/"));
  EXPECT_EQ(third.exitCode, 1) << third.output;
  ::kill(first.pid, SIGINT);
  EXPECT_EQ(first.wait(), 130) << readFile(tmp / "first.log");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(hiddenEntries(tmp.path()).empty());
}

TEST(CliLeftovers, AKilledRunLeavesNothingTheNextRunDoesNotClean) {
  TempDir tmp("kill9");
  const std::string out = tmp / "run";
  Background first;
  start(first, slow("--out " + out), tmp / "first.log");
  const fs::path partial = tmp.path() / (".run.partial-" + std::to_string(first.pid));
  ASSERT_TRUE(waitFor(partial));
  ::kill(first.pid, SIGKILL);
  EXPECT_EQ(first.wait(), -SIGKILL);
  ASSERT_TRUE(fs::exists(partial));
  const auto next = runCli(quick("--out " + out));
  ASSERT_EQ(next.exitCode, 0) << next.output;
  EXPECT_TRUE(fs::exists(out + "/summary.json"));
  for (const std::string& name : hiddenEntries(tmp.path())) ADD_FAILURE() << "left: " << name;
}

TEST(CliRender, AnExistingImageIsReplacedOnlyWithOverwrite) {
  TempDir tmp("render");
  const std::string png = tmp / "map.png";
  const std::string args = "render --data " + dataFile(kScb) + " --width 300 --height 200 --out ";
  ASSERT_EQ(runCli(args + png).exitCode, 0);
  const std::string first = readFile(png);
  ASSERT_FALSE(first.empty());
  const auto again = runCli(args + png + " --time-index 5");
  EXPECT_EQ(again.exitCode, 1) << again.output;
  EXPECT_NE(again.output.find(png + " already exists"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos) << again.output;
  EXPECT_EQ(readFile(png), first);
  const auto replaced = runCli(args + png + " --time-index 5 --overwrite");
  ASSERT_EQ(replaced.exitCode, 0) << replaced.output;
  EXPECT_NE(readFile(png), first);
  EXPECT_TRUE(hiddenEntries(tmp.path()).empty());
}

// The README's headless main job: train into runs/scb, draw runs/scb/map.png, and the next
// `train --overwrite` into runs/scb replaces the folder, map included.
TEST(CliRender, AMapDrawnIntoARunFolderIsReplacedWithTheRun) {
  TempDir tmp("runmap");
  const std::string run = tmp / "scb";
  ASSERT_EQ(runCli(quick("--out " + run)).exitCode, 0);
  const auto drawn = runCli("render --data " + dataFile(kScb) + " --run " + run +
                            " --width 300 --height 200 --out " + run + "/map.png");
  ASSERT_EQ(drawn.exitCode, 0) << drawn.output;
  const auto again = runCli(quick("--overwrite --out " + run));
  ASSERT_EQ(again.exitCode, 0) << again.output;
  EXPECT_FALSE(fs::exists(fs::path(run) / "map.png"));
  EXPECT_TRUE(fs::exists(fs::path(run) / "summary.json"));
  EXPECT_TRUE(hiddenEntries(tmp.path()).empty());
}

TEST(CliTrain, OutWithATrailingSlashIsTheFolder) {
  TempDir tmp("slash");
  const auto r = runCli(quick("--out " + tmp / "run/"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(tmp.path() / "run" / "summary.json"));
  EXPECT_TRUE(hiddenEntries(tmp.path()).empty());
  const auto again = runCli(quick("--overwrite --out " + tmp / "./run//"));
  ASSERT_EQ(again.exitCode, 0) << again.output;
  EXPECT_TRUE(hiddenEntries(tmp.path()).empty());
}

TEST(CliSweep, AnInterruptedSweepNamesResumeAndResumeFinishesIt) {
  TempDir tmp("resume");
  writeStudy(tmp / "study.json", "resume", 6, 400, 400);
  const std::string cfg = "sweep --config " + tmp / "study.json" + " --threads 1 --no-plots";
  Background sweep;
  start(sweep, cfg + " --out " + tmp / "study/", tmp / "sweep.log");
  ASSERT_TRUE(waitFor(tmp.path() / "study" / "runs" / "base_lambda_0.5_seed1" / "summary.json"));
  ::kill(sweep.pid, SIGINT);
  const int code = sweep.wait();
  const std::string log = readFile(tmp / "sweep.log");
  if (code == 0) GTEST_SKIP() << "the sweep finished before it was interrupted";
  EXPECT_EQ(code, 130) << log;
  EXPECT_NE(log.find("--resume"), std::string::npos) << log;
  const auto resumed = runCli(cfg + " --quiet --resume --out " + tmp / "study");
  ASSERT_EQ(resumed.exitCode, 0) << resumed.output;
  EXPECT_EQ(count(readFile(tmp / "study/summary.csv"), "\n"), 7u);  // header + 6 runs
  for (const std::string& name : hiddenEntries(tmp.path() / "study" / "runs"))
    ADD_FAILURE() << "left: " << name;
}

// A small file system that fills up; skipped where mounting is not permitted.
class CliFullDisk : public testing::SmallDisk {
 protected:
  CliFullDisk() : SmallDisk("1m", "cli") {}
};

TEST_F(CliFullDisk, TrainAndSweepFailWithOneMessageExitOneAndKeepEarlierResults) {
  ASSERT_EQ(runCli(quick("--out " + d("first"))).exitCode, 0);
  const std::string summary = readFile(d("first/summary.json"));
  const std::string policy = readFile(d("first/policy.nc"));
  writeStudy((dir_ / "study.json").string(), "full", 2, 10, 100);
  for (const std::uintmax_t leave : {0u, 8u << 10, 130u << 10}) {
    SCOPED_TRACE("free bytes " + std::to_string(leave));
    fill(leave);
    const auto train = runCli(quick("--overwrite --out " + d("first")));
    EXPECT_EQ(train.exitCode, 1) << train.output;
    EXPECT_EQ(count(train.output, "No space left on device"), 1u) << train.output;
    EXPECT_NE(train.output.find("oceanrl train: cannot write " + d("first")), std::string::npos)
        << train.output;
    EXPECT_EQ(train.output.find("HDF5"), std::string::npos) << train.output;
    EXPECT_EQ(readFile(d("first/summary.json")), summary);
    EXPECT_EQ(readFile(d("first/policy.nc")), policy);
    const auto sweep = runCli("sweep --config " + d("study.json") + " --quiet --out " + d("study"));
    EXPECT_EQ(sweep.exitCode, 1) << sweep.output;
    EXPECT_EQ(count(sweep.output, "No space left on device"), 1u) << sweep.output;
    EXPECT_EQ(sweep.output.find("HDF5"), std::string::npos) << sweep.output;
    for (const std::string& name : hiddenEntries(dir_)) ADD_FAILURE() << "left: " << name;
    fs::remove(dir_ / "filler");
  }
}

}  // namespace
}  // namespace oceanrl
