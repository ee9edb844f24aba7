// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/ConfigJson.h"

#include <algorithm>
#include <climits>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "io/DataChecksums.h"
#include "io/InputFile.h"
#include "io/JsonText.h"
#include "sim/Environment.h"
#include "sim/SettingsSchema.h"

namespace oceanrl {
namespace {

using nlohmann::json;
using T = SettingType;

// Exactly -1 is how config.json and policy.nc files written before null spelled "not set";
// they still read as such. Any other value is kept, so validate() refuses a negative one.
constexpr double kLegacyUnset = -1.0;

json toJson(const SettingDescriptor& d, const SettingValue& v) {
  switch (d.type) {
    case T::Int:
      return std::get<int>(v);
    case T::UInt64:
      return std::get<std::uint64_t>(v);
    case T::Double:
      return std::get<double>(v);
    case T::OptionalDouble: {
      // null: not set (the key is kept so studies can sweep it)
      const auto& o = std::get<std::optional<double>>(v);
      return o ? json(*o) : json(nullptr);
    }
    case T::Bool:
      return std::get<bool>(v);
    case T::Enum:
      return formatSettingValue(d, v);
    case T::LonLat:
      return json::array({std::get<LonLat>(v).lon, std::get<LonLat>(v).lat});
    case T::IntRange: {
      const auto [first, last] = std::get<std::pair<int, int>>(v);
      return json::array({first, last});
    }
    case T::String:
      return std::get<std::string>(v);
  }
  return nullptr;
}

[[noreturn]] void fail(const SettingDescriptor& d, const std::string& expected) {
  throw SettingsError("config: " + d.path() + " must be " + expected);
}

// "\"stay\" or \"end\"": the names of an enum setting for a message.
std::string quotedNames(const SettingDescriptor& d) {
  std::string s;
  for (size_t i = 0; i < d.names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == d.names.size() ? " or " : ", ") + ("\"" + d.names[i] + "\"");
  return s;
}

// The int in `v` (an integer of setting `d`; `whole` is the setting's value, for the
// message). Unsigned values above INT64_MAX and signed ones outside int: named as written,
// never wrapped.
int wholeNumber(const SettingDescriptor& d, const json& v, const json& whole) {
  const bool fits = v.is_number_unsigned()
                        ? v.get<std::uint64_t>() <= std::uint64_t(INT_MAX)
                        : v.get<std::int64_t>() >= INT_MIN && v.get<std::int64_t>() <= INT_MAX;
  if (!fits)
    throw SettingsError("config: " + d.path() + " " + whole.dump() + " is out of range (" +
                        std::to_string(INT_MIN) + " to " + std::to_string(INT_MAX) + ")");
  return static_cast<int>(v.get<std::int64_t>());
}

// The value `v` gives setting `d`; nullopt keeps the current one (an empty enum name).
// Throws SettingsError naming the key for a value of the wrong type.
std::optional<SettingValue> fromJson(const SettingDescriptor& d, const json& v) {
  switch (d.type) {
    case T::Int:
      if (!v.is_number_integer()) fail(d, "a whole number");
      return wholeNumber(d, v, v);
    case T::UInt64:
      // nlohmann keeps integers above INT64_MAX as uint64: every seed reads back exactly.
      if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
        fail(d, "a whole number from 0 to 18446744073709551615");
      return v.get<std::uint64_t>();
    case T::Double:
      if (!v.is_number()) fail(d, "a number");
      return v.get<double>();
    case T::OptionalDouble: {
      if (v.is_null()) return std::optional<double>{};
      if (!v.is_number()) fail(d, "a number, or null (or left out) for none");
      const double x = v.get<double>();
      return x == kLegacyUnset ? std::optional<double>{} : std::optional<double>{x};
    }
    case T::Bool:
      if (!v.is_boolean()) fail(d, "true or false");
      return v.get<bool>();
    case T::Enum: {
      if (!v.is_string()) fail(d, "a string");
      const std::string name = v.get<std::string>();
      if (name.empty()) return std::nullopt;
      for (size_t i = 0; i < d.names.size(); ++i)
        if (d.names[i] == name) return static_cast<int>(i);
      fail(d, quotedNames(d));
    }
    case T::LonLat:
      if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
        fail(d, "[lon, lat] in degrees");
      return LonLat{v[0].get<double>(), v[1].get<double>()};
    case T::IntRange:
      if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer())
        fail(d, "[first, last] model time indices");
      return std::pair<int, int>{wholeNumber(d, v[0], v), wholeNumber(d, v[1], v)};
    case T::String:
      if (!v.is_string()) fail(d, "a string");
      requireNoNulCharacter(v.get<std::string>(), "config: " + d.path());
      return v.get<std::string>();
  }
  return std::nullopt;
}

}  // namespace

json settingsToJson(const RunSettings& s,
                    const std::function<bool(const SettingDescriptor&)>& include) {
  json j = json::object();
  for (const SettingDescriptor& d : settingsSchema()) {
    if (include && !include(d)) continue;
    const SettingValue v = d.get(s);
    if (d.omitUnset && !d.isSet(v)) continue;
    j[d.section][d.key] = toJson(d, v);
  }
  return j;
}

json settingsToJson(const RunSettings& s) { return settingsToJson(s, nullptr); }

RunSettings settingsFromJson(const json& j, const RunSettings& base) {
  RunSettings s = base;
  if (!j.is_object()) throw SettingsError("config: the top level must be a JSON object");
  if (const auto v = j.find("version"); v != j.end()) {
    const bool known = v->is_number_unsigned()  ? v->get<std::uint64_t>() == kConfigVersion
                       : v->is_number_integer() ? v->get<std::int64_t>() == kConfigVersion
                                                : false;
    if (!known)
      throw SettingsError("config: version " + v->dump() +
                          " is not known; this oceanrl reads "
                          "version " +
                          std::to_string(kConfigVersion) + " (written by another oceanrl?)");
  }
  if (const auto v = j.find("program"); v != j.end() && !v->is_string())
    throw SettingsError("config: program must be a string");
  const std::vector<std::string>& sections = settingSections();
  for (const std::string& name : sections)
    if (j.contains(name) && !j[name].is_object())
      throw SettingsError("config: " + name + " must be an object");
  for (const std::string& name : sections) {
    const auto section = j.find(name);
    if (section == j.end()) continue;
    std::set<std::string> known;
    for (const SettingDescriptor& d : settingsSchema()) {
      if (d.section != name) continue;
      known.insert(d.key);
      if (const auto v = section->find(d.key); v != section->end())
        if (const auto value = fromJson(d, *v)) d.set(s, *value);
    }
    // Every key must be a setting: a typo never runs silently with a default.
    for (const auto& item : section->items())
      if (!known.count(item.key()))
        throw SettingsError("config: unknown setting '" + name + "." + item.key() + "'");
  }
  for (const auto& item : j.items())
    if (item.key() != "version" && item.key() != "program" && item.key() != kDataChecksumsKey &&
        std::find(sections.begin(), sections.end(), item.key()) == sections.end())
      throw SettingsError("config: unknown setting '" + item.key() + "'");
  return s;
}

json readJsonFile(const std::string& path) {
  // Opened without blocking and refused unless a regular file (a FIFO or /dev/zero never
  // ends); read with a hard limit (core/io/InputFile).
  const std::string text = readSettingsFile(path, "config file", kMaxJsonFileBytes);
  return parseJsonText(text, path);
}

}  // namespace oceanrl
