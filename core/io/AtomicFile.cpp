// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/AtomicFile.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "io/LiveOutputs.h"
#include "sim/Environment.h"  // SettingsError

namespace oceanrl {
namespace fs = std::filesystem;

namespace {

std::mutex& aliasMutex() {
  static std::mutex m;
  return m;
}

struct Alias {
  fs::path staging, target;
  bool deferSync = false;
};

std::vector<Alias>& aliases() {
  static std::vector<Alias> a;
  return a;
}

// `p` relative to `base` if `p` lies inside it (lexically), else empty.
std::optional<fs::path> inside(const fs::path& p, const fs::path& base) {
  auto b = base.begin(), i = p.begin();
  for (; b != base.end(); ++b, ++i) {
    if (b->empty()) continue;  // a trailing separator of `base`
    if (i == p.end() || *i != *b) return std::nullopt;
  }
  fs::path rest;
  for (; i != p.end(); ++i) rest /= *i;
  return rest;
}

// `path` lies in a staging folder whose files are flushed together before it is renamed
// into place (DisplayAlias with deferSync).
bool syncDeferred(const fs::path& path) {
  std::lock_guard<std::mutex> lock(aliasMutex());
  for (const Alias& a : aliases())
    if (a.deferSync && inside(path, a.staging)) return true;
  return false;
}

[[noreturn]] void fail(const fs::path& path, const std::string& reason) {
  throw SettingsError("cannot write " + displayPath(path) + ": " + reason);
}

std::string errnoText(int e) { return std::strerror(e); }

fs::path folderOf(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

}  // namespace

void removeStaleTemporaries(const fs::path& folder, const std::string& name) {
  const std::string prefix = "." + name + ".tmp-";
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    const long pid = pidAfterPrefix(entry, prefix);
    if (pid <= 0 || pid == ::getpid() || processAlive(static_cast<pid_t>(pid))) continue;
    std::error_code ignored;
    if (it->is_regular_file(ignored)) fs::remove(it->path(), ignored);
  }
}

namespace {

void syncFolder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);  // best effort: the rename is already atomic; this makes it durable
  ::close(fd);
}

// fsync `tmp`, give it the mode of the file it replaces, rename it over `target`.
void commitTemporary(const fs::path& tmp, const fs::path& target, const fs::path& shown,
                     bool alreadySynced) {
  const bool deferred = syncDeferred(target);
  if (deferred) alreadySynced = true;
  auto discard = [&] {
    std::error_code ignored;
    fs::remove(tmp, ignored);
  };
  if (!alreadySynced) {
    const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
      const int e = errno;
      discard();
      fail(shown, errnoText(e));
    }
    if (::fsync(fd) != 0 && errno != EINVAL) {  // EINVAL: the file system cannot sync
      const int e = errno;
      ::close(fd);
      discard();
      fail(shown, errnoText(e));
    }
    ::close(fd);
  }
  struct stat old {};
  if (::stat(target.c_str(), &old) == 0 && S_ISREG(old.st_mode))
    ::chmod(tmp.c_str(), old.st_mode & 07777);
  {
    const auto moving = liveOutputs::commitLock();
    if (::rename(tmp.c_str(), target.c_str()) != 0) {
      const int e = errno;
      discard();
      fail(shown, errnoText(e));
    }
    if (!deferred) liveOutputs::noteCommitted(target);
  }
  if (!deferred) syncFolder(folderOf(target));
}

// A temporary listed while it exists, so that a process ending on a signal removes it.
struct LiveTemporary {
  explicit LiveTemporary(fs::path p) : path(std::move(p)) { liveOutputs::addFile(path); }
  ~LiveTemporary() { liveOutputs::dropFile(path); }
  LiveTemporary(const LiveTemporary&) = delete;
  LiveTemporary& operator=(const LiveTemporary&) = delete;
  fs::path path;
};

fs::path temporaryFor(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  return folderOf(target) / ("." + target.filename().string() + ".tmp-" +
                             std::to_string(::getpid()) + "-" + std::to_string(++counter));
}

// A symbolic link is kept: the file it points to is replaced.
fs::path realTarget(const fs::path& path) {
  std::error_code ec;
  if (fs::is_symlink(path, ec)) {
    const fs::path real = fs::canonical(path, ec);
    if (!ec) return real;
  }
  return path;
}

}  // namespace

std::string displayPath(const fs::path& path) {
  std::lock_guard<std::mutex> lock(aliasMutex());
  for (auto it = aliases().rbegin(); it != aliases().rend(); ++it)
    if (const auto rest = inside(path, it->staging)) return (it->target / *rest).string();
  return path.string();
}

