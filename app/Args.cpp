// SPDX-License-Identifier: GPL-3.0-or-later
#include "Args.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "sim/Environment.h"

namespace oceanrl::cli {
namespace {

bool parseDouble(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

}  // namespace

Args::Args(int argc, char** argv, int first, const std::set<std::string>& valueOptions,
           const std::set<std::string>& switches) {
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) != 0 || a == "--") {
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2);
    std::optional<std::string> inlineValue;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      inlineValue = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (switches.count(name)) {
      if (inlineValue) throw UsageError("--" + name + " takes no value");
      switchesSeen_.insert(name);
    } else if (valueOptions.count(name)) {
      if (inlineValue) {
        values_[name] = *inlineValue;
      } else {
        if (i + 1 >= argc) throw UsageError("--" + name + " needs a value");
        values_[name] = argv[++i];
      }
    } else {
      throw UsageError("unknown option --" + name);
    }
  }
}

bool Args::has(const std::string& name) const {
  return switchesSeen_.count(name) > 0 || values_.count(name) > 0;
}

std::optional<std::string> Args::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::require(const std::string& name) const {
  const auto v = value(name);
  if (!v) throw UsageError("--" + name + " is required");
  return *v;
}

double Args::number(const std::string& name, double fallback) const {
  const auto v = value(name);
  if (!v) return fallback;
  double d = 0;
  if (!parseDouble(*v, &d)) throw UsageError("--" + name + " expects a number, got '" + *v + "'");
  return d;
}

int Args::integer(const std::string& name, int fallback) const {
  const auto v = value(name);
  if (!v) return fallback;
  // Digits are read as an integer (no rounding through double); "1e3" is accepted too.
  errno = 0;
  char* end = nullptr;
  long long n = std::strtoll(v->c_str(), &end, 10);
  const bool integerText = !v->empty() && end == v->c_str() + v->size();
  if (!integerText) {
    double d = 0;
    if (!parseDouble(*v, &d) || d != std::floor(d))
      throw UsageError("--" + name + " expects a whole number, got '" + *v + "'");
    if (std::fabs(d) > 9e18)
      throw SettingsError("--" + name + " " + *v + " is out of range (at most " +
                          std::to_string(INT_MAX) + ")");
    n = static_cast<long long>(d);
  } else if (errno == ERANGE) {
    throw SettingsError("--" + name + " " + *v + " is out of range (at most " +
                        std::to_string(INT_MAX) + ")");
  }
  if (n < INT_MIN || n > INT_MAX)
    throw SettingsError("--" + name + " " + *v + " is out of range (" + std::to_string(INT_MIN) +
                        " to " + std::to_string(INT_MAX) + ")");
  return static_cast<int>(n);
}

std::optional<std::uint64_t> Args::unsignedInteger(const std::string& name) const {
  const auto v = value(name);
  if (!v) return std::nullopt;
  const std::string& t = *v;
  const size_t digits = t.find_first_not_of("0123456789", t[0] == '+' || t[0] == '-' ? 1 : 0);
  if (t.empty() || digits != std::string::npos || t == "+" || t == "-")
    throw UsageError("--" + name + " expects a whole number, got '" + t + "'");
  if (t[0] == '-')
    throw SettingsError("--" + name + " must be a whole number from 0 to " +
                        std::to_string(UINT64_MAX) + ", got " + t);
  errno = 0;
  const unsigned long long n = std::strtoull(t.c_str(), nullptr, 10);
  if (errno == ERANGE)
    throw SettingsError("--" + name + " must be a whole number from 0 to " +
                        std::to_string(UINT64_MAX) + ", got " + t);
  return static_cast<std::uint64_t>(n);
}

std::optional<LonLat> Args::lonLat(const std::string& name) const {
  const auto v = value(name);
  if (!v) return std::nullopt;
  return parseLonLat(*v, "--" + name);
}

LonLat parseLonLat(const std::string& text, const std::string& what) {
  const auto comma = text.find(',');
  double lon = 0, lat = 0;
  if (comma == std::string::npos || !parseDouble(text.substr(0, comma), &lon) ||
      !parseDouble(text.substr(comma + 1), &lat))
    throw UsageError(what + " expects LON,LAT in degrees (e.g. -118.5,33.4), got '" + text + "'");
  if (lat < -90 || lat > 90 || lon < -360 || lon > 360)
    throw UsageError(what + " " + text + " is not a valid longitude,latitude");
  return {lon, lat};
}

}  // namespace oceanrl::cli
