// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <string>

#include "io/SafeRemove.h"

namespace oceanrl {

// Every file oceanrl reads is opened the same way: O_RDONLY | O_NONBLOCK | O_NOCTTY, then
// fstat on the open descriptor. Anything but a regular file (a FIFO, a device, a socket, a
// folder) is refused by name before a byte is read, so neither `--config /dev/zero` (a
// device that never ends) nor a FIFO (which blocks until a writer comes) can hang a
// command, and a read is bounded by a byte limit taken from the open file, not its name.

// What the file at `mode` is, for a message: "a FIFO", "a character device", "a folder".
std::string fileKindText(unsigned mode);

// The regular file `path` open for reading (O_NONBLOCK cleared again), with its size.
// `what` starts the messages ("config file", "" for a data file). Throws `Error` with
// "WHAT PATH: file not found", "WHAT PATH: not a regular file (a FIFO)", or the reason.
struct InputFile {
  Fd fd;
  std::uint64_t size = 0;
};
InputFile openInputFileForData(const std::string& path);     // DataError
InputFile openInputFileForSettings(const std::string& path,  // SettingsError
                                   const std::string& what);

// Throws DataError unless `path` names a regular file (checked as above): for libraries
// that open the file by name themselves (netCDF).
void requireRegularDataFile(const std::string& path);

// The whole regular file, at most `limit` bytes (checked on the descriptor and while
// reading: a file that grows past it is refused too). Throws SettingsError naming the file
// and the limit ("WHAT PATH is 80 MiB; a WHAT is at most 64 MiB").
std::string readSettingsFile(const std::string& path, const std::string& what, std::uint64_t limit);

// The same for a data file oceanrl reads whole (episodes.csv): DataError.
std::string readDataFile(const std::string& path, std::uint64_t limit);

}  // namespace oceanrl
