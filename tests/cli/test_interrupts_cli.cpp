// SPDX-License-Identifier: GPL-3.0-or-later
// Ctrl-C (SIGINT) and SIGTERM at any moment of a command, as a user sends them: while a big
// file loads, while the mission is planned, while the agent trains, while the folder is
// written. Every command ends with one line ("interrupted; ..."), exit 128 + the signal
// (130, 143), and leaves no .NAME.lock, .NAME.partial-PID or temporary behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "../support/NcFiles.h"
#include "CliRunner.h"

namespace oceanrl {
namespace {

using namespace testing;  // CliRunner.h
namespace fs = std::filesystem;

// The executable started in the background, output to `log`.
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

// Hidden entries anywhere under `dir` but folder markers: .NAME.lock, .NAME.partial-PID,
// .NAME.old-PID, .NAME.tmp-PID-N.
// Waits (up to 20 s) until process `pid` catches `signo` (its handler is installed: the
// command has started), from /proc/PID/status.
bool catches(pid_t pid, int signo) {
  for (int k = 0; k < 2000; ++k) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    bool oceanrl = false;  // not yet the shell that execs it
    while (std::getline(in, line)) {
      if (line.rfind("Name:", 0) == 0) oceanrl = line.find("oceanrl") != std::string::npos;
      if (oceanrl && line.rfind("SigCgt:", 0) == 0) {
        const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
        if (mask & (1ull << (signo - 1))) return true;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name[0] == '.' && name != ".oceanrl-run") out.push_back(it->path().string());
  }
  return out;
}

size_t lines(const std::string& text) {
  size_t n = 0;
  for (const char c : text) n += c == '\n';
  return n;
}

// A mission inside the big field.
const char* kBigMission = " --start -119.5,33.5 --goal -119.3,33.6";

// A field large enough that loading it takes a noticeable time (1500 x 1500 nodes, 3 hours,
// 54 MB), written for a test and removed after it.
class BigFile {
 public:
  BigFile()
      : path_((fs::temp_directory_path() /
               ("oceanrl_interrupts_big_" + std::to_string(::getpid()) + ".nc"))
                  .string()) {
    std::vector<double> lon, lat;
    for (int k = 0; k < 1500; ++k) lon.push_back(-120.0 + k * 0.001);
    for (int k = 0; k < 1500; ++k) lat.push_back(33.0 + k * 0.001);
    writeGrid(path_, lon, lat, {0.0, 1.0, 2.0},
              [](double lo, double la) { return 0.1 * std::sin(40 * lo) * std::cos(40 * la); });
  }
  ~BigFile() {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Sends `signo` to `args` after each delay; each run ends with one line or finishes.
void interruptAtSeveralPoints(const std::string& name, const std::string& args,
                              const std::vector<int>& delaysMs, int signo,
                              const std::string& out = "") {
  TempDir tmp("interrupt_" + name);
  int interrupted = 0;
  for (const int delay : delaysMs) {
    SCOPED_TRACE(name + " after " + std::to_string(delay) + " ms");
    if (!out.empty()) fs::remove_all(tmp.path() / out);
    std::string command = args;
    for (size_t at; (at = command.find("{tmp}")) != std::string::npos;)
      command.replace(at, 5, tmp.path().string());
    Background b;
    start(b, command, tmp / "log.txt");
    ASSERT_TRUE(catches(b.pid, signo));
    std::this_thread::sleep_for(std::chrono::milliseconds(delay));
    ::kill(b.pid, signo);
    const int code = b.wait();
    const std::string log = readFile(tmp / "log.txt");
    if (code == 0) continue;  // it finished first
    ++interrupted;
    EXPECT_EQ(code, 128 + signo) << log;
    // One message for the interrupt, as the last line. A command whose work was already done
    // (its own lines printed, its output written whole) says so in that message.
    const std::string said = "oceanrl " + name.substr(0, name.find('_')) + ": interrupted; ";
    const size_t at = log.find(said);
    ASSERT_NE(at, std::string::npos) << log;
    EXPECT_EQ(log.find(said, at + 1), std::string::npos) << log;
    EXPECT_TRUE(at == 0 || log[at - 1] == '\n') << log;
    EXPECT_EQ(lines(log.substr(at)), 1u) << log;
    if (at > 0) EXPECT_NE(log.find("written whole before it"), std::string::npos) << log;
    for (const std::string& e : leftovers(tmp.path())) ADD_FAILURE() << "left: " << e;
    if (!out.empty() && log.find("nothing written") != std::string::npos) {
      EXPECT_FALSE(fs::exists(tmp.path() / out)) << log;
    }
  }
  EXPECT_GT(interrupted, 0) << name << " always finished before the signal";
}

TEST(CliInterrupts, TrainEndsCleanlyWhileLoadingTrainingAndWriting) {
  const BigFile big;
  const std::string& data = big.path();
  // A run of a few seconds: the signal falls into loading, training and writing.
  for (const int signo : {SIGINT, SIGTERM})
    interruptAtSeveralPoints("train",
                             "train --data " + data + kBigMission +
                                 " --episodes 300 --max-steps 300 --quiet --out {tmp}/run",
                             {20, 150, 400, 800, 1500, 2500, 4000}, signo, "run");
}

TEST(CliInterrupts, TrainSeedsOptimalAndEvaluateEndCleanly) {
  const BigFile big;
  const std::string& data = big.path();
  TempDir policy("interrupt_policy");
  ASSERT_EQ(runCli(quick("--out " + policy / "run")).exitCode, 0);
  for (const int signo : {SIGINT, SIGTERM}) {
    interruptAtSeveralPoints("train_seeds",
                             "train --data " + data + kBigMission +
                                 " --episodes 200 --max-steps 300 --seeds 1-3 --quiet --out "
                                 "{tmp}/seeds",
                             {20, 300, 900, 2000}, signo, "seeds");
    interruptAtSeveralPoints("optimal", "optimal --data " + data + kBigMission + " --out {tmp}/o",
                             {20, 200, 600}, signo, "o");
    interruptAtSeveralPoints("evaluate",
                             "evaluate --policy " + policy / "run/policy.nc" + " --data " +
                                 dataFile(kScb) + " --all-hours --quiet --out {tmp}/eval",
                             {5, 30, 80, 200}, signo, "eval");
  }
}

TEST(CliInterrupts, SweepEndsCleanlyAndKeepsFinishedRuns) {
  TempDir tmp("interrupt_sweep_study");
  const std::string study = tmp / "study.json";
  std::ofstream(study)
      << R"({"seeds": 3, "base": {"data": {"path": ")" << dataFile(kScb)
      << R"("}, "learner": {"episodes": 200}, "environment": {"max_steps": 300}}})";
  for (const int signo : {SIGINT, SIGTERM})
    interruptAtSeveralPoints("sweep",
                             "sweep --config " + study +
                                 " --threads 2 --no-plots --quiet --out "
                                 "{tmp}/study",
                             {20, 200, 600, 1200}, signo, "study");
}

}  // namespace
}  // namespace oceanrl
