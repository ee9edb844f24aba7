// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <mutex>
#include <vector>

namespace oceanrl {

// What this process is writing right now and must not leave behind if it ends on a signal:
// the staging folders (".NAME.partial-PID") and claim files (".NAME.lock") of OutputFolder
// and the temporaries (".NAME.tmp-PID-N") of AtomicFile. Thread-safe.
namespace liveOutputs {

void addFolder(const std::filesystem::path& staging);
void dropFolder(const std::filesystem::path& staging);
void addFile(const std::filesystem::path& file);
void dropFile(const std::filesystem::path& file);
// A folder moved into place whole (OutputFolder::commit): results that a signal keeps.
void noteCommitted(const std::filesystem::path& target);

// Held while a folder or file is moved into place, so that an end on a signal sees either
// the staging folder or the finished result, never half of a replacement.
std::unique_lock<std::recursive_mutex> commitLock();

// For a process about to end on a signal (it calls _exit next): takes the commit lock for
// good (no folder is moved into place after this), removes every staging folder, claim file
// and temporary listed, without following links, and returns the folders committed so far.
std::vector<std::filesystem::path> removeAllForExit();

// True once removeAllForExit has begun: the failures of writes whose files it removed are
// not the user's news.
bool exitInProgress();

}  // namespace liveOutputs
}  // namespace oceanrl
