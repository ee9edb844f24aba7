// SPDX-License-Identifier: GPL-3.0-or-later
// Nothing a user owns is ever lost: output folders replace only what oceanrl wrote, one
// writer at a time, leftovers of killed runs are cleaned, every file is written whole or not
// at all, a full disk is one message, and HDF5 never prints to the terminal.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "../support/SmallDisk.h"
#include "CoreTestSupport.h"
#include "experiments/SweepRunner.h"
#include "io/AtomicFile.h"
#include "io/PolicyFile.h"
#include "io/RunFolder.h"
#include "ocean/OceanReader.h"
#include "run/TrainingRun.h"
#include "sim/Environment.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;

const std::string& kScb = testing::kScbPath;

using testing::readText;
using testing::Scratch;

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// The message of the SettingsError `f` throws, or "" if it throws none.
template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const SettingsError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> hiddenEntries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!name.empty() && name[0] == '.') out.push_back(name);
  }
  return out;
}

void writeRun(const fs::path& target, bool overwrite, const std::string& content) {
  OutputFolder out(target, overwrite);
  writeTextFile(out.file("summary.json"), content);
  fs::create_directories(out.file("plots"));
  writeTextFile(out.file("plots/steps.csv"), content);
  out.commit();
}

// A PID that belonged to a process which has exited and been reaped.
pid_t deadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

std::shared_ptr<const FlowField> scbField() { return testing::scbSurface(); }
RunSettings smallRun() { return testing::shortRun(20, 200); }

TEST(OverwriteSafety, AFolderOceanrlDidNotWriteIsRefusedAndKeptWhole) {
  Scratch tmp("foreign");
  const fs::path mine = tmp / "mine";
  fs::create_directories(mine / "sub");
  writeText(mine / "notes.txt", "my notes");
  writeText(mine / "sub" / "scb.nc", "my data");
  const std::string message = errorOf([&] { OutputFolder out(mine, true); });
  EXPECT_NE(message.find(mine.string()), std::string::npos) << message;
  EXPECT_NE(message.find("not written by oceanrl"), std::string::npos) << message;
  EXPECT_EQ(readText(mine / "notes.txt"), "my notes");
  EXPECT_EQ(readText(mine / "sub" / "scb.nc"), "my data");
  EXPECT_TRUE(hiddenEntries(tmp.path()).empty());  // no staging folder, no lock left
}

TEST(OverwriteSafety, ARunFolderHoldingAUserFileIsRefusedAndTheFileKept) {
  Scratch tmp("userfile");
  const fs::path run = tmp / "run";
  writeRun(run, false, "first");
  writeText(run / "plots" / "my_figure.svg", "mine");
  const std::string message = errorOf([&] { writeRun(run, true, "second"); });
  EXPECT_NE(message.find("plots/my_figure.svg"), std::string::npos) << message;
  EXPECT_NE(message.find("oceanrl did not write"), std::string::npos) << message;
  EXPECT_EQ(readText(run / "summary.json"), "first");
  EXPECT_EQ(readText(run / "plots" / "my_figure.svg"), "mine");
}

TEST(OverwriteSafety, ItsOwnRunFolderIsReplacedWithoutLeftovers) {
  Scratch tmp("own");
  const fs::path run = tmp / "run";
  writeRun(run, false, "first");
  EXPECT_NE(errorOf([&] { writeRun(run, false, "second"); }).find("--overwrite"),
            std::string::npos);
  writeRun(run, true, "second");
  EXPECT_EQ(readText(run / "summary.json"), "second");
  EXPECT_EQ(readText(run / "plots" / "steps.csv"), "second");
  EXPECT_TRUE(fs::exists(run / kFolderMarker));
  EXPECT_TRUE(hiddenEntries(tmp.path()).empty());
}

TEST(OverwriteSafety, AStudyFolderIsNotReplacedAsARun) {
  Scratch tmp("study");
  const SweepPlan plan =
      SweepPlan::fromJson({{"name", "tiny"},
                           {"seeds", 1},
                           {"base", {{"data", {{"path", kScb}}}, {"learner", {{"episodes", 5}}}}},
                           {"parameters", {{{"name", "epsilon"}, {"values", {0.1}}}}}});
  prepareSweepFolder(tmp / "study", plan);
  const std::string message = errorOf([&] { OutputFolder out(tmp / "study", true); });
  EXPECT_NE(message.find("study folder"), std::string::npos) << message;
  EXPECT_TRUE(fs::exists(tmp / "study" / "sweep.json"));
  // A study never goes into a folder of the user's files either.
  fs::create_directories(tmp / "home");
  writeText(tmp / "home" / "notes.txt", "mine");
  const std::string intoHome = errorOf([&] { prepareSweepFolder(tmp / "home", plan); });
  EXPECT_NE(intoHome.find("not an oceanrl study folder"), std::string::npos) << intoHome;
  EXPECT_FALSE(fs::exists(tmp / "home" / "runs"));
  EXPECT_FALSE(fs::exists(tmp / "home" / "sweep.json"));
}

