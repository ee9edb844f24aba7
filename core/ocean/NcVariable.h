// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <mutex>
#include <netcdf>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace oceanrl {

// Thin, exception-translating helpers over netCDF-C++4. Every failure becomes DataError
// naming the file and variable, so callers never see netCDF exceptions.

// Opens `path` read-only; DataError for a missing, non-NetCDF or damaged file. A name
// registered by an InMemoryNetcdfFile that is alive is opened from its bytes instead.
std::unique_ptr<netCDF::NcFile> openNetcdf(const std::string& path);

// While alive, openNetcdf(name) reads the NetCDF file whose bytes are `bytes` (netCDF-C's
// nc_open_mem) instead of the file system, so a file held in memory goes through the same
// readers and checks as one on disk. `bytes` must outlive this object. A second
// registration of a name that is in use throws DataError.
class InMemoryNetcdfFile {
 public:
  InMemoryNetcdfFile(std::string name, std::string_view bytes);
  ~InMemoryNetcdfFile();
  InMemoryNetcdfFile(const InMemoryNetcdfFile&) = delete;
  InMemoryNetcdfFile& operator=(const InMemoryNetcdfFile&) = delete;
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

// netCDF-C and Debian's HDF5 are not thread-safe: every use of a file (open, reads or
// writes, close) holds this process-wide lock, so sweeps and the app's worker threads can
// load fields and write policies concurrently. Declare the lock before the NcFile so the
// file closes under it. It also turns off HDF5's automatic error printing in the calling
// thread (once per thread).
std::unique_lock<std::recursive_mutex> lockNetcdf();
// Held across fork() by ocean/IsolatedRead: the netCDF lock and the lock of the table of
// files in memory, which the child's open takes. A lock another thread held at the fork
// would stay held in the child for ever.
struct NetcdfForkLocks {
  std::unique_lock<std::recursive_mutex> netcdf;
  std::unique_lock<std::mutex> memoryFiles;
};
NetcdfForkLocks lockNetcdfForFork();
// In a child process made by fork() (ocean/IsolatedRead): those locks made anew, since the
// copies are held by the thread that forked, which has another id in the child.
void resetNetcdfLockAfterFork();

// The variable with the first matching name, else the first whose standard_name matches.
std::optional<netCDF::NcVar> findVariable(const netCDF::NcFile& file,
                                          const std::vector<std::string>& names,
                                          const std::vector<std::string>& standardNames = {});
std::optional<netCDF::NcVar> variableNamed(const netCDF::NcFile& file, const std::string& name);
bool hasDimension(const netCDF::NcFile& file, const std::string& name);

std::string textAttribute(const netCDF::NcVar& var, const std::string& name);
std::optional<double> numberAttribute(const netCDF::NcVar& var, const std::string& name);
std::vector<std::string> dimensionNames(const netCDF::NcVar& var);
std::vector<size_t> dimensionSizes(const netCDF::NcVar& var);

// How a variable is packed and which raw values mean "no data".
struct Packing {
  double scale = 1.0, offset = 0.0;
  std::vector<double> missingRaw;  // _FillValue and missing_value, as raw (packed) values
  bool packed = false;             // integer type with scale_factor/add_offset
  std::string rawTypeName;
};
Packing packingOf(const netCDF::NcVar& var);

// Reads the hyperslab (all of it when start/count are empty) and unpacks it: raw values equal
// to _FillValue or missing_value, or NaN, become NaN; the rest become raw*scale + offset.
// The comparison is on the raw value, so a fill that the packed type cannot hold (1e37 on
// int16) simply never matches. `path` is only used in error messages.
std::vector<double> readUnpacked(const netCDF::NcVar& var, const std::string& path,
                                 const std::vector<size_t>& start = {},
                                 const std::vector<size_t>& count = {});

// Whole variable as int64 (for integer time axes: no detour through double).
std::vector<long long> readInt64(const netCDF::NcVar& var, const std::string& path);

// One scalar (or first element), unpacked; nullopt if missing/fill.
std::optional<double> readScalar(const netCDF::NcVar& var, const std::string& path);

bool isIntegerType(const netCDF::NcVar& var);

}  // namespace oceanrl
