// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <netcdf>
#include <string>
#include <string_view>

namespace oceanrl {

// The bytes of a file at an offset, for the classic header check: copies `n` bytes at
// `offset` into `out` and returns how many it could (fewer at the end of the file).
using ByteSource = std::function<std::size_t(std::uint64_t offset, char* out, std::size_t n)>;

// Walks a classic (CDF-1, CDF-2, CDF-5) header before netCDF-C reads it, and throws
// DataError for any count that could make netCDF-C ask for more memory than the file can
// hold. netCDF-C allocates what a header count says (a name's length, an attribute's values
// times their type's size, a list's entries, a variable's dimension ids) before it finds the
// file too short, so a damaged count in a 17 KB file could make it ask for gigabytes. The
// whole header is walked, however long, reading only its structural words through `bytes`
// (attribute values are skipped, not read). Refused too: names longer than netCDF's 256
// bytes, types a classic file cannot hold (netCDF-C takes types 7-12 in any header), more
// than netCDF's 1024 dimensions in a variable. A file that is not classic, or whose header
// breaks off in a way netCDF-C refuses itself, is left to netCDF-C.
void checkClassicHeader(const ByteSource& bytes, std::uintmax_t fileSize, const std::string& path);
void checkClassicHeader(std::string_view file, const std::string& path);
void checkClassicHeader(std::FILE* file, std::uintmax_t fileSize, const std::string& path);

// netCDF-3 files cut short still open, and reads past the end silently return fill values.
// The data of every variable must fit in the file, so a file smaller than the sum of all
// variable sizes is truncated or damaged (a product of sizes that overflows counts as more
// than any file). netCDF-4/HDF5 files fail on open or read instead and are not checked.
void checkClassicFileComplete(const netCDF::NcFile& file, const std::string& path,
                              std::uintmax_t actual);

}  // namespace oceanrl
