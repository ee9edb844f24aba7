// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace oceanrl {

// config.json records the SHA-256 of every file its run read, so `train --config
// RUN/config.json` can tell when a data file changed since (and would silently give other
// results). Under this top-level key: {"/absolute/path/file.nc": "hex digest", ...}.
inline constexpr const char* kDataChecksumsKey = "data_sha256";

// The files a run reads: each file of the data setting (a series: every file, globs expanded)
// and the grid file ("" for none). `dataPath` is the path as the run resolved it.
std::vector<std::string> dataFilesOfRun(const std::string& dataPath, const std::string& grid);

// {"ABSOLUTE PATH": "SHA-256", ...} of `files`; "" for a file that cannot be read.
nlohmann::json dataFileChecksums(const std::vector<std::string>& files);

// {"ABSOLUTE PATH": sha} for one file whose checksum the caller has already.
nlohmann::json dataFileChecksum(const std::string& file, const std::string& sha);

// Refuses a run on data that changed: for each file of `now` that `recorded` (the data_sha256
// of config file `configPath`) names with another checksum, SettingsError
// "FILE changed since CONFIG was written: its SHA-256 is now X, the config recorded Y; ...".
// A file `recorded` does not name (the run was given other data) is not checked. A
// data_sha256 that is not an object of strings is a SettingsError naming the config.
void requireUnchangedData(const nlohmann::json& recorded, const nlohmann::json& now,
                          const std::string& configPath);

}  // namespace oceanrl
