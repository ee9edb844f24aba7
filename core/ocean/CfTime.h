// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <string>

namespace oceanrl {

// The CF calendars (CF conventions 4.4.1). The real-world calendars differ in how a date
// is written, not in how time passes: "standard" (= "gregorian", the default) writes dates
// before 1582-10-15 in the Julian calendar and later ones in the Gregorian, so "days since
// 0001-01-01" starts two days before proleptic Gregorian 0001-01-01; "proleptic_gregorian"
// uses Gregorian rules throughout; "julian" uses Julian rules throughout. Their dates become
// true instants (Unix seconds, shown in the proleptic Gregorian calendar, as UTC is). The
// model calendars noleap/365_day, all_leap/366_day and 360_day count fixed-length years;
// their dates are shown as the same civil date (360_day 30 Feb rolls into March).
// Years are as cftime (1.6) writes them: standard and julian have no year 0 (-1 is 1 BC);
// proleptic_gregorian (ISO 8601) and the model calendars count a year 0.
enum class CfCalendar { kStandard, kProlepticGregorian, kJulian, kNoLeap, kAllLeap, kDay360 };

// "UNIT since DATE" decoded once per time variable, then applied to every value.
struct CfTimeUnits {
  std::int64_t nanosecondsPerUnit = 1'000'000'000;  // exact for ns ... days
  CfCalendar calendar = CfCalendar::kStandard;
  // Reference date as written, in the file's calendar.
  int year = 1970, month = 1, day = 1;
  double secondOfDay = 0.0;       // hh:mm:ss(.fff)
  double utcOffsetSeconds = 0.0;  // "+hh:mm" suffix; subtract to get UTC
};

// Parses CF time units ("days since 1980-1-1 00:00:00", "hours since 2011-10-01T00:00:00Z",
// "nanoseconds since 2022-07-27 09:00:00", ...) and a calendar attribute (empty = standard).
// Throws DataError naming `variableName` when the text cannot be understood.
CfTimeUnits parseCfTimeUnits(const std::string& units, const std::string& calendar,
                             const std::string& variableName);

// Seconds since 1970-01-01T00:00:00Z for one value of the time variable. The integer
// overload keeps int64 counts (e.g. nanoseconds) exact instead of going through double.
double cfToUnixSeconds(const CfTimeUnits& units, double value);
double cfToUnixSeconds(const CfTimeUnits& units, std::int64_t value);

// "2022-01-01T19:00:00Z" (rounded to the nearest second).
std::string isoUtc(double unixSeconds);

// Days since 1970-01-01 (proleptic Gregorian) of a date of the Julian calendar, with
// astronomical year numbering (year 0 = 1 BC); out-of-range days/months roll over.
std::int64_t daysFromJulian(int year, int month, int day);

// Proleptic Gregorian day number: days since 1970-01-01 for a civil date. Out-of-range
// days/months roll over (2021-02-30 == 2021-03-02), which 360_day dates rely on.
std::int64_t daysFromCivil(int year, int month, int day);

}  // namespace oceanrl
