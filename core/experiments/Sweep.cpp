// SPDX-License-Identifier: GPL-3.0-or-later
#include "experiments/Sweep.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>

#include "io/ConfigJson.h"
#include "io/JsonText.h"
#include "sim/Environment.h"

namespace oceanrl {
namespace {

using nlohmann::json;

constexpr const char* kSections[] = {"data", "mission", "vehicle", "environment", "learner"};

std::string slug(const std::string& text) {
  std::string out;
  for (const char c : text)
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') out += c;
  return out.empty() ? "x" : out;
}

// A condition's label starts the names of its run folders: a plain name, never a path
// ("../../x" would name a hidden folder) nor hidden.
void requirePlainLabel(const std::string& label) {
  const bool plain = !label.empty() && label[0] != '.' &&
                     label.find_first_of(std::string("/\\\0", 3)) == std::string::npos &&
                     slug(label)[0] != '.';
  if (!plain)
    throw SettingsError("sweep: condition label '" + label +
                        "' is not a plain name; a label names the run folders, so it may not "
                        "be empty, hold '/' or '\\', or start with '.'");
}

// Resolves "epsilon" or "learner.epsilon" to (section, key) against the settings JSON.
std::pair<std::string, std::string> resolveParameter(const std::string& name,
                                                     const json& settings) {
  const auto dot = name.find('.');
  if (dot != std::string::npos) {
    const std::string section = name.substr(0, dot), key = name.substr(dot + 1);
    if (!settings.contains(section) || !settings[section].contains(key))
      throw SettingsError("sweep: unknown parameter '" + name +
                          "' (use a section.key of config.json)");
    return {section, key};
  }
  std::vector<std::string> found;
  for (const char* section : kSections)
    if (settings[section].contains(name)) found.push_back(section);
  if (found.empty())
    throw SettingsError("sweep: unknown parameter '" + name + "' (use a key of config.json)");
  if (found.size() > 1)
    throw SettingsError("sweep: parameter '" + name + "' is ambiguous; write " + found[0] + "." +
                        name);
  return {found[0], name};
}

}  // namespace

std::string sweepValueText(const json& value) {
  if (value.is_null()) return "";
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number_float()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", value.get<double>());
    return buf;
  }
  return value.dump();
}

