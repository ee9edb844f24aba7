// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/RunFolder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <set>

#include "Errors.h"
#include "io/JsonText.h"
#include "io/MissionExport.h"

namespace oceanrl {
namespace fs = std::filesystem;

namespace {

std::string versionText() { return OCEANRL_VERSION; }

// The PID of "<prefix><digits>" (exactly), else -1.
long exactPid(const std::string& name, const std::string& prefix) {
  const long pid = pidAfterPrefix(name, prefix);
  if (pid <= 0 || name.size() != prefix.size() + std::to_string(pid).size()) return -1;
  return pid;
}

std::optional<nlohmann::json> readMarker(const fs::path& folder) {
  std::ifstream in(folder / kFolderMarker, std::ios::binary);
  if (!in) return std::nullopt;
  try {
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    nlohmann::json j = parseJsonText(text, (folder / kFolderMarker).string());
    if (j.is_object()) return j;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// Every entry under `folder` but the marker, relative, directories with a trailing '/'.
std::vector<std::string> entriesOf(const fs::path& folder) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string rel = it->path().lexically_relative(folder).generic_string();
    if (rel == kFolderMarker) continue;
    std::error_code ignored;
    out.push_back(it->symlink_status(ignored).type() == fs::file_type::directory ? rel + "/" : rel);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The files a run marker lists, checked to stay inside the folder.
std::set<std::string> ownedFiles(const nlohmann::json& marker) {
  std::set<std::string> files;
  const auto it = marker.find("files");
  if (it == marker.end() || !it->is_array()) return files;
  for (const auto& f : *it) {
    if (!f.is_string()) continue;
    const fs::path p = fs::path(f.get<std::string>()).lexically_normal();
    if (p.empty() || p.is_absolute() || *p.begin() == "..") continue;
    files.insert(p.generic_string());
  }
  return files;
}

std::set<std::string> ownedFolders(const std::set<std::string>& files) {
  std::set<std::string> dirs;
  for (const std::string& f : files)
    for (fs::path p = fs::path(f).parent_path(); !p.empty(); p = p.parent_path())
      dirs.insert(p.generic_string() + "/");
  return dirs;
}

// Deletes what the marker of `folder` lists, the marker and the folders left empty; never
// anything else. True if the folder is gone.
bool removeOwnedFolder(const fs::path& folder) noexcept {
  try {
    const auto marker = readMarker(folder);
    if (!marker || marker->value("kind", "") != "run") return false;
    const std::set<std::string> files = ownedFiles(*marker);
    std::error_code ec;
    for (const std::string& f : files) {
      const fs::path p = folder / f;
      if (fs::symlink_status(p, ec).type() != fs::file_type::directory) fs::remove(p, ec);
    }
    fs::remove(folder / kFolderMarker, ec);
    std::vector<std::string> dirs;
    for (const std::string& d : ownedFolders(files)) dirs.push_back(d);
    std::sort(dirs.begin(), dirs.end(), [](const std::string& a, const std::string& b) {
      return a.size() > b.size();  // deepest first
    });
    for (const std::string& d : dirs) fs::remove(folder / d, ec);  // only if empty
    fs::remove(folder, ec);                                        // only if empty
    return !fs::exists(folder, ec);
  } catch (...) {
    return false;
  }
}

// A staging folder: everything in it was written by oceanrl. One killed before its marker
// was in place holds at most the marker's temporary file.
void removeStagingFolder(const fs::path& folder) noexcept {
  try {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return;
    const auto marker = readMarker(folder);
    bool ours = marker && marker->value("kind", "") == "partial";
    if (!ours) {
      ours = true;
      const std::string markerTemporary = std::string(".") + kFolderMarker + ".tmp-";
      for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
        if (it->path().filename().string().rfind(markerTemporary, 0) != 0) ours = false;
      if (ec) ours = false;
    }
    if (ours) fs::remove_all(folder, ec);
  } catch (...) {
  }
}

// Leftovers of runs into `target` by processes that died (kill -9, power loss): their
// partial folders go; an old folder is put back if its replacement never arrived, else
// its oceanrl files are removed.
void cleanLeftovers(const fs::path& target) {
  const fs::path parent = target.parent_path();
  const std::string name = target.filename().string();
  const std::string partial = "." + name + ".partial-", old = "." + name + ".old-";
  std::vector<fs::path> partials, olds;
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    long pid = exactPid(entry, partial);
    if (pid > 0 && pid != ::getpid() && !processAlive(static_cast<pid_t>(pid)))
      partials.push_back(it->path());
    pid = exactPid(entry, old);
    if (pid > 0 && pid != ::getpid() && !processAlive(static_cast<pid_t>(pid)))
      olds.push_back(it->path());
  }
  for (const fs::path& p : partials) removeStagingFolder(p);
  for (const fs::path& p : olds) {
    std::error_code e;
    if (!fs::exists(target, e) && readMarker(p)) {
      fs::rename(p, target, e);
      if (!e) continue;
    }
    removeOwnedFolder(p);
  }
}

void syncFolder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

fs::path normaliseFolderPath(const fs::path& folder) {
  if (folder.empty()) throw SettingsError("--out needs a folder name");
  fs::path n = folder.lexically_normal();
  if (!n.has_filename()) n = n.parent_path();
  if (n.filename() == "." || n.filename() == "..") {
    n = fs::absolute(n).lexically_normal();
    if (!n.has_filename()) n = n.parent_path();
  }
  if (!n.has_filename() || n.filename() == "." || n.filename() == "..")
    throw SettingsError("cannot write into " + folder.string() + ": give a folder name for --out");
  return n;
}

void requireReplaceable(const fs::path& folder) {
  const auto marker = readMarker(folder);
  if (!marker)
    throw SettingsError(folder.string() + " was not written by oceanrl (it has no " +
                        kFolderMarker +
                        " file), and --overwrite replaces only folders oceanrl wrote: move it "
                        "away or choose another --out");
  const std::string kind = marker->value("kind", "");
  if (kind == "study")
    throw SettingsError(folder.string() +
                        " is an oceanrl study folder, not a run folder; --overwrite replaces "
                        "only run folders: choose another --out");
  if (kind != "run" || !marker->contains("files"))
    throw SettingsError(
        "--overwrite replaces only a finished run folder written by oceanrl, "
        "and " +
        folder.string() +
        " is not one; move it away or choose "
        "another --out");
  const std::set<std::string> files = ownedFiles(*marker);
  const std::set<std::string> dirs = ownedFolders(files);
  for (const std::string& e : entriesOf(folder)) {
    const bool isDir = !e.empty() && e.back() == '/';
    if (isDir ? dirs.count(e) : files.count(e)) continue;
    throw SettingsError(folder.string() + " holds " + e +
                        ", which oceanrl did not write; --overwrite would delete it: move it "
                        "away or choose another --out");
  }
}

FolderClaim::FolderClaim(const fs::path& folder) {
  const fs::path parent = folder.parent_path().empty() ? fs::path(".") : folder.parent_path();
  const fs::path lock = parent / ("." + folder.filename().string() + ".lock");
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw SettingsError("cannot write into " + parent.string() + ": " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      if (e == EWOULDBLOCK) {
        // The holder writes its PID right after locking; give it a moment to do so.
        long pid = 0;
        for (int k = 0; k < 20 && pid <= 0; ++k) {
          char buf[32] = {};
          const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
          if (n > 0) pid = std::strtol(buf, nullptr, 10);
          if (pid <= 0) ::usleep(5000);
        }
        ::close(fd);
        throw SettingsError(folder.string() + " is being written by another oceanrl run" +
                            (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()) +
                            "; wait for it to finish or choose another --out");
      }
      ::close(fd);
      if (e == ENOLCK || e == EOPNOTSUPP) return;  // a file system without locks: no claim
      throw SettingsError("cannot lock " + lock.string() + ": " + std::strerror(e));
    }
    // The previous holder may have removed the file between our open and our lock: then
    // this lock is on a file nobody else sees, and we try again.
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) != 0 || ::stat(lock.c_str(), &named) != 0 ||
        held.st_ino != named.st_ino || held.st_dev != named.st_dev) {
      ::close(fd);
      continue;
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
      // The claim holds without the PID; the message of a second run just lacks it.
    }
    lockFile_ = lock;
    fd_ = fd;
    return;
  }
  throw SettingsError("cannot claim " + folder.string() + ": its lock file keeps changing");
}

