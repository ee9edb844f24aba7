// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/Sha256.h"
#include "ocean/OceanReader.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;

// FIPS 180-4 / NIST CSRC example vectors for SHA-256.
TEST(Sha256, NistVectors) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmno"
                      "ijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu"),
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PiecewiseUpdatesEqualOneUpdate) {
  std::string message;
  for (int i = 0; i < 1000; ++i) message += static_cast<char>((i * 37) & 0xff);
  for (const size_t piece : {size_t(1), size_t(3), size_t(63), size_t(64), size_t(65)}) {
    Sha256 h;
    for (size_t at = 0; at < message.size(); at += piece)
      h.update(message.data() + at, std::min(piece, message.size() - at));
    EXPECT_EQ(h.hexDigest(), sha256Hex(message)) << "pieces of " << piece;
  }
}

TEST(Sha256, OfFileEqualsOfItsBytesAndNamesAMissingFile) {
  const fs::path file =
      fs::temp_directory_path() / ("oceanrl_test_sha256_" + std::to_string(::getpid()));
  const std::string bytes(3 << 20, 'x');  // several read chunks
  std::ofstream(file, std::ios::binary) << bytes;
  EXPECT_EQ(sha256OfFile(file.string()), sha256Hex(bytes));
  fs::remove(file);
  try {
    sha256OfFile(file.string());
    FAIL() << "no error for a missing file";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace oceanrl
