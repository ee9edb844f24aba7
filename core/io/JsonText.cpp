// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/JsonText.h"

#include <climits>
#include <cstdint>
#include <set>
#include <vector>

#include "Errors.h"

namespace oceanrl {
namespace {

using nlohmann::json;

// Thrown by the parse callback to stop at once; turned into a SettingsError with the line.
struct Refusal {
  std::string what;
};

// One open container while parsing: an object's keys so far and the key being read.
struct Level {
  bool object = false;
  std::string key;
  std::set<std::string> keys;
};

// "learner", "conditions[].base.learner", or "the top level".
std::string whereOf(const std::vector<Level>& levels) {
  std::string where;
  for (size_t i = 0; i + 1 < levels.size(); ++i) {
    if (levels[i].object)
      where += (where.empty() ? "" : ".") + levels[i].key;
    else
      where += "[]";
  }
  return where.empty() ? "the top level" : where;
}

// The line and column of 1-based byte `byte` of `text`.
std::pair<size_t, size_t> lineAndColumn(std::string_view text, size_t byte) {
  size_t line = 1, column = 1;
  for (size_t k = 0; k + 1 < byte && k < text.size(); ++k) {
    if (text[k] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

}  // namespace

json parseJsonText(std::string_view text, const std::string& name) {
  std::vector<Level> levels;
  levels.reserve(kMaxJsonDepth + 1);
  // depth: how many containers enclose the event (0 for the top-level value). A key event
  // comes at the depth of its object's members, one below the object itself.
  const json::parser_callback_t check = [&levels](int depth, json::parse_event_t event,
                                                  json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (depth >= kMaxJsonDepth)
          throw Refusal{"JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels"};
        levels.resize(static_cast<size_t>(depth));
        levels.push_back(Level{event == json::parse_event_t::object_start, {}, {}});
        break;
      case json::parse_event_t::key: {
        Level& object = levels[static_cast<size_t>(depth) - 1];
        object.key = parsed.get<std::string>();
        if (!object.keys.insert(object.key).second) {
          levels.resize(static_cast<size_t>(depth));
          throw Refusal{"key '" + object.key + "' appears twice in " + whereOf(levels)};
        }
        break;
      }
      default:
        break;
    }
    return true;
  };
  try {
    return json::parse(text.begin(), text.end(), check);
  } catch (const Refusal& r) {
    throw SettingsError(name + ": " + r.what);
  } catch (const json::parse_error& e) {
    const auto [line, column] = lineAndColumn(text, e.byte);
    throw SettingsError(name + " is not valid JSON (line " + std::to_string(line) + ", column " +
                        std::to_string(column) + ")");
  } catch (const json::exception&) {
    throw SettingsError(name + " is not valid JSON");
  }
}

std::optional<int> intOfJson(const json& v) {
  if (v.is_number_unsigned())
    return v.get<std::uint64_t>() <= std::uint64_t(INT_MAX)
               ? std::optional<int>(static_cast<int>(v.get<std::uint64_t>()))
               : std::nullopt;
  if (!v.is_number_integer()) return std::nullopt;
  const std::int64_t n = v.get<std::int64_t>();
  return n >= INT_MIN && n <= INT_MAX ? std::optional<int>(static_cast<int>(n)) : std::nullopt;
}

void requireNoNulCharacter(const std::string& value, const std::string& what) {
  if (value.find('\0') != std::string::npos)
    throw SettingsError(what +
                        " holds the character \\u0000, which no file or folder name can hold");
}

}  // namespace oceanrl
