#pragma once

#include <cstdint>
#include <string>

namespace oceanrl {

// CF calendars that matter for ocean model output. Gregorian, standard and
// proleptic_gregorian differ only before 1582, so all three (and "none") are treated as the
// proleptic Gregorian calendar; model output is never that old.
enum class CfCalendar { kGregorian, kNoLeap, kAllLeap, kDay360 };

// "UNIT since DATE" decoded once per time variable, then applied to every value.
struct CfTimeUnits {
  std::int64_t nanosecondsPerUnit = 1'000'000'000;  // exact for ns ... days
  CfCalendar calendar = CfCalendar::kGregorian;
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

// Proleptic Gregorian day number: days since 1970-01-01 for a civil date. Out-of-range
// days/months roll over (2021-02-30 == 2021-03-02), which 360_day dates rely on.
std::int64_t daysFromCivil(int year, int month, int day);

}  // namespace oceanrl
