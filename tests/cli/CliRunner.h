// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "../support/FreshDir.h"

namespace oceanrl::testing {

struct CliResult {
  int exitCode = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line and captures its standard output (redirect stderr in `command`
// to keep it) and exit code; -1 when the command did not exit normally.
inline CliResult runShell(const std::string& command) {
  CliResult r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// The real `oceanrl` executable with `args` (a shell-quoted string), as a command line.
inline std::string oceanrlCommand(const std::string& args) {
  return std::string("\"") + OCEANRL_EXE + "\" " + args;
}

// Runs the real `oceanrl` executable with `args` and captures what a user would see in the
// terminal (stdout and stderr together).
inline CliResult runCli(const std::string& args) {
  return runShell(oceanrlCommand(args) + " 2>&1");
}

inline std::string dataFile(const std::string& name) {
  return std::string(OCEANRL_SOURCE_DIR) + "/data/" + name;
}

// The bundled Southern California Bight field, the default of every command.
inline constexpr const char* kScb = "caroms_scb_san_pedro_bay_surface_20220101.nc";

// A quick training run on the bundled field, with `extra` options.
inline std::string quick(const std::string& extra = "") {
  return "train --data " + dataFile(kScb) + " --episodes 30 --max-steps 400 --quiet " + extra;
}

// A fresh empty folder whose entries are named as strings for command lines.
class TempDir : public FreshDir {
 public:
  explicit TempDir(const std::string& name) : FreshDir("cli_" + name) {}
  std::string operator/(const std::string& name) const { return (path() / name).string(); }
};

inline std::string readFile(const std::string& path) {
  std::string s;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    std::array<char, 4096> buf{};
    size_t n = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) s.append(buf.data(), n);
    std::fclose(f);
  }
  return s;
}

}  // namespace oceanrl::testing
