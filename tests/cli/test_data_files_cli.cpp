// SPDX-License-Identifier: GPL-3.0-or-later
// Which data file a command uses, and files whose axes cannot serve, as a user meets them.
#include <gtest/gtest.h>

#include <filesystem>
#include <netcdf>
#include <string>
#include <vector>

#include "../support/NcFiles.h"
#include "CliRunner.h"

namespace oceanrl {
namespace {
using namespace testing;  // CliRunner.h
namespace fs = std::filesystem;

const std::string kScb = "caroms_scb_san_pedro_bay_surface_20220101.nc";

TEST(CliDataFile, AMissingFolderNeverFallsBackToTheBundledFile) {
  TempDir tmp("nosuchdir");
  const std::string wrong = "/no/such/dir/" + kScb;
  const auto r = runCli("train --data " + wrong + " --episodes 2 --quiet --out " + (tmp / "run"));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find(wrong), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not found"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("bundled"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(tmp / "run"));
  // The same for a relative path with a folder part.
  const auto rel =
      runCli("train --data nosuchdir/" + kScb + " --episodes 2 --quiet --out " + (tmp / "rel"));
  EXPECT_EQ(rel.exitCode, 1) << rel.output;
  EXPECT_EQ(rel.output.find("bundled"), std::string::npos) << rel.output;
}

TEST(CliDataFile, ABareNameUsesTheBundledFileAndSaysWhich) {
  TempDir tmp("barename");
  // Run from a folder without the file so the bare name is not found as given.
  const auto r = runCli("train --data " + kScb + " --episodes 2 --max-steps 50 --quiet --out " +
                        (tmp / "run"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("using the bundled data file"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/data/" + kScb), std::string::npos) << r.output;
  // A file of that name in the current folder is used as given, without a note.
  fs::copy_file(dataFile(kScb), tmp / kScb);
  const std::string cd = "cd '" + tmp.path().string() + "' && ";
  const auto here = testing::runShell(cd + testing::oceanrlCommand("info " + kScb) + " 2>&1");
  EXPECT_EQ(here.exitCode, 0) << here.output;
  EXPECT_EQ(here.output.find("bundled"), std::string::npos) << here.output;
}

// A regular grid whose axes are chosen by the test, with a uniform current.
void writeGrid(const std::string& path, const std::vector<double>& lon,
               const std::vector<double>& lat, const std::vector<double>& times) {
  testing::writeGrid(
      path, lon, lat, times, [](double, double) { return 0.2; }, "hours since 2020-01-01 00:00:00",
      times.empty());
}

TEST(CliInfo, BadAxesAreRefusedNamingTheFileAndTheProblem) {
  TempDir tmp("badaxes");
  const std::vector<double> lon{240.0, 240.25, 240.5}, lat{33.0, 33.25, 33.5};
  struct Case {
    std::string file, expected;
    std::vector<double> lat, times;
  };
  const std::vector<Case> cases{
      {"empty_time.nc", "time dimension 'time' is empty", lat, {}},
      {"beyond_the_pole.nc", "outside -90..90", {89.5, 90.0, 90.5}, {0.0}},
      {"repeated_time.nc", "not strictly increasing", lat, {0.0, 1.0, 1.0}},
  };
  for (const Case& c : cases) {
    const std::string path = tmp / c.file;
    writeGrid(path, lon, c.lat, c.times);
    for (const std::string& extra : {std::string(), std::string(" --at -119.75,33.25")}) {
      const auto r = runCli("info " + path + extra);
      EXPECT_EQ(r.exitCode, 1) << c.file << extra << "\n" << r.output;
      EXPECT_NE(r.output.find(path), std::string::npos) << r.output;
      EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
    }
  }
  // The same grid with good axes, in 0..360 longitudes, is open water in degrees west, and
  // --at takes either convention.
  const std::string good = tmp / "east.nc";
  writeGrid(good, lon, lat, {0.0, 1.0});
  const auto r = runCli("info " + good);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("lon 120.000W .. 119.500W"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Land/no data: 0.0%"), std::string::npos) << r.output;
  for (const char* at : {"-119.75,33.25", "240.25,33.25"}) {
    const auto p = runCli("info " + good + " --at " + at);
    ASSERT_EQ(p.exitCode, 0) << p.output;
    EXPECT_NE(p.output.find("u = 0.200 m/s east"), std::string::npos) << at << "\n" << p.output;
  }
}

}  // namespace
}  // namespace oceanrl
