// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/NcVariable.h"

#include <hdf5.h>
#include <netcdf.h>
#include <netcdf_mem.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>

#include "io/InputFile.h"
#include "ocean/OceanReader.h"

namespace oceanrl {
namespace {

[[noreturn]] void rethrow(const std::string& path, const std::string& variable,
                          const std::exception& e) {
  throw DataError(path + ": cannot read variable '" + variable + "': " + e.what() +
                  " (file truncated or damaged?)");
}

std::vector<size_t> fullCount(const netCDF::NcVar& var) { return dimensionSizes(var); }

// netCDF-3 files cut short still open, and reads past the end silently return fill values.
// The data of every variable must fit in the file, so a file smaller than the sum of all
// variable sizes is truncated. (netCDF-4/HDF5 files fail on open or read instead.)
void checkClassicFileComplete(const netCDF::NcFile& file, const std::string& path,
                              std::uintmax_t actual) {
  int format = 0;
  if (nc_inq_format(file.getId(), &format) != NC_NOERR) return;
  if (format != NC_FORMAT_CLASSIC && format != NC_FORMAT_64BIT_OFFSET && format != NC_FORMAT_CDF5)
    return;
  std::uintmax_t needed = 0;
  try {
    for (const auto& [name, var] : file.getVars()) {
      std::uintmax_t bytes = var.getType().getSize();
      for (const auto& dim : var.getDims()) bytes *= dim.getSize();
      needed += bytes;
    }
  } catch (const std::exception&) {
    return;
  }
  if (actual < needed)
    throw DataError(path + ": file truncated or damaged: " + std::to_string(actual) +
                    " bytes, but its variables need at least " + std::to_string(needed));
}

// A classic (CDF-1, CDF-2, CDF-5) header's counts checked against the bytes the file has,
// before netCDF-C reads it: netCDF-C allocates what a count says (a name's length, an
// attribute's values, a variable's dimension ids) before it finds the file too short, so a
// damaged count could make it ask for gigabytes. Only counts that cannot fit are refused;
// where the header runs past the `prefix` bytes given, or holds a tag or type this walk does
// not know, it stops and leaves the file to netCDF-C.
class ClassicHeaderCheck {
 public:
  ClassicHeaderCheck(const char* prefix, std::size_t available, std::uintmax_t fileSize,
                     const std::string& path)
      : p_(reinterpret_cast<const unsigned char*>(prefix)),
        available_(available),
        size_(fileSize),
        path_(path) {}

  void run() {
    if (available_ < 4 || p_[0] != 'C' || p_[1] != 'D' || p_[2] != 'F') return;
    version_ = p_[3];
    if (version_ != 1 && version_ != 2 && version_ != 5) return;
    pos_ = 4;
    std::uint64_t v = 0;
    if (!count(&v)) return;  // numrecs
    // Dimensions: a name and a length each (8 bytes at the least).
    if (!list(0x0A, "dimensions", 8, [&] { return name() && count(&v); })) return;
    if (!list(0x0C, "global attributes", 12, [&] { return attribute(); })) return;
    list(0x0B, "variables", 24, [&] {
      std::uint64_t dims = 0, unused = 0;
      if (!name() || !count(&dims)) return false;
      if (!fits(dims, version_ == 5 ? 8 : 4, "dimension ids of a variable")) return false;
      if (!skip(dims * (version_ == 5 ? 8 : 4))) return false;
      if (!list(0x0C, "attributes of a variable", 12, [&] { return attribute(); })) return false;
      std::uint32_t type = 0;
      return word(&type) && count(&unused) && skip(version_ == 1 ? 4 : 8);  // vsize, begin
    });
  }

