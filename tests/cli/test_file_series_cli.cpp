// SPDX-License-Identifier: GPL-3.0-or-later
// A time series split over several files, as a user names it on the command line.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../core/SplitTimes.h"
#include "CliRunner.h"

namespace oceanrl {
namespace {
using namespace testing;  // CliRunner.h
namespace fs = std::filesystem;
using testing_support::writeTimes;

std::vector<int> hours(int first, int last) {
  std::vector<int> h;
  for (int t = first; t <= last; ++t) h.push_back(t);
  return h;
}

TEST(CliFileSeries, AQuotedGlobTrainsOnTheSeriesAndAGapIsRefused) {
  TempDir tmp("series");
  const std::string src = dataFile("caroms_scb_san_pedro_bay_surface_20220101.nc");
  writeTimes(src, tmp / "his_01.nc", hours(0, 11));
  writeTimes(src, tmp / "his_02.nc", hours(12, 24));
  const std::string glob = "'" + (tmp / "his_*.nc") + "'";
  const auto info = runCli("info " + glob);
  ASSERT_EQ(info.exitCode, 0) << info.output;
  EXPECT_NE(info.output.find("series of 2 files, 25 times"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("Times:       25"), std::string::npos) << info.output;
  const auto run = runCli("train --data " + glob +
                          " --time-range 10,14 --time-varying --episodes 2 --max-steps 50 "
                          "--quiet --out " +
                          (tmp / "run"));
  EXPECT_EQ(run.exitCode, 0) << run.output;

  writeTimes(src, tmp / "his_02.nc", hours(13, 24));  // hour 12 missing
  const auto gap = runCli("train --data " + (tmp / "his_01.nc") + "," + (tmp / "his_02.nc") +
                          " --episodes 2 --quiet --out " + (tmp / "gap"));
  EXPECT_EQ(gap.exitCode, 1) << gap.output;
  EXPECT_NE(gap.output.find("a gap of 2 h between " + (tmp / "his_01.nc")), std::string::npos)
      << gap.output;
  EXPECT_NE(gap.output.find("and " + (tmp / "his_02.nc") + " (first"), std::string::npos)
      << gap.output;
}

}  // namespace
}  // namespace oceanrl
