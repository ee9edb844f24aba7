// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/SafeRemove.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <vector>

namespace oceanrl {

Fd::~Fd() {
  if (fd_ >= 0) ::close(fd_);
}

Fd& Fd::operator=(Fd&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.release();
  }
  return *this;
}

namespace {

constexpr int kFolderFlags = O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC;

// "a/b/c" as its components; empty if any is empty, "." or "..".
std::vector<std::string> componentsOf(const std::string& relative) {
  std::vector<std::string> parts;
  size_t at = 0;
  while (at <= relative.size()) {
    const size_t slash = relative.find('/', at);
    const std::string part =
        relative.substr(at, slash == std::string::npos ? std::string::npos : slash - at);
    if (part.empty() || part == "." || part == "..") return {};
    parts.push_back(part);
    if (slash == std::string::npos) break;
    at = slash + 1;
  }
  return parts;
}

// The folder holding the last component of `parts`, walked from `dirfd` without links.
Fd parentOf(int dirfd, const std::vector<std::string>& parts) {
  Fd current(::fcntl(dirfd, F_DUPFD_CLOEXEC, 0));
  for (size_t k = 0; current && k + 1 < parts.size(); ++k)
    current = openSubfolderNoFollow(current.get(), parts[k]);
  return current;
}

// Everything in the folder `fd` removed, without following links; false if some stayed.
bool emptyFolder(int fd, int depth) {
  if (depth > 256) return false;  // deeper than oceanrl ever writes
  const int listFd = ::fcntl(fd, F_DUPFD_CLOEXEC, 0);
  if (listFd < 0) return false;
  DIR* dir = ::fdopendir(listFd);
  if (!dir) {
    ::close(listFd);
    return false;
  }
  std::vector<std::string> names;
  while (const dirent* e = ::readdir(dir)) {
    const std::string name = e->d_name;
    if (name != "." && name != "..") names.push_back(name);
  }
  ::closedir(dir);
  bool all = true;
  for (const std::string& name : names) {
    struct stat st {};
    if (::fstatat(fd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
      all = all && errno == ENOENT;
      continue;
    }
    if (S_ISDIR(st.st_mode)) {
      const Fd sub = openSubfolderNoFollow(fd, name);
      if (!sub || !emptyFolder(sub.get(), depth + 1)) {
        all = false;
        continue;
      }
      if (::unlinkat(fd, name.c_str(), AT_REMOVEDIR) != 0 && errno != ENOENT) all = false;
    } else if (::unlinkat(fd, name.c_str(), 0) != 0 && errno != ENOENT) {
      all = false;
    }
  }
  return all;
}

}  // namespace

Fd openFolderNoFollow(const std::string& path) { return Fd(::open(path.c_str(), kFolderFlags)); }

Fd openSubfolderNoFollow(int dirfd, const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos)
    return Fd();
  return Fd(::openat(dirfd, name.c_str(), kFolderFlags));
}

bool ownedByMe(int fd) {
  struct stat st {};
  return ::fstat(fd, &st) == 0 && st.st_uid == ::geteuid();
}

std::optional<std::string> readSmallFileAt(int dirfd, const std::string& name, size_t limit) {
  const Fd fd(
      ::openat(dirfd, name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  struct stat st {};
  if (!fd || ::fstat(fd.get(), &st) != 0 || !S_ISREG(st.st_mode) ||
      static_cast<unsigned long long>(st.st_size) > limit)
    return std::nullopt;
  std::string text;
  char buf[8192];
  while (true) {
    const ssize_t n = ::read(fd.get(), buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return std::nullopt;
    if (n == 0) break;
    text.append(buf, static_cast<size_t>(n));
    if (text.size() > limit) return std::nullopt;
  }
  return text;
}

bool unlinkBeneath(int dirfd, const std::string& relative) {
  const std::vector<std::string> parts = componentsOf(relative);
  if (parts.empty()) return false;
  const Fd parent = parentOf(dirfd, parts);
  if (!parent) return false;
  struct stat st {};
  if (::fstatat(parent.get(), parts.back().c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0 ||
      S_ISDIR(st.st_mode))
    return false;
  return ::unlinkat(parent.get(), parts.back().c_str(), 0) == 0;
}

bool removeEmptyFolderBeneath(int dirfd, const std::string& relative) {
  const std::vector<std::string> parts = componentsOf(relative);
  if (parts.empty()) return false;
  const Fd parent = parentOf(dirfd, parts);
  if (!parent) return false;
  struct stat st {};
  if (::fstatat(parent.get(), parts.back().c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0 ||
      !S_ISDIR(st.st_mode))
    return false;
  return ::unlinkat(parent.get(), parts.back().c_str(), AT_REMOVEDIR) == 0;
}

bool removeTreeAt(int dirfd, const std::string& name) {
  if (componentsOf(name).size() != 1) return false;
  struct stat st {};
  if (::fstatat(dirfd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) return errno == ENOENT;
  if (!S_ISDIR(st.st_mode)) return ::unlinkat(dirfd, name.c_str(), 0) == 0;
  const Fd sub = openSubfolderNoFollow(dirfd, name);
  if (!sub) return false;
  emptyFolder(sub.get(), 0);
  return ::unlinkat(dirfd, name.c_str(), AT_REMOVEDIR) == 0 || errno == ENOENT;
}

}  // namespace oceanrl