DisplayAlias::DisplayAlias(fs::path staging, fs::path target, bool deferSync)
    : staging_(std::move(staging)) {
  std::lock_guard<std::mutex> lock(aliasMutex());
  aliases().push_back({staging_, std::move(target), deferSync});
}

DisplayAlias::~DisplayAlias() {
  std::lock_guard<std::mutex> lock(aliasMutex());
  auto& a = aliases();
  for (auto it = a.begin(); it != a.end(); ++it)
    if (it->staging == staging_) {
      a.erase(it);
      break;
    }
}

bool processAlive(pid_t pid) {
  if (pid <= 0) return true;  // not a single process: never treat as gone
  return ::kill(pid, 0) == 0 || errno != ESRCH;
}

long pidAfterPrefix(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return -1;
  long pid = 0;
  size_t i = prefix.size();
  for (; i < name.size() && name[i] >= '0' && name[i] <= '9'; ++i) {
    pid = pid * 10 + (name[i] - '0');
    if (pid > 1L << 31) return -1;
  }
  if (i == prefix.size()) return -1;
  if (i < name.size() && name[i] != '-' && name[i] != '.') return -1;
  return pid;
}

std::string writeFailureReason(const fs::path& folder) {
  if (::access(folder.c_str(), W_OK) != 0) return errnoText(errno);
  struct statvfs st {};
  if (::statvfs(folder.c_str(), &st) == 0) {
    const unsigned long long freeBytes =
        static_cast<unsigned long long>(st.f_bavail) * static_cast<unsigned long long>(st.f_frsize);
    if (freeBytes < (1ull << 20) || (st.f_files > 0 && st.f_favail == 0)) return errnoText(ENOSPC);
  }
  return "the write failed";
}

void writeFileAtomically(const fs::path& path, const std::function<bool(const fs::path&)>& write) {
  const fs::path target = realTarget(path);
  const fs::path folder = folderOf(target);
  removeStaleTemporaries(folder, target.filename().string());
  const fs::path tmp = temporaryFor(target);
  const LiveTemporary live(tmp);
  bool ok = false;
  try {
    ok = write(tmp);
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
  if (!ok) {
    const std::string reason = writeFailureReason(folder);  // before freeing the space
    std::error_code ignored;
    fs::remove(tmp, ignored);
    fail(path, reason);
  }
  commitTemporary(tmp, target, path, false);
}

void writeBytesAtomically(const fs::path& path, std::string_view bytes) {
  const fs::path target = realTarget(path);
  const fs::path folder = folderOf(target);
  removeStaleTemporaries(folder, target.filename().string());
  const fs::path tmp = temporaryFor(target);
  const LiveTemporary live(tmp);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) fail(path, errnoText(errno));
  auto abandon = [&](int e) {
    ::close(fd);
    std::error_code ignored;
    fs::remove(tmp, ignored);
    fail(path, errnoText(e));
  };
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      abandon(errno);
    }
    done += static_cast<size_t>(n);
  }
  if (!syncDeferred(target) && ::fsync(fd) != 0 && errno != EINVAL) abandon(errno);
  if (::close(fd) != 0) {
    const int e = errno;
    std::error_code ignored;
    fs::remove(tmp, ignored);
    fail(path, errnoText(e));
  }
  commitTemporary(tmp, target, path, true);
}

void syncFolderContents(const fs::path& folder) {
  std::vector<fs::path> entries;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) || it->is_directory(ec)) entries.push_back(it->path());
  if (ec) fail(folder, ec.message());
  entries.push_back(folder);
  // In parallel: a journalling file system commits concurrent flushes together.
  std::atomic<size_t> next{0};
  std::mutex failureMutex;
  std::optional<std::pair<fs::path, int>> failure;
  auto work = [&] {
    for (size_t k; (k = next.fetch_add(1)) < entries.size();) {
      const int fd = ::open(entries[k].c_str(), O_RDONLY | O_CLOEXEC);
      const int e = fd < 0 ? errno : (::fsync(fd) != 0 && errno != EINVAL ? errno : 0);
      if (fd >= 0) ::close(fd);
      if (e != 0) {
        std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure) failure.emplace(entries[k], e);
      }
    }
  };
  const size_t helpers = std::min<size_t>(entries.size() - 1, 7);
  std::vector<std::thread> threads;
  try {
    for (size_t t = 0; t < helpers; ++t) threads.emplace_back(work);
  } catch (const std::system_error&) {
    // No thread to spare (a memory or thread limit): the helpers that started and this
    // thread flush everything.
  }
  work();
  for (std::thread& t : threads) t.join();
  if (failure) fail(failure->first, errnoText(failure->second));
}

}  // namespace oceanrl
