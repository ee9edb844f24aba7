// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace oceanrl::testing {

// A small tmpfs that fills up, for tests of what a full disk does to a save. Mounting needs
// root or CAP_SYS_ADMIN: where it is refused, the fixture skips the test and says why.
// `Size` is the mount option ("400k", "1m").
class SmallDisk : public ::testing::Test {
 protected:
  explicit SmallDisk(std::string size, std::string name)
      : size_(std::move(size)),
        dir_(std::filesystem::temp_directory_path() /
             ("oceanrl_" + name + "_fulldisk_" + std::to_string(::getpid()))) {}

  void SetUp() override {
    std::filesystem::create_directories(dir_);
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", 0, ("size=" + size_).c_str()) != 0) {
      const int e = errno;
      std::filesystem::remove(dir_);
      GTEST_SKIP() << "cannot mount a small tmpfs here (" << std::strerror(e)
                   << "); needs root or CAP_SYS_ADMIN";
    }
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

  // Fills the file system, then frees `leave` bytes.
  void fill(std::uintmax_t leave) {
    {
      std::ofstream f(dir_ / "filler", std::ios::binary);
      const std::string block(4096, 'x');
      while (f.write(block.data(), block.size())) {
      }
    }
    const std::uintmax_t size = std::filesystem::file_size(dir_ / "filler");
    std::filesystem::resize_file(dir_ / "filler", size > leave ? size - leave : 0);
  }
  std::string d(const std::string& name) const { return (dir_ / name).string(); }
  const std::filesystem::path& dir() const { return dir_; }

  std::string size_;
  std::filesystem::path dir_;
  bool mounted_ = false;
};

}  // namespace oceanrl::testing
