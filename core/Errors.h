// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <stdexcept>

namespace oceanrl {

// The failures a user sees, each with one message in the user's words. The command line
// exits with 1 for DataError and SettingsError and with 2 for UsageError.

// A data file that cannot serve, with one message naming the file, the variable and what
// was expected. Every reader failure surfaces as this type (never a netCDF exception).
class DataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A mission or vehicle setting that cannot work (start on land, goal outside the region,
// ...). The message names the setting and what was expected.
class SettingsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A command-line mistake (syntax only: an unknown option, a missing value).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace oceanrl
