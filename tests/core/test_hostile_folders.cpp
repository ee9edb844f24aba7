// SPDX-License-Identifier: GPL-3.0-or-later
// Crafted leftovers and markers never reach outside their folder: the clean-up of killed
// runs walks every listed path from the folder's descriptor without following a link, and
// only in a real folder of this user with oceanrl's marker. Non-regular input files are
// refused by name without blocking. Output folders are never the current folder or above.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>

#include "CoreTestSupport.h"
#include "experiments/Study.h"
#include "experiments/Sweep.h"
#include "io/AtomicFile.h"
#include "io/ConfigJson.h"
#include "io/InputFile.h"
#include "io/RunFolder.h"
#include "io/Sha256.h"
#include "ocean/NcVariable.h"
#include "sim/Environment.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;

using testing::readText;
using testing::Scratch;

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// A PID no process has: a child that has exited and been reaped.
pid_t deadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

// Runs `f` in a child process; true if it returned within `seconds` (a blocked read fails
// the test instead of hanging it). The child's exit code is 0 if `f` returned true.
bool finishesWithin(double seconds, const std::function<bool()>& f, bool* ok = nullptr) {
  const pid_t child = ::fork();
  if (child == 0) {
    bool result = false;
    try {
      result = f();
    } catch (...) {
    }
    ::_exit(result ? 0 : 1);
  }
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (std::chrono::steady_clock::now() < end) {
    if (::waitpid(child, &status, WNOHANG) == child) {
      if (ok) *ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      return true;
    }
    ::usleep(10000);
  }
  ::kill(child, SIGKILL);
  ::waitpid(child, &status, 0);
  return false;
}

// The leftover of a run replaced by a killed process: `.NAME.old-PID` with a run marker
// listing `files`.
fs::path craftOld(const fs::path& parent, const std::string& name, pid_t pid,
                  const std::vector<std::string>& files) {
  const fs::path old = parent / ("." + name + ".old-" + std::to_string(pid));
  fs::create_directory(old);
  nlohmann::json list = nlohmann::json::array();
  for (const auto& f : files) list.push_back(f);
  writeText(old / kFolderMarker, nlohmann::json{{"kind", "run"}, {"files", list}}.dump());
  return old;
}

void writeRun(const fs::path& target, bool overwrite) {
  OutputFolder out(target, overwrite);
  writeTextFile(out.file("summary.json"), "{}");
  out.commit();
}

TEST(HostileLeftovers, ALinkInTheMiddleOfAListedPathDeletesNothingOutside) {
  // mkdir .mk6.old-PID; ln -s ../victimdir .mk6.old-PID/sub; a marker listing
  // sub/victim.txt; then an ordinary run into mk6 (which holds files: refused).
  Scratch tmp("hostile_mid_link");
  fs::create_directory(tmp / "victimdir");
  writeText(tmp / "victimdir" / "victim.txt", "the user's");
  fs::create_directory(tmp / "mk6");
  writeText(tmp / "mk6" / "notes.txt", "x");
  const fs::path old = craftOld(tmp.path(), "mk6", deadPid(), {"sub/victim.txt"});
  fs::create_directory_symlink("../victimdir", old / "sub");
  EXPECT_NE(errorOf([&] { OutputFolder out(tmp / "mk6", false); }).find("already holds files"),
            std::string::npos);
  EXPECT_EQ(readText(tmp / "victimdir" / "victim.txt"), "the user's");
  EXPECT_TRUE(fs::is_symlink(old / "sub"));  // not listed: left alone
  // Without mk6, a crafted old folder is put back whole (a link is never followed).
  fs::remove_all(tmp / "mk6");
  const fs::path again = craftOld(tmp.path(), "mk6", deadPid(), {"sub/victim.txt"});
  fs::create_directory_symlink("../victimdir", again / "sub");
  EXPECT_NE(errorOf([&] { OutputFolder out(tmp / "mk6", false); }).find("already holds files"),
            std::string::npos);
  EXPECT_EQ(readText(tmp / "victimdir" / "victim.txt"), "the user's");
  EXPECT_TRUE(fs::is_symlink(tmp / "mk6" / "sub"));
}