 private:
  [[noreturn]] void refuse(const std::string& what, std::uint64_t n) const {
    throw DataError(path_ + ": damaged NetCDF header: " + std::to_string(n) + " " + what +
                    " cannot fit in a file of " + std::to_string(size_) + " bytes");
  }
  bool word(std::uint32_t* out) {
    if (pos_ + 4 > available_) return false;
    *out = (std::uint32_t(p_[pos_]) << 24) | (std::uint32_t(p_[pos_ + 1]) << 16) |
           (std::uint32_t(p_[pos_ + 2]) << 8) | std::uint32_t(p_[pos_ + 3]);
    pos_ += 4;
    return true;
  }
  // A count: 4 bytes, 8 in CDF-5.
  bool count(std::uint64_t* out) {
    std::uint32_t hi = 0, lo = 0;
    if (version_ != 5) {
      if (!word(&lo)) return false;
      *out = lo;
      return true;
    }
    if (!word(&hi) || !word(&lo)) return false;
    *out = (std::uint64_t(hi) << 32) | lo;
    return true;
  }
  // n items of at least `bytes` each in what is left of the file, or refuse.
  bool fits(std::uint64_t n, std::uint64_t bytes, const char* what) const {
    const std::uint64_t left = size_ > pos_ ? size_ - pos_ : 0;
    if (n > left / bytes) refuse(what, n);
    return true;
  }
  bool skip(std::uint64_t n) {
    if (n > available_ - pos_) return false;  // past the bytes at hand: stop checking
    pos_ += static_cast<std::size_t>(n);
    return true;
  }
  bool name() {
    std::uint64_t n = 0;
    if (!count(&n)) return false;
    fits(n, 1, "bytes of a name");
    return skip((n + 3) / 4 * 4);
  }
  bool attribute() {
    std::uint32_t type = 0;
    std::uint64_t n = 0;
    if (!name() || !word(&type) || !count(&n)) return false;
    static constexpr int kSize[] = {0, 1, 1, 2, 4, 4, 8, 1, 2, 4, 8, 8};
    if (type < 1 || type > (version_ == 5 ? 11u : 6u)) return false;  // unknown: netCDF-C's
    fits(n, kSize[type], "attribute values");
    return skip((n * kSize[type] + 3) / 4 * 4);
  }
  // ABSENT (two zero words) or `tag`, a count and that many items of at least `least` bytes.
  template <class Item>
  bool list(std::uint32_t tag, const char* what, std::uint64_t least, Item item) {
    std::uint32_t t = 0;
    std::uint64_t n = 0;
    if (!word(&t) || !count(&n)) return false;
    if (t == 0) return n == 0;
    if (t != tag) return false;
    fits(n, least, what);
    for (std::uint64_t k = 0; k < n; ++k)
      if (!item()) return false;
    return true;
  }

  const unsigned char* p_;
  std::size_t available_;
  std::uintmax_t size_;
  const std::string& path_;
  std::size_t pos_ = 0;
  int version_ = 0;
};

// Recognise the format by its magic bytes first: netCDF-C's own message for a text file
// ("NetCDF: Unknown file format") is less helpful than naming what was expected.
void requireNetcdfSignature(const char* magic, std::size_t size, const std::string& path) {
  const bool classic = size >= 4 && magic[0] == 'C' && magic[1] == 'D' && magic[2] == 'F' &&
                       (magic[3] == 1 || magic[3] == 2 || magic[3] == 5);
  const bool hdf5 = size >= 8 && std::string(magic + 1, 3) == "HDF";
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
  requireNetcdfSignature(bytes.data(), bytes.size(), path);
  ClassicHeaderCheck(bytes.data(), bytes.size(), bytes.size(), path).run();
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

std::unique_lock<std::recursive_mutex> lockNetcdf() {
  static std::recursive_mutex mutex;
  std::unique_lock<std::recursive_mutex> lock(mutex);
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
    const InputFile in = openInputFileForData(path);
    // The first MiB holds the header of any file oceanrl reads; a longer header is checked
    // as far as it goes.
    std::string head(std::size_t(1) << 20, '\0');
    size_t got = 0;
    while (got < head.size()) {
      const ssize_t n =
          ::pread(in.fd.get(), head.data() + got, head.size() - got, static_cast<off_t>(got));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      got += static_cast<size_t>(n);
    }
    head.resize(got);
    requireNetcdfSignature(head.data(), head.size(), path);
    ClassicHeaderCheck(head.data(), head.size(), in.size, path).run();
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
  const std::string name = var.getName();
  try {
    std::vector<size_t> start = startIn, count = countIn;
    if (count.empty()) {
      count = fullCount(var);
      start.assign(count.size(), 0);
    }
    size_t total = 1;
    for (size_t c : count) total *= c;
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
  } catch (const std::exception& e) {
    rethrow(path, name, e);
  }
}

std::vector<long long> readInt64(const netCDF::NcVar& var, const std::string& path) {
  try {
    size_t total = 1;
    for (size_t c : dimensionSizes(var)) total *= c;
    std::vector<long long> values(total);
    if (total > 0) var.getVar(values.data());
    return values;
  } catch (const std::exception& e) {
    rethrow(path, var.getName(), e);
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