TEST(FolderClaim, ASecondWriterIsRefusedAtOnceNamingThePid) {
  Scratch tmp("claim");
  const fs::path run = tmp / "run";
  {
    OutputFolder first(run, false);
    const std::string message = errorOf([&] { OutputFolder second(run, true); });
    EXPECT_NE(message.find(run.string() + " is being written by another oceanrl run (pid " +
                           std::to_string(::getpid()) + ")"),
              std::string::npos)
        << message;
    writeTextFile(first.file("summary.json"), "first");
    first.commit();
  }
  EXPECT_EQ(readText(run / "summary.json"), "first");
  writeRun(run, true, "again");  // the claim is gone with its owner
  EXPECT_TRUE(hiddenEntries(tmp.path()).empty());
}

TEST(FolderClaim, TrailingSlashAndDotSegmentsNameTheSameFolder) {
  Scratch tmp("slash");
  OutputFolder first(tmp.path() / "run" / "", false);
  EXPECT_EQ(first.target(), tmp.path() / "run");
  EXPECT_NE(
      errorOf([&] { OutputFolder second(tmp.path() / "." / "run", false); }).find("being written"),
      std::string::npos);
  writeTextFile(first.file("a.txt"), "x");
  first.commit();
  EXPECT_EQ(readText(tmp / "run" / "a.txt"), "x");
}

