// SPDX-License-Identifier: GPL-3.0-or-later
// Longitude conventions, CF calendars and malformed axes of real-world files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <netcdf>
#include <string>
#include <vector>

#include "../support/NcFiles.h"
#include "ocean/CfTime.h"
#include "ocean/DatasetReport.h"
#include "ocean/OceanReader.h"
#include "sim/Environment.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;

std::string dataFile(const std::string& name) {
  return std::string(OCEANRL_SOURCE_DIR) + "/data/" + name;
}

fs::path scratch() {
  const fs::path dir =
      fs::temp_directory_path() / ("oceanrl_conventions_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// A copy of `from` (netCDF-4) with every value of variable `lonName` shifted by `shift`.
void copyWithLongitudes(const std::string& from, const std::string& to, const std::string& lonName,
                        double shift) {
  testing::copyNetcdf(from, to, netCDF::NcFile::nc4,
                      [&](const std::string& name, std::vector<double>& values) {
                        if (name != lonName) return false;
                        for (double& x : values) x += shift;
                        return true;
                      });
}

void expectSameField(const FlowField& a, const FlowField& b) {
  ASSERT_EQ(a.nx(), b.nx());
  ASSERT_EQ(a.ny(), b.ny());
  ASSERT_EQ(a.nt(), b.nt());
  // Longitudes stored as float lose ~1e-5 degrees at 240 E.
  EXPECT_NEAR(a.dx(), b.dx(), 1e-5 * a.dx());
  EXPECT_NEAR(a.dy(), b.dy(), 1e-5 * a.dy());
  EXPECT_NEAR(a.projection().lon0(), b.projection().lon0(), 2e-5);
  EXPECT_DOUBLE_EQ(a.landFraction(), b.landFraction());
  for (int t = 0; t < a.nt(); ++t)
    for (int j = 0; j < a.ny(); ++j)
      for (int i = 0; i < a.nx(); ++i) {
        ASSERT_EQ(a.waterNode(j, i), b.waterNode(j, i)) << j << "," << i;
        ASSERT_EQ(a.u(t, j, i), b.u(t, j, i));
        ASSERT_EQ(a.v(t, j, i), b.v(t, j, i));
      }
}

TEST(Longitudes, A0To360FileReadsLikeTheMinus180To180OneAndMissionsTakeEither) {
  const fs::path dir = scratch();
  for (const auto& [name, lonVar] : std::vector<std::pair<std::string, std::string>>{
           {"hfradar_santa_barbara_channel_2km_20171031T16.nc", "lon"},
           {"rtofs_washington_coast_surface_20241028.nc", "lon"},
           {"caroms_scb_san_pedro_bay_surface_20220101.nc", "lon"},
           {"roms_wcofs_ncal_offshore_surface_20220728.nc", "lon_rho"}}) {
    const std::string shifted = (dir / ("east_" + name)).string();
    copyWithLongitudes(dataFile(name), shifted, lonVar, 360.0);
    const FlowField original = loadFlowField(dataFile(name), SliceRequest{});
    const FlowField east = loadFlowField(shifted, SliceRequest{});
    SCOPED_TRACE(name);
    expectSameField(original, east);
    const DatasetInfo info = openOceanFile(shifted)->info();
    const DatasetInfo ref = openOceanFile(dataFile(name))->info();
    EXPECT_NEAR(info.lonMin, ref.lonMin, 1e-4);
    EXPECT_NEAR(info.lonMax, ref.lonMax, 1e-4);
    EXPECT_LT(info.lonMax, 0.0) << "shown as degrees west";
    EXPECT_LT(east.landFraction(), 0.99);
  }
  // A mission typed in either convention is the same mission.
  const FlowField scb = loadFlowField(
      (dir / "east_caroms_scb_san_pedro_bay_surface_20220101.nc").string(), SliceRequest{});
  RunSettings west;  // the default SCB mission, degrees west
  RunSettings eastern = west;
  eastern.mission.start.lon += 360.0;
  eastern.mission.goal.lon += 360.0;
  const MissionXY a = resolveMission(scb, west.mission);
  const MissionXY b = resolveMission(scb, eastern.mission);
  EXPECT_NEAR(a.start.x, b.start.x, 1e-6);
  EXPECT_NEAR(a.goal.x, b.goal.x, 1e-6);
  EXPECT_NEAR(a.distance, b.distance, 1e-6);
  EXPECT_EQ(describePoint(scb, west.mission.start), describePoint(scb, eastern.mission.start));
  fs::remove_all(dir);
}

using testing::writeGrid;

double westEast(double lon) { return std::remainder(lon, 360.0); }  // -180..180

TEST(Longitudes, AGridAcrossThePrimeMeridianStoredAs0To360IsPutInOrder) {
  const fs::path dir = scratch();
  // 359.0 .. 359.75 and 0.0 .. 1.0 in steps of 0.25, stored in 0..360 order (0 first), so
  // the file's columns run 0 .. 1, then jump back to 359.
  std::vector<double> lon;
  for (int k = 0; k <= 4; ++k) lon.push_back(0.25 * k);
  for (int k = 0; k < 4; ++k) lon.push_back(359.0 + 0.25 * k);
  const std::vector<double> lat{50.0, 50.25, 50.5, 50.75};
  const auto current = [](double lo, double) { return 0.1 * westEast(lo); };  // u = lon/10
  const std::string path = (dir / "prime_meridian.nc").string();
  writeGrid(path, lon, lat, {0.0}, current);
  const FlowField f = loadFlowField(path, SliceRequest{});
  const DatasetInfo info = openOceanFile(path)->info();
  EXPECT_NEAR(info.lonMin, -1.0, 1e-9);
  EXPECT_NEAR(info.lonMax, 1.0, 1e-9);
  EXPECT_EQ(f.nx(), 9);
  EXPECT_DOUBLE_EQ(f.landFraction(), 0.0);
  EXPECT_NEAR(f.dx(), 0.25 * f.projection().metresPerDegLon(), 1e-6);
  for (double lo : {-0.9, -0.5, -0.1, 0.0, 0.3, 0.8}) {
    for (double typed : {lo, lo + 360.0}) {
      const Vec2 p = f.projection().toXY({typed, 50.4});
      ASSERT_TRUE(f.isWater(p.x, p.y)) << typed;
      EXPECT_NEAR(f.velocity(p.x, p.y, 0).x, 0.1 * lo, 1e-6) << typed;
    }
  }
  // A grid across the 180th meridian stays in 0..360 (contiguous there).
  std::vector<double> dateLine;
  for (int k = 0; k < 9; ++k) dateLine.push_back(179.0 + 0.25 * k);  // 179 .. 181
  const std::string pacific = (dir / "date_line.nc").string();
  writeGrid(pacific, dateLine, lat, {0.0}, [](double lo, double) { return 0.01 * (lo - 180.0); });
  const FlowField g = loadFlowField(pacific, SliceRequest{});
  EXPECT_EQ(g.nx(), 9);
  EXPECT_NEAR(g.dx(), 0.25 * g.projection().metresPerDegLon(), 1e-6);
  for (double typed : {180.5, -179.5}) {
    const Vec2 p = g.projection().toXY({typed, 50.4});
    EXPECT_NEAR(g.velocity(p.x, p.y, 0).x, 0.005, 1e-6) << typed;
  }
  fs::remove_all(dir);
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const DataError& e) {
    return e.what();
  }
  return "no DataError";
}

TEST(ReaderBadAxes, EmptyTimeLatitudeBeyondThePoleAndNonIncreasingTimesAreRefused) {
  const fs::path dir = scratch();
  const std::vector<double> lon{10.0, 10.5, 11.0}, lat{40.0, 40.5, 41.0};
  const auto still = [](double, double) { return 0.2; };
  struct Case {
    std::string file, expected;
    std::function<void(const std::string&)> write;
  };
  const std::vector<Case> cases{
      {"empty_time.nc", "time dimension 'time' is empty",
       [&](const std::string& p) {
         writeGrid(p, lon, lat, {}, still, "hours since 2020-01-01", true);
       }},
      {"north_of_the_pole.nc", "outside -90..90",
       [&](const std::string& p) {
         writeGrid(p, lon, {89.0, 90.0, 91.0}, {0.0}, still);
       }},
      {"south_of_the_pole.nc", "outside -90..90",
       [&](const std::string& p) {
         writeGrid(p, lon, {-91.0, -90.5, -90.0}, {0.0}, still);
       }},
      {"repeated_time.nc", "not strictly increasing",
       [&](const std::string& p) {
         writeGrid(p, lon, lat, {0.0, 1.0, 1.0}, still);
       }},
      {"backwards_time.nc", "not strictly increasing",
       [&](const std::string& p) {
         writeGrid(p, lon, lat, {2.0, 1.0}, still);
       }},
  };
  for (const Case& c : cases) {
    const std::string path = (dir / c.file).string();
    c.write(path);
    const std::string opened = errorOf([&] { openOceanFile(path); });
    EXPECT_NE(opened.find(path), std::string::npos) << opened;
    EXPECT_NE(opened.find(c.expected), std::string::npos) << opened;
    const std::string loaded = errorOf([&] { loadFlowField(path, SliceRequest{}); });
    EXPECT_EQ(loaded, opened);
  }
  fs::remove_all(dir);
}

// Expected values computed once with cftime 1.6.2 (python3-cftime, Debian 12):
//   d = cftime.num2date(value, units, calendar)
//   real-world calendars: cftime.date2num(d.change_calendar('proleptic_gregorian'),
//                                         'seconds since 1970-01-01', 'proleptic_gregorian')
TEST(CfCalendars, RealWorldCalendarsMatchCftime) {
  auto decode = [](const char* units, double value, const char* calendar) {
    return cfToUnixSeconds(parseCfTimeUnits(units, calendar, "time"), value);
  };
  // standard (the default) is Julian before 1582-10-15: "days since 0001-01-01" starts two
  // days before proleptic Gregorian 0001-01-01. num2date gives 2019-12-31T00:00:00.
  EXPECT_DOUBLE_EQ(decode("days since 0001-01-01", 737425.0, "standard"), 1577750400.0);
  EXPECT_DOUBLE_EQ(decode("days since 0001-01-01", 737425.0, ""), 1577750400.0);
  EXPECT_DOUBLE_EQ(decode("days since 0001-01-01", 737425.0, "gregorian"), 1577750400.0);
  EXPECT_DOUBLE_EQ(decode("days since 0001-01-01", 0.0, "standard"), -62135769600.0);
  // proleptic_gregorian: 2020-01-02T00:00:00.
  EXPECT_DOUBLE_EQ(decode("days since 0001-01-01", 737425.0, "proleptic_gregorian"), 1577923200.0);
  // The reform: the day after Julian 1582-10-04 is Gregorian 1582-10-15.
  EXPECT_DOUBLE_EQ(decode("days since 1582-10-04", 1.0, "standard"), -12219292800.0);
  EXPECT_DOUBLE_EQ(decode("days since 1582-10-15", -1.0, "standard"), -12219379200.0);
  EXPECT_DOUBLE_EQ(decode("days since 1500-03-01", 0.0, "standard"), -14825808000.0);
  // julian throughout: Julian 1970-01-01 is 13 days after Gregorian 1970-01-01; 1900 and
  // 2000 are leap years.
  EXPECT_DOUBLE_EQ(decode("days since 1970-01-01", 0.0, "julian"), 1123200.0);
  EXPECT_DOUBLE_EQ(decode("days since 2000-01-01", 59.0, "julian"), 952905600.0);
  EXPECT_DOUBLE_EQ(decode("hours since 1900-02-28", 24.0, "julian"), -2202854400.0);
  // Year numbering: standard has no year 0 (-1 is 1 BC); proleptic_gregorian has one.
  EXPECT_DOUBLE_EQ(decode("days since -0001-01-01", 0.0, "standard"), -62167392000.0);
  EXPECT_DOUBLE_EQ(decode("days since -0001-01-01", 0.0, "proleptic_gregorian"), -62198755200.0);
  // After the reform standard and proleptic_gregorian agree.
  EXPECT_EQ(decode("hours since 2000-01-01", 5, "standard"),
            decode("hours since 2000-01-01", 5, "proleptic_gregorian"));
}

TEST(CfCalendars, ModelCalendarsMatchCftimeDates) {
  auto iso = [](const char* units, double value, const char* calendar) {
    return isoUtc(cfToUnixSeconds(parseCfTimeUnits(units, calendar, "time"), value));
  };
  // cftime.num2date(...).isoformat(); model-calendar dates are shown as the same civil date.
  EXPECT_EQ(iso("days since 2001-01-01", 365, "noleap"), "2002-01-01T00:00:00Z");
  EXPECT_EQ(iso("days since 2000-01-01", 59, "365_day"), "2000-03-01T00:00:00Z");
  EXPECT_EQ(iso("hours since 0001-01-01", 24.0 * 365 * 2020, "noleap"), "2021-01-01T00:00:00Z");
  // all_leap 2001-02-29 is shown as 2001-03-01.
  EXPECT_EQ(iso("days since 2001-01-01", 59, "all_leap"), "2001-03-01T00:00:00Z");
  EXPECT_EQ(iso("days since 2000-01-01", 45, "360_day"), "2000-02-16T00:00:00Z");
  // 360_day 2000-02-30 + 1 day = 2000-03-01.
  EXPECT_EQ(iso("days since 2000-02-30", 1, "360_day"), "2000-03-01T00:00:00Z");
}

TEST(CfCalendars, DatesThatDoNotExistAreRefused) {
  auto message = [](const char* units, const char* calendar) {
    try {
      parseCfTimeUnits(units, calendar, "time");
    } catch (const DataError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("days since 1582-10-10", "standard").find("do not exist"), std::string::npos);
  EXPECT_EQ(message("days since 1582-10-10", "proleptic_gregorian"), "accepted");
  EXPECT_NE(message("days since 0000-01-01", "julian").find("year 0"), std::string::npos);
  EXPECT_EQ(message("days since 0000-01-01", "proleptic_gregorian"), "accepted");
  EXPECT_NE(message("days since 2000-01-31", "360_day").find("30 days"), std::string::npos);
  EXPECT_NE(message("days since 2000-01-01", "lunar").find("unknown calendar"), std::string::npos);
}

}  // namespace
}  // namespace oceanrl
