// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/InputFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "Errors.h"
#include "sim/Settings.h"  // formatBytes

namespace oceanrl {

namespace {

std::string prefixOf(const std::string& what, const std::string& path) {
  return (what.empty() ? "" : what + " ") + path;
}

// The open regular file, or a message (empty on success) saying why not; `opened` tells
// whether the file could be opened at all.
InputFile openRegular(const std::string& path, std::string* why, bool* opened) {
  InputFile f;
  f.fd = Fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  *opened = static_cast<bool>(f.fd);
  if (!f.fd) {
    const int e = errno;
    *why = e == ENOENT ? "file not found" : std::strerror(e);
    return f;
  }
  struct stat st {};
  if (::fstat(f.fd.get(), &st) != 0) {
    *why = std::strerror(errno);
    return InputFile{};
  }
  if (!S_ISREG(st.st_mode)) {
    *why = S_ISDIR(st.st_mode) ? "it is a folder, not a file"
                               : "not a regular file (" + fileKindText(st.st_mode) + ")";
    return InputFile{};
  }
  // Reads block as usual from here on (a regular file never blocks anyway).
  const int flags = ::fcntl(f.fd.get(), F_GETFL);
  if (flags >= 0) ::fcntl(f.fd.get(), F_SETFL, flags & ~O_NONBLOCK);
  f.size = static_cast<std::uint64_t>(st.st_size);
  return f;
}

}  // namespace

std::string fileKindText(unsigned mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a file";
}

InputFile openInputFileForData(const std::string& path) {
  std::string why;
  bool opened = false;
  InputFile f = openRegular(path, &why, &opened);
  if (!why.empty()) throw DataError(path + ": " + why);
  return f;
}

InputFile openInputFileForSettings(const std::string& path, const std::string& what) {
  std::string why;
  bool opened = false;
  InputFile f = openRegular(path, &why, &opened);
  if (!why.empty())
    throw SettingsError((opened ? "" : "cannot open ") + prefixOf(what, path) + ": " + why);
  return f;
}

void requireRegularDataFile(const std::string& path) { (void)openInputFileForData(path); }

namespace {

// All of `f`, at most `limit` bytes; `fail(bytes, atLeast)` throws for a larger file.
template <typename TooLarge, typename Failed>
std::string readAll(const InputFile& f, std::uint64_t limit, TooLarge tooLarge, Failed failed) {
  if (f.size > limit) tooLarge(f.size, false);
  std::string text;
  text.reserve(static_cast<size_t>(f.size));
  char buf[1 << 16];
  while (true) {
    const ssize_t n = ::read(f.fd.get(), buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) failed(std::strerror(errno));
    if (n <= 0) break;
    if (text.size() + static_cast<size_t>(n) > limit) tooLarge(limit, true);
    text.append(buf, static_cast<size_t>(n));
  }
  return text;
}

}  // namespace

std::string readSettingsFile(const std::string& path, const std::string& what,
                             std::uint64_t limit) {
  const InputFile f = openInputFileForSettings(path, what);
  return readAll(
      f, limit,
      [&](std::uint64_t bytes, bool atLeast) {
        throw SettingsError(prefixOf(what, path) + " is " + (atLeast ? "over " : "") +
                            formatBytes(double(bytes)) + "; a " + what + " is at most " +
                            formatBytes(double(limit)));
      },
      [&](const std::string& why) {
        throw SettingsError("cannot read " + prefixOf(what, path) + ": " + why);
      });
}

std::string readDataFile(const std::string& path, std::uint64_t limit) {
  const InputFile f = openInputFileForData(path);
  return readAll(
      f, limit,
      [&](std::uint64_t bytes, bool atLeast) {
        throw DataError(path + " is " + (atLeast ? "over " : "") + formatBytes(double(bytes)) +
                        "; at most " + formatBytes(double(limit)) + " are read");
      },
      [&](const std::string& why) { throw DataError("cannot read " + path + ": " + why); });
}

}  // namespace oceanrl
