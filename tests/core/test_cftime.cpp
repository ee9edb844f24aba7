// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "ocean/CfTime.h"
#include "ocean/OceanReader.h"

namespace oceanrl {
namespace {

double decode(const std::string& units, double value, const std::string& calendar = "") {
  return cfToUnixSeconds(parseCfTimeUnits(units, calendar, "time"), value);
}

TEST(CfTime, CivilDaysMatchKnownDates) {
  EXPECT_EQ(daysFromCivil(1970, 1, 1), 0);
  EXPECT_EQ(daysFromCivil(2000, 3, 1), 11017);
  EXPECT_EQ(daysFromCivil(1950, 1, 1), -7305);
  EXPECT_EQ(daysFromCivil(2021, 2, 30), daysFromCivil(2021, 3, 2));  // rolls over
}

TEST(CfTime, DateForms) {
  // CA ROMS: 2022-01-01 19:00 is 15341.791666... days after 1980-1-1.
  EXPECT_EQ(isoUtc(decode("days since 1980-1-1 00:00:00", 15341.0 + 19.0 / 24.0)),
            "2022-01-01T19:00:00Z");
  EXPECT_EQ(isoUtc(decode("hours since 2011-10-01T00:00:00Z", 53344)), "2017-10-31T16:00:00Z");
  EXPECT_EQ(isoUtc(decode("seconds since 2006-01-01", 0)), "2006-01-01T00:00:00Z");
  EXPECT_EQ(isoUtc(decode("seconds since 1970-01-01 00:00:00 UTC", 86400)), "1970-01-02T00:00:00Z");
  EXPECT_EQ(isoUtc(decode("minutes since 2000-01-01 00:00:30.5", 1.0)), "2000-01-01T00:01:31Z");
  EXPECT_DOUBLE_EQ(decode("seconds since 1970-01-01 00:00:00.25", 0.0), 0.25);
  // A local reference time with an offset: 00:00 at +02:00 is 22:00 UTC the day before.
  EXPECT_EQ(isoUtc(decode("hours since 2020-06-01 00:00:00 +02:00", 0)), "2020-05-31T22:00:00Z");
  EXPECT_EQ(isoUtc(decode("hours since 2020-06-01T00:00:00-0530", 0)), "2020-06-01T05:30:00Z");
  EXPECT_EQ(isoUtc(decode("Days Since 2000-12-31 00:00:00", 8702.125)), "2024-10-28T03:00:00Z");
  EXPECT_EQ(isoUtc(decode("milliseconds since 1970-01-01", 1500.0)), "1970-01-01T00:00:02Z");
}

TEST(CfTime, Int64NanosecondsStayExact) {
  const auto u = parseCfTimeUnits("nanoseconds since 2022-07-27 09:00:00", "proleptic_gregorian",
                                  "ocean_time");
  const double base = cfToUnixSeconds(u, std::int64_t{0});
  EXPECT_EQ(isoUtc(base), "2022-07-27T09:00:00Z");
  // SFBOFS second time: 3,607,031,249,984 ns = 3607.031249984 s.
  EXPECT_NEAR(cfToUnixSeconds(u, std::int64_t{3607031249984}) - base, 3607.031249984, 1e-6);
  // A value beyond 2^53 ns still resolves to the nanosecond part.
  const std::int64_t big = 9'007'199'254'740'993LL;  // 2^53 + 1 ns, ~104 days
  EXPECT_NEAR(cfToUnixSeconds(u, big) - base, 9007199.254740993, 1e-6);
  const auto us = parseCfTimeUnits("microseconds since 1970-01-01", "", "t");
  EXPECT_NEAR(cfToUnixSeconds(us, std::int64_t{-1}), -1e-6, 1e-12);
}

TEST(CfTime, ModelCalendars) {
  // noleap: 365 days after 2001-01-01 is 2002-01-01; 59 days is 1 March.
  EXPECT_EQ(isoUtc(decode("days since 2001-01-01", 365, "noleap")), "2002-01-01T00:00:00Z");
  EXPECT_EQ(isoUtc(decode("days since 2000-01-01", 59, "365_day")), "2000-03-01T00:00:00Z");
  // Gregorian 2000 is a leap year: day 59 is 29 Feb.
  EXPECT_EQ(isoUtc(decode("days since 2000-01-01", 59, "gregorian")), "2000-02-29T00:00:00Z");
  // all_leap: 2001 has a 29 Feb (shown as 1 March in the civil calendar).
  EXPECT_EQ(isoUtc(decode("days since 2001-01-01", 366, "all_leap")), "2002-01-01T00:00:00Z");
  EXPECT_EQ(isoUtc(decode("days since 2001-01-01", 60, "366_day")), "2001-03-01T00:00:00Z");
  // 360_day: a year is 360 days, every month 30.
  EXPECT_EQ(isoUtc(decode("days since 2000-01-01", 360, "360_day")), "2001-01-01T00:00:00Z");
  EXPECT_EQ(isoUtc(decode("days since 2000-01-01", 45, "360_day")), "2000-02-16T00:00:00Z");
  EXPECT_EQ(decode("hours since 2000-01-01", 5, "standard"),
            decode("hours since 2000-01-01", 5, "proleptic_gregorian"));
  EXPECT_EQ(decode("hours since 2000-01-01", 5, "none"), decode("hours since 2000-01-01", 5));
}

TEST(CfTime, BadUnitsNameTheVariable) {
  try {
    parseCfTimeUnits("fortnights since 2000-01-01", "", "ocean_time");
    FAIL() << "no exception";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("ocean_time"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("fortnights"), std::string::npos);
  }
  EXPECT_THROW(parseCfTimeUnits("days", "", "time"), DataError);
  EXPECT_THROW(parseCfTimeUnits("days since yesterday", "", "time"), DataError);
  EXPECT_THROW(parseCfTimeUnits("days since 2000-13-01", "", "time"), DataError);
  EXPECT_THROW(parseCfTimeUnits("days since 2000-01-01", "martian", "time"), DataError);
  EXPECT_THROW(parseCfTimeUnits("", "", "time"), DataError);
}

TEST(CfTime, IsoFormatting) {
  EXPECT_EQ(isoUtc(0), "1970-01-01T00:00:00Z");
  EXPECT_EQ(isoUtc(-1), "1969-12-31T23:59:59Z");
  EXPECT_EQ(isoUtc(1640995200.0 + 19 * 3600 - 1e-6), "2022-01-01T19:00:00Z");
}

}  // namespace
}  // namespace oceanrl
