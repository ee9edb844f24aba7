// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "Errors.h"
#include "ocean/Projection.h"

namespace oceanrl::cli {

using oceanrl::UsageError;  // core/Errors.h

// `--name value` options and `--flag` switches after a subcommand. Every option must be
// declared, so a typo is reported instead of silently ignored.
class Args {
 public:
  // valueOptions take a value (`--episodes 10`, `--episodes=10`); switches take none.
  Args(int argc, char** argv, int first, const std::set<std::string>& valueOptions,
       const std::set<std::string>& switches);

  bool has(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  std::string require(const std::string& name) const;
  double number(const std::string& name, double fallback) const;
  // A whole number; UsageError for text that is not one, SettingsError (exit 1) for one
  // outside int.
  int integer(const std::string& name, int fallback) const;
  // A whole number from 0 to UINT64_MAX read exactly (seeds); nullopt when absent.
  std::optional<std::uint64_t> unsignedInteger(const std::string& name) const;
  std::optional<LonLat> lonLat(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> switchesSeen_;
  std::vector<std::string> positional_;
};

// "LON,LAT" -> LonLat; throws UsageError naming `what` on anything else.
LonLat parseLonLat(const std::string& text, const std::string& what);

}  // namespace oceanrl::cli
