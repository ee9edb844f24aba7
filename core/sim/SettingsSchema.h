// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "sim/Settings.h"

namespace oceanrl {

// One description of every setting of RunSettings, which config.json, the command line and
// its --help, validate(), the presets and the app's panel all iterate. RunSettings stays the
// plain struct the hot loop reads; a descriptor reaches into it through get/set.
// A new setting: a member in Settings.h and one entry in settingsSchema() (SettingsSchema.cpp).

enum class SettingType {
  Int,
  UInt64,
  Double,
  OptionalDouble,
  Bool,
  Enum,
  LonLat,
  IntRange,
  String
};
// Where a setting shows: the --help block and the panel's section. The Data group (file,
// layer, hour) is chosen in the app's window, not in the panel.
enum class SettingGroup { Data, Mission, Vehicle, Episode, Learner };

// A value of any setting. Enum: the index into `names` (the enumerator's value); IntRange:
// first and last, (-1, -1) when unset; OptionalDouble: nullopt when unset.
using SettingValue = std::variant<int, std::uint64_t, double, std::optional<double>, bool,
                                  std::string, LonLat, std::pair<int, int>>;

// The valid values of a number: min and max, each included unless open. Unbounded sides
// are infinite. Doubles must also be finite.
struct SettingRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool minOpen = false, maxOpen = false;
  bool hasMin() const { return min > -std::numeric_limits<double>::infinity(); }
  bool hasMax() const { return max < std::numeric_limits<double>::infinity(); }
  bool contains(double v) const;
};

// Longitudes and latitudes a mission point may have (validate() and the panel).
inline constexpr SettingRange kLongitudeRange{-360.0, 360.0};
inline constexpr SettingRange kLatitudeRange{-90.0, 90.0};

struct SettingDescriptor {
  const char* section = "";  // config.json object: data, mission, vehicle, environment, learner
  const char* key = "";      // key inside it
  std::string flag;          // command-line option without "--" ("" for none); Bool: a switch
                             // that sets true
  const char* label = "";    // the setting in messages: "max steps", "final epsilon"
  const char* title = "";    // the panel's label
  const char* help = "";     // one line for --help and the panel's tooltip
  std::string metavar;       // --help's value name: "LON,LAT"
  const char* unit = "";     // "m", "m/s", "s", "degrees"
  const char* note = "";     // said after the range in messages: "positive down"
  SettingType type = SettingType::Int;
  SettingGroup group = SettingGroup::Learner;
  SettingRange range;
  std::vector<std::string> names;   // Enum: the spellings in config.json and on the command line
  std::vector<std::string> labels;  // Enum: the panel's words for them (empty: the names)
  int decimals = 3;                 // the panel's precision and step
  double step = 1.0;
  bool omitUnset = false;  // config.json leaves it out when unset (empty string, no range)
  // String: what the panel offers besides typing. `choices`: the usual values; `files`: a
  // file dialog with this filter ("NetCDF (*.nc)"), several files joined by ',' when
  // `severalFiles`.
  std::vector<std::string> choices;
  const char* files = nullptr;
  bool severalFiles = false;
  // Checked by validate() only when this holds (depth: not at the surface); nullptr: always.
  bool (*applies)(const RunSettings&) = nullptr;
  SettingValue (*get)(const RunSettings&) = nullptr;
  // Converts numbers to the setting's type (a preset's 0.0 for an optional, 40 for a double).
  void (*set)(RunSettings&, const SettingValue&) = nullptr;

  std::string path() const { return std::string(section) + "." + key; }  // "learner.alpha"
  SettingValue defaultValue() const { return get(RunSettings{}); }
  bool isSet(const SettingValue& v) const;  // false for an empty string, no range or no value
};

// Every setting, in the order of --help and the panel.
const std::vector<SettingDescriptor>& settingsSchema();
// The descriptor of "section.key"; nullptr if there is none.
const SettingDescriptor* findSetting(const std::string& path);
// The config.json sections, in schema order.
const std::vector<std::string>& settingSections();
const char* toString(SettingGroup g);  // "data", "mission", ...

// The command-line spelling of a value: "0.7", "-118.7,33.38", "goal-relative", "3,7".
std::string formatSettingValue(const SettingDescriptor& d, const SettingValue& v);
// "in [0, 1]", "> 0 m/s", "between 1 and 64": the valid values, in words; empty if any.
std::string describeRange(const SettingDescriptor& d);
// The message validate() gives for a value outside the descriptor's range, or nullopt.
std::optional<std::string> settingProblem(const SettingDescriptor& d, const SettingValue& v);

}  // namespace oceanrl