TEST(HostileLeftovers, ParentAndAbsolutePathsInAMarkerAreNeverRemoved) {
  Scratch tmp("hostile_paths");
  writeText(tmp / "outside.txt", "keep");
  fs::create_directory(tmp / "elsewhere");
  writeText(tmp / "elsewhere" / "abs.txt", "keep");
  fs::create_directory(tmp / "run");
  writeText(tmp / "run" / "user.txt", "x");
  const fs::path old =
      craftOld(tmp.path(), "run", deadPid(),
               {"../outside.txt", "sub/../../outside.txt", (tmp / "elsewhere" / "abs.txt").string(),
                "./../outside.txt", std::string("a\0/../../outside.txt", 20), "mine.txt"});
  writeText(old / "mine.txt", "oceanrl's");
  EXPECT_FALSE(errorOf([&] { OutputFolder out(tmp / "run", false); }).empty());
  EXPECT_EQ(readText(tmp / "outside.txt"), "keep");
  EXPECT_EQ(readText(tmp / "elsewhere" / "abs.txt"), "keep");
  EXPECT_FALSE(fs::exists(old));  // its own file went, and the folder with it
}

TEST(HostileLeftovers, LinksInsideARunFolderLoseOnlyTheLinks) {
  Scratch tmp("hostile_links");
  writeText(tmp / "target.txt", "keep");
  fs::create_directory(tmp / "dir");
  writeText(tmp / "dir" / "inner.txt", "keep");
  writeText(tmp / "hard.txt", "keep hard");
  fs::create_directory(tmp / "run");
  writeText(tmp / "run" / "user.txt", "x");
  const fs::path old = craftOld(tmp.path(), "run", deadPid(),
                                {"file-link", "dir-link/inner.txt", "dir-link", "hard-link"});
  fs::create_symlink(tmp / "target.txt", old / "file-link");
  fs::create_directory_symlink(tmp / "dir", old / "dir-link");
  fs::create_hard_link(tmp / "hard.txt", old / "hard-link");
  EXPECT_FALSE(errorOf([&] { OutputFolder out(tmp / "run", false); }).empty());
  EXPECT_EQ(readText(tmp / "target.txt"), "keep");
  EXPECT_EQ(readText(tmp / "dir" / "inner.txt"), "keep");
  EXPECT_EQ(readText(tmp / "hard.txt"), "keep hard");
  EXPECT_EQ(fs::hard_link_count(tmp / "hard.txt"), 1u);  // the listed name was unlinked
  EXPECT_FALSE(fs::exists(fs::symlink_status(old)));
}

TEST(HostileLeftovers, OverwritingARunWhoseFilesBecameLinksKeepsWhatTheyPointTo) {
  Scratch tmp("hostile_overwrite");
  writeRun(tmp / "run", false);
  writeText(tmp / "precious.txt", "keep");
  fs::create_hard_link(tmp / "precious.txt", tmp / "hard.txt");
  // The listed summary.json is now a link to a user's file.
  fs::remove(tmp / "run" / "summary.json");
  fs::create_symlink(tmp / "precious.txt", tmp / "run" / "summary.json");
  writeRun(tmp / "run", true);
  EXPECT_EQ(readText(tmp / "precious.txt"), "keep");
  EXPECT_EQ(readText(tmp / "run" / "summary.json"), "{}");
  EXPECT_FALSE(fs::is_symlink(tmp / "run" / "summary.json"));
  // A listed file that is a hard link of the user's file: replacing the run unlinks the
  // name and never writes through it.
  fs::remove(tmp / "run" / "summary.json");
  fs::create_hard_link(tmp / "hard.txt", tmp / "run" / "summary.json");
  writeRun(tmp / "run", true);
  EXPECT_EQ(readText(tmp / "precious.txt"), "keep");
  EXPECT_EQ(readText(tmp / "hard.txt"), "keep");
}

TEST(HostileLeftovers, LeftoversOfALivingProcessAreNotTouched) {
  Scratch tmp("hostile_alive");
  const pid_t child = ::fork();
  if (child == 0) {
    ::pause();
    ::_exit(0);
  }
  const fs::path old = craftOld(tmp.path(), "run", child, {"mine.txt"});
  writeText(old / "mine.txt", "theirs");
  const fs::path partial = tmp / (".run.partial-" + std::to_string(child));
  fs::create_directory(partial);
  writeText(partial / kFolderMarker, R"({"kind":"partial"})");
  writeRun(tmp / "run", false);
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_EQ(readText(old / "mine.txt"), "theirs");
  EXPECT_TRUE(fs::exists(partial / kFolderMarker));
}

