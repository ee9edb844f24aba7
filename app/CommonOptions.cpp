// SPDX-License-Identifier: GPL-3.0-or-later
#include "CommonOptions.h"

#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <ios>
#include <mutex>
#include <netcdf>
#include <new>
#include <nlohmann/json.hpp>
#include <set>

#include "io/LiveOutputs.h"
#include "ocean/DataFiles.h"
#include "ocean/FileSeries.h"
#include "ocean/OceanReader.h"
#include "sim/Environment.h"
#include "sim/Presets.h"
#include "sim/RunData.h"
#include "sim/SettingsSchema.h"

namespace oceanrl::cli {
namespace fs = std::filesystem;

namespace {

bool isDataSetting(const SettingDescriptor& d) { return std::strcmp(d.section, "data") == 0; }

// "goal-relative or incremental", "a, b or c": the names of an enum setting.
std::string joinedNames(const SettingDescriptor& d) {
  std::string s;
  for (size_t i = 0; i < d.names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == d.names.size() ? " or " : ", ") + d.names[i];
  return s;
}

// "FIRST,LAST" model time indices, each read as a whole number and checked against int
// before narrowing, so 4294967296 is refused as typed and never runs as hour 0.
std::pair<int, int> timeRangeOf(const std::string& flag, const std::string& text) {
  const auto comma = text.find(',');
  long long n[2] = {-1, -1};
  bool beyond = false;
  for (int k = 0; k < 2; ++k) {
    const std::string part = comma == std::string::npos
                                 ? std::string()
                                 : (k == 0 ? text.substr(0, comma) : text.substr(comma + 1));
    const bool digits = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
    if (!digits)
      throw UsageError("--" + flag + " expects FIRST,LAST model time indices (0 <= FIRST <= " +
                       "LAST), got '" + text + "'");
    errno = 0;
    n[k] = std::strtoll(part.c_str(), nullptr, 10);
    beyond = beyond || errno == ERANGE || n[k] > INT_MAX;
  }
  if (beyond)
    throw SettingsError("--" + flag + " " + text +
                        " is out of range: model time indices are 0 to " + std::to_string(INT_MAX));
  if (n[1] < n[0])
    throw UsageError("--" + flag + " expects FIRST,LAST model time indices (0 <= FIRST <= " +
                     "LAST), got '" + text + "'");
  return {static_cast<int>(n[0]), static_cast<int>(n[1])};
}

// The value of option --FLAG for setting `d`, read by the setting's type.
SettingValue optionValue(const Args& a, const SettingDescriptor& d) {
  const std::string& flag = d.flag;
  const std::string text = a.value(flag).value_or("");
  switch (d.type) {
    case SettingType::Int:
      return a.integer(flag, 0);
    case SettingType::UInt64:
      return *a.unsignedInteger(flag);
    case SettingType::Double:
      return a.number(flag, 0.0);
    // Given = this value; validate() refuses one outside the range.
    case SettingType::OptionalDouble:
      return std::optional<double>(a.number(flag, 0.0));
    case SettingType::Bool:
      return true;  // a switch
    case SettingType::LonLat:
      return *a.lonLat(flag);
    case SettingType::Enum:
      for (size_t i = 0; i < d.names.size(); ++i)
        if (d.names[i] == text) return static_cast<int>(i);
      throw UsageError("--" + flag + " must be " + joinedNames(d) + ", got '" + text + "'");
    case SettingType::IntRange:
      return timeRangeOf(flag, text);
    case SettingType::String:
      try {
        (void)nlohmann::json(text).dump();  // config.json records the file name, as UTF-8 text
      } catch (const nlohmann::json::type_error&) {
        throw UsageError("--" + flag +
                         ": the file name is not valid UTF-8 text, so the run could not "
                         "record it in config.json; rename the file");
      }
      return text;
  }
  return {};
}

// Applies every option given for the settings `which` accepts.
void applyOptions(const Args& a, RunSettings* s, bool (*which)(const SettingDescriptor&)) {
  for (const SettingDescriptor& d : settingsSchema())
    if (!d.flag.empty() && which(d) && a.has(d.flag)) d.set(*s, optionValue(a, d));
}

// "  --flag VALUE            help (default X)", wrapped at 92 columns under the help column.
void helpLine(std::string* out, const std::string& option, std::string text) {
  constexpr size_t kColumn = 26, kWidth = 92;
  std::string line = "  " + option;
  line += line.size() + 2 <= kColumn ? std::string(kColumn - line.size(), ' ') : "  ";
  size_t at = 0;
  while (at < text.size()) {
    const size_t room = kWidth > line.size() ? kWidth - line.size() : 20;
    size_t end = text.size() - at <= room ? text.size() : text.rfind(' ', at + room);
    if (end == std::string::npos || end <= at) end = text.find(' ', at + room);
    if (end == std::string::npos) end = text.size();
    *out += line + text.substr(at, end - at) + "\n";
    at = end + 1;
    line = std::string(kColumn, ' ');
  }
}

}  // namespace

const std::set<std::string>& runValueOptions() {
  static const std::set<std::string> k = [] {
    std::set<std::string> v{"preset", "config"};
    for (const SettingDescriptor& d : settingsSchema())
      if (!d.flag.empty() && d.type != SettingType::Bool) v.insert(d.flag);
    return v;
  }();
  return k;
}

const std::set<std::string>& runSwitches() {
  static const std::set<std::string> k = [] {
    std::set<std::string> v;
    for (const SettingDescriptor& d : settingsSchema())
      if (!d.flag.empty() && d.type == SettingType::Bool) v.insert(d.flag);
    return v;
  }();
  return k;
}

void applyDataOptions(const Args& a, RunSettings* s) {
  if (a.has("surface") && a.has("depth"))
    throw UsageError("give either --surface or --depth, not both");
  if (a.has("time-index") && a.has("time-varying"))
    throw UsageError(
        "give either --time-index or --time-varying; with --time-varying, "
        "--time-index is the start hour only through --config");
  applyOptions(a, s, isDataSetting);
  // A depth is a layer below the surface, and 0 is the surface itself.
  if (a.has("depth")) s->data.surface = s->data.depthMetres == 0.0;
  // The start hour is one of the hours read.
  if (a.has("time-range") && !a.has("time-index") &&
      (s->data.timeIndex < s->data.timeRangeFirst || s->data.timeIndex > s->data.timeRangeLast))
    s->data.timeIndex = s->data.timeRangeFirst;
}

void applyRunOptions(const Args& a, RunSettings* s) {
  if (auto name = a.value("preset")) {
    if (a.has("config"))
      throw UsageError("give either --preset or --config (a config file holds every setting)");
    if (!applyPreset(*name, s)) {
      std::string known;
      for (const Preset& p : presets()) known += (known.empty() ? "" : ", ") + p.name;
      throw UsageError("unknown preset '" + *name + "' (known: " + known + ")");
    }
  }
  applyOptions(a, s, [](const SettingDescriptor& d) { return !isDataSetting(d); });
}

std::string runOptionsHelp() {
  const RunSettings defaults;
  std::string out;
  for (const SettingGroup group : {SettingGroup::Data, SettingGroup::Mission, SettingGroup::Vehicle,
                                   SettingGroup::Episode, SettingGroup::Learner}) {
    out += std::string(toString(group)) + ":\n";
    for (const SettingDescriptor& d : settingsSchema()) {
      if (d.group != group || d.flag.empty()) continue;
      const std::string option = "--" + d.flag + (d.metavar.empty() ? "" : " " + d.metavar);
      std::string text = d.help, choices;
      for (const std::string& name : d.names) choices += (choices.empty() ? "" : " | ") + name;
      const SettingValue v = d.get(defaults);
      if (!choices.empty())
        text += " (" + choices + "; default " + formatSettingValue(d, v) + ")";
      else if (d.type == SettingType::OptionalDouble && !d.isSet(v))
        text += " (default: none)";
      else if (d.type != SettingType::Bool && d.isSet(v))
        text += " (default " + formatSettingValue(d, v) + ")";
      helpLine(&out, option, text);
    }
  }
  helpLine(&out, "--preset NAME", "paper (the defaults) | best (near time-optimal, slower)");
  helpLine(&out, "--config FILE.json", "settings from a run's config.json (flags override it)");
  return out;
}

std::string resolveDataPath(const std::string& path, const std::string& baseDir) {
  if (isFileSeries(path)) {  // each listed file by the same rule; globs as given
    std::string joined;
    for (const std::string& part : seriesFiles(path))
      joined += (joined.empty() ? "" : ",") + resolveDataPath(part, baseDir);
    return joined;
  }
  const DataFileChoice choice = resolveDataFile(path, baseDir);
  if (choice.bundled) {  // said once per name, however often a command resolves it
    static std::mutex mutex;
    static std::set<std::string> said;
    const std::lock_guard<std::mutex> lock(mutex);
    if (said.insert(path).second)
      std::fprintf(stderr, "oceanrl: %s\n", bundledFileNote(path, choice.path).c_str());
  }
  return choice.path;
}

std::shared_ptr<const FlowField> loadField(const RunSettings& s, bool everyTime) {
  return loadRunField(s, resolveDataPath(s.data.path), everyTime);
}

int reportFailure(const char* command) {
  // Ending on a signal, the watcher removed the files this failure is about and says so
  // itself (app/Interrupts.h): this thread only waits for the end.
  while (liveOutputs::exitInProgress()) ::pause();
  try {
    throw;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "oceanrl %s: %s\n(see `oceanrl %s --help`)\n", command, e.what(), command);
    return 2;
  } catch (const DataError& e) {
    std::fprintf(stderr, "oceanrl %s: %s\n", command, e.what());
    return 1;
  } catch (const SettingsError& e) {
    std::fprintf(stderr, "oceanrl %s: %s\n", command, e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "oceanrl %s: out of memory: the settings or files ask for more memory than "
                 "this machine has\n",
                 command);
    return 1;
  } catch (const fs::filesystem_error& e) {
    // The path and the system's reason ("Permission denied"), not the library's wording.
    std::fprintf(stderr, "oceanrl %s: cannot access %s: %s\n", command, e.path1().string().c_str(),
                 e.code().message().c_str());
    return 1;
  } catch (const netCDF::exceptions::NcException&) {
    std::fprintf(stderr,
                 "oceanrl %s: a NetCDF file could not be read or written; it may be truncated, "
                 "damaged or on a full disk\n",
                 command);
    return 1;
  } catch (const nlohmann::json::exception&) {
    std::fprintf(stderr, "oceanrl %s: a JSON file holds a value of an unexpected type\n", command);
    return 1;
  } catch (const std::ios_base::failure&) {
    std::fprintf(stderr, "oceanrl %s: a file could not be read or written\n", command);
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "oceanrl %s: %s\n", command, e.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "oceanrl %s: unexpected failure\n", command);
    return 1;
  }
}

}  // namespace oceanrl::cli
