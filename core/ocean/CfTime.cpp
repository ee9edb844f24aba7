// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/CfTime.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "ocean/OceanReader.h"

namespace oceanrl {
namespace {

std::string lowerTrimmed(const std::string& text) {
  std::string out;
  for (char c : text) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto first = out.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = out.find_last_not_of(" \t\r\n");
  return out.substr(first, last - first + 1);
}

[[noreturn]] void badUnits(const std::string& units, const std::string& variableName,
                           const std::string& why) {
  throw DataError("time variable '" + variableName + "': cannot understand units \"" + units +
                  "\" (" + why + "); expected e.g. \"hours since 2000-01-01 00:00:00\"");
}

// Small cursor over the date text; every reader returns false instead of throwing so the
// caller can produce one message that names the variable.
struct Scanner {
  std::string_view text;
  size_t pos = 0;
  bool done() const { return pos >= text.size(); }
  char peek() const { return done() ? '\0' : text[pos]; }
  void skipSpaces() {
    while (!done() && text[pos] == ' ') ++pos;
  }
  bool integer(int& value, int maxDigits = 9) {
    size_t start = pos;
    long long v = 0;
    while (!done() && std::isdigit(static_cast<unsigned char>(text[pos])) &&
           pos - start < static_cast<size_t>(maxDigits)) {
      v = v * 10 + (text[pos] - '0');
      ++pos;
    }
    if (pos == start) return false;
    value = static_cast<int>(v);
    return true;
  }
  bool literal(char c) {
    if (peek() != c) return false;
    ++pos;
    return true;
  }
};

std::int64_t nanosecondsForUnit(const std::string& unit) {
  static const std::pair<const char*, std::int64_t> kUnits[] = {
      {"nanoseconds", 1},
      {"nanosecond", 1},
      {"ns", 1},
      {"microseconds", 1000},
      {"microsecond", 1000},
      {"us", 1000},
      {"milliseconds", 1000000},
      {"millisecond", 1000000},
      {"msec", 1000000},
      {"ms", 1000000},
      {"seconds", 1000000000LL},
      {"second", 1000000000LL},
      {"secs", 1000000000LL},
      {"sec", 1000000000LL},
      {"s", 1000000000LL},
      {"minutes", 60000000000LL},
      {"minute", 60000000000LL},
      {"mins", 60000000000LL},
      {"min", 60000000000LL},
      {"hours", 3600000000000LL},
      {"hour", 3600000000000LL},
      {"hrs", 3600000000000LL},
      {"hr", 3600000000000LL},
      {"h", 3600000000000LL},
      {"days", 86400000000000LL},
      {"day", 86400000000000LL},
      {"d", 86400000000000LL},
  };
  for (const auto& [name, ns] : kUnits)
    if (unit == name) return ns;
  return 0;
}

constexpr int kCumulativeDays[12] = {0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334};
constexpr int kCumulativeLeapDays[12] = {0, 31, 60, 91, 121, 152, 182, 213, 244, 274, 305, 335};

std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
  return q;
}

// Days since year 0 in a calendar with fixed-length years, and back.
std::int64_t fixedCalendarDay(CfCalendar cal, int y, int m, int d) {
  switch (cal) {
    case CfCalendar::kNoLeap:
      return 365LL * y + kCumulativeDays[m - 1] + d - 1;
    case CfCalendar::kAllLeap:
      return 366LL * y + kCumulativeLeapDays[m - 1] + d - 1;
    default:
      return 360LL * y + 30LL * (m - 1) + d - 1;
  }
}

void fixedCalendarDate(CfCalendar cal, std::int64_t dayNumber, int& y, int& m, int& d) {
  const int yearLength = cal == CfCalendar::kNoLeap ? 365 : cal == CfCalendar::kAllLeap ? 366 : 360;
  y = static_cast<int>(floorDiv(dayNumber, yearLength));
  int doy = static_cast<int>(dayNumber - static_cast<std::int64_t>(y) * yearLength);
  if (cal == CfCalendar::kDay360) {
    m = doy / 30 + 1;
    d = doy % 30 + 1;
    return;
  }
  const int* table = cal == CfCalendar::kNoLeap ? kCumulativeDays : kCumulativeLeapDays;
  m = 12;
  while (m > 1 && table[m - 1] > doy) --m;
  d = doy - table[m - 1] + 1;
}

// The standard and julian calendars write no year 0: -1 is 1 BC, astronomical year 0.
int astronomicalYear(int year) { return year < 0 ? year + 1 : year; }

// Days since 1970-01-01 of the reference date of a real-world calendar.
std::int64_t referenceDay(const CfTimeUnits& u) {
  switch (u.calendar) {
    case CfCalendar::kProlepticGregorian:
      return daysFromCivil(u.year, u.month, u.day);  // ISO 8601: has a year 0
    case CfCalendar::kJulian:
      return daysFromJulian(astronomicalYear(u.year), u.month, u.day);
    default: {  // standard: Julian before the 1582-10-15 reform, Gregorian from it
      const bool gregorian =
          u.year > 1582 || (u.year == 1582 && (u.month > 10 || (u.month == 10 && u.day >= 15)));
      return gregorian ? daysFromCivil(u.year, u.month, u.day)
                       : daysFromJulian(astronomicalYear(u.year), u.month, u.day);
    }
  }
}

// Seconds since 1970 of "reference date + (wholeSeconds + fractionSeconds)".
double addToReference(const CfTimeUnits& u, std::int64_t wholeSeconds, double fractionSeconds) {
  // Split the reference second-of-day so the large integer part stays integral.
  const double refWhole = std::floor(u.secondOfDay);
  const double refFraction = u.secondOfDay - refWhole;
  const std::int64_t total = wholeSeconds + static_cast<std::int64_t>(refWhole);
  const std::int64_t dayOffset = floorDiv(total, 86400);
  const std::int64_t secondOfDay = total - dayOffset * 86400;
  std::int64_t unixDay = 0;
  if (u.calendar == CfCalendar::kProlepticGregorian || u.calendar == CfCalendar::kStandard ||
      u.calendar == CfCalendar::kJulian) {
    unixDay = referenceDay(u) + dayOffset;
  } else {
    int y = 0, m = 0, d = 0;
    fixedCalendarDate(u.calendar, fixedCalendarDay(u.calendar, u.year, u.month, u.day) + dayOffset,
                      y, m, d);
    // A date of a model calendar is shown as the same civil date (360_day 30 Feb rolls
    // into March); this keeps displayed dates matching what the modellers wrote.
    unixDay = daysFromCivil(y, m, d);
  }
  return static_cast<double>(unixDay * 86400 + secondOfDay) + (refFraction + fractionSeconds) -
         u.utcOffsetSeconds;
}

}  // namespace

