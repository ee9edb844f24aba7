// SPDX-License-Identifier: GPL-3.0-or-later
// Hostile folders and files as a user meets them, with the real executable: a crafted
// leftover never deletes outside its folder, devices and FIFOs are refused at once, output
// folders are never the current folder, a study never goes into a run folder, headless
// drawing prints no Qt noise, a thread that cannot start is one message, and Ctrl-C or
// SIGTERM at any moment ends every command with one line and no leftovers.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "CliRunner.h"

namespace oceanrl {
namespace {

using namespace testing;  // CliRunner.h
namespace fs = std::filesystem;

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The hidden entries of `dir` (leftovers: .NAME.lock, .NAME.partial-PID, temporaries).
std::vector<std::string> hiddenEntries(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string()[0] == '.') out.push_back(e.path().filename().string());
  return out;
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(CliHostileLeftovers, ACraftedOldFolderWithALinkDeletesNothingOutside) {
  if (::kill(999999, 0) == 0) GTEST_SKIP() << "a process 999999 is running";
  TempDir tmp("recipe");
  for (const bool targetExists : {true, false}) {
    SCOPED_TRACE(targetExists ? "mk6 exists" : "no mk6");
    fs::remove_all(tmp.path() / "victimdir");
    fs::remove_all(tmp.path() / "mk6");
    const std::string setup =
        "cd " + tmp.path().string() +
        " && mkdir victimdir && echo data > victimdir/victim.txt && mkdir .mk6.old-999999 && "
        "ln -s ../victimdir .mk6.old-999999/sub && "
        "echo '{\"kind\":\"run\",\"files\":[\"sub/victim.txt\"]}' > .mk6.old-999999/.oceanrl-run" +
        std::string(targetExists ? " && mkdir mk6 && echo x > mk6/notes.txt" : "");
    ASSERT_EQ(runShell(setup).exitCode, 0);
    const auto r = runShell("cd " + tmp.path().string() + " && " +
                            oceanrlCommand(quick("--out mk6")) + " 2>&1");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("already holds files"), std::string::npos) << r.output;
    EXPECT_EQ(readFile(tmp / "victimdir/victim.txt"), "data\n");
    fs::remove_all(tmp.path() / ".mk6.old-999999");
  }
}

TEST(CliNonRegular, DevicesAndFifosAreRefusedAtOnceNamingTheFile) {
  TempDir tmp("fifo");
  const std::string fifo = tmp / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A study folder whose sweep.json is a FIFO, for merge.
  fs::create_directory(tmp.path() / "study");
  ASSERT_EQ(::mkfifo((tmp.path() / "study" / "sweep.json").c_str(), 0600), 0);
  // A run folder whose config.json is a FIFO, for render --run.
  fs::create_directory(tmp.path() / "run");
  ASSERT_EQ(::mkfifo((tmp.path() / "run" / "config.json").c_str(), 0600), 0);
  struct Case {
    std::string args, named;
  };
  const std::vector<Case> cases{
      {quick("--config /dev/zero --out " + tmp / "a"),
       "/dev/zero: not a regular file (a character device)"},
      {quick("--config " + fifo + " --out " + tmp / "a"), fifo + ": not a regular file (a FIFO)"},
      {"train --data " + fifo + " --episodes 5 --quiet --out " + tmp / "a",
       fifo + ": not a regular file (a FIFO)"},
      {"info " + fifo, fifo + ": not a regular file (a FIFO)"},
      {"info /dev/zero", "/dev/zero: not a regular file (a character device)"},
      {"optimal --data " + fifo + " --out " + tmp / "o", fifo + ": not a regular file (a FIFO)"},
      {"evaluate --policy " + fifo + " --out " + tmp / "e", fifo + ": not a regular file (a FIFO)"},
      {quick("--init-policy " + fifo + " --out " + tmp / "a"),
       fifo + ": not a regular file (a FIFO)"},
      {"train --data " + dataFile("roms_wcofs_ncal_offshore_his_20220728.nc") + " --grid " + fifo +
           " --episodes 5 --quiet --out " + tmp / "a",
       fifo + ": not a regular file (a FIFO)"},
      {"sweep --config " + fifo + " --out " + tmp / "s", fifo + ": not a regular file (a FIFO)"},
      {"bench --config /dev/zero", "/dev/zero: not a regular file (a character device)"},
      {"merge " + tmp / "study", "sweep.json: not a regular file (a FIFO)"},
      {"render --run " + tmp / "run" + " --out " + tmp / "m.png",
       "config.json: not a regular file"},
  };
  for (const Case& c : cases) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = runShell("timeout 30 " + oceanrlCommand(c.args) + " 2>&1");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.exitCode, 1) << c.args << "\n" << r.output;
    EXPECT_LT(seconds, 10.0) << c.args;
    EXPECT_NE(r.output.find(c.named), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(count(r.output, "\n"), 1u) << c.args << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(tmp.path() / "a"));
}

