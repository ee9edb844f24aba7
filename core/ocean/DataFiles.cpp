// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/DataFiles.h"

#include <filesystem>
#include <system_error>

namespace oceanrl {
namespace fs = std::filesystem;

bool isBareFileName(const std::string& path) {
  if (path.empty() || path == "." || path == "..") return false;
  const fs::path p(path);
  return !p.has_parent_path() && !p.has_root_path();
}

bool mayBeBundled(const std::string& path) {
  if (isBareFileName(path)) return true;
  const fs::path p(path);
  return p.parent_path() == "data" && isBareFileName(p.filename().string());
}

DataFileChoice resolveDataFile(const std::string& path, const std::vector<std::string>& bundledDirs,
                               const std::string& baseDir) {
  std::error_code ec;
  if (path.empty() || fs::is_regular_file(path, ec)) return {path, false};
  if (!baseDir.empty() && fs::path(path).is_relative()) {
    const fs::path near = fs::path(baseDir) / path;
    if (fs::is_regular_file(near, ec)) return {near.string(), false};
  }
  if (mayBeBundled(path))
    for (const std::string& d : bundledDirs) {
      const fs::path candidate = fs::path(d) / fs::path(path).filename();
      if (fs::is_regular_file(candidate, ec)) {
        const fs::path canonical = fs::weakly_canonical(candidate, ec);
        return {ec ? candidate.string() : canonical.string(), true};
      }
    }
  return {path, false};
}

std::vector<std::string> bundledDataDirectories(const std::string& executableDir,
                                                const std::string& sourceDir) {
  std::vector<std::string> out;
  if (!executableDir.empty()) {
    const fs::path exe(executableDir);
    out.push_back((exe / "data").string());
    out.push_back((exe / ".." / "share" / "oceanrl" / "data").lexically_normal().string());
    fs::path up = exe;
    for (int k = 0; k < 4 && up.has_parent_path() && up.parent_path() != up; ++k) {
      up = up.parent_path();
      out.push_back((up / "data").string());
    }
  }
  if (!sourceDir.empty()) out.push_back((fs::path(sourceDir) / "data").string());
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (!ec) out.push_back((cwd / "data").string());
  return out;
}

std::string bundledFileNote(const std::string& asGiven, const std::string& chosen) {
  return "'" + asGiven + "' is not in the current folder; using the bundled data file " + chosen;
}

}  // namespace oceanrl
