// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/Leftovers.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include "io/AtomicFile.h"
#include "io/JsonText.h"
#include "io/RunFolder.h"
#include "io/SafeRemove.h"

namespace oceanrl {
namespace fs = std::filesystem;

namespace {

constexpr size_t kMaxMarkerBytes = size_t(16) << 20;

// The PID of "<prefix><digits>" (exactly), else -1.
long exactPid(const std::string& name, const std::string& prefix) {
  const long pid = pidAfterPrefix(name, prefix);
  if (pid <= 0 || name.size() != prefix.size() + std::to_string(pid).size()) return -1;
  return pid;
}

Fd openParent(const fs::path& folder) {
  const fs::path parent = folder.parent_path().empty() ? fs::path(".") : folder.parent_path();
  return Fd(::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
}

// The marker of the folder `dirfd`, only if it is a regular file of this user.
std::optional<nlohmann::json> myMarkerAt(int dirfd) {
  struct stat st {};
  if (::fstatat(dirfd, kFolderMarker, &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(st.st_mode) ||
      st.st_uid != ::geteuid())
    return std::nullopt;
  return readMarkerAt(dirfd);
}

bool isGone(int parentFd, const std::string& name) {
  struct stat st {};
  return ::fstatat(parentFd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0 && errno == ENOENT;
}

}  // namespace

std::optional<nlohmann::json> readMarkerAt(int dirfd) {
  const auto text = readSmallFileAt(dirfd, kFolderMarker, kMaxMarkerBytes);
  if (!text) return std::nullopt;
  try {
    nlohmann::json j = parseJsonText(*text, kFolderMarker);
    if (j.is_object()) return j;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

std::optional<nlohmann::json> readMarker(const fs::path& folder) {
  const Fd dir(::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (!dir) return std::nullopt;
  return readMarkerAt(dir.get());
}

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

std::set<std::string> ownedFiles(const nlohmann::json& marker) {
  std::set<std::string> files;
  const auto it = marker.find("files");
  if (it == marker.end() || !it->is_array()) return files;
  for (const auto& f : *it) {
    if (!f.is_string()) continue;
    const std::string text = f.get<std::string>();
    if (text.find('\0') != std::string::npos) continue;
    const fs::path p = fs::path(text).lexically_normal();
    if (p.empty() || p.is_absolute() || *p.begin() == ".." || p == ".") continue;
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

bool removeOwnedFolder(const fs::path& folder) noexcept {
  try {
    const Fd parent = openParent(folder);
    const std::string name = folder.filename().string();
    if (!parent) return false;
    const Fd dir = openSubfolderNoFollow(parent.get(), name);
    if (!dir || !ownedByMe(dir.get())) return false;
    const auto marker = myMarkerAt(dir.get());
    if (!marker || marker->value("kind", "") != "run") return false;
    const std::set<std::string> files = ownedFiles(*marker);
    for (const std::string& f : files) unlinkBeneath(dir.get(), f);
    ::unlinkat(dir.get(), kFolderMarker, 0);
    std::vector<std::string> dirs;
    for (const std::string& d : ownedFolders(files)) dirs.push_back(d.substr(0, d.size() - 1));
    std::sort(dirs.begin(), dirs.end(), [](const std::string& a, const std::string& b) {
      return a.size() > b.size();  // deepest first
    });
    for (const std::string& d : dirs) removeEmptyFolderBeneath(dir.get(), d);  // only if empty
    ::unlinkat(parent.get(), name.c_str(), AT_REMOVEDIR);                      // only if empty
    return isGone(parent.get(), name);
  } catch (...) {
    return false;
  }
}

void removeStagingFolder(const fs::path& folder) noexcept {
  try {
    const Fd parent = openParent(folder);
    const std::string name = folder.filename().string();
    if (!parent) return;
    const Fd dir = openSubfolderNoFollow(parent.get(), name);
    if (!dir || !ownedByMe(dir.get())) return;
    const auto marker = myMarkerAt(dir.get());
    bool ours = marker && marker->value("kind", "") == "partial";
    if (!ours) {
      // Killed before its marker was in place: it holds at most the marker's temporary.
      ours = true;
      const std::string markerTemporary = std::string(".") + kFolderMarker + ".tmp-";
      std::error_code ec;
      for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
        if (it->path().filename().string().rfind(markerTemporary, 0) != 0) ours = false;
      if (ec) ours = false;
    }
    if (ours) removeTreeAt(parent.get(), name);
  } catch (...) {
  }
}

void cleanLeftovers(const fs::path& target) {
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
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
    // Only a real folder of this user with a run marker is oceanrl's to put back or clear.
    const Fd parentFd = openParent(p);
    if (!parentFd) continue;
    const Fd dir = openSubfolderNoFollow(parentFd.get(), p.filename().string());
    if (!dir || !ownedByMe(dir.get())) continue;
    const auto marker = myMarkerAt(dir.get());
    if (!marker || marker->value("kind", "") != "run") continue;
    std::error_code e;
    if (!fs::exists(fs::symlink_status(target, e)) &&
        ::renameat2(parentFd.get(), p.filename().c_str(), parentFd.get(), name.c_str(),
                    RENAME_NOREPLACE) == 0)
      continue;
    removeOwnedFolder(p);
  }
}

}  // namespace oceanrl
