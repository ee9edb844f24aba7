// SPDX-License-Identifier: GPL-3.0-or-later
// Every input the fuzz targets (fuzz/) ever crashed on, kept under
// tests/fuzz-regressions/<target>/, fed to the same entry point in a normal build: each must
// now be read or refused with the program's own DataError / SettingsError / UsageError.
// Inputs under <target>/disabled/ still fail; their DISABLED_ test names the open finding.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "Errors.h"
#include "FuzzInputs.h"
#include "ocean/NcVariable.h"
#include "ocean/OceanReader.h"

namespace fs = std::filesystem;
using namespace oceanrl;

namespace {

const fs::path kRegressions = fs::path(OCEANRL_SOURCE_DIR) / "tests" / "fuzz-regressions";

std::string readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().filename().string().front() != '.')
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

fuzz::InputFunction inputOf(const std::string& target) {
  for (const auto& t : fuzz::targets())
    if (target == t.name) return t.run;
  return nullptr;
}

// Feeds every file of `dir` to `target`'s entry point; returns how many there were.
int feedAll(const std::string& target, const fs::path& dir) {
  const fuzz::InputFunction run = inputOf(target);
  EXPECT_NE(run, nullptr) << target;
  int n = 0;
  for (const fs::path& file : filesIn(dir)) {
    SCOPED_TRACE(file.string());
    const std::string bytes = readBytes(file);
    try {
      run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (...) {
      bool clean = fuzz::isCleanRefusal();
      std::string what = "(not a std::exception)";
      try {
        throw;
      } catch (const std::exception& e) {
        what = e.what();
      } catch (...) {
      }
      EXPECT_TRUE(clean) << file << " raised an exception that is not a clean refusal: " << what;
    }
    ++n;
  }
  return n;
}

class FuzzRegression : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(FuzzRegression, EveryReproducerIsReadOrRefusedCleanly) {
  const int n = feedAll(GetParam(), kRegressions / GetParam());
  RecordProperty("inputs", n);
}

TEST_P(FuzzRegression, DISABLED_OpenFindingsAreReadOrRefusedCleanly) {
  feedAll(GetParam(), kRegressions / GetParam() / "disabled");
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzRegression,
                         ::testing::Values("netcdf", "policy", "config", "study", "cli"),
                         [](const auto& info) { return info.param; });

TEST(FuzzRegressionTargets, EveryTargetHasARegressionFolderEntryPoint) {
  for (const auto& t : fuzz::targets()) EXPECT_NE(inputOf(t.name), nullptr) << t.name;
  EXPECT_EQ(fuzz::targets().size(), 5u);
}

// The in-memory entry point the NetCDF fuzz target uses reads exactly what the disk path does,
// for a classic (CDF-1/2) and a NetCDF-4 (HDF5) file.
class InMemoryNetcdf : public ::testing::TestWithParam<std::string> {};

TEST_P(InMemoryNetcdf, FieldFromMemoryEqualsFieldFromDisk) {
  const fs::path file = fs::path(OCEANRL_SOURCE_DIR) / "data" / GetParam();
  SliceRequest request;
  request.timeIndex = 0;
  const FlowField disk = loadFlowField(file.string(), request);
  const FlowField memory = loadFlowFieldFromMemory(readBytes(file), request, "in-memory.nc");
  ASSERT_EQ(memory.nx(), disk.nx());
  ASSERT_EQ(memory.ny(), disk.ny());
  ASSERT_EQ(memory.nt(), disk.nt());
  EXPECT_EQ(memory.times(), disk.times());
  EXPECT_TRUE(std::equal(disk.uvData(), disk.uvData() + 2 * size_t(disk.nx()) * disk.ny(),
                         memory.uvData()));
  EXPECT_EQ(memory.origin().path, "in-memory.nc");
}

INSTANTIATE_TEST_SUITE_P(Formats, InMemoryNetcdf,
                         ::testing::Values("caroms_scb_san_pedro_bay_surface_20220101.nc",
                                           "hfradar_santa_barbara_channel_2km_20171031T16.nc"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.index == 0 ? std::string("Classic") : "NetcdfFour";
                         });

TEST(InMemoryNetcdfRefusal, TruncatedClassicFileInMemoryIsDataErrorNamingIt) {
  const std::string bytes = readBytes(fs::path(OCEANRL_SOURCE_DIR) / "data" /
                                      "caroms_scb_san_pedro_bay_surface_20220101.nc");
  SliceRequest request;
  try {
    loadFlowFieldFromMemory(std::string_view(bytes).substr(0, bytes.size() / 2), request, "cut.nc");
    FAIL() << "a truncated file was read";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.nc"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST(InMemoryNetcdfRefusal, TextInMemoryIsNotANetcdfFile) {
  SliceRequest request;
  EXPECT_THROW(loadFlowFieldFromMemory("hello, world\n", request, "text.nc"), DataError);
}

TEST(InMemoryNetcdf, NameIsServedFromMemoryOnlyWhileRegistered) {
  const std::string bytes = readBytes(fs::path(OCEANRL_SOURCE_DIR) / "data" /
                                      "caroms_scb_san_pedro_bay_surface_20220101.nc");
  {
    const InMemoryNetcdfFile memory("registered.nc", bytes);
    EXPECT_THROW(InMemoryNetcdfFile("registered.nc", bytes), DataError);
    EXPECT_NO_THROW(openOceanFile("registered.nc"));
  }
  EXPECT_THROW(openOceanFile("registered.nc"), DataError);  // no such file on disk
}

// Classic headers whose counts cannot fit in their file (a variable with 4.2 billion
// dimension ids, an attribute of 1.1 billion values) are refused before netCDF-C reads them:
// it would allocate what the count says first (16.8 GB and 9 GB, found by the netcdf and
// policy targets). On disk and in memory alike, with a message naming the damage.
TEST(ClassicHeaderCheck, CountsThatCannotFitAreRefusedBeforeNetcdfCAllocates) {
  for (const fs::path& file :
       {kRegressions / "netcdf" / "classic-header-dimension-ids-16-gib.nc",
        kRegressions / "policy" / "classic-header-attribute-values-9-gib.nc"}) {
    SCOPED_TRACE(file.string());
    const std::string bytes = readBytes(file);
    ASSERT_GT(bytes.size(), 100u);
    auto expectDamagedHeader = [](const std::function<void()>& open) {
      try {
        open();
        ADD_FAILURE() << "the damaged header was read";
      } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("damaged NetCDF header"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("cannot fit in a file of"), std::string::npos)
            << e.what();
      }
    };
    expectDamagedHeader([&] { openNetcdf(file.string()); });
    expectDamagedHeader([&] { loadFlowFieldFromMemory(bytes, SliceRequest{}, "memory.nc"); });
  }
}

// The check passes every real file: the bundled fields open as before.
TEST(ClassicHeaderCheck, TheBundledFilesStillOpen) {
  for (const auto& entry : fs::directory_iterator(fs::path(OCEANRL_SOURCE_DIR) / "data")) {
    if (entry.path().extension() != ".nc") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(openNetcdf(entry.path().string()));
    const std::string bytes = readBytes(entry.path());
    const InMemoryNetcdfFile memory("bundled-in-memory.nc", bytes);
    EXPECT_NO_THROW(openNetcdf("bundled-in-memory.nc"));
  }
}
