// SPDX-License-Identifier: GPL-3.0-or-later
// Run-folder files read back (episodes.csv) and the bundled files found by the one resolver.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "CoreTestSupport.h"
#include "io/RunFolder.h"
#include "ocean/DataFiles.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;

using testing::Scratch;

TEST(EpisodesCsv, ReadsBackWhatTheRunWrote) {
  const Scratch dir("run_files_roundtrip");
  std::vector<EpisodeStats> written;
  for (int k = 1; k <= 5; ++k) {
    EpisodeStats e;
    e.episode = k;
    e.steps = 100 - 7 * k;
    e.ret = -0.1 * e.steps + (k % 2 ? 100.0 : 0.0) + 1.0 / 3.0;
    e.reachedGoal = k % 2;
    e.end = {-118.25 + 0.001 * k, 33.5 - 0.002 * k};
    written.push_back(e);
  }
  writeEpisodesCsv(dir / "episodes.csv", written, 60);
  const std::vector<EpisodeStats> read = readEpisodesCsv(dir / "episodes.csv");
  ASSERT_EQ(read.size(), written.size());
  for (size_t k = 0; k < read.size(); ++k) {
    EXPECT_EQ(read[k].episode, written[k].episode);
    EXPECT_EQ(read[k].steps, written[k].steps);
    EXPECT_NEAR(read[k].ret, written[k].ret, 1e-8);
    EXPECT_EQ(read[k].reachedGoal, written[k].reachedGoal);
    EXPECT_NEAR(read[k].end.lon, written[k].end.lon, 1e-6);
    EXPECT_NEAR(read[k].end.lat, written[k].end.lat, 1e-6);
  }
}

TEST(EpisodesCsv, ColumnsByNameAndBadRowsNamedByLine) {
  const Scratch dir("run_files_columns");
  std::ofstream(dir / "reordered.csv")
      << "end_lat,end_lon,extra,reached_goal,return,steps,episode\n"
      << "33.5,-118.2,x,1,-3.5,35,1\r\n"
      << "\n"
      << "33.6,-118.3,y,0,-40,400,2\n";
  const std::vector<EpisodeStats> e = readEpisodesCsv(dir / "reordered.csv");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].steps, 35);
  EXPECT_TRUE(e[0].reachedGoal);
  EXPECT_EQ(e[1].episode, 2);
  EXPECT_EQ(e[1].end.lon, -118.3);

  std::ofstream(dir / "bad.csv") << "episode,steps,return,reached_goal,end_lon,end_lat\n"
                                 << "1,35,-3.5,1,-118.2,33.5\n"
                                 << "2,35x,-3.5,1,-118.2,33.5\n";
  try {
    readEpisodesCsv(dir / "bad.csv");
    FAIL() << "a malformed row is refused";
  } catch (const DataError& err) {
    EXPECT_NE(std::string(err.what()).find("bad.csv: line 3"), std::string::npos) << err.what();
  }
  std::ofstream(dir / "short.csv") << "episode,steps,return\n1,2,3\n";
  try {
    readEpisodesCsv(dir / "short.csv");
    FAIL() << "a missing column is refused";
  } catch (const DataError& err) {
    EXPECT_NE(std::string(err.what()).find("no column reached_goal"), std::string::npos)
        << err.what();
  }
  EXPECT_THROW(readEpisodesCsv(dir / "missing.csv"), DataError);
}

TEST(BundledFiles, TheInstallFolderComesBeforeTheSourceTree) {
  const auto dirs = installDirectories("/opt/oceanrl/bin", "/src/oceanrl", "/usr/share/oceanrl");
  ASSERT_GE(dirs.size(), 5u);
  EXPECT_EQ(dirs[0], "/opt/oceanrl/bin");
  EXPECT_EQ(dirs[1], "/opt/oceanrl/share/oceanrl");
  const auto install = std::find(dirs.begin(), dirs.end(), "/usr/share/oceanrl");
  const auto source = std::find(dirs.begin(), dirs.end(), "/src/oceanrl");
  ASSERT_NE(install, dirs.end());
  ASSERT_NE(source, dirs.end());
  EXPECT_LT(install, source);
  EXPECT_EQ(bundledDataDirectories("/opt/oceanrl/bin", "", "")[0], "/opt/oceanrl/bin/data");
}

TEST(BundledFiles, TheProgramFindsItsDataAndStudiesFromTheBuildTree) {
  // The test binary runs in the build tree, whose source tree holds data/ and resources/.
  const std::string field = findBundledDataFile("caroms_scb_san_pedro_bay_surface_20220101.nc");
  ASSERT_FALSE(field.empty());
  EXPECT_TRUE(fs::is_regular_file(field));
  EXPECT_TRUE(findBundledDataFile("no_such_field.nc").empty());
  const std::string fig7 = findPreset("fig7");
  ASSERT_FALSE(fig7.empty());
  EXPECT_EQ(fs::path(fig7).extension(), ".json");
  EXPECT_TRUE(findPreset("no_such_study").empty());
  EXPECT_TRUE(findPreset("../data/x").empty()) << "a name, not a path";
  const std::vector<std::string> presets = bundledPresets();
  EXPECT_NE(std::find(presets.begin(), presets.end(), fig7), presets.end());
  if (!fs::exists("caroms_scb_san_pedro_bay_surface_20220101.nc")) {
    const DataFileChoice c = resolveDataFile("caroms_scb_san_pedro_bay_surface_20220101.nc", "");
    EXPECT_TRUE(c.bundled);
    EXPECT_EQ(c.path, field);
  }
}

}  // namespace
}  // namespace oceanrl
