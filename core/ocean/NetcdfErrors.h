// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <exception>
#include <string>

namespace netCDF {
class NcVar;
}

namespace oceanrl {

// A netCDF-C++ exception in the user's words, without the library's own text (its source
// file and line): "its HDF5 data is damaged", "it is compressed with the zstd filter
// (HDF5 filter 32015), which this system's HDF5 does not have", "it holds text (char), not
// numbers". Empty when `e` is not a netCDF exception. With `var`, a filter error names the
// variable's filters that are missing.
std::string netcdfProblemOf(const std::exception& e);
std::string netcdfProblemOf(const std::exception& e, const netCDF::NcVar& var);

// The variable's first filter that this process's HDF5 cannot apply, as "the zstd filter
// (HDF5 filter 32015)"; empty when every filter is there.
std::string missingFilterOf(const netCDF::NcVar& var);

}  // namespace oceanrl

#include <cstddef>
#include <vector>

namespace oceanrl {

// Before a variable's values are read: the number of values in `count` (a hyperslab of
// `var`), or DataError naming `path` and the variable when it holds text (char or string)
// instead of numbers, or when `bytesPerValue` each would need more than the read memory
// limit (ocean/IsolatedRead.h).
std::size_t requireReadable(const netCDF::NcVar& var, const std::string& path,
                            const std::vector<std::size_t>& count, std::size_t bytesPerValue);

}  // namespace oceanrl
