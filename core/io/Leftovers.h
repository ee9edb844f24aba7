// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The folder marker (kFolderMarker) as read back, and the clean-up of what killed runs left
// behind: the internals of OutputFolder (core/io/OutputFolder.cpp).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace oceanrl {

// The marker of `folder` as a JSON object, read without following a link and without
// blocking (a marker that is a link, a FIFO, a device or over 16 MiB is no marker).
std::optional<nlohmann::json> readMarker(const std::filesystem::path& folder);
// The marker in the folder open as `dirfd`.
std::optional<nlohmann::json> readMarkerAt(int dirfd);

// Every entry under `folder` but the marker, relative, directories with a trailing '/'.
std::vector<std::string> entriesOf(const std::filesystem::path& folder);
// The files a run marker lists: relative paths that stay inside the folder (no absolute
// path, no "..", no NUL).
std::set<std::string> ownedFiles(const nlohmann::json& marker);
// The folders those files lie in ("a/b/" and "a/" for "a/b/c").
std::set<std::string> ownedFolders(const std::set<std::string>& files);

// Deletes what the marker of the run folder `folder` lists, the marker and the folders left
// empty; never anything else, and nothing at all unless the folder and its marker are real
// (not links) and belong to this user. Every path is walked from the folder's descriptor
// without following a link (core/io/SafeRemove.h). True if the folder is gone.
bool removeOwnedFolder(const std::filesystem::path& folder) noexcept;

// Removes a staging folder (".NAME.partial-PID") that oceanrl made: one whose marker says
// "partial", or one killed before its marker was in place (it holds at most the marker's
// temporary file). Links in it are removed, never followed.
void removeStagingFolder(const std::filesystem::path& folder) noexcept;

// Leftovers of runs into `target` by processes that died (kill -9, power loss): their
// partial folders go; an old folder is put back if its replacement never arrived, else
// its oceanrl files are removed. Leftovers of living processes are never touched.
void cleanLeftovers(const std::filesystem::path& target);

}  // namespace oceanrl
