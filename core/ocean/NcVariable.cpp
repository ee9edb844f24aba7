// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/NcVariable.h"

#include <hdf5.h>
#include <netcdf.h>
#include <netcdf_mem.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "io/InputFile.h"
#include "ocean/ClassicHeader.h"
#include "ocean/IsolatedRead.h"
#include "ocean/NetcdfErrors.h"
#include "ocean/OceanReader.h"

namespace oceanrl {
namespace {

[[noreturn]] void rethrow(const std::string& path, const netCDF::NcVar& var,
                          const std::exception& e) {
  std::string problem = netcdfProblemOf(e, var);
  if (problem.empty()) problem = std::string(e.what()) + " (file truncated or damaged?)";
  throw DataError(path + ": cannot read variable '" + var.getName() + "': " + problem);
}

std::vector<size_t> fullCount(const netCDF::NcVar& var) { return dimensionSizes(var); }

// Recognise the format by its magic bytes first: netCDF-C's own message for a text file
// ("NetCDF: Unknown file format") is less helpful than naming what was expected. HDF5's
// signature sits at 0 or, after a user block, at 512, 1024, 2048, ... bytes: `at(offset,
// out)` gives the 8 bytes there (false past the end).
template <class At>
void requireNetcdfSignature(const char* magic, std::size_t size, const std::string& path, At at) {
  const bool classic = size >= 4 && magic[0] == 'C' && magic[1] == 'D' && magic[2] == 'F' &&
                       (magic[3] == 1 || magic[3] == 2 || magic[3] == 5);
  bool hdf5 = false;
  char probe[8];
  for (std::uint64_t offset = 0;
       !classic && !hdf5 && offset < (std::uint64_t(1) << 40) && at(offset, probe);
       offset = offset == 0 ? 512 : 2 * offset)
    hdf5 = std::string_view(probe, 8) == std::string_view("\x89HDF\r\n\x1a\n", 8);
  if (!classic && !hdf5)
    throw DataError(path +
                    ": not a NetCDF file (no netCDF-3 'CDF' or netCDF-4/HDF5 signature at the "
                    "start)");
}

// The files InMemoryNetcdfFile serves, by name.
std::mutex& memoryFilesMutex() {
  static std::mutex mutex;
  return mutex;
}
std::map<std::string, std::string_view>& memoryFiles() {
  static std::map<std::string, std::string_view> files;
  return files;
}
std::optional<std::string_view> memoryFile(const std::string& name) {
  const std::lock_guard<std::mutex> lock(memoryFilesMutex());
  const auto it = memoryFiles().find(name);
  if (it == memoryFiles().end()) return std::nullopt;
  return it->second;
}

// An NcFile over a netCDF-C id opened elsewhere (nc_open_mem); closes it like any NcFile.
class NcFileOfId : public netCDF::NcFile {
 public:
  explicit NcFileOfId(int ncid) {
    myId = ncid;
    nullObject = false;
  }
};

std::unique_ptr<netCDF::NcFile> openNetcdfInMemory(const std::string& path,
                                                   std::string_view bytes) {
  requireNetcdfSignature(bytes.data(), bytes.size(), path, [&](std::uint64_t at, char* out) {
    if (at + 8 > bytes.size()) return false;
    std::memcpy(out, bytes.data() + at, 8);
    return true;
  });
  checkClassicHeader(bytes, path);
  int ncid = -1;
  // NC_NOWRITE: netCDF-C only reads the buffer (the cast is its API's, not a write).
  const int status =
      nc_open_mem(path.c_str(), NC_NOWRITE, bytes.size(), const_cast<char*>(bytes.data()), &ncid);
  if (status != NC_NOERR)
    throw DataError(path + ": cannot open as NetCDF (" + nc_strerror(status) +
                    "); the file may be truncated or damaged");
  std::unique_ptr<netCDF::NcFile> file = std::make_unique<NcFileOfId>(ncid);
  checkClassicFileComplete(*file, path, bytes.size());
  return file;
}

}  // namespace

InMemoryNetcdfFile::InMemoryNetcdfFile(std::string name, std::string_view bytes)
    : name_(std::move(name)) {
  const std::lock_guard<std::mutex> lock(memoryFilesMutex());
  if (!memoryFiles().emplace(name_, bytes).second)
    throw DataError(name_ + ": a file of this name is already open in memory");
}

InMemoryNetcdfFile::~InMemoryNetcdfFile() {
  const std::lock_guard<std::mutex> lock(memoryFilesMutex());
  memoryFiles().erase(name_);
}

std::recursive_mutex& netcdfMutex() {
  static std::recursive_mutex mutex;
  return mutex;
}

void resetNetcdfLockAfterFork() {
  // The copy of the mutex is held by the thread that forked, which in the child has another
  // id: make it new (an unlocked mutex of this one thread).
  new (&netcdfMutex()) std::recursive_mutex();
  new (&memoryFilesMutex()) std::mutex();
}

NetcdfForkLocks lockNetcdfForFork() {
  // The order of every other use: the netCDF lock, then the table (openNetcdf).
  NetcdfForkLocks locks{lockNetcdf(), {}};
  locks.memoryFiles = std::unique_lock<std::mutex>(memoryFilesMutex());
  return locks;
}

std::unique_lock<std::recursive_mutex> lockNetcdf() {
  std::unique_lock<std::recursive_mutex> lock(netcdfMutex());
  // HDF5 prints its error stack ("HDF5-DIAG ...") to stderr unless told not to, and that
  // setting is per thread: netCDF turns it off only in the thread that first opens a file.
  // oceanrl reports every failure itself, so it is off in every thread that uses NetCDF.
  thread_local bool quiet = false;
  if (!quiet) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    quiet = true;
  }
  return lock;
}

