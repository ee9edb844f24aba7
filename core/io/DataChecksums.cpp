// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/DataChecksums.h"

#include <filesystem>

#include "Errors.h"
#include "io/Sha256.h"
#include "ocean/FileSeries.h"

namespace oceanrl {
namespace fs = std::filesystem;

namespace {

// The one spelling of a file in data_sha256: absolute and normal, so the same file read from
// another folder (a relative --data, the config given from elsewhere) is found again.
std::string keyOf(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::path(path).lexically_normal().string() : p.string();
}

}  // namespace

std::vector<std::string> dataFilesOfRun(const std::string& dataPath, const std::string& grid) {
  std::vector<std::string> files =
      isFileSeries(dataPath) ? seriesFiles(dataPath) : std::vector<std::string>{dataPath};
  if (!grid.empty()) files.push_back(grid);
  return files;
}

nlohmann::json dataFileChecksums(const std::vector<std::string>& files) {
  nlohmann::json j = nlohmann::json::object();
  for (const std::string& f : files) {
    std::string sha;
    std::error_code ec;
    try {
      // Only a regular file: a device or a FIFO would be read forever (the reader refuses it).
      if (fs::is_regular_file(f, ec)) sha = sha256OfFile(f);
    } catch (const DataError&) {
      sha = "";  // unknown: a later run cannot check it, and says nothing about it
    }
    j[keyOf(f)] = sha;
  }
  return j;
}

nlohmann::json dataFileChecksum(const std::string& file, const std::string& sha) {
  return {{keyOf(file), sha}};
}

void requireUnchangedData(const nlohmann::json& recorded, const nlohmann::json& now,
                          const std::string& configPath) {
  if (!recorded.is_object())
    throw SettingsError(configPath + ": " + kDataChecksumsKey +
                        " must be an object of file: SHA-256 text");
  for (const auto& item : recorded.items())
    if (!item.value().is_string())
      throw SettingsError(configPath + ": " + kDataChecksumsKey + " of " + item.key() +
                          " must be SHA-256 text");
  for (const auto& item : now.items()) {
    const auto was = recorded.find(item.key());
    if (was == recorded.end()) continue;
    const std::string before = was->get<std::string>(), after = item.value().get<std::string>();
    if (before.empty() || before == after) continue;
    throw SettingsError(item.key() + " changed since " + configPath +
                        " was written: its SHA-256 is now " +
                        (after.empty() ? std::string("unknown (it cannot be read)") : after) +
                        ", the config recorded " + before +
                        "; the run would not repeat the one that config describes. Pass "
                        "--allow-changed-data to train on the file as it is now");
  }
}

}  // namespace oceanrl