FolderClaim::~FolderClaim() {
  if (fd_ < 0) return;
  ::unlink(lockFile_.c_str());  // while still locked: see the constructor
  ::close(fd_);
}

OutputFolder::OutputFolder(fs::path target, bool overwrite)
    : target_(normaliseFolderPath(target)), overwrite_(overwrite) {
  std::error_code ec;
  fs::path parent = target_.parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec))
    throw SettingsError("cannot create output folder " + target_.string() + ": " + parent.string() +
                        " does not exist");
  claim_ = std::make_unique<FolderClaim>(target_);
  cleanLeftovers(parent / target_.filename());
  requireTargetMayBeReplaced();
  staging_ =
      parent / ("." + target_.filename().string() + ".partial-" + std::to_string(::getpid()));
  removeStagingFolder(staging_);
  if (!fs::create_directory(staging_, ec))
    throw SettingsError("cannot create output folder in " + parent.string() + ": " +
                        (ec ? ec.message() : staging_.string() + " is in the way"));
  alias_ = std::make_unique<DisplayAlias>(staging_, target_, true);
  try {
    writeJson(staging_ / kFolderMarker, {{"kind", "partial"},
                                         {"oceanrl_version", versionText()},
                                         {"pid", static_cast<long>(::getpid())}});
  } catch (...) {
    alias_.reset();
    fs::remove_all(staging_, ec);
    throw;
  }
}

