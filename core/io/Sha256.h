#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace oceanrl {

// SHA-256 (FIPS 180-4), enough to fingerprint the data file a policy was trained on without
// pulling in a crypto library. Not constant-time; not for secrets.
class Sha256 {
 public:
  Sha256();
  void update(const void* data, size_t size);
  // Lower-case hex digest of everything fed so far. Call once.
  std::string hexDigest();

 private:
  void compress(const std::uint8_t* block);

  std::uint32_t state_[8];
  std::uint8_t buffer_[64];
  size_t buffered_ = 0;
  std::uint64_t totalBytes_ = 0;
};

std::string sha256Hex(const std::string& bytes);
// Digest of a file's contents; throws DataError naming the file if it cannot be read.
std::string sha256OfFile(const std::string& path);

}  // namespace oceanrl