std::int64_t daysFromCivil(int year, int month, int day) {
  // Normalise the month first so that month 13 or 0 roll over; days roll over naturally.
  std::int64_t y = year + floorDiv(month - 1, 12);
  const std::int64_t m = month - 1 - 12 * floorDiv(month - 1, 12) + 1;  // 1..12
  y -= m <= 2;
  const std::int64_t era = floorDiv(y, 400);
  const std::int64_t yoe = y - era * 400;
  const std::int64_t mp = (m + 9) % 12;
  const std::int64_t doy = (153 * mp + 2) / 5;
  const std::int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468 + (day - 1);
}

std::int64_t daysFromJulian(int year, int month, int day) {
  std::int64_t y = year + floorDiv(month - 1, 12);
  const std::int64_t m = month - 1 - 12 * floorDiv(month - 1, 12) + 1;  // 1..12
  // Julian day number (Richards' algorithm, floor division for years before -4800).
  const std::int64_t a = (14 - m) / 12;
  const std::int64_t yy = y + 4800 - a;
  const std::int64_t mm = m + 12 * a - 3;
  const std::int64_t jdn = (153 * mm + 2) / 5 + 365 * yy + floorDiv(yy, 4) - 32083;
  return jdn - 2440588 + day;  // JDN 2440588 is 1970-01-01; day 1 adds nothing
}