TEST(Leftovers, PartialFolderOfAKilledRunIsRemovedByTheNextRun) {
  Scratch tmp("killed");
  const fs::path run = tmp / "run";
  const pid_t child = ::fork();
  if (child == 0) {
    OutputFolder out(run, false);
    writeTextFile(out.file("episodes.csv"), "half");
    ::kill(::getpid(), SIGKILL);  // no destructor runs: as `kill -9` during a run
    ::_exit(1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const fs::path partial = tmp / (".run.partial-" + std::to_string(child));
  ASSERT_TRUE(fs::exists(partial / "episodes.csv"));
  writeRun(run, false, "fresh");
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_EQ(readText(run / "summary.json"), "fresh");
  EXPECT_TRUE(hiddenEntries(tmp.path()).empty());
}

TEST(Leftovers, OldFolderOfARunKilledWhileReplacingIsPutBack) {
  Scratch tmp("oldback");
  const fs::path run = tmp / "run";
  writeRun(run, false, "previous");
  // Killed between moving the old results aside and moving the new ones in.
  const fs::path old = tmp / (".run.old-" + std::to_string(deadPid()));
  fs::rename(run, old);
  const std::string message = errorOf([&] { OutputFolder out(run, false); });
  EXPECT_NE(message.find("already holds files"), std::string::npos) << message;
  EXPECT_EQ(readText(run / "summary.json"), "previous");
  EXPECT_FALSE(fs::exists(old));
  // Killed after the new results were in place: the old copy goes.
  writeRun(tmp / "other", false, "older");
  const fs::path stale = tmp / (".run.old-" + std::to_string(deadPid()));
  fs::rename(tmp / "other", stale);
  writeRun(run, true, "newest");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_EQ(readText(run / "summary.json"), "newest");
}

TEST(Leftovers, FoldersOfLiveProcessesAndUnmarkedFoldersAreLeftAlone) {
  Scratch tmp("alive");
  const fs::path live = tmp / ".run.partial-1";  // pid 1 is always alive
  fs::create_directories(live);
  writeText(live / kFolderMarker, R"({"kind": "partial"})");
  const fs::path unmarked = tmp / (".run.old-" + std::to_string(deadPid()));
  fs::create_directories(unmarked);
  writeText(unmarked / "notes.txt", "not oceanrl's");
  writeRun(tmp / "run", false, "x");
  EXPECT_TRUE(fs::exists(live / kFolderMarker));
  EXPECT_EQ(readText(unmarked / "notes.txt"), "not oceanrl's");
}

TEST(AtomicFile, AFailedWriteKeepsThePreviousFileAndLeavesNoTemporary) {
  Scratch tmp("atomic");
  const fs::path file = tmp / "table.csv";
  writeTextFile(file, "previous\n");
  EXPECT_THROW(writeFileAtomically(file,
                                   [](const fs::path& t) {
                                     std::ofstream(t) << "half";
                                     throw SettingsError("the writer failed");
                                     return true;
                                   }),
               SettingsError);
  const std::string message = errorOf([&] {
    writeFileAtomically(file, [](const fs::path& t) {
      std::ofstream(t) << "half";
      return false;  // a library that only says "failed"
    });
  });
  EXPECT_EQ(message.rfind("cannot write " + file.string() + ": ", 0), 0u) << message;
  EXPECT_EQ(readText(file), "previous\n");
  EXPECT_EQ(fs::directory_iterator(tmp.path())->path().filename(), "table.csv");
  EXPECT_EQ(std::distance(fs::directory_iterator(tmp.path()), fs::directory_iterator()), 1);
  writeTextFile(file, "next\n");
  EXPECT_EQ(readText(file), "next\n");
}

TEST(AtomicFile, TemporaryOfADeadProcessIsRemovedOnTheNextWrite) {
  Scratch tmp("stale");
  const fs::path stale = tmp / (".policy.nc.tmp-" + std::to_string(deadPid()) + "-1");
  const fs::path live = tmp / ".policy.nc.tmp-1-1";
  writeText(stale, "half a policy");
  writeText(live, "someone else's");
  writeTextFile(tmp / "policy.nc", "x");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
}

TEST(AtomicFile, MessagesNameTheFileWhereItWillAppear) {
  Scratch tmp("alias");
  OutputFolder out(tmp / "run", false);
  EXPECT_EQ(displayPath(out.file("policy.nc")), (tmp / "run" / "policy.nc").string());
}

TEST(PolicyFile, ASaveThatFailsKeepsThePreviousPolicy) {
  Scratch tmp("policykeep");
  Trainer trainer(scbField(), smallRun());
  trainer.run();
  const fs::path file = tmp / "policy.nc";
  writePolicyFile(file, trainer, "first");
  const std::string before = readText(file);
  // A folder in the way of the rename: the save fails after the whole file was written.
  const fs::path blocked = tmp / "blocked.nc";
  fs::create_directories(blocked / "x");
  const std::string message = errorOf([&] { writePolicyFile(blocked, trainer, "second"); });
  EXPECT_NE(message.find("cannot write " + blocked.string()), std::string::npos) << message;
  EXPECT_TRUE(fs::exists(blocked / "x"));
  // The same save elsewhere: the previous file is replaced whole, never in place.
  trainer.run();
  writePolicyFile(file, trainer, "second");
  EXPECT_NE(readText(file), before);
  EXPECT_EQ(readPolicyFile(file.string()).weights, trainer.learner().weights());
  EXPECT_EQ(hiddenEntries(tmp.path()).size(), 0u);
}

// HDF5's error stack is per thread; before the fix, errors in a worker thread were dumped.
TEST(Hdf5Diagnostics, NoHdf5DiagFromWorkerThreads) {
  Scratch tmp("hdf5");
  Trainer trainer(scbField(), smallRun());
  trainer.run();
  writePolicyFile(tmp / "good.nc", trainer, "test");
  const std::string bytes = readText(tmp / "good.nc");
  writeText(tmp / "cut.nc", bytes.substr(0, bytes.size() / 3));  // HDF5 signature, cut short
  ::testing::internal::CaptureStderr();
  std::string writeError, readError;
  std::thread worker([&] {
    writeError = errorOf(
        [&] { writePolicyFile(fs::path("/nonexistent-folder/sub/policy.nc"), trainer, "test"); });
    try {
      readPolicyFile((tmp / "cut.nc").string());
    } catch (const DataError& e) {
      readError = e.what();
    }
  });
  worker.join();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(writeError.find("/nonexistent-folder/sub/policy.nc"), std::string::npos) << writeError;
  EXPECT_NE(readError.find("cut.nc"), std::string::npos) << readError;
  EXPECT_EQ(err.find("HDF5-DIAG"), std::string::npos) << err;
  EXPECT_TRUE(err.empty()) << err;
}

// A small file system that fills up; skipped where mounting is not permitted.
class FullDisk : public testing::SmallDisk {
 protected:
  FullDisk() : SmallDisk("400k", "test") {}
};

TEST_F(FullDisk, RunFolderAndPolicyWritesFailWithOneMessageAndKeepEarlierResults) {
  TrainingRun run(scbField(), smallRun());
  run.train();
  {
    OutputFolder out(dir_ / "first", false);
    run.writeRunFolder(out);
    out.commit();
  }
  const std::string summary = readText(dir_ / "first" / "summary.json");
  const std::string policy = readText(dir_ / "first" / "policy.nc");
  // The disk fills up at different files of the folder: the marker, a table, the policy.
  std::string message;
  for (const std::uintmax_t leave : {0u, 16u << 10, 64u << 10, 96u << 10}) {
    SCOPED_TRACE("free bytes " + std::to_string(leave));
    fill(leave);
    message = errorOf([&] {
      OutputFolder out(dir_ / "first", true);
      run.writeRunFolder(out);
      out.commit();
    });
    EXPECT_NE(message.find(": No space left on device"), std::string::npos) << message;
    EXPECT_EQ(message.rfind("cannot write " + (dir_ / "first").string() + "/", 0), 0u) << message;
    EXPECT_EQ(message.find(".partial"), std::string::npos) << message;
    EXPECT_EQ(readText(dir_ / "first" / "summary.json"), summary);
    EXPECT_EQ(readText(dir_ / "first" / "policy.nc"), policy);
    for (const std::string& name : hiddenEntries(dir_)) ADD_FAILURE() << "left behind: " << name;
    fs::remove(dir_ / "filler");
  }
  fill(0);
  message = errorOf([&] { writePolicyFile(dir_ / "first" / "policy.nc", run.trainer(), "x"); });
  EXPECT_EQ(message, "cannot write " + (dir_ / "first" / "policy.nc").string() +
                         ": No space left on device");
  EXPECT_EQ(readText(dir_ / "first" / "policy.nc"), policy);
}

}  // namespace
}  // namespace oceanrl
