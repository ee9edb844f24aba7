// SPDX-License-Identifier: GPL-3.0-or-later
// Hostile NetCDF files given to the real executable: every command refuses them with one
// message naming the file, exit code 1, no signal, in bounded time and memory (the reading
// runs in a child process, ocean/IsolatedRead.h).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <regex>
#include <string>

#include "../support/HostileFiles.h"
#include "CliRunner.h"

using namespace oceanrl::testing;

namespace {

struct Measured {
  int exitCode = -1;
  int signal = 0;
  std::string output;
  double seconds = 0;
  long maxRssMiB = 0;  // the command and every process it started
};

// Runs `oceanrl ARGS` with `env` (NAME=VALUE ...) through sh, measuring its wall time and
// the largest resident size among it and its children (wait4).
Measured runMeasured(const std::string& args, const std::string& env, const TempDir& dir) {
  const std::string out = dir / "output.txt";
  const std::string command = env + " " + oceanrlCommand(args) + " >" + out + " 2>&1";
  const auto start = std::chrono::steady_clock::now();
  Measured m;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.maxRssMiB = usage.ru_maxrss / 1024;
  if (WIFEXITED(status)) m.exitCode = WEXITSTATUS(status);
  // sh reports a signal of its child as 128 + N
  if (m.exitCode > 128) m.signal = m.exitCode - 128;
  if (WIFSIGNALED(status)) m.signal = WTERMSIG(status);
  m.output = readFile(out);
  return m;
}

// The commands that read a data file, each with what it needs besides --data.
std::vector<std::string> commandsOn(const std::string& file, const TempDir& dir) {
  return {"info " + file, "train --episodes 2 --quiet --out " + (dir / "run") + " --data " + file,
          "optimal --out " + (dir / "opt") + " --data " + file,
          "render --width 200 --height 150 --out " + (dir / "map.png") + " --data " + file};
}

void expectCleanRefusal(const Measured& m, const std::string& file, const std::regex& what,
                        double seconds, long rssMiB) {
  EXPECT_EQ(m.exitCode, 1) << m.output;
  EXPECT_EQ(m.signal, 0) << m.output;
  EXPECT_LT(m.seconds, seconds) << m.output;
  EXPECT_LT(m.maxRssMiB, rssMiB) << m.output;
  EXPECT_NE(m.output.find(file + ": "), std::string::npos) << m.output;
  EXPECT_TRUE(std::regex_search(m.output, what)) << m.output;
  for (const char* text : {"NetCDF:", "HDF error", ".cpp", "line:", "terminate called"})
    EXPECT_EQ(m.output.find(text), std::string::npos) << m.output;
}

}  // namespace

TEST(HostileFilesCli, AnExternalLinkToItselfIsRefusedByEveryCommand) {
  TempDir dir("hostile_link");
  const std::string file = dir / "self-link.nc";
  writeExternalLinkToSelf(file);
  for (const std::string& args : commandsOn(file, dir)) {
    SCOPED_TRACE(args);
    expectCleanRefusal(runMeasured(args, "OCEANRL_READ_TIMEOUT_S=4", dir), file,
                       std::regex("crashed reading this file|took longer than 4 s: refused"), 30,
                       2048);
  }
}

TEST(HostileFilesCli, TheDenseLinkCrashFileIsRefusedByEveryCommand) {
  TempDir dir("hostile_dense");
  const std::string file = dir / "dense-link.nc";
  writeBytes(file, bytesOf(std::string(OCEANRL_SOURCE_DIR) +
                           "/tests/fuzz-regressions/netcdf/hdf5-dense-link-table-free-crash.nc"));
  for (const std::string& args : commandsOn(file, dir)) {
    SCOPED_TRACE(args);
    expectCleanRefusal(runMeasured(args, "", dir), file, std::regex(": "), 30, 2048);
  }
}

TEST(HostileFilesCli, AGroupCycleIsRefusedAtTheTimeLimit) {
  TempDir dir("hostile_cycle");
  for (const bool toRoot : {false, true}) {
    const std::string file = dir / (toRoot ? "cycle-root.nc" : "cycle-self.nc");
    writeGroupCycle(file, toRoot);
    for (const std::string& args : {"info " + file, commandsOn(file, dir)[1]}) {
      SCOPED_TRACE(args);
      expectCleanRefusal(runMeasured(args, "OCEANRL_READ_TIMEOUT_S=2", dir), file,
                         std::regex("took longer than 2 s: refused|crashed reading"), 20, 2048);
    }
  }
}

TEST(HostileFilesCli, BombsAndHugeSizesAreRefusedWithinTheMemoryLimit) {
  TempDir dir("hostile_bombs");
  const std::string bomb = dir / "bomb.nc", sparse = dir / "sparse.nc", huge = dir / "huge.nc";
  writeDeflateBomb(bomb, 16384, 8192);
  writeSparseClassic(sparse, 16000, 10000, 2);  // 2.6 GB of holes; one hour needs 3.6 GiB
  writeHugeUnwritten(huge, 75000, 150000);
  // train hashes its data file before reading it, which for the sparse file's 2.6 GB of
  // holes takes longer than the read's refusal: info alone for that one.
  for (const std::string& args : {"info " + bomb, commandsOn(bomb, dir)[1], "info " + sparse}) {
    SCOPED_TRACE(args);
    const std::string file = args.find(bomb) != std::string::npos ? bomb : sparse;
    expectCleanRefusal(runMeasured(args, "OCEANRL_READ_MEMORY_MB=512", dir), file,
                       std::regex("more than (the limit of )?512 MiB: refused"), 60, 1536);
  }
  // No limit given: the default (at most 4 GiB) refuses 252 GiB from the dimensions.
  expectCleanRefusal(runMeasured("info " + huge, "", dir), huge,
                     std::regex("needs 251.5 GiB, more than the limit of [0-9]+ MiB: refused"), 30,
                     1024);
}

TEST(HostileFilesCli, DamageFiltersAndTextAreNamedWithoutLibraryText) {
  TempDir dir("hostile_damage");
  const std::string chunk = dir / "chunk.nc", zstd = dir / "zstd.nc", text = dir / "char.nc";
  writeDamagedChunk(chunk);
  writeMissingFilter(zstd);
  writeCharVelocity(text);
  expectCleanRefusal(runMeasured("info " + chunk, "", dir), chunk,
                     std::regex("its HDF5 data is damaged"), 30, 1024);
  expectCleanRefusal(runMeasured("info " + zstd, "", dir), zstd,
                     std::regex("the zstd filter \\(HDF5 filter 32015\\)"), 30, 1024);
  expectCleanRefusal(runMeasured(commandsOn(text, dir)[1], "", dir), text,
                     std::regex("variable 'u' holds text \\(char\\), not numbers"), 30, 1024);
}

TEST(HostileFilesCli, AUserBlockFileIsReadAsNcdumpReadsIt) {
  TempDir dir("hostile_userblock");
  const std::string file = dir / "user-block.nc";
  writeWithUserBlock(file);
  ASSERT_EQ(runShell("ncdump -h " + file + " >/dev/null 2>&1").exitCode, 0);
  const CliResult r = runCli("info " + file);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("regular grid"), std::string::npos) << r.output;
}
