// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/LiveOutputs.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <set>

#include "io/SafeRemove.h"

namespace oceanrl::liveOutputs {
namespace fs = std::filesystem;

namespace {

struct Registry {
  std::mutex mutex;
  std::multiset<fs::path> folders, files;
  std::vector<fs::path> committed;
};

Registry& registry() {
  static Registry* r = new Registry;  // never destroyed: a signal may end the process any time
  return *r;
}

std::recursive_mutex& commitMutex() {
  static std::recursive_mutex* m = new std::recursive_mutex;
  return *m;
}

std::atomic<bool> gExiting{false};

void eraseOne(std::multiset<fs::path>& set, const fs::path& p) {
  const auto it = set.find(p);
  if (it != set.end()) set.erase(it);
}

// The folder holding `p` open without following its last component, and p's name.
Fd parentFolderOf(const fs::path& p) {
  const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  return Fd(::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
}

}  // namespace

// After removeAllForExit() has taken its list the process is about to end: a thread that
// would start a new output waits for that instead, so nothing appears that is not removed.
void waitForExitIfExiting(std::unique_lock<std::mutex>& lock) {
  if (!gExiting.load()) return;
  lock.unlock();
  for (;;) ::pause();
}

void addFolder(const fs::path& staging) {
  std::unique_lock<std::mutex> lock(registry().mutex);
  waitForExitIfExiting(lock);
  registry().folders.insert(staging);
}

void dropFolder(const fs::path& staging) {
  const std::lock_guard<std::mutex> lock(registry().mutex);
  eraseOne(registry().folders, staging);
}

void addFile(const fs::path& file) {
  std::unique_lock<std::mutex> lock(registry().mutex);
  waitForExitIfExiting(lock);
  registry().files.insert(file);
}

void dropFile(const fs::path& file) {
  const std::lock_guard<std::mutex> lock(registry().mutex);
  eraseOne(registry().files, file);
}

void noteCommitted(const fs::path& target) {
  const std::lock_guard<std::mutex> lock(registry().mutex);
  registry().committed.push_back(target);
}

std::unique_lock<std::recursive_mutex> commitLock() {
  return std::unique_lock<std::recursive_mutex>(commitMutex());
}

bool exitInProgress() { return gExiting.load(); }

std::vector<fs::path> removeAllForExit() {
  gExiting.store(true);
  // Kept locked until the process ends: nothing is renamed into place any more.
  commitMutex().lock();
  std::multiset<fs::path> folders, files;
  std::vector<fs::path> committed;
  {
    const std::lock_guard<std::mutex> lock(registry().mutex);
    folders = registry().folders;
    files = registry().files;
    committed = registry().committed;
  }
  // Other threads may still be writing into a staging folder: a file that appears while it
  // is emptied is caught by the next pass.
  for (int pass = 0; pass < 5; ++pass) {
    bool left = false;
    for (const fs::path& f : folders) {
      const Fd parent = parentFolderOf(f);
      if (parent && !removeTreeAt(parent.get(), f.filename().string())) left = true;
    }
    if (!left) break;
    ::usleep(2000);
  }
  for (const fs::path& f : files) {
    const Fd parent = parentFolderOf(f);
    if (parent) ::unlinkat(parent.get(), f.filename().c_str(), 0);
  }
  // A folder committed inside a staging folder (train --seeds' seed-N) went with it.
  std::vector<fs::path> kept;
  for (const fs::path& c : committed) {
    bool inStaging = false;
    for (const fs::path& f : folders) {
      const std::string a = f.lexically_normal().string() + "/", b = c.lexically_normal().string();
      if (b.compare(0, a.size(), a) == 0) inStaging = true;
    }
    if (!inStaging && std::find(kept.begin(), kept.end(), c) == kept.end()) kept.push_back(c);
  }
  return kept;
}

}  // namespace oceanrl::liveOutputs
