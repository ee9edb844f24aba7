// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace oceanrl::testing {

struct CliResult {
  int exitCode = -1;
  std::string output;  // stdout and stderr together
};

// Runs the real `oceanrl` executable with `args` (a shell-quoted string) and captures what a
// user would see in the terminal.
inline CliResult runCli(const std::string& args) {
  const std::string command = std::string("\"") + OCEANRL_EXE + "\" " + args + " 2>&1";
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

inline std::string dataFile(const std::string& name) {
  return std::string(OCEANRL_SOURCE_DIR) + "/data/" + name;
}

// The bundled Southern California Bight field, the default of every command.
inline constexpr const char* kScb = "caroms_scb_san_pedro_bay_surface_20220101.nc";

// A quick training run on the bundled field, with `extra` options.
inline std::string quick(const std::string& extra = "") {
  return "train --data " + dataFile(kScb) + " --episodes 30 --max-steps 400 --quiet " + extra;
}

// A fresh empty folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("oceanrl_cli_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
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
