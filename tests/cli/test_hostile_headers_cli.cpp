// SPDX-License-Identifier: GPL-3.0-or-later
// Classic NetCDF headers whose counts ask for gigabytes (tests/fuzz-regressions/netcdf and
// policy) are refused by the real executable with one message, exit 1, and a peak resident
// size far below what the counts ask: the check runs before netCDF-C allocates. (How long a
// refusal takes is measured in bench/hostile_headers.sh, not here.)
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "CliRunner.h"

namespace fs = std::filesystem;
using namespace oceanrl::testing;

namespace {

const fs::path kRegressions = fs::path(OCEANRL_SOURCE_DIR) / "tests" / "fuzz-regressions";

struct Run {
  int exitCode = -1;
  long peakKilobytes = 0;
  std::string stderrText;
};

// Runs the executable with `args`, stdout to /dev/null, and returns its exit code, its peak
// resident size (wait4's ru_maxrss) and its stderr.
Run runMeasured(const std::vector<std::string>& args) {
  const fs::path errFile = fs::path(::testing::TempDir()) / "hostile-header-stderr.txt";
  Run r;
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int out = ::open("/dev/null", O_WRONLY);
    const int err = ::open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    std::vector<char*> argv{const_cast<char*>(OCEANRL_EXE)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(OCEANRL_EXE, argv.data());
    ::_exit(127);
  }
  int status = 0;
  struct rusage usage {};
  ::wait4(pid, &status, 0, &usage);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.peakKilobytes = usage.ru_maxrss;
  FILE* f = std::fopen(errFile.c_str(), "r");
  if (f) {
    char buf[4096];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) r.stderrText.append(buf, n);
    std::fclose(f);
  }
  return r;
}

void expectRefusedSmall(const std::vector<std::string>& args, const std::string& file) {
  const Run r = runMeasured(args);
  EXPECT_EQ(r.exitCode, 1) << r.stderrText;
  EXPECT_NE(r.stderrText.find("damaged NetCDF header"), std::string::npos) << r.stderrText;
  EXPECT_NE(r.stderrText.find(fs::path(file).filename().string()), std::string::npos)
      << r.stderrText;
  EXPECT_EQ(r.stderrText.find("NetCDF:"), std::string::npos) << r.stderrText;
  EXPECT_LT(r.peakKilobytes, 300 * 1024) << file;
}

std::vector<fs::path> classicHeaderFiles(const std::string& target) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kRegressions / target))
    if (e.is_regular_file() && e.path().filename().string().rfind("classic-header-", 0) == 0)
      files.push_back(e.path());
  return files;
}

}  // namespace

TEST(CliHostileHeaders, InfoRefusesEveryDamagedClassicHeaderUnder300Megabytes) {
  const auto files = classicHeaderFiles("netcdf");
  ASSERT_GE(files.size(), 3u);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    expectRefusedSmall({"info", f.string()}, f.string());
  }
}

TEST(CliHostileHeaders, EvaluateRefusesEveryDamagedClassicPolicyHeaderUnder300Megabytes) {
  const auto files = classicHeaderFiles("policy");
  ASSERT_GE(files.size(), 2u);
  TempDir dir("hostile_headers");
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    expectRefusedSmall({"evaluate", "--policy", f.string(), "--out", dir / "eval"}, f.string());
    EXPECT_FALSE(fs::exists(dir / "eval"));
  }
}