std::unique_ptr<netCDF::NcFile> openNetcdf(const std::string& path) {
  if (const auto bytes = memoryFile(path)) return openNetcdfInMemory(path, *bytes);
  namespace fs = std::filesystem;
  std::error_code ec;
  {
    // Opened without blocking and refused unless a regular file: a FIFO or a device would
    // block or never end inside netCDF (core/io/InputFile).
    const InputFile input = openInputFileForData(path);
    const int copy = ::dup(input.fd.get());
    std::FILE* stream = copy >= 0 ? ::fdopen(copy, "rb") : nullptr;
    if (!stream && copy >= 0) ::close(copy);
    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(stream, &std::fclose);
    char magic[8] = {};
    const std::size_t got = in ? std::fread(magic, 1, sizeof magic, in.get()) : 0;
    requireNetcdfSignature(magic, got, path, [&](std::uint64_t at, char* out) {
      return in && ::fseeko(in.get(), off_t(at), SEEK_SET) == 0 &&
             std::fread(out, 1, 8, in.get()) == 8;
    });
    if (in) checkClassicHeader(in.get(), input.size, path);
  }
  std::unique_ptr<netCDF::NcFile> file;
  try {
    file = std::make_unique<netCDF::NcFile>(path, netCDF::NcFile::read);
  } catch (const std::exception&) {
    // netCDF's own text names its source file and line, not the user's problem.
    throw DataError(path + ": cannot open as NetCDF; the file may be truncated or damaged");
  }
  const std::uintmax_t actual = fs::file_size(path, ec);
  if (!ec) checkClassicFileComplete(*file, path, actual);
  return file;
}

