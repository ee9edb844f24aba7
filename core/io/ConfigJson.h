// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/Settings.h"

namespace oceanrl {

// RunSettings <-> JSON, the format of config.json in every run folder and of --config.
// Reading is strict: an unknown key or a value of the wrong type is a SettingsError naming
// the key, so a typo in a study's config never runs silently with a default.
nlohmann::json settingsToJson(const RunSettings& s);
// Only the settings `include` accepts (a preset file: the panel's settings but the mission).
struct SettingDescriptor;
nlohmann::json settingsToJson(const RunSettings& s,
                              const std::function<bool(const SettingDescriptor&)>& include);
// The "version" of config.json this program writes and reads; another one is refused.
inline constexpr int kConfigVersion = 1;
// A config or study file larger than this is refused before it is read.
inline constexpr std::uintmax_t kMaxJsonFileBytes = 64ull << 20;
// Applies the keys present in `j` over `base` (missing keys keep base's values).
RunSettings settingsFromJson(const nlohmann::json& j, const RunSettings& base = RunSettings{});
// Reads a JSON file; throws SettingsError naming the file on I/O or parse errors.
nlohmann::json readJsonFile(const std::string& path);

}  // namespace oceanrl
