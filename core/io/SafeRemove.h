// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <string>

namespace oceanrl {

// Removal inside a folder that never follows a symbolic link. Every path is walked one
// component at a time from an open folder descriptor with openat(O_DIRECTORY | O_NOFOLLOW),
// so a link anywhere along the way (sub -> ../victim) stops the walk instead of leading
// out of the folder, and a folder swapped for a link between two calls cannot redirect the
// next one. Names are only ever unlinked: no file is opened for writing, truncated or
// overwritten, so removing one name of a hard-linked file leaves the data under its other
// names untouched.

// An open file descriptor, closed when the object dies.
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd();
  Fd(Fd&& o) noexcept : fd_(o.release()) {}
  Fd& operator=(Fd&& o) noexcept;
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  explicit operator bool() const { return fd_ >= 0; }
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }

 private:
  int fd_ = -1;
};

// The folder `path` (relative to the working folder, or absolute) opened with
// O_DIRECTORY | O_NOFOLLOW: invalid if it is a link, not a folder, or cannot be opened.
// Only the last component is checked; the components before it are the user's own path.
Fd openFolderNoFollow(const std::string& path);
// The entry `name` (one component) of the folder `dirfd`, opened as a folder without
// following a link.
Fd openSubfolderNoFollow(int dirfd, const std::string& name);

// True if the folder `dirfd` and the entry are owned by this process's user.
bool ownedByMe(int fd);

// The contents of the regular file `name` in folder `dirfd`, opened without following a
// link and without blocking (a FIFO or device is refused, never read), if it holds at most
// `limit` bytes; otherwise nothing.
std::optional<std::string> readSmallFileAt(int dirfd, const std::string& name, size_t limit);

// Unlinks the file or link `relative` ("a/b/c", no ".", ".." or empty component) under
// `dirfd`; never a folder. False when a component is missing, a link or not a folder.
bool unlinkBeneath(int dirfd, const std::string& relative);
// Removes the folder `relative` under `dirfd` if it is empty (and not a link).
bool removeEmptyFolderBeneath(int dirfd, const std::string& relative);
// Removes the entry `name` of `dirfd` and, if it is a real folder, everything in it,
// without following any link (a link is removed, never what it points to). True if gone.
bool removeTreeAt(int dirfd, const std::string& name);

}  // namespace oceanrl