TEST(CliOutputPlaces, TheCurrentFolderAndItsAncestorsAreNeverAnOutputFolder) {
  TempDir tmp("places");
  ASSERT_EQ(runCli(quick("--out " + tmp / "run")).exitCode, 0);
  const std::string summary = readFile(tmp / "run/summary.json");
  fs::create_directories(tmp.path() / "home" / "me");
  for (const std::string out : {".", "./", "..", "/", "../run", "$HOME", "$HOME/.."}) {
    for (const std::string& command : {quick("--overwrite --out " + out),
                                       "sweep --preset fig7 --episodes 5 --seeds 1 "
                                       "--no-plots --overwrite --out " +
                                           out}) {
      const auto r = runShell("cd " + tmp / "run" + " && export HOME=" + tmp / "home/me" + " && " +
                              oceanrlCommand(command) + " 2>&1");
      EXPECT_EQ(r.exitCode, 1) << command << "\n" << r.output;
      EXPECT_EQ(count(r.output, "\n"), 1u) << command << "\n" << r.output;
    }
  }
  EXPECT_EQ(readFile(tmp / "run/summary.json"), summary);
  EXPECT_TRUE(hiddenEntries(tmp.path()).empty());
  const auto r =
      runShell("cd " + tmp / "run" + " && " + oceanrlCommand(quick("--out .")) + " 2>&1");
  EXPECT_NE(r.output.find("--out . is the current folder"), std::string::npos) << r.output;
}

TEST(CliOutputPlaces, AStudyIsNeverWrittenIntoARunFolderNorNamedOutsideRuns) {
  TempDir tmp("study_places");
  ASSERT_EQ(runCli(quick("--out " + tmp / "run")).exitCode, 0);
  const std::string study = tmp / "study.json";
  writeText(study, R"({"seeds": 1, "base": {"data": {"path": ")" + dataFile(kScb) +
                       R"("}, "learner": {"episodes": 5}, "environment": {"max_steps": 50}}})");
  for (const char* flags : {"", " --overwrite", " --resume"}) {
    const auto r =
        runCli("sweep --config " + study + " --no-plots --quiet --out " + tmp / "run" + flags);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("is an oceanrl run folder, not a study folder"), std::string::npos)
        << r.output;
  }
  EXPECT_FALSE(fs::exists(tmp.path() / "run" / "sweep.json"));
  EXPECT_FALSE(fs::exists(tmp.path() / "run" / "runs"));
  // A label that is a path would name a hidden run folder above runs/.
  const std::string labelled = tmp / "label.json";
  writeText(labelled, R"({"seeds": 1, "conditions": [{"label": "../../x"}], "base": {"data":
    {"path": ")" + dataFile(kScb) +
                          R"("}, "learner": {"episodes": 5}}})");
  const auto r = runCli("sweep --config " + labelled + " --no-plots --quiet --out " + tmp / "s");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("condition label '../../x' is not a plain name"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "s"));
}

