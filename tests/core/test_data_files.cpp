// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "ocean/DataFiles.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;

TEST(DataFiles, OnlyABareNameOrTheBundledSpellingFallsBackToTheBundledFile) {
  const fs::path root =
      fs::temp_directory_path() / ("oceanrl_datafiles_" + std::to_string(::getpid()));
  fs::create_directories(root / "bundle" / "data");
  fs::create_directories(root / "study");
  std::ofstream(root / "bundle" / "data" / "field.nc") << "x";
  std::ofstream(root / "study" / "near.nc") << "x";
  const std::vector<std::string> dirs{(root / "nothing" / "data").string(),
                                      (root / "bundle" / "data").string()};
  const std::string bundled = fs::weakly_canonical(root / "bundle" / "data" / "field.nc").string();

  DataFileChoice c = resolveDataFile("field.nc", dirs);
  EXPECT_TRUE(c.bundled);
  EXPECT_EQ(c.path, bundled);
  c = resolveDataFile("data/field.nc", dirs);
  EXPECT_TRUE(c.bundled);
  EXPECT_EQ(c.path, bundled);
  for (const std::string& p : {std::string("/no/such/dir/field.nc"), std::string("other/field.nc"),
                               std::string("./field.nc"), std::string("data/sub/field.nc")}) {
    c = resolveDataFile(p, dirs);
    EXPECT_FALSE(c.bundled) << p;
    EXPECT_EQ(c.path, p) << "as given, so the reader names the missing file";
  }
  // An existing file is used as given; a relative one is found beside the study.
  const std::string existing = (root / "study" / "near.nc").string();
  EXPECT_EQ(resolveDataFile(existing, dirs).path, existing);
  c = resolveDataFile("near.nc", dirs, (root / "study").string());
  EXPECT_FALSE(c.bundled);
  EXPECT_EQ(c.path, (root / "study" / "near.nc").string());
  EXPECT_FALSE(resolveDataFile("missing.nc", dirs).bundled);
  EXPECT_NE(bundledFileNote("field.nc", bundled).find(bundled), std::string::npos);
  fs::remove_all(root);
}

TEST(DataFiles, BundledFoldersBesideTheExecutableAndAboveItThenTheSourceTree) {
  const auto dirs = bundledDataDirectories("/opt/oceanrl/bin", "/src/oceanrl");
  ASSERT_GE(dirs.size(), 4u);
  EXPECT_EQ(dirs[0], "/opt/oceanrl/bin/data");
  EXPECT_EQ(dirs[1], "/opt/oceanrl/share/oceanrl/data");
  EXPECT_EQ(dirs[2], "/opt/oceanrl/data");
  EXPECT_NE(std::find(dirs.begin(), dirs.end(), "/src/oceanrl/data"), dirs.end());
}

}  // namespace
}  // namespace oceanrl
