// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/DataFiles.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <system_error>

#include "ocean/BuildPlaces.h"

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

std::vector<std::string> installDirectories(const std::string& executableDir,
                                            const std::string& sourceDir,
                                            const std::string& installDir) {
  std::vector<std::string> out;
  if (!executableDir.empty()) {
    const fs::path exe(executableDir);
    out.push_back(exe.string());
    out.push_back((exe / ".." / "share" / "oceanrl").lexically_normal().string());
    fs::path up = exe;
    for (int k = 0; k < 4 && up.has_parent_path() && up.parent_path() != up; ++k) {
      up = up.parent_path();
      out.push_back(up.string());
    }
  }
  if (!installDir.empty()) out.push_back(installDir);
  if (!sourceDir.empty()) out.push_back(sourceDir);
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (!ec) out.push_back(cwd.string());
  return out;
}

std::vector<std::string> bundledDataDirectories(const std::string& executableDir,
                                                const std::string& sourceDir,
                                                const std::string& installDir) {
  std::vector<std::string> out;
  for (const std::string& d : installDirectories(executableDir, sourceDir, installDir))
    out.push_back((fs::path(d) / "data").string());
  return out;
}

namespace {

std::vector<std::string> programDirectories() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return installDirectories(ec ? std::string() : exe.parent_path().string(), buildSourceDir(),
                            buildInstallDataDir());
}

// The first of `dirs` holding the regular file `name`, canonical; "" if none.
std::string firstFileIn(const std::vector<std::string>& dirs, const std::string& name) {
  std::error_code ec;
  for (const std::string& d : dirs) {
    const fs::path candidate = fs::path(d) / name;
    if (fs::is_regular_file(candidate, ec)) {
      const fs::path canonical = fs::canonical(candidate, ec);
      return ec ? candidate.string() : canonical.string();
    }
  }
  return {};
}

}  // namespace

std::vector<std::string> bundledDataDirectories() {
  std::vector<std::string> out;
  for (const std::string& d : programDirectories()) out.push_back((fs::path(d) / "data").string());
  return out;
}

std::vector<std::string> presetDirectories() {
  std::vector<std::string> out;
  for (const std::string& d : programDirectories()) {
    out.push_back((fs::path(d) / "resources" / "sweeps").string());
    out.push_back((fs::path(d) / "sweeps").string());
  }
  return out;
}

std::string findBundledDataFile(const std::string& fileName) {
  return firstFileIn(bundledDataDirectories(), fileName);
}

DataFileChoice resolveDataFile(const std::string& path, const std::string& baseDir) {
  static const std::vector<std::string> dirs = bundledDataDirectories();
  return resolveDataFile(path, dirs, baseDir);
}

std::vector<std::string> bundledPresets() {
  std::vector<std::string> out;
  std::set<std::string> names;
  for (const std::string& d : presetDirectories()) {
    std::error_code ec;
    std::vector<fs::path> files;
    for (fs::directory_iterator it(d, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().extension() == ".json" && it->is_regular_file(ec)) files.push_back(it->path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files)
      if (names.insert(f.filename().string()).second) {
        const fs::path canonical = fs::canonical(f, ec);
        out.push_back(ec ? f.string() : canonical.string());
      }
  }
  return out;
}

std::string findPreset(const std::string& name) {
  if (name.empty() || !isBareFileName(name + ".json")) return {};
  for (const std::string& d : presetDirectories())
    for (const std::string& file : {name + ".json", "paper_" + name + ".json"})
      if (std::string found = firstFileIn({d}, file); !found.empty()) return found;
  return {};
}

std::string bundledFileNote(const std::string& asGiven, const std::string& chosen) {
  return "'" + asGiven + "' is not in the current folder; using the bundled data file " + chosen;
}

}  // namespace oceanrl
