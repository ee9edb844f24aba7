// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/ClassicHeader.h"

#include <netcdf.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <vector>

#include "Errors.h"

namespace oceanrl {
namespace {

constexpr std::uint64_t kMaxName = NC_MAX_NAME;  // bytes
constexpr std::uint64_t kMaxVariableDims = NC_MAX_VAR_DIMS;

// The bytes of a type in a header (0: not a type of this format). CDF-1 and CDF-2 hold the six
// classic types; CDF-5 adds the unsigned and 64-bit integers. NC_STRING is in none.
std::uint64_t typeSize(std::uint32_t type, int version) {
  static constexpr std::uint64_t kSize[] = {0, 1, 1, 2, 4, 4, 8, 1, 2, 4, 8, 8};
  const std::uint32_t last = version == 5 ? 11u : 6u;
  return type >= 1 && type <= last ? kSize[type] : 0;
}

class Walk {
 public:
  Walk(const ByteSource& bytes, std::uintmax_t fileSize, const std::string& path)
      : bytes_(bytes), size_(fileSize), path_(path) {}

  void run() {
    char magic[4];
    if (bytes_(0, magic, 4) != 4 || magic[0] != 'C' || magic[1] != 'D' || magic[2] != 'F') return;
    version_ = magic[3];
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
      if (dims > kMaxVariableDims) refuse("dimensions in one variable (netCDF allows 1024)", dims);
      const std::uint64_t idBytes = version_ == 5 ? 8 : 4;
      fits(dims, idBytes, "dimension ids of a variable");
      skip(dims * idBytes);
      if (!list(0x0C, "attributes of a variable", 12, [&] { return attribute(); })) return false;
      std::uint32_t type = 0;
      if (!word(&type)) return false;
      if (typeSize(type, version_) == 0) refuseType("variable", type);
      return count(&unused) && skip(version_ == 1 ? 4 : 8);  // vsize, begin
    });
  }

 private:
  [[noreturn]] void refuse(const std::string& what, std::uint64_t n) const {
    throw DataError(path_ + ": damaged NetCDF header: " + std::to_string(n) + " " + what +
                    " cannot fit in a file of " + std::to_string(size_) + " bytes");
  }
  [[noreturn]] void refuseType(const char* of, std::uint32_t type) const {
    throw DataError(path_ + ": damaged NetCDF header: an " + of + " of type " +
                    std::to_string(type) + ", which a CDF-" + std::to_string(version_) +
                    " file cannot hold");
  }
  // Reads through a window of the file, so a long header costs few reads.
  bool read(char* out, std::size_t n) {
    if (pos_ + n > size_) return false;
    if (pos_ < windowStart_ || pos_ + n > windowStart_ + window_.size()) {
      window_.resize(kWindow);
      windowStart_ = pos_;
      window_.resize(bytes_(pos_, window_.data(), kWindow));
      if (window_.size() < n) return false;
    }
    std::memcpy(out, window_.data() + (pos_ - windowStart_), n);
    pos_ += n;
    return true;
  }
  bool word(std::uint32_t* out) {
    unsigned char b[4];
    if (!read(reinterpret_cast<char*>(b), 4)) return false;
    *out = (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) |
           std::uint32_t(b[3]);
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
  void fits(std::uint64_t n, std::uint64_t bytes, const char* what) const {
    const std::uint64_t left = size_ > pos_ ? size_ - pos_ : 0;
    if (n > left / bytes) refuse(what, n);
  }
  // Skips bytes that `fits` has bounded by the file's size.
  bool skip(std::uint64_t n) {
    if (n > size_ - std::min<std::uint64_t>(size_, pos_)) return false;
    pos_ += n;
    return true;
  }
  bool name() {
    std::uint64_t n = 0;
    if (!count(&n)) return false;
    if (n > kMaxName) refuse("bytes in one name (netCDF allows 256)", n);
    fits(n, 1, "bytes of a name");
    return skip((n + 3) / 4 * 4);
  }
  bool attribute() {
    std::uint32_t type = 0;
    std::uint64_t n = 0;
    if (!name() || !word(&type) || !count(&n)) return false;
    const std::uint64_t size = typeSize(type, version_);
    if (size == 0) refuseType("attribute", type);
    fits(n, size, "attribute values");
    return skip((n * size + 3) / 4 * 4);
  }
  // ABSENT (a count of 0, whatever the tag: netCDF-C reads it so) or `tag`, a count and that
  // many items of at least `least` bytes. Another tag with entries: netCDF-C refuses it.
  template <class Item>
  bool list(std::uint32_t tag, const char* what, std::uint64_t least, Item item) {
    std::uint32_t t = 0;
    std::uint64_t n = 0;
    if (!word(&t) || !count(&n)) return false;
    if (n == 0) return true;
    if (t != tag) return false;
    fits(n, least, what);
    for (std::uint64_t k = 0; k < n; ++k)
      if (!item()) return false;
    return true;
  }

  static constexpr std::size_t kWindow = std::size_t(1) << 16;
  const ByteSource& bytes_;
  std::uintmax_t size_;
  const std::string& path_;
  std::uint64_t pos_ = 0;
  int version_ = 0;
  std::vector<char> window_;
  std::uint64_t windowStart_ = 0;
};

}  // namespace

void checkClassicHeader(const ByteSource& bytes, std::uintmax_t fileSize, const std::string& path) {
  Walk(bytes, fileSize, path).run();
}

void checkClassicHeader(std::string_view file, const std::string& path) {
  const ByteSource bytes = [file](std::uint64_t offset, char* out, std::size_t n) {
    if (offset >= file.size()) return std::size_t(0);
    const std::size_t k = std::min<std::uint64_t>(n, file.size() - offset);
    std::memcpy(out, file.data() + offset, k);
    return k;
  };
  checkClassicHeader(bytes, file.size(), path);
}

void checkClassicHeader(std::FILE* file, std::uintmax_t fileSize, const std::string& path) {
  const ByteSource bytes = [file](std::uint64_t offset, char* out, std::size_t n) {
    if (offset > static_cast<std::uint64_t>(std::numeric_limits<long>::max()) ||
        std::fseek(file, static_cast<long>(offset), SEEK_SET) != 0)
      return std::size_t(0);
    return std::fread(out, 1, n, file);
  };
  checkClassicHeader(bytes, fileSize, path);
}

void checkClassicFileComplete(const netCDF::NcFile& file, const std::string& path,
                              std::uintmax_t actual) {
  int format = 0;
  if (nc_inq_format(file.getId(), &format) != NC_NOERR) return;
  if (format != NC_FORMAT_CLASSIC && format != NC_FORMAT_64BIT_OFFSET && format != NC_FORMAT_CDF5)
    return;
  constexpr std::uintmax_t kMore = std::numeric_limits<std::uintmax_t>::max();
  std::uintmax_t needed = 0;
  try {
    for (const auto& [name, var] : file.getVars()) {
      std::uintmax_t bytes = var.getType().getSize();
      for (const auto& dim : var.getDims()) {
        const std::uintmax_t n = dim.getSize();
        bytes = n != 0 && bytes > kMore / n ? kMore : bytes * n;
      }
      needed = needed > kMore - bytes ? kMore : needed + bytes;
    }
  } catch (const std::exception&) {
    return;
  }
  if (actual < needed)
    throw DataError(path + ": file truncated or damaged: " + std::to_string(actual) +
                    " bytes, but its variables need " +
                    (needed == kMore ? std::string("more than any file holds")
                                     : "at least " + std::to_string(needed)));
}

}  // namespace oceanrl
