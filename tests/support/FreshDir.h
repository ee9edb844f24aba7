// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace oceanrl::testing {

// A fresh empty folder under the system temp dir (its name carries the test's PID), removed
// with everything in it when the object dies.
class FreshDir {
 public:
  explicit FreshDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("oceanrl_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~FreshDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  FreshDir(const FreshDir&) = delete;
  FreshDir& operator=(const FreshDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace oceanrl::testing