SweepPlan SweepPlan::fromJson(const json& config) {
  if (!config.is_object()) throw SettingsError("sweep: the config must be a JSON object");
  for (const auto& item : config.items()) {
    static const std::set<std::string> kKeys{"name",  "title",      "description", "base",
                                             "seeds", "conditions", "parameters",  "caption"};
    if (!kKeys.count(item.key())) throw SettingsError("sweep: unknown key '" + item.key() + "'");
  }
  for (const char* key : {"name", "title", "description", "caption"})
    if (config.contains(key) && !config[key].is_string())
      throw SettingsError(std::string("sweep: ") + key + " must be a string");
  if (config.contains("name"))
    requireNoNulCharacter(config["name"].get<std::string>(), "sweep: name");
  SweepPlan plan;
  plan.config_ = config;
  plan.name_ = config.value("name", std::string("sweep"));
  RunSettings base;
  if (config.contains("base")) {
    try {
      base = settingsFromJson(config["base"]);
    } catch (const SettingsError& e) {
      throw SettingsError(std::string("sweep: base: ") + e.what());
    }
  }

  if (config.contains("seeds")) {
    const json& s = config["seeds"];
    if (s.is_number_integer()) {
      // A count: seeds 1..n. Checked in 64 bits before anything is allocated.
      const bool positive =
          s.is_number_unsigned() ? s.get<std::uint64_t>() >= 1 : s.get<std::int64_t>() >= 1;
      if (!positive) throw SettingsError("sweep: seeds must be a count >= 1 or a list of seeds");
      if (s.get<std::uint64_t>() > std::uint64_t(kMaxSweepRuns))
        throw SettingsError("sweep: seeds " + s.dump() + " is more than the " +
                            std::to_string(kMaxSweepRuns) + " runs a study may have");
      const auto count = static_cast<int>(s.get<std::uint64_t>());
      for (int k = 1; k <= count; ++k) plan.seeds_.push_back(static_cast<std::uint64_t>(k));
    } else if (s.is_array() && !s.empty()) {
      if (s.size() > static_cast<size_t>(kMaxSweepRuns))
        throw SettingsError("sweep: " + std::to_string(s.size()) + " seeds are more than the " +
                            std::to_string(kMaxSweepRuns) + " runs a study may have");
      std::set<std::uint64_t> seen;
      for (const json& v : s) {
        // nlohmann keeps integers above INT64_MAX as uint64: every seed is taken exactly.
        if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
          throw SettingsError("sweep: seeds must be whole numbers from 0 to " +
                              std::to_string(UINT64_MAX) + ", got " + v.dump());
        const std::uint64_t seed = v.get<std::uint64_t>();
        if (!seen.insert(seed).second)
          throw SettingsError("sweep: seed " + std::to_string(seed) +
                              " is listed twice; each seed names a run folder, so give each "
                              "once");
        plan.seeds_.push_back(seed);
      }
    } else {
      throw SettingsError("sweep: seeds must be a count >= 1 or a list of seeds");
    }
  } else {
    plan.seeds_.push_back(base.learner.seed);
  }

  struct Condition {
    std::string label;
    json settings;
  };
  std::vector<Condition> conditions;
  if (config.contains("conditions")) {
    if (!config["conditions"].is_array() || config["conditions"].empty())
      throw SettingsError("sweep: conditions must be a non-empty list");
    for (const json& c : config["conditions"]) {
      if (!c.is_object() || !c.contains("label") || !c["label"].is_string())
        throw SettingsError("sweep: every condition needs a \"label\" string");
      requireNoNulCharacter(c["label"].get<std::string>(), "sweep: a condition's label");
      requirePlainLabel(c["label"].get<std::string>());
      for (const auto& item : c.items())
        if (item.key() != "label" && item.key() != "settings")
          throw SettingsError("sweep: unknown key '" + item.key() + "' in condition " +
                              c["label"].get<std::string>());
      conditions.push_back({c["label"], c.value("settings", json::object())});
    }
  } else {
    conditions.push_back({"base", json::object()});
  }

  struct Parameter {
    std::string name;
    std::vector<json> values;
  };
  std::vector<Parameter> parameters;
  if (config.contains("parameters")) {
    if (!config["parameters"].is_array()) throw SettingsError("sweep: parameters must be a list");
    for (const json& p : config["parameters"]) {
      if (!p.is_object() || !p.contains("name") || !p["name"].is_string() ||
          !p.contains("values") || !p["values"].is_array() || p["values"].empty())
        throw SettingsError(
            "sweep: every parameter needs a \"name\" and a non-empty \"values\" list");
      requireNoNulCharacter(p["name"].get<std::string>(), "sweep: a parameter's name");
      parameters.push_back({p["name"], std::vector<json>(p["values"].begin(), p["values"].end())});
    }
  }

  std::set<std::string> names;
  for (const Condition& c : conditions) {
    json conditionJson = settingsToJson(base);
    try {
      conditionJson = settingsToJson(settingsFromJson(c.settings, base));
    } catch (const SettingsError& e) {
      throw SettingsError("sweep: condition " + c.label + ": " + e.what());
    }
    auto addPoint = [&](const std::string& section, const std::string& key, const json& value) {
      json j = conditionJson;
      if (!section.empty()) j[section][key] = value;
      SweepPoint p;
      p.index = static_cast<int>(plan.points_.size());
      p.condition = c.label;
      p.section = section;
      p.parameter = key;
      p.value = value;
      p.name =
          slug(c.label) + (key.empty() ? "" : "_" + slug(key) + "_" + slug(sweepValueText(value)));
      if (!names.insert(p.name).second)
        throw SettingsError("sweep: two points are both named " + p.name +
                            " (repeated value or condition label?)");
      try {
        p.settings = settingsFromJson(j);
      } catch (const SettingsError& e) {
        throw SettingsError("sweep: point " + p.name + ": " + e.what());
      }
      const auto problems = p.settings.validate();
      if (!problems.empty())
        throw SettingsError("sweep: point " + p.name + ": " + problems.front());
      plan.points_.push_back(std::move(p));
    };
    auto checkSize = [&](size_t morePoints) {
      const std::uint64_t runs =
          (std::uint64_t(plan.points_.size()) + morePoints) * std::uint64_t(plan.seeds_.size());
      if (runs > std::uint64_t(kMaxSweepRuns))
        throw SettingsError("sweep: the study expands to " + std::to_string(runs) +
                            " runs or more (points x seeds); a study may have at most " +
                            std::to_string(kMaxSweepRuns));
    };
    checkSize(parameters.empty() ? 1 : 0);
    if (parameters.empty()) addPoint("", "", nullptr);
    for (const Parameter& param : parameters) {
      checkSize(param.values.size());
      const auto [section, key] = resolveParameter(param.name, conditionJson);
      for (const json& v : param.values) addPoint(section, key, v);
    }
  }
  plan.buildRuns();
  return plan;
}

void SweepPlan::buildRuns() {
  runs_.clear();
  for (const SweepPoint& p : points_) {
    for (const std::uint64_t seed : seeds_) {
      SweepRunSpec r;
      r.index = static_cast<int>(runs_.size());
      r.point = p.index;
      r.seed = seed;
      r.name = p.name + "_seed" + std::to_string(seed);
      r.settings = p.settings;
      r.settings.learner.seed = seed;
      runs_.push_back(std::move(r));
    }
  }
}

std::vector<int> SweepPlan::runsOfPoint(int point) const {
  std::vector<int> out;
  for (const SweepRunSpec& r : runs_)
    if (r.point == point) out.push_back(r.index);
  return out;
}

void SweepPlan::overrideEpisodes(int episodes) {
  if (episodes < 1 || episodes > SettingsLimits::kMaxEpisodes)
    throw SettingsError("sweep: --episodes must be between 1 and " +
                        std::to_string(SettingsLimits::kMaxEpisodes) + ", got " +
                        std::to_string(episodes));
  for (SweepPoint& p : points_) p.settings.learner.episodes = episodes;
  config_["base"]["learner"]["episodes"] = episodes;
  buildRuns();
}

void SweepPlan::overrideSeeds(int count) {
  if (count < 1) throw SettingsError("sweep: --seeds must be >= 1, got " + std::to_string(count));
  if (std::uint64_t(count) * points_.size() > std::uint64_t(kMaxSweepRuns))
    throw SettingsError("sweep: --seeds " + std::to_string(count) + " expands the study to " +
                        std::to_string(std::uint64_t(count) * points_.size()) +
                        " runs; a study may have at most " + std::to_string(kMaxSweepRuns));
  seeds_.clear();
  for (int k = 1; k <= count; ++k) seeds_.push_back(static_cast<std::uint64_t>(k));
  config_["seeds"] = count;
  buildRuns();
}

}  // namespace oceanrl