void OutputFolder::requireTargetMayBeReplaced() const {
  std::error_code ec;
  if (!fs::exists(target_, ec)) return;
  if (!fs::is_directory(target_, ec))
    throw SettingsError("output " + target_.string() + " exists and is not a folder");
  if (fs::is_empty(target_, ec)) return;
  if (!overwrite_)
    throw SettingsError("output folder " + target_.string() +
                        " already holds files; choose another --out or pass --overwrite");
  requireReplaceable(target_);
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  alias_.reset();
  removeStagingFolder(staging_);
}

void OutputFolder::commit() {
  if (committed_) return;
  std::vector<std::string> files;
  for (const std::string& e : entriesOf(staging_))
    if (e.back() != '/') files.push_back(e);
  writeJson(staging_ / kFolderMarker,
            {{"kind", "run"}, {"oceanrl_version", versionText()}, {"files", files}});
  // Every file reaches the disk before the folder appears under its name.
  syncFolderContents(staging_);
  std::error_code ec;
  fs::path old;
  if (fs::exists(target_, ec)) {
    // Checked again: the folder may have appeared or changed while the run trained.
    requireTargetMayBeReplaced();
    old = staging_.parent_path() /
          ("." + target_.filename().string() + ".old-" + std::to_string(::getpid()));
    fs::rename(target_, old, ec);
    if (ec) throw SettingsError("cannot replace " + target_.string() + ": " + ec.message());
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    std::error_code ignored;
    if (!old.empty()) fs::rename(old, target_, ignored);
    throw SettingsError("cannot move results into " + target_.string() + ": " + ec.message());
  }
  committed_ = true;
  alias_.reset();
  syncFolder(staging_.parent_path());
  if (!old.empty() && !fs::remove(old, ec)) removeOwnedFolder(old);  // remove: if empty
}

void writeTextFile(const fs::path& file, const std::string& text) {
  writeBytesAtomically(file, text);
}