CfTimeUnits parseCfTimeUnits(const std::string& unitsText, const std::string& calendarText,
                             const std::string& variableName) {
  CfTimeUnits out;
  const std::string units = lowerTrimmed(unitsText);
  const auto since = units.find(" since ");
  if (units.empty()) badUnits(unitsText, variableName, "no units attribute");
  if (since == std::string::npos) badUnits(unitsText, variableName, "no \"since\"");
  const std::string unitWord = lowerTrimmed(units.substr(0, since));
  out.nanosecondsPerUnit = nanosecondsForUnit(unitWord);
  if (out.nanosecondsPerUnit == 0)
    badUnits(unitsText, variableName, "unknown time unit \"" + unitWord + "\"");

  Scanner s{std::string_view(units).substr(since + 7)};
  s.skipSpaces();
  bool negativeYear = s.literal('-');
  if (!s.integer(out.year, 5) || !s.literal('-') || !s.integer(out.month, 2) || !s.literal('-') ||
      !s.integer(out.day, 2))
    badUnits(unitsText, variableName, "reference date is not YYYY-MM-DD");
  if (negativeYear) out.year = -out.year;
  if (out.month < 1 || out.month > 12 || out.day < 1 || out.day > 31)
    badUnits(unitsText, variableName, "reference date out of range");
  if (s.peek() == 't' || s.peek() == ' ') {
    s.pos++;
    s.skipSpaces();
    int hh = 0, mm = 0, ss = 0;
    if (std::isdigit(static_cast<unsigned char>(s.peek()))) {
      if (!s.integer(hh, 2) || !s.literal(':') || !s.integer(mm, 2))
        badUnits(unitsText, variableName, "reference time is not hh:mm[:ss]");
      double fraction = 0.0;
      if (s.literal(':')) {
        if (!s.integer(ss, 2)) badUnits(unitsText, variableName, "bad seconds");
        if (s.literal('.')) {
          double scale = 0.1;
          while (std::isdigit(static_cast<unsigned char>(s.peek()))) {
            fraction += scale * (s.text[s.pos++] - '0');
            scale *= 0.1;
          }
        }
      }
      if (hh > 24 || mm > 59 || ss > 60) badUnits(unitsText, variableName, "bad time of day");
      out.secondOfDay = hh * 3600.0 + mm * 60.0 + ss + fraction;
    }
  }
  s.skipSpaces();
  // Zone: Z, UTC/GMT, or a numeric offset +h, +hh:mm, -hhmm.
  if (s.literal('z')) {
  } else if (s.text.substr(s.pos, 3) == "utc" || s.text.substr(s.pos, 3) == "gmt") {
    s.pos += 3;
  } else if (s.peek() == '+' || s.peek() == '-') {
    const double sign = s.peek() == '-' ? -1.0 : 1.0;
    s.pos++;
    int first = 0, minutes = 0;
    const size_t start = s.pos;
    if (!s.integer(first, 4)) badUnits(unitsText, variableName, "bad UTC offset");
    int hours = first;
    if (s.pos - start > 2) {  // "+0530"
      hours = first / 100;
      minutes = first % 100;
    } else if (s.literal(':') && !s.integer(minutes, 2)) {
      badUnits(unitsText, variableName, "bad UTC offset");
    }
    out.utcOffsetSeconds = sign * (hours * 3600.0 + minutes * 60.0);
  }
  s.skipSpaces();
  if (!s.done()) badUnits(unitsText, variableName, "unexpected text after the reference date");

  const std::string cal = lowerTrimmed(calendarText);
  if (cal.empty() || cal == "standard" || cal == "gregorian" || cal == "none") {
    out.calendar = CfCalendar::kStandard;
  } else if (cal == "proleptic_gregorian") {
    out.calendar = CfCalendar::kProlepticGregorian;
  } else if (cal == "julian") {
    out.calendar = CfCalendar::kJulian;
  } else if (cal == "noleap" || cal == "365_day") {
    out.calendar = CfCalendar::kNoLeap;
  } else if (cal == "all_leap" || cal == "366_day") {
    out.calendar = CfCalendar::kAllLeap;
  } else if (cal == "360_day") {
    out.calendar = CfCalendar::kDay360;
  } else {
    throw DataError("time variable '" + variableName + "': unknown calendar \"" + calendarText +
                    "\" (known: standard, gregorian, proleptic_gregorian, julian, noleap, "
                    "365_day, all_leap, 366_day, 360_day)");
  }
  const bool noYearZero =
      out.calendar == CfCalendar::kStandard || out.calendar == CfCalendar::kJulian;
  if (noYearZero && out.year == 0)
    badUnits(unitsText, variableName,
             "year 0 does not exist in the " + (cal.empty() ? std::string("standard") : cal) +
                 " calendar (1 BC is year -1)");
  if (out.calendar == CfCalendar::kStandard && out.year == 1582 && out.month == 10 && out.day > 4 &&
      out.day < 15)
    badUnits(unitsText, variableName,
             "1582-10-05 to 1582-10-14 do not exist in the standard calendar (the Gregorian "
             "reform)");
  if (out.calendar == CfCalendar::kDay360 && out.day > 30)
    badUnits(unitsText, variableName, "a 360_day month has 30 days");
  return out;
}