TEST(CliHeadless, RenderAndSweepPrintNoRuntimeFolderNoise) {
  TempDir tmp("xdg");
  const std::string study = tmp / "study.json";
  writeText(study, R"({"seeds": 1, "base": {"data": {"path": ")" + dataFile(kScb) +
                       R"("}, "learner": {"episodes": 5}, "environment": {"max_steps": 50}}})");
  for (const std::string& command :
       {"render --out " + tmp / "m.png", "render --out " + tmp / "m.pdf --width 400 --height 300",
        "sweep --config " + study + " --quiet --out " + tmp / "s",
        quick("--plots --out " + tmp / "r")}) {
    const auto r = runShell("env -u XDG_RUNTIME_DIR -u DISPLAY -u WAYLAND_DISPLAY " +
                            oceanrlCommand(command) + " 2>&1 >/dev/null");
    EXPECT_EQ(r.output.find("XDG_RUNTIME_DIR"), std::string::npos) << command << "\n" << r.output;
    EXPECT_EQ(r.output.find("QStandardPaths"), std::string::npos) << command << "\n" << r.output;
    EXPECT_EQ(r.exitCode, 0) << command << "\n" << r.output;
  }
  EXPECT_TRUE(fs::exists(tmp.path() / "m.png"));
  EXPECT_TRUE(fs::exists(tmp.path() / "s" / "plots" / "sweep.png"));
}

}  // namespace
}  // namespace oceanrl

namespace oceanrl {
namespace {

using namespace testing;  // CliRunner.h
namespace fs = std::filesystem;

// Under `ulimit -v` with 1 GiB thread stacks, each limit below lets a different number of
// threads start (none, some, all): every command ends with 0, or 1 and one message, and
// leaves nothing behind; never "terminate called" (a thread object destroyed unjoined).
TEST(CliThreads, AThreadThatCannotStartIsOneMessageAndNoLeftovers) {
  const std::string limits = "ulimit -s 1048576 && ulimit -v ";
  if (runShell(limits + "1400000 && " + oceanrlCommand("--version")).exitCode != 0)
    GTEST_SKIP() << "the executable does not start under ulimit -v (a sanitizer build)";
  TempDir tmp("threads");
  const std::string study = tmp / "study.json";
  writeText(study, R"({"seeds": 4, "base": {"data": {"path": ")" + dataFile(kScb) +
                       R"("}, "learner": {"episodes": 30}, "environment": {"max_steps": 200}}})");
  int refused = 0;
  for (const int megabytes : {1400, 1900, 2400, 2900, 3400, 4400, 6400}) {
    for (const std::string& command :
         {quick("--out " + tmp / "t"), quick("--seeds 1-4 --out " + tmp / "s"),
          "sweep --config " + study + " --threads 4 --no-plots --quiet --out " + tmp / "w"}) {
      SCOPED_TRACE(std::to_string(megabytes) + " MB: " + command);
      fs::remove_all(tmp.path() / "t");
      fs::remove_all(tmp.path() / "s");
      fs::remove_all(tmp.path() / "w");
      const auto r = runShell("bash -c '" + limits + std::to_string(megabytes * 1000) + " && " +
                              oceanrlCommand(command) + "' 2>&1");
      EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
      EXPECT_TRUE(r.exitCode == 0 || r.exitCode == 1) << r.exitCode << "\n" << r.output;
      if (r.exitCode == 1) {
        ++refused;
        EXPECT_EQ(count(r.output, "\n"), 1u) << r.output;
        EXPECT_TRUE(r.output.find("cannot start a thread: ") != std::string::npos ||
                    r.output.find("out of memory") != std::string::npos)
            << r.output;
      }
      EXPECT_TRUE(hiddenEntries(tmp.path()).empty());
      if (fs::exists(tmp.path() / "w" / "runs")) {
        EXPECT_TRUE(hiddenEntries(tmp.path() / "w" / "runs").empty());
      }
    }
  }
  EXPECT_GT(refused, 0) << "no limit was tight enough to refuse a thread";
}

}  // namespace
}  // namespace oceanrl