std::optional<netCDF::NcVar> variableNamed(const netCDF::NcFile& file, const std::string& name) {
  try {
    netCDF::NcVar var = file.getVar(name);
    if (var.isNull()) return std::nullopt;
    return var;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

bool hasDimension(const netCDF::NcFile& file, const std::string& name) {
  try {
    return !file.getDim(name).isNull();
  } catch (const std::exception&) {
    return false;
  }
}

std::optional<netCDF::NcVar> findVariable(const netCDF::NcFile& file,
                                          const std::vector<std::string>& names,
                                          const std::vector<std::string>& standardNames) {
  for (const auto& name : names)
    if (auto var = variableNamed(file, name)) return var;
  if (standardNames.empty()) return std::nullopt;
  try {
    for (const auto& [name, var] : file.getVars()) {
      const std::string sn = textAttribute(var, "standard_name");
      for (const auto& wanted : standardNames)
        if (sn == wanted) return var;
    }
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

std::string textAttribute(const netCDF::NcVar& var, const std::string& name) {
  try {
    const auto atts = var.getAtts();
    const auto it = atts.find(name);
    if (it == atts.end()) return {};
    if (it->second.getType() != netCDF::ncChar && it->second.getType() != netCDF::ncString)
      return {};
    std::string value;
    it->second.getValues(value);
    while (!value.empty() && value.back() == '\0') value.pop_back();
    return value;
  } catch (const std::exception&) {
    return {};
  }
}

std::optional<double> numberAttribute(const netCDF::NcVar& var, const std::string& name) {
  try {
    const auto atts = var.getAtts();
    const auto it = atts.find(name);
    if (it == atts.end()) return std::nullopt;
    const auto type = it->second.getType();
    if (type == netCDF::ncChar || type == netCDF::ncString || it->second.getAttLength() < 1)
      return std::nullopt;
    std::vector<double> values(it->second.getAttLength());
    it->second.getValues(values.data());
    return values.front();
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::vector<std::string> dimensionNames(const netCDF::NcVar& var) {
  std::vector<std::string> out;
  for (const auto& dim : var.getDims()) out.push_back(dim.getName());
  return out;
}

std::vector<size_t> dimensionSizes(const netCDF::NcVar& var) {
  std::vector<size_t> out;
  for (const auto& dim : var.getDims()) out.push_back(dim.getSize());
  return out;
}

bool isIntegerType(const netCDF::NcVar& var) {
  const auto t = var.getType();
  return t == netCDF::ncByte || t == netCDF::ncUbyte || t == netCDF::ncShort ||
         t == netCDF::ncUshort || t == netCDF::ncInt || t == netCDF::ncUint ||
         t == netCDF::ncInt64 || t == netCDF::ncUint64;
}

Packing packingOf(const netCDF::NcVar& var) {
  Packing p;
  p.scale = numberAttribute(var, "scale_factor").value_or(1.0);
  p.offset = numberAttribute(var, "add_offset").value_or(0.0);
  p.packed = isIntegerType(var) && (p.scale != 1.0 || p.offset != 0.0);
  p.rawTypeName = var.getType().getName();
  for (const char* att : {"_FillValue", "missing_value"}) {
    try {
      const auto atts = var.getAtts();
      const auto it = atts.find(att);
      if (it == atts.end()) continue;
      const auto type = it->second.getType();
      if (type == netCDF::ncChar || type == netCDF::ncString) continue;
      std::vector<double> values(it->second.getAttLength());
      it->second.getValues(values.data());
      p.missingRaw.insert(p.missingRaw.end(), values.begin(), values.end());
    } catch (const std::exception&) {
    }
  }
  return p;
}

std::vector<double> readUnpacked(const netCDF::NcVar& var, const std::string& path,
                                 const std::vector<size_t>& startIn,
                                 const std::vector<size_t>& countIn) {
  try {
    std::vector<size_t> start = startIn, count = countIn;
    if (count.empty()) {
      count = fullCount(var);
      start.assign(count.size(), 0);
    }
    const size_t total = requireReadable(var, path, count, sizeof(double));
    std::vector<double> values(total);
    if (total == 0) return values;
    if (count.empty())
      var.getVar(values.data());  // scalar
    else
      var.getVar(start, count, values.data());
    const Packing p = packingOf(var);
    for (double& x : values) {
      bool missing = std::isnan(x);
      for (double m : p.missingRaw)
        if (x == m || (std::isnan(m) && std::isnan(x))) missing = true;
      x = missing ? std::nan("") : x * p.scale + p.offset;
    }
    return values;
  } catch (const DataError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;  // the memory limit's message (ocean/IsolatedRead)
  } catch (const std::exception& e) {
    rethrow(path, var, e);
  }
}

std::vector<long long> readInt64(const netCDF::NcVar& var, const std::string& path) {
  try {
    const size_t total = requireReadable(var, path, dimensionSizes(var), sizeof(long long));
    std::vector<long long> values(total);
    if (total > 0) var.getVar(values.data());
    return values;
  } catch (const DataError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;  // the memory limit's message (ocean/IsolatedRead)
  } catch (const std::exception& e) {
    rethrow(path, var, e);
  }
}

std::optional<double> readScalar(const netCDF::NcVar& var, const std::string& path) {
  std::vector<size_t> start, count;
  for (size_t i = 0; i < dimensionSizes(var).size(); ++i) {
    start.push_back(0);
    count.push_back(1);
  }
  std::vector<double> v = readUnpacked(var, path, start, count);
  if (v.empty() || std::isnan(v.front())) return std::nullopt;
  return v.front();
}

}  // namespace oceanrl
