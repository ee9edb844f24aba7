// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <string>

struct evp_md_ctx_st;  // OpenSSL's EVP_MD_CTX

namespace oceanrl {

// SHA-256 (FIPS 180-4) through OpenSSL's EVP interface (libcrypto), to fingerprint the data
// file a policy was trained on. Not for secrets (nothing here needs to be).
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void update(const void* data, size_t size);
  // Lower-case hex digest of everything fed so far. Call once.
  std::string hexDigest();

 private:
  ::evp_md_ctx_st* context_;
};

std::string sha256Hex(const std::string& bytes);
// Digest of a file's contents; throws DataError naming the file if it cannot be read.
std::string sha256OfFile(const std::string& path);

}  // namespace oceanrl
