// SPDX-License-Identifier: GPL-3.0-or-later
// A time series split over several files: joined by time, gaps and overlaps refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "SplitTimes.h"
#include "ocean/CfTime.h"
#include "ocean/FileSeries.h"
#include "ocean/OceanReader.h"
#include "sim/RunData.h"
#include "sim/Settings.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;
using testing_support::writeTimes;

const std::string kSource =
    OCEANRL_SOURCE_DIR "/data/caroms_scb_san_pedro_bay_surface_20220101.nc";  // 25 hours

std::string timeOf(int t) { return isoUtc(openOceanFile(kSource)->info().times.at(t)); }

std::vector<int> hours(int first, int last) {
  std::vector<int> h;
  for (int t = first; t <= last; ++t) h.push_back(t);
  return h;
}

class FileSeries : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("oceanrl_series_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::vector<int>& keep) {
    const std::string p = (dir_ / name).string();
    writeTimes(kSource, p, keep);
    return p;
  }
  static void expectSame(const FlowField& a, const FlowField& b) {
    ASSERT_EQ(a.nx(), b.nx());
    ASSERT_EQ(a.ny(), b.ny());
    ASSERT_EQ(a.nt(), b.nt());
    EXPECT_EQ(a.times(), b.times());
    EXPECT_EQ(a.firstTimeIndex(), b.firstTimeIndex());
    EXPECT_DOUBLE_EQ(a.x0(), b.x0());
    EXPECT_DOUBLE_EQ(a.dx(), b.dx());
    int water = 0;
    for (int j = 0; j < a.ny(); ++j)
      for (int i = 0; i < a.nx(); ++i) {
        ASSERT_EQ(a.waterNode(j, i), b.waterNode(j, i)) << j << "," << i;
        water += a.waterNode(j, i);
      }
    ASSERT_GT(water, 0);
    for (int t = 0; t < a.nt(); ++t)
      for (int j = 0; j < a.ny(); j += 3)
        for (int i = 0; i < a.nx(); i += 4) {
          EXPECT_EQ(a.u(t, j, i), b.u(t, j, i)) << t << " " << j << " " << i;
          EXPECT_EQ(a.v(t, j, i), b.v(t, j, i)) << t << " " << j << " " << i;
        }
  }
  fs::path dir_;
};

TEST_F(FileSeries, ThreeFilesInAnyOrderEqualTheWholeFile) {
  const std::string a = write("a.nc", hours(0, 7)), b = write("b.nc", hours(8, 15)),
                    c = write("c.nc", hours(16, 24));
  const auto whole = openOceanFile(kSource);
  const auto series = openOceanFile(c + "," + a + "," + b);  // sorted by first time
  EXPECT_EQ(series->info().times, whole->info().times);
  EXPECT_NE(series->info().notes.front().find("series of 3 files, 25 times"), std::string::npos)
      << series->info().notes.front();
  SliceRequest all;
  expectSame(series->read(all), whole->read(all));
}

TEST_F(FileSeries, GlobExpandsInSortedOrder) {
  const std::string b = write("his_02.nc", hours(12, 24)), a = write("his_01.nc", hours(0, 11));
  const std::string pattern = (dir_ / "his_*.nc").string();
  EXPECT_TRUE(isFileSeries(pattern));
  EXPECT_EQ(seriesFiles(pattern), (std::vector<std::string>{a, b}));
  SliceRequest all;
  expectSame(openOceanFile(pattern)->read(all), openOceanFile(kSource)->read(all));
  EXPECT_THROW(seriesFiles((dir_ / "none_*.nc").string()), DataError);
}

TEST_F(FileSeries, TimeIndicesCountOverTheSeriesAndReadOnlyThoseHours) {
  const std::string spec = write("a.nc", hours(0, 7)) + "," + write("b.nc", hours(8, 15)) + "," +
                           write("c.nc", hours(16, 24));
  const auto whole = openOceanFile(kSource);
  const auto series = openOceanFile(spec);
  SliceRequest range;
  range.timeRange = std::make_pair(6, 17);  // crosses both boundaries
  const FlowField r = series->read(range);
  EXPECT_EQ(r.nt(), 12);
  EXPECT_EQ(r.firstTimeIndex(), 6);
  expectSame(r, whole->read(range));
  SliceRequest one;
  one.timeIndex = 9;
  expectSame(series->read(one), whole->read(one));
  one.timeIndex = 25;
  EXPECT_THROW(series->read(one), DataError);

  // A run's partial load: a time-varying run from hour 10 reads hours 10.. only.
  RunSettings s;
  s.data.path = spec;
  s.data.timeVarying = true;
  s.data.timeIndex = 10;
  s.environment.maxSteps = 10;
  s.vehicle.dt = 600;  // 100 minutes: hours 10..12
  const auto field = loadRunField(s, spec);
  EXPECT_EQ(field->firstTimeIndex(), 10);
  EXPECT_EQ(field->nt(), 3);
  SliceRequest expected;
  expected.timeRange = std::make_pair(10, 12);
  expectSame(*field, whole->read(expected));
}

TEST_F(FileSeries, GapIsRefusedNamingBothFiles) {
  const std::string a = write("a.nc", hours(0, 7)), b = write("b.nc", hours(9, 15)),
                    c = write("c.nc", hours(16, 24));  // hour 8 missing
  try {
    openOceanFile(a + "," + b + "," + c);
    FAIL() << "a gap was accepted";
  } catch (const DataError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("a gap of 2 h between " + a + " (last " + timeOf(7)), std::string::npos) << m;
    EXPECT_NE(m.find("and " + b + " (first " + timeOf(9)), std::string::npos) << m;
    EXPECT_NE(m.find("the files step every 1 h"), std::string::npos) << m;
  }
}

TEST_F(FileSeries, OverlapAndRepeatedFileAreRefusedNamingBothFiles) {
  const std::string a = write("a.nc", hours(0, 8)), b = write("b.nc", hours(8, 24));
  try {
    openOceanFile(a + "," + b);
    FAIL() << "an overlap was accepted";
  } catch (const DataError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(b + " overlaps " + a + ": its first time " + timeOf(8)), std::string::npos)
        << m;
    EXPECT_NE(m.find("is not after " + a + "'s last time " + timeOf(8)), std::string::npos) << m;
  }
  EXPECT_THROW(openOceanFile(a + "," + a), DataError);
}

TEST_F(FileSeries, AnotherGridIsRefused) {
  const std::string a = write("a.nc", hours(0, 12));
  const std::string other =
      OCEANRL_SOURCE_DIR "/data/sfbofs_sf_bay_entrance_regulargrid_20220727.nc";
  try {
    openOceanFile(a + "," + other);
    FAIL() << "another grid was accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(other + ": grid differs from " + a + " ("),
              std::string::npos)
        << e.what();
  }
}

TEST_F(FileSeries, ExistingFileWithCommaIsOneFile) {
  const std::string odd = write("odd,name.nc", hours(0, 3));
  EXPECT_FALSE(isFileSeries(odd));
  EXPECT_EQ(openOceanFile(odd)->info().times.size(), 4u);
}

}  // namespace
}  // namespace oceanrl