double cfToUnixSeconds(const CfTimeUnits& units, double value) {
  if (!std::isfinite(value)) return value;
  const double seconds = value * (static_cast<double>(units.nanosecondsPerUnit) * 1e-9);
  // Beyond 1e15 s (31 million years) a value is no model time, and would overflow below.
  if (!(std::fabs(seconds) <= 1e15)) return std::nan("");
  const double whole = std::floor(seconds);
  return addToReference(units, static_cast<std::int64_t>(whole), seconds - whole);
}

double cfToUnixSeconds(const CfTimeUnits& units, std::int64_t value) {
  const std::int64_t ns = units.nanosecondsPerUnit;
  if (ns >= 1'000'000'000) {
    std::int64_t seconds = 0;
    if (__builtin_mul_overflow(value, ns / 1'000'000'000, &seconds) ||
        seconds > 1'000'000'000'000'000 || seconds < -1'000'000'000'000'000)
      return std::nan("");  // no model time (see the double overload)
    return addToReference(units, seconds, 0.0);
  }
  const std::int64_t perSecond = 1'000'000'000 / ns;
  const std::int64_t whole = floorDiv(value, perSecond);
  const std::int64_t rest = value - whole * perSecond;
  return addToReference(units, whole, static_cast<double>(rest) / static_cast<double>(perSecond));
}

std::string isoUtc(double unixSeconds) {
  if (!std::isfinite(unixSeconds)) return "invalid time";
  const std::int64_t total = static_cast<std::int64_t>(std::llround(unixSeconds));
  const std::int64_t day = floorDiv(total, 86400);
  const std::int64_t sod = total - day * 86400;
  // Inverse of daysFromCivil (Howard Hinnant's algorithm).
  const std::int64_t z = day + 719468;
  const std::int64_t era = floorDiv(z, 146097);
  const std::int64_t doe = z - era * 146097;
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  std::int64_t y = yoe + era * 400;
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const std::int64_t mp = (5 * doy + 2) / 153;
  const std::int64_t d = doy - (153 * mp + 2) / 5 + 1;
  const std::int64_t m = mp < 10 ? mp + 3 : mp - 9;
  y += m <= 2;
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%04lld-%02lld-%02lldT%02lld:%02lld:%02lldZ",
                static_cast<long long>(y), static_cast<long long>(m), static_cast<long long>(d),
                static_cast<long long>(sod / 3600), static_cast<long long>(sod / 60 % 60),
                static_cast<long long>(sod % 60));
  return buffer;
}

}  // namespace oceanrl