namespace {

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

void writeEpisodesCsv(const fs::path& file, const std::vector<EpisodeStats>& episodes,
                      int optimalSteps) {
  std::string s = "episode,steps,return,reached_goal,end_lon,end_lat,optimality_gap\n";
  s.reserve(episodes.size() * 56 + 64);
  char line[160];
  for (const EpisodeStats& e : episodes) {
    const int n = std::snprintf(line, sizeof line, "%d,%d,%.10g,%d,%.6f,%.6f,", e.episode, e.steps,
                                e.ret, e.reachedGoal ? 1 : 0, e.end.lon, e.end.lat);
    if (const double gap = optimalityGap(e.steps, e.reachedGoal, optimalSteps); gap > 0)
      std::snprintf(line + n, sizeof line - n, "%.4f", gap);
    s += line;
    s += '\n';
  }
  writeTextFile(file, s);
}

void writePathCsv(const fs::path& file, const std::vector<PathPoint>& path) {
  std::string s = "step,time_s,lon,lat,x_m,y_m,heading_deg,speed_mps,action\n";
  char line[200];
  for (const PathPoint& p : path) {
    std::snprintf(line, sizeof line, "%d,%.1f,%.6f,%.6f,%.2f,%.2f,%.2f,%.3f,%d\n", p.step,
                  p.elapsed, p.position.lon, p.position.lat, p.x, p.y, compassBearingDeg(p.heading),
                  p.speedThroughWater, p.action);
    s += line;
  }
  writeTextFile(file, s);
}

void writePathGeoJson(const fs::path& file, const std::vector<PathPoint>& path,
                      const MissionSettings& mission, const nlohmann::json& properties,
                      const std::string& startTimeIso) {
  using nlohmann::json;
  json coords = json::array();
  json times = json::array();
  json headings = json::array();  // compass bearings, as heading_deg everywhere
  for (const PathPoint& p : path) {
    headings.push_back(std::round(compassBearingDeg(p.heading) * 100) / 100);
    coords.push_back(
        {std::stod(fmt("%.6f", p.position.lon)), std::stod(fmt("%.6f", p.position.lat))});
    times.push_back(p.elapsed);
  }
  json lineProps = properties;
  lineProps["name"] = "path";
  lineProps["time_s"] = times;
  lineProps["heading_deg"] = headings;
  if (!startTimeIso.empty()) lineProps["start_time"] = startTimeIso;
  json fc = {{"type", "FeatureCollection"}, {"features", json::array()}};
  fc["features"].push_back({{"type", "Feature"},
                            {"geometry", {{"type", "LineString"}, {"coordinates", coords}}},
                            {"properties", lineProps}});
  fc["features"].push_back(
      {{"type", "Feature"},
       {"geometry", {{"type", "Point"}, {"coordinates", {mission.start.lon, mission.start.lat}}}},
       {"properties", {{"name", "start"}}}});
  fc["features"].push_back(
      {{"type", "Feature"},
       {"geometry", {{"type", "Point"}, {"coordinates", {mission.goal.lon, mission.goal.lat}}}},
       {"properties", {{"name", "goal"}}}});
  writeTextFile(file, fc.dump(1) + "\n");
}

void recordFileInRunFolder(const fs::path& file) {
  const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  std::optional<nlohmann::json> marker = readMarker(folder);
  if (!marker || marker->value("kind", "") != "run") return;
  nlohmann::json& files = (*marker)["files"];
  if (!files.is_array()) return;
  const std::string name = file.filename().generic_string();
  for (const auto& f : files)
    if (f.is_string() && f.get<std::string>() == name) return;
  files.push_back(name);
  writeJson(folder / kFolderMarker, *marker);
}

void writeJson(const fs::path& file, const nlohmann::json& j) {
  writeTextFile(file, j.dump(2) + "\n");
}

namespace {

std::vector<std::string> splitCsvLine(std::string line) {
  while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
  std::vector<std::string> cells;
  size_t k = 0;
  while (true) {
    const size_t comma = line.find(',', k);
    cells.push_back(line.substr(k, comma == std::string::npos ? std::string::npos : comma - k));
    if (comma == std::string::npos) return cells;
    k = comma + 1;
  }
}

// The whole cell as a finite number.
bool cellNumber(const std::vector<std::string>& cells, size_t column, double* out) {
  if (column >= cells.size() || cells[column].empty()) return false;
  const char* text = cells[column].c_str();
  char* end = nullptr;
  *out = std::strtod(text, &end);
  return end == text + cells[column].size() && std::isfinite(*out);
}

}  // namespace

std::vector<EpisodeStats> readEpisodesCsv(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw DataError("cannot read " + file.string());
  std::string line;
  if (!std::getline(in, line)) throw DataError(file.string() + ": empty episodes file");
  const std::vector<std::string> header = splitCsvLine(line);
  size_t column[6];
  const char* names[6] = {"episode", "steps", "return", "reached_goal", "end_lon", "end_lat"};
  for (int c = 0; c < 6; ++c) {
    const auto it = std::find(header.begin(), header.end(), names[c]);
    if (it == header.end()) throw DataError(file.string() + ": no column " + names[c]);
    column[c] = static_cast<size_t>(it - header.begin());
  }
  std::vector<EpisodeStats> out;
  for (int lineNo = 2; std::getline(in, line); ++lineNo) {
    const std::vector<std::string> cells = splitCsvLine(line);
    if (cells.size() == 1 && cells[0].empty()) continue;
    const auto bad = [&](const std::string& what) {
      return DataError(file.string() + ": line " + std::to_string(lineNo) +
                       " is not a valid episode row (" + what + ")");
    };
    if (cells.size() < header.size())
      throw bad(std::to_string(cells.size()) + " cells, " + std::to_string(header.size()) +
                " columns");
    double v[6];
    for (int c = 0; c < 6; ++c) {
      const bool whole = c < 2 || c == 3;  // episode, steps, reached_goal
      if (!cellNumber(cells, column[c], &v[c]) ||
          (whole && (v[c] != std::floor(v[c]) || std::fabs(v[c]) > 2e9)) || (c == 1 && v[c] < 0) ||
          (c == 3 && v[c] != 0.0 && v[c] != 1.0))
        throw bad(std::string(names[c]) + " '" + cells[column[c]] + "'");
    }
    EpisodeStats e;
    e.episode = static_cast<int>(v[0]);
    e.steps = static_cast<int>(v[1]);
    e.ret = v[2];
    e.reachedGoal = v[3] != 0.0;
    e.end = {v[4], v[5]};
    out.push_back(e);
  }
  return out;
}

}  // namespace oceanrl
