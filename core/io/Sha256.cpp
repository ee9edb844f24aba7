// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/Sha256.h"

#include <openssl/evp.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "io/InputFile.h"
#include "ocean/OceanReader.h"

namespace oceanrl {

Sha256::Sha256() : context_(EVP_MD_CTX_new()) {
  if (!context_ || EVP_DigestInit_ex(context_, EVP_sha256(), nullptr) != 1) {
    EVP_MD_CTX_free(context_);
    throw std::runtime_error("OpenSSL cannot start a SHA-256 digest");
  }
}

Sha256::~Sha256() { EVP_MD_CTX_free(context_); }

void Sha256::update(const void* data, size_t size) {
  if (size > 0 && EVP_DigestUpdate(context_, data, size) != 1)
    throw std::runtime_error("OpenSSL SHA-256 update failed");
}

std::string Sha256::hexDigest() {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_DigestFinal_ex(context_, digest, &length) != 1)
    throw std::runtime_error("OpenSSL SHA-256 digest failed");
  static const char* kHex = "0123456789abcdef";
  std::string out;
  out.reserve(2 * length);
  for (unsigned int i = 0; i < length; ++i) {
    out += kHex[digest[i] >> 4];
    out += kHex[digest[i] & 0xf];
  }
  return out;
}

std::string sha256Hex(const std::string& bytes) {
  Sha256 h;
  h.update(bytes.data(), bytes.size());
  return h.hexDigest();
}

std::string sha256OfFile(const std::string& path) {
  // Refused unless a regular file: a FIFO or a device would block or never end.
  const InputFile in = openInputFileForData(path);
  Sha256 h;
  std::vector<char> chunk(1 << 20);
  while (true) {
    const ssize_t n = ::read(in.fd.get(), chunk.data(), chunk.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw DataError("error reading " + path + " to compute its checksum");
    if (n == 0) break;
    h.update(chunk.data(), static_cast<size_t>(n));
  }
  return h.hexDigest();
}

}  // namespace oceanrl
