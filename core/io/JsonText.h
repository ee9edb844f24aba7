// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace oceanrl {

// The one way oceanrl reads JSON text: config files, study files, a run's config.json and
// summary.json, a study's sweep.json, a policy's config_json attribute, a folder's marker and
// the app's saved settings all go through parseJsonText.
//
// No real file nests deeper than a few levels; nlohmann's dump, copy and destructor recurse
// once per level, so a value nested 300,000 deep would overflow the stack. The parser
// refuses the first container deeper than kMaxJsonDepth before building it, so no deep value
// ever exists in memory.
inline constexpr int kMaxJsonDepth = 64;

// Parses `text`; `name` (a file's path, or "saved settings") starts every message. Throws
// SettingsError:
//   "NAME is not valid JSON (line L, column C)"
//   "NAME: JSON nested deeper than 64 levels"
//   "NAME: key 'alpha' appears twice in learner" (an object's key given twice: JSON lets the
//   last one win silently, which hides a typo or an edit that was meant to replace it)
nlohmann::json parseJsonText(std::string_view text, const std::string& name);

// The whole number `v` holds when it fits an int, else nullopt (never wrapped: 2^32 is not 0).
std::optional<int> intOfJson(const nlohmann::json& v);

// A string from a JSON file used as a path or a name: one holding "\u0000" would be used cut
// at that character by the system but recorded whole. Throws SettingsError
// "WHAT holds the character \u0000, which no file or folder name can hold".
void requireNoNulCharacter(const std::string& value, const std::string& what);

}  // namespace oceanrl
