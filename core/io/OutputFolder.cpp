// SPDX-License-Identifier: GPL-3.0-or-later
// Claiming an output folder, staging it and moving it into place (OutputFolder); the
// clean-up of what killed runs left is in io/Leftovers.cpp.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <set>

#include "Errors.h"
#include "io/Leftovers.h"
#include "io/LiveOutputs.h"
#include "io/RunFolder.h"

namespace oceanrl {
namespace fs = std::filesystem;

namespace {

std::string versionText() { return OCEANRL_VERSION; }

void syncFolder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// `a` is `b` or a folder holding it (component by component).
bool holds(const fs::path& a, const fs::path& b) {
  auto i = a.begin(), j = b.begin();
  for (; i != a.end(); ++i, ++j) {
    if (i->empty()) continue;  // a trailing separator
    if (j == b.end() || *i != *j) return false;
  }
  return true;
}

// An output folder is replaced whole (a run) or filled (a study): never the current folder,
// a folder holding it (`--out .`, `..`, `/`) or the home folder, which would be pulled from
// under the shell and the user's files.
void requireNotAroundTheWorkingFolder(const fs::path& n, const fs::path& given) {
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(fs::absolute(n, ec), ec);
  if (ec || target.empty()) return;
  const fs::path cwd = fs::weakly_canonical(fs::current_path(ec), ec);
  if (!ec && holds(target, cwd))
    throw SettingsError(
        "--out " + given.string() + " is " +
        (target == cwd ? "the current folder" : "a folder holding the current one") +
        "; an output folder is replaced whole: give a new folder name");
  if (const char* home = std::getenv("HOME"); home && *home) {
    const fs::path h = fs::weakly_canonical(fs::path(home), ec);
    if (!ec && holds(target, h))
      throw SettingsError("--out " + given.string() + " is " +
                          (target == h ? "the home folder" : "a folder holding the home folder") +
                          "; an output folder is replaced whole: give a new folder name");
  }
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
  requireNotAroundTheWorkingFolder(n, folder);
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
    // Listed before it can exist by our hand, so that an end on a signal between its making
    // and its locking removes it too; a lock file another run made is listed once it is ours.
    liveOutputs::addFile(lock);
    int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    const bool created = fd >= 0;
    if (!created) {
      const int e = errno;
      liveOutputs::dropFile(lock);
      if (e != EEXIST)
        throw SettingsError("cannot write into " + parent.string() + ": " + std::strerror(e));
      fd = ::open(lock.c_str(), O_RDWR | O_CLOEXEC);
      if (fd < 0) {
        if (errno == ENOENT) continue;  // its holder has just removed it
        throw SettingsError("cannot write into " + parent.string() + ": " + std::strerror(errno));
      }
    }
    auto giveUp = [&] {
      if (created) liveOutputs::dropFile(lock);
      ::close(fd);
    };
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
        giveUp();
        throw SettingsError(folder.string() + " is being written by another oceanrl run" +
                            (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()) +
                            "; wait for it to finish or choose another --out");
      }
      if (created) ::unlink(lock.c_str());
      giveUp();
      if (e == ENOLCK || e == EOPNOTSUPP) return;  // a file system without locks: no claim
      throw SettingsError("cannot lock " + lock.string() + ": " + std::strerror(e));
    }
    // The previous holder may have removed the file between our open and our lock: then
    // this lock is on a file nobody else sees, and we try again.
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) != 0 || ::stat(lock.c_str(), &named) != 0 ||
        held.st_ino != named.st_ino || held.st_dev != named.st_dev) {
      giveUp();
      continue;
    }
    if (!created) liveOutputs::addFile(lock);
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
  liveOutputs::dropFile(lockFile_);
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
  // Known to the interrupt handler before it exists: a signal between the two leaves nothing.
  liveOutputs::addFolder(staging_);
  if (!fs::create_directory(staging_, ec)) {
    liveOutputs::dropFolder(staging_);
    throw SettingsError("cannot create output folder in " + parent.string() + ": " +
                        (ec ? ec.message() : staging_.string() + " is in the way"));
  }
  alias_ = std::make_unique<DisplayAlias>(staging_, target_, true);
  try {
    writeJson(staging_ / kFolderMarker, {{"kind", "partial"},
                                         {"oceanrl_version", versionText()},
                                         {"pid", static_cast<long>(::getpid())}});
  } catch (...) {
    alias_.reset();
    removeStagingFolder(staging_);
    liveOutputs::dropFolder(staging_);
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
  liveOutputs::dropFolder(staging_);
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
  // A signal that ends the process sees the staging folder or the result, never half.
  const auto moving = liveOutputs::commitLock();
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
  liveOutputs::dropFolder(staging_);
  liveOutputs::noteCommitted(target_);
  alias_.reset();
  syncFolder(staging_.parent_path());
  if (!old.empty() && !fs::remove(old, ec)) removeOwnedFolder(old);  // remove: if empty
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

}  // namespace oceanrl
