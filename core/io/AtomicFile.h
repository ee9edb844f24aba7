// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace oceanrl {

// Every file oceanrl writes appears whole or not at all, and a failed or killed write never
// destroys the previous file of that name: the content goes to a hidden temporary file in
// the same folder (".NAME.tmp-PID-N"), is flushed to disk (fsync) and then renamed over
// `path` (atomic on POSIX file systems). The folder is fsync-ed after the rename.
//
// `write` writes the whole file at the temporary path it is given (any library may do so:
// Qt, netCDF, ...); if it throws, the temporary file is removed and the exception passes
// through. A failure of the library without an exception is reported by returning false;
// the helper then throws SettingsError "cannot write PATH: REASON", with the reason found
// from the folder (no space left, not writable, ...).
// A leftover temporary file of `path` from a process that no longer runs is removed.
// Throws SettingsError naming `path` (see displayPath) on any failure; thread-safe.
void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<bool(const std::filesystem::path& tmp)>& write);

// The same for content held in memory (text, CSV, JSON, an encoded image, a NetCDF image):
// written with POSIX calls, so the message carries the system's reason, e.g.
// "cannot write runs/x/policy.nc: No space left on device".
void writeBytesAtomically(const std::filesystem::path& path, std::string_view bytes);

// The name to show a user for `path`: a file inside a staging folder of OutputFolder is
// named by where it will appear (runs/x/summary.json, not runs/.x.partial-123/summary.json).
std::string displayPath(const std::filesystem::path& path);

// While alive, files under `staging` are shown as under `target` in messages. Thread-safe.
// With `deferSync`, the files written atomically under `staging` (a folder nothing reads
// until it is renamed into place) are not flushed one by one: the owner calls
// syncFolderContents(staging) once before the rename.
class DisplayAlias {
 public:
  DisplayAlias(std::filesystem::path staging, std::filesystem::path target, bool deferSync = false);
  ~DisplayAlias();
  DisplayAlias(const DisplayAlias&) = delete;
  DisplayAlias& operator=(const DisplayAlias&) = delete;

 private:
  std::filesystem::path staging_;
};

// Flushes every file and folder under `folder`, and `folder`, to disk (fsync), several at a
// time. Throws SettingsError naming the first that fails.
void syncFolderContents(const std::filesystem::path& folder);

// True unless no process `pid` exists (kill(pid, 0) fails with ESRCH). A process of another
// user counts as alive.
bool processAlive(pid_t pid);

// Removes the temporary files of `name` in `folder` (".NAME.tmp-PID...") left by processes
// that no longer run. writeFileAtomically and writeBytesAtomically call it.
void removeStaleTemporaries(const std::filesystem::path& folder, const std::string& name);

// If `name` is "<prefix><digits>[suffix...]", the number; else -1.
long pidAfterPrefix(const std::string& name, const std::string& prefix);

// Why writing into `folder` fails, in the system's words ("No space left on device",
// "Permission denied", ...): for libraries that report failure without errno.
std::string writeFailureReason(const std::filesystem::path& folder);

}  // namespace oceanrl