TEST(HostileLeftovers, APartialFolderOfADeadProcessLosesItsLinksNeverTheirTargets) {
  Scratch tmp("hostile_partial");
  fs::create_directory(tmp / "victimdir");
  writeText(tmp / "victimdir" / "victim.txt", "keep");
  writeText(tmp / "file.txt", "keep");
  const fs::path partial = tmp / (".run.partial-" + std::to_string(deadPid()));
  fs::create_directories(partial / "deep");
  writeText(partial / kFolderMarker, R"({"kind":"partial"})");
  fs::create_directory_symlink("../victimdir", partial / "sub");
  fs::create_directory_symlink("../../victimdir", partial / "deep" / "sub");
  fs::create_symlink("../file.txt", partial / "file-link");
  fs::create_hard_link(tmp / "file.txt", partial / "hard");
  writeRun(tmp / "run", false);
  EXPECT_FALSE(fs::exists(fs::symlink_status(partial)));
  EXPECT_EQ(readText(tmp / "victimdir" / "victim.txt"), "keep");
  EXPECT_EQ(readText(tmp / "file.txt"), "keep");
  // A partial folder whose marker is not oceanrl's is left alone.
  const fs::path foreign = tmp / (".run.partial-" + std::to_string(deadPid()));
  fs::create_directory(foreign);
  writeText(foreign / "user.txt", "x");
  writeRun(tmp / "run2", false);
  writeRun(tmp / "run", true);
  EXPECT_TRUE(fs::exists(foreign / "user.txt"));
}

TEST(HostileLeftovers, AFolderOfAnotherUserOrALinkedMarkerIsNotOceanrls) {
  Scratch tmp("hostile_owner");
  writeText(tmp / "real-marker", R"({"kind":"run","files":["x.txt"]})");
  fs::create_directory(tmp / "run");
  writeText(tmp / "run" / "user.txt", "x");
  // The marker is a link (to a file that reads as a marker).
  const fs::path linked = tmp / (".run.old-" + std::to_string(deadPid()));
  fs::create_directory(linked);
  fs::create_symlink(tmp / "real-marker", linked / kFolderMarker);
  writeText(linked / "x.txt", "keep");
  // The marker is a FIFO: never read (it would block).
  const fs::path fifo = tmp / (".run.old-" + std::to_string(deadPid()));
  fs::create_directory(fifo);
  ASSERT_EQ(::mkfifo((fifo / kFolderMarker).c_str(), 0600), 0);
  writeText(fifo / "x.txt", "keep");
  bool refused = false;
  ASSERT_TRUE(finishesWithin(
      20, [&] { return !errorOf([&] { OutputFolder out(tmp / "run", false); }).empty(); },
      &refused));
  EXPECT_TRUE(refused);
  EXPECT_EQ(readText(linked / "x.txt"), "keep");
  EXPECT_EQ(readText(fifo / "x.txt"), "keep");
  if (::geteuid() == 0) {
    // Another user's folder, marker and all (possible to make only as root).
    const fs::path theirs = craftOld(tmp.path(), "run", deadPid(), {"x.txt"});
    writeText(theirs / "x.txt", "keep");
    ASSERT_EQ(::chown(theirs.c_str(), 65534, 65534), 0);
    ASSERT_EQ(::chown((theirs / kFolderMarker).c_str(), 65534, 65534), 0);
    EXPECT_FALSE(errorOf([&] { OutputFolder out(tmp / "run", false); }).empty());
    EXPECT_EQ(readText(theirs / "x.txt"), "keep");
  }
}

