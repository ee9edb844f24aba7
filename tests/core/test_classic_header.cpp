// SPDX-License-Identifier: GPL-3.0-or-later
// The classic (CDF-1, CDF-2, CDF-5) header check against hand-built headers: every count, and
// every product of a count and a type's size, that could make netCDF-C allocate more than the
// file holds is refused before netCDF-C reads the header, however far into the header it is;
// the shapes netCDF-C itself reads (an empty list under any tag) are walked the same way.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "Errors.h"
#include "ocean/ClassicHeader.h"
#include "ocean/NcVariable.h"

using namespace oceanrl;

namespace {

// A classic header written field by field, big-endian as the format has it.
class Header {
 public:
  explicit Header(int version) : version_(version) {
    bytes_ = std::string("CDF") + char(version);
    count(0);  // numrecs
  }
  Header& word(std::uint32_t w) {
    for (int s = 24; s >= 0; s -= 8) bytes_ += char((w >> s) & 0xFF);
    return *this;
  }
  Header& count(std::uint64_t n) {
    if (version_ == 5) word(std::uint32_t(n >> 32));
    return word(std::uint32_t(n));
  }
  Header& name(const std::string& s) {
    count(s.size());
    bytes_ += s;
    bytes_.append((4 - s.size() % 4) % 4, '\0');
    return *this;
  }
  Header& noDimensions() { return word(0).count(0); }
  Header& oneDimension(std::uint64_t length) { return word(0x0A).count(1).name("x").count(length); }
  Header& attributes(std::uint64_t n) { return word(0x0C).count(n); }
  Header& attribute(const std::string& n, std::uint32_t type, std::uint64_t values) {
    return name(n).word(type).count(values);
  }
  Header& pad(std::size_t n) {
    bytes_.append(n, '\0');
    return *this;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  int version_;
  std::string bytes_;
};

std::string refusal(const std::string& file) {
  try {
    checkClassicHeader(file, "hand.nc");
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

// netCDF-C reads attribute types 7-12 in any classic header and allocates values times the
// type's size: an NC_INT64 attribute of 1.6 billion values asked for 12.8 GB from a 17 KB file.
TEST(ClassicHeaderWalk, TypesACdf1OrCdf2FileCannotHoldAreRefused) {
  for (const int version : {1, 2}) {
    for (const std::uint32_t type : {7u, 8u, 9u, 10u, 11u, 12u, 13u, 0u}) {
      SCOPED_TRACE(std::to_string(version) + "/" + std::to_string(type));
      const Header h =
          Header(version).noDimensions().attributes(1).attribute("t", type, 1600000000).pad(17000);
      const std::string why = refusal(h.bytes());
      EXPECT_TRUE(contains(why, "damaged NetCDF header")) << why;
      EXPECT_TRUE(contains(why, "type " + std::to_string(type))) << why;
    }
  }
}

TEST(ClassicHeaderWalk, Cdf5TakesItsIntegerTypesButNotStrings) {
  const Header ok = Header(5).noDimensions().attributes(1).attribute("t", 10, 2).pad(16);
  EXPECT_EQ(refusal(ok.bytes()), "");
  const Header huge = Header(5).noDimensions().attributes(1).attribute("t", 11, 1ull << 61).pad(64);
  EXPECT_TRUE(contains(refusal(huge.bytes()), "attribute values cannot fit"))
      << refusal(huge.bytes());
  const Header strings = Header(5).noDimensions().attributes(1).attribute("t", 12, 1).pad(16);
  EXPECT_TRUE(contains(refusal(strings.bytes()), "type 12")) << refusal(strings.bytes());
}

// An empty list under a tag that is not ABSENT's zero: netCDF-C takes it and reads on, so the
// walk must read on too, or the attribute after it goes unchecked.
TEST(ClassicHeaderWalk, AnEmptyListUnderAnyTagIsWalkedPast) {
  const Header h =
      Header(1).word(0x12345678).count(0).attributes(1).attribute("t", 2, 3000000000u).pad(17000);
  EXPECT_TRUE(contains(refusal(h.bytes()), "3000000000 attribute values cannot fit"))
      << refusal(h.bytes());
}

// The old check stopped at the first MiB: a bad count after 2 MiB of honest attributes.
TEST(ClassicHeaderWalk, TheWholeHeaderIsWalkedHoweverLong) {
  Header h(2);
  h.noDimensions().attributes(3);
  h.attribute("a", 2, 1 << 20).pad(1 << 20);
  h.attribute("b", 2, 1 << 20).pad(1 << 20);
  h.attribute("c", 6, 900000000u).pad(4096);
  const std::string why = refusal(h.bytes());
  EXPECT_TRUE(contains(why, "900000000 attribute values cannot fit")) << why;
  const std::string path = ::testing::TempDir() + "/long-header.nc";
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fwrite(h.bytes().data(), 1, h.bytes().size(), f);
  std::fclose(f);
  try {
    openNetcdf(path);
    FAIL() << "the damaged header on disk was read";
  } catch (const DataError& e) {
    EXPECT_TRUE(contains(e.what(), "900000000 attribute values cannot fit")) << e.what();
  }
}

TEST(ClassicHeaderWalk, NamesLongerThanNetcdfAllowsAreRefused) {
  const Header h = Header(1).oneDimension(4).word(0x0C).count(1).name(std::string(300, 'n'));
  EXPECT_TRUE(contains(refusal(h.bytes() + std::string(64, '\0')), "bytes in one name"));
  const Header ok = Header(1).oneDimension(4).attributes(0);
  EXPECT_EQ(refusal(ok.bytes() + std::string(64, '\0')), "");
}

TEST(ClassicHeaderWalk, ListCountsAndVariableDimensionsAreBoundedByTheFile) {
  const Header dims = Header(5).word(0x0A).count(1ull << 40).pad(64);
  EXPECT_TRUE(contains(refusal(dims.bytes()), "dimensions cannot fit")) << refusal(dims.bytes());
  Header vars(1);
  vars.oneDimension(4).attributes(0).word(0x0B).count(1).name("v").count(5000).pad(30000);
  EXPECT_TRUE(contains(refusal(vars.bytes()), "dimensions in one variable"))
      << refusal(vars.bytes());
}

// A product of dimension lengths that overflows 64 bits must not wrap round to a small size
// that the file seems to hold.
TEST(ClassicHeaderWalk, ThreeFourGigaDimensionsNeedMoreThanAnyFile) {
  const std::string path = ::testing::TempDir() + "/overflow.nc";
  {
    // CDF-5: x, y, z of 2^32 each and a byte variable over them: 2^96 bytes, 0 after a wrap.
    Header h(5);
    h.word(0x0A).count(3);
    for (const char* n : {"x", "y", "z"}) h.name(n).count(std::uint64_t(1) << 32);
    h.attributes(0).word(0x0B).count(1).name("v").count(3).count(0).count(1).count(2);
    h.attributes(0).word(1).count(0).count(1024);
    std::string bytes = h.bytes();
    bytes.resize(2048, '\0');
    FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
  }
  try {
    openNetcdf(path);
    FAIL() << "a file of 2 KB was opened as holding 2^96 bytes";
  } catch (const DataError& e) {
    EXPECT_TRUE(contains(e.what(), "truncated or damaged") || contains(e.what(), "cannot open"))
        << e.what();
  }
}