TEST(NonRegularInputs, DevicesAndFifosAreRefusedByNameWithoutBlocking) {
  Scratch tmp("nonregular");
  const std::string fifo = (tmp / "pipe").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  struct Case {
    std::string path, kind;
    std::function<void(const std::string&)> read;
  };
  const std::vector<Case> cases{
      {"/dev/zero", "a character device", [](const std::string& p) { readJsonFile(p); }},
      {fifo, "a FIFO", [](const std::string& p) { readJsonFile(p); }},
      {fifo, "a FIFO", [](const std::string& p) { openNetcdf(p); }},
      {"/dev/zero", "a character device", [](const std::string& p) { openNetcdf(p); }},
      {fifo, "a FIFO", [](const std::string& p) { sha256OfFile(p); }},
      {fifo, "a FIFO", [](const std::string& p) { readEpisodesCsv(p); }},
  };
  for (const Case& c : cases) {
    bool named = false;
    ASSERT_TRUE(finishesWithin(
        20,
        [&] {
          const std::string m = errorOf([&] { c.read(c.path); });
          return m.find(c.path + ": not a regular file (" + c.kind + ")") != std::string::npos;
        },
        &named))
        << c.path << " blocks";
    EXPECT_TRUE(named) << c.path << " (" << c.kind << ")";
  }
}

TEST(NonRegularInputs, AStudyFolderWhoseSweepJsonIsAFifoIsRefused) {
  Scratch tmp("sweep_fifo");
  ASSERT_EQ(::mkfifo((tmp / "sweep.json").c_str(), 0600), 0);
  bool named = false;
  ASSERT_TRUE(finishesWithin(
      20,
      [&] {
        return errorOf([&] { Study::open(tmp.path(), {}); }).find("not a regular file (a FIFO)") !=
               std::string::npos;
      },
      &named));
  EXPECT_TRUE(named);
}

TEST(OutputFolderPlaces, TheCurrentFolderItsAncestorsAndHomeAreRefused) {
  Scratch tmp("out_places");
  fs::create_directories(tmp / "a" / "b");
  const fs::path before = fs::current_path();
  fs::current_path(tmp / "a" / "b");
  for (const char* p : {".", "./", "..", "../..", "/", "../b"})
    EXPECT_FALSE(errorOf([&] { normaliseFolderPath(p); }).empty()) << p;
  EXPECT_NE(errorOf([&] { normaliseFolderPath("."); }).find("the current folder"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { normaliseFolderPath(".."); }).find("holding the current one"),
            std::string::npos);
  EXPECT_TRUE(errorOf([&] { normaliseFolderPath("c"); }).empty());
  EXPECT_TRUE(errorOf([&] { normaliseFolderPath("../c"); }).empty());
  const char* home = std::getenv("HOME");
  const std::string savedHome = home ? home : "";
  ::setenv("HOME", (tmp / "a").c_str(), 1);
  fs::current_path(tmp.path());
  EXPECT_NE(errorOf([&] { normaliseFolderPath("a"); }).find("the home folder"), std::string::npos);
  EXPECT_TRUE(errorOf([&] { normaliseFolderPath("a/c"); }).empty());
  if (home)
    ::setenv("HOME", savedHome.c_str(), 1);
  else
    ::unsetenv("HOME");
  fs::current_path(before);
}

TEST(OutputFolderPlaces, AStudyIsNeverWrittenIntoARunFolder) {
  Scratch tmp("study_in_run");
  writeRun(tmp / "run", false);
  const SweepPlan plan = SweepPlan::fromJson(nlohmann::json{{"seeds", 1}});
  const std::string m = errorOf([&] { prepareSweepFolder(tmp / "run", plan); });
  EXPECT_NE(m.find("is an oceanrl run folder, not a study folder"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(tmp / "run" / "sweep.json"));
  EXPECT_FALSE(fs::exists(tmp / "run" / "runs"));
}

TEST(OutputFolderPlaces, ConditionLabelsArePlainNames) {
  for (const char* label : {"../../x", "a/b", ".hidden", "", "..", "a\\b"}) {
    const nlohmann::json study = {{"conditions", {{{"label", label}}}}};
    const std::string m = errorOf([&] { SweepPlan::fromJson(study); });
    EXPECT_NE(m.find("is not a plain name"), std::string::npos) << label << ": " << m;
  }
  EXPECT_TRUE(errorOf([&] {
                SweepPlan::fromJson({{"conditions", {{{"label", "5 m"}}, {{"label", "surface"}}}}});
              }).empty());
}

}  // namespace
}  // namespace oceanrl
