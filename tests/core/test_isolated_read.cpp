// SPDX-License-Identifier: GPL-3.0-or-later
// Reads of untrusted NetCDF files run in a child process (ocean/IsolatedRead.h): the field
// comes back whole, and a crash, hang or memory blow-up in the child is one DataError naming
// the file while this process lives on. Hostile files from tests/support/HostileFiles.h.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <regex>
#include <thread>

#include "../support/HostileFiles.h"
#include "CoreTestSupport.h"
#include "Errors.h"
#include "ocean/IsolatedOceanReader.h"
#include "ocean/IsolatedRead.h"
#include "ocean/NcVariable.h"
#include "ocean/OceanReader.h"

namespace fs = std::filesystem;
using namespace oceanrl;
using namespace oceanrl::testing;

namespace {

const fs::path kData = fs::path(OCEANRL_SOURCE_DIR) / "data";
const fs::path kRegressions = fs::path(OCEANRL_SOURCE_DIR) / "tests" / "fuzz-regressions";

// The limits for one test, restored after it.
class Limits {
 public:
  Limits(double seconds, std::uint64_t megabytes) {
    setReadLimits(ReadLimits{seconds, megabytes << 20, true});
  }
  ~Limits() { setReadLimits(std::nullopt); }
};

// The message of the DataError `read` throws, failing the test when it throws none.
template <class Read>
std::string refusalOf(Read read) {
  try {
    read();
  } catch (const DataError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no DataError";
  return {};
}

// No library text reaches a user: netCDF's and HDF5's own words, their source files.
void expectNoLibraryText(const std::string& message) {
  for (const char* text : {"NetCDF:", "HDF error", ".cpp", ".c line", "line:", "H5"})
    EXPECT_EQ(message.find(text), std::string::npos) << message;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool sameField(const FlowField& a, const FlowField& b) {
  if (a.nx() != b.nx() || a.ny() != b.ny() || a.nt() != b.nt() || a.x0() != b.x0() ||
      a.y0() != b.y0() || a.dx() != b.dx() || a.dy() != b.dy() || a.times() != b.times() ||
      a.firstTimeIndex() != b.firstTimeIndex() || a.projection().lon0() != b.projection().lon0() ||
      a.projection().lat0() != b.projection().lat0() || a.gridPerMetreX() != b.gridPerMetreX() ||
      a.origin().path != b.origin().path || a.origin().family != b.origin().family ||
      a.origin().uVariable != b.origin().uVariable ||
      a.origin().verticalLabel != b.origin().verticalLabel)
    return false;
  const std::size_t nodes = std::size_t(a.nx()) * a.ny();
  if (std::memcmp(a.uvData(), b.uvData(), 2 * nodes * a.nt() * sizeof(float)) != 0 ||
      std::memcmp(a.waterData(), b.waterData(), nodes) != 0)
    return false;
  for (int j = 0; j < a.ny(); ++j)
    for (int i = 0; i < a.nx(); ++i)
      if (a.nodeKind(j, i) != b.nodeKind(j, i)) return false;
  return true;
}

}  // namespace

TEST(IsolatedRead, ReadsRunInAChildProcess) {
#if defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "ThreadSanitizer builds read in-process";
#endif
  EXPECT_TRUE(readsInChildProcess());
  const pid_t self = ::getpid();
  const pid_t reader = isolatedRead<pid_t>(
      "pid", [] { return ::getpid(); }, [](ResultWriter& out, pid_t p) { out.value(p); },
      [](ResultReader& in) { return in.value<pid_t>(); });
  EXPECT_NE(reader, self);
}

TEST(IsolatedRead, EveryBundledFileGivesTheSameFieldAsInProcess) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kData)) {
    if (entry.path().extension() != ".nc") continue;
    SCOPED_TRACE(entry.path().string());
    const std::string path = entry.path().string();
    const auto here = openOceanFileHere(path, "");
    const auto isolated = openOceanFile(path);
    const DatasetInfo a = here->info(), b = isolated->info();
    EXPECT_EQ(a.family, b.family);
    EXPECT_EQ(a.times, b.times);
    EXPECT_EQ(a.levels, b.levels);
    EXPECT_EQ(a.notes, b.notes);
    EXPECT_EQ(a.nativeNx, b.nativeNx);
    EXPECT_EQ(a.lonMin, b.lonMin);
    EXPECT_EQ(a.depthNote, b.depthNote);
    SliceRequest all;
    all.timeIndex = std::nullopt;
    EXPECT_TRUE(sameField(here->read(all), isolated->read(all)));
    EXPECT_TRUE(sameField(here->read(SliceRequest{}), loadFlowField(path, SliceRequest{})));
    ++files;
  }
  EXPECT_GE(files, 5);
}

TEST(IsolatedRead, AFileInMemoryIsReadInTheChildToo) {
  const std::string bytes = readText(kScbPath);
  const FlowField field = loadFlowFieldFromMemory(bytes, SliceRequest{}, "scb-in-memory.nc");
  EXPECT_TRUE(sameField(field, [&] {
    const InMemoryNetcdfFile memory("scb-in-memory.nc", bytes);
    return openOceanFileHere("scb-in-memory.nc", "")->read(SliceRequest{});
  }()));
}

TEST(IsolatedRead, ErrorsOfTheReaderKeepTheirTypeAndText) {
  EXPECT_EQ(refusalOf([] { loadFlowField("/nonexistent/x.nc", SliceRequest{}); }),
            "/nonexistent/x.nc: file not found");
  EXPECT_THROW(isolatedRead<int>(
                   "f", []() -> int { throw SettingsError("f: a setting"); },
                   [](ResultWriter&, int) {}, [](ResultReader&) { return 0; }),
               SettingsError);
}

TEST(IsolatedRead, ACrashInTheChildIsOneDataErrorNamingTheFile) {
  if (!readsInChildProcess()) GTEST_SKIP() << "reads run in-process in this build";
  const std::string message = refusalOf([] {
    isolatedRead<int>(
        "crash.nc",
        []() -> int {
          ::raise(SIGSEGV);
          return 0;
        },
        [](ResultWriter&, int) {}, [](ResultReader&) { return 0; });
  });
  EXPECT_EQ(message,
            "crash.nc: the NetCDF/HDF5 library crashed reading this file (signal 11): it is "
            "damaged or hostile");
}

TEST(IsolatedRead, AHangIsKilledAtTheTimeLimit) {
  if (!readsInChildProcess()) GTEST_SKIP() << "reads run in-process in this build";
  const Limits limits(0.5, 1024);
  const auto start = std::chrono::steady_clock::now();
  const std::string message = refusalOf([] {
    isolatedRead<int>(
        "hang.nc",
        []() -> int {
          for (;;) ::pause();
        },
        [](ResultWriter&, int) {}, [](ResultReader&) { return 0; });
  });
  EXPECT_LT(secondsSince(start), 3.0);
  EXPECT_EQ(message,
            "hang.nc: reading took longer than 0.5 s: refused (OCEANRL_READ_TIMEOUT_S sets the "
            "limit)");
}

TEST(IsolatedRead, ACancelledReadKillsItsChildAtOnce) {
  if (!readsInChildProcess()) GTEST_SKIP() << "reads run in-process in this build";
  const Limits limits(30, 1024);
  std::atomic<bool> cancelled{false};
  std::thread cancel([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    cancelled = true;
  });
  const auto start = std::chrono::steady_clock::now();
  const std::string message = refusalOf([&] {
    const ReadCancellation scope(cancelled);
    isolatedRead<int>(
        "hang.nc",
        []() -> int {
          for (;;) ::pause();
        },
        [](ResultWriter&, int) {}, [](ResultReader&) { return 0; });
  });
  cancel.join();
  EXPECT_LT(secondsSince(start), 3.0);
  // The read returns only once its child is killed and reaped.
  EXPECT_EQ(message, "hang.nc: the read was cancelled");
}

TEST(IsolatedRead, AMemoryBlowUpIsStoppedAtTheLimit) {
  if (!readsInChildProcess()) GTEST_SKIP() << "reads run in-process in this build";
  const Limits limits(20, 128);
  const std::string message = refusalOf([] {
    isolatedRead<int>(
        "big.nc",
        []() -> int {
          std::vector<std::unique_ptr<char[]>> blocks;
          for (int k = 0; k < 1024; ++k) {  // 8 GB in 8 MB blocks, each touched
            blocks.emplace_back(new char[8 << 20]);
            std::memset(blocks.back().get(), 1, 8 << 20);
          }
          return 0;
        },
        [](ResultWriter&, int) {}, [](ResultReader&) { return 0; });
  });
  EXPECT_EQ(message,
            "big.nc: reading needs more than 128 MiB: refused (OCEANRL_READ_MEMORY_MB sets the "
            "limit)");
}

TEST(IsolatedRead, ThreadsReadingAtOnceWhileOthersHoldTheNetcdfLock) {
  std::atomic<bool> stop{false};
  std::thread locker([&] {
    while (!stop) {
      const auto lock = lockNetcdf();
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });
  std::vector<std::thread> readers;
  std::atomic<int> fields{0};
  for (int t = 0; t < 4; ++t)
    readers.emplace_back([&] {
      for (int k = 0; k < 5; ++k)
        if (loadFlowField(kScbPath, SliceRequest{}).nx() > 1) ++fields;
    });
  for (auto& r : readers) r.join();
  stop = true;
  locker.join();
  EXPECT_EQ(fields, 20);
}

// --- hostile files ------------------------------------------------------------------------

class HostileFile : public ::testing::Test {
 protected:
  Scratch dir{"hostile"};
  std::string file(const std::string& name) const { return (dir / name).string(); }
};

// The recursion ends in whichever limit it meets first: the stack (a crash), the time or the
// memory, depending on the build.

// A child is a copy of the process at the fork: a lock another thread held then stays held
// in the child for ever. The reading child takes none of the locks other threads take
// outside the netCDF lock: the read limits (every read's start, setReadLimits) and the
// table of files in memory. Before, a child that met one held hung to the time limit.
TEST(IsolatedRead, ReadsFinishWhileOtherThreadsTakeTheLimitsAndMemoryFileLocks) {
#if defined(__SANITIZE_ADDRESS__)
  // That sanitizer's allocator is not fork-safe, and these threads allocate all the time.
  GTEST_SKIP() << "AddressSanitizer's allocator is not fork-safe (ocean/IsolatedRead.h)";
#endif
  if (!readsInChildProcess()) GTEST_SKIP() << "reads run in-process in this build";
  const Limits limits(10.0, 2048);
  std::atomic<bool> stop{false};
  std::thread limitsUser([&] {
    while (!stop) setReadLimits(ReadLimits{10.0, 2048ull << 20, true});
  });
  std::thread memoryUser([&] {
    const std::string bytes = "not a file";
    for (int k = 0; !stop; ++k)
      const InMemoryNetcdfFile memory("other-" + std::to_string(k), bytes);
  });
  const auto start = std::chrono::steady_clock::now();
  int fields = 0;
  std::string refusal;
  for (int k = 0; k < 40 && refusal.empty(); ++k) try {
      if (loadFlowField(kScbPath, SliceRequest{}).nx() > 1) ++fields;
    } catch (const DataError& e) {
      refusal = e.what();
    }
  stop = true;
  limitsUser.join();
  memoryUser.join();
  EXPECT_EQ(fields, 40) << refusal;
  EXPECT_LT(secondsSince(start), 9.0) << "a child hung on a lock held at the fork";
}
TEST_F(HostileFile, AnExternalLinkToItselfIsRefused) {
  const std::string path = file("self-link.nc");
  writeExternalLinkToSelf(path);
  const Limits limits(5, 1024);
  const auto start = std::chrono::steady_clock::now();
  const std::string message = refusalOf([&] { openOceanFile(path); });
  EXPECT_LT(secondsSince(start), 10.0);
  EXPECT_TRUE(std::regex_search(message, std::regex("^" + path +
                                                    ": (the NetCDF/HDF5 library crashed reading "
                                                    "this file|reading took longer than 5 s|"
                                                    "reading needs more than 1024 MiB: refused)")))
      << message;
  expectNoLibraryText(message);
}

TEST_F(HostileFile, AGroupCycleIsRefusedAtTheTimeLimit) {
  for (const bool toRoot : {false, true}) {
    SCOPED_TRACE(toRoot ? "to the root" : "to itself");
    const std::string path = file(toRoot ? "cycle-root.nc" : "cycle-self.nc");
    writeGroupCycle(path, toRoot);
    const Limits limits(2, 1024);
    const auto start = std::chrono::steady_clock::now();
    const std::string message = refusalOf([&] { loadFlowField(path, SliceRequest{}); });
    EXPECT_LT(secondsSince(start), 8.0);
    EXPECT_TRUE(message.rfind(path + ": ", 0) == 0) << message;
    EXPECT_TRUE(message.find("took longer than 2 s: refused") != std::string::npos ||
                message.find("crashed reading this file") != std::string::npos)
        << message;
    expectNoLibraryText(message);
  }
}

TEST_F(HostileFile, TheDenseLinkCrashFilesAreRefused) {
  for (const char* name :
       {"netcdf/hdf5-dense-link-table-free-crash.nc", "policy/hdf5-crash-on-damaged-policy.nc"}) {
    SCOPED_TRACE(name);
    const std::string bytes = readText(kRegressions / name);
    ASSERT_FALSE(bytes.empty());
    const std::string path = file("crash.nc");
    writeBytes(path, bytes);
    const std::string message = refusalOf([&] { loadFlowField(path, SliceRequest{}); });
    EXPECT_TRUE(message.rfind(path + ": ", 0) == 0) << message;
    expectNoLibraryText(message);
  }
}

TEST_F(HostileFile, AUserBlockBeforeTheHdf5DataIsRead) {
  const std::string plain = file("plain.nc"), blocked = file("user-block.nc");
  writeCurrentFile(plain);
  for (const std::size_t block : {512u, 1024u, 4096u}) {
    SCOPED_TRACE(block);
    writeWithUserBlock(blocked, block);
    const FlowField a = loadFlowField(plain, SliceRequest{});
    const FlowField b = loadFlowField(blocked, SliceRequest{});
    EXPECT_EQ(a.nx(), b.nx());
    EXPECT_EQ(std::memcmp(a.uvData(), b.uvData(), 2 * sizeof(float) * a.nx() * a.ny()), 0);
  }
}

TEST_F(HostileFile, ADamagedChunkSaysSoWithoutLibraryText) {
  const std::string path = file("damaged-chunk.nc");
  writeDamagedChunk(path);
  const std::string message = refusalOf([&] { loadFlowField(path, SliceRequest{}); });
  EXPECT_TRUE(message.rfind(path + ": ", 0) == 0) << message;
  EXPECT_NE(message.find("damaged"), std::string::npos) << message;
  expectNoLibraryText(message);
}

TEST_F(HostileFile, AMissingFilterIsNamed) {
  const std::string path = file("zstd.nc");
  writeMissingFilter(path);
  const std::string message = refusalOf([&] { loadFlowField(path, SliceRequest{}); });
  EXPECT_EQ(message, path +
                         ": cannot read variable 'u': it is compressed with the zstd filter "
                         "(HDF5 filter 32015), which this system's HDF5 does not have");
}

TEST_F(HostileFile, ACharVelocityIsRefusedByName) {
  const std::string path = file("char.nc");
  writeCharVelocity(path);
  const std::string message = refusalOf([&] { loadFlowField(path, SliceRequest{}); });
  EXPECT_NE(message.find("variable 'u' holds text (char), not numbers"), std::string::npos)
      << message;
  expectNoLibraryText(message);
}

TEST_F(HostileFile, A90GigabyteRequestIsRefusedWithItsSize) {
  const std::string path = file("huge.nc");
  writeHugeUnwritten(path, 75000, 150000);  // 2 x 11.25e9 values
  EXPECT_LT(fs::file_size(path), 4u << 20);
  const std::string message = refusalOf([&] { loadFlowField(path, SliceRequest{}); });
  EXPECT_TRUE(std::regex_search(
      message,
      std::regex("^" + path +
                 ": reading the slice \\(1 time of 75000 x 150000 points\\) needs 251.5 GiB, "
                 "more than the limit of [0-9]+ MiB: refused")))
      << message;
}

TEST_F(HostileFile, ASparseFileIsRefusedBeforeItsMemoryIsTaken) {
  const std::string path = file("sparse.nc");
  writeSparseClassic(path, 4000, 3000, 40);  // 2 x 480e6 values of holes
  const Limits limits(30, 512);
  const std::string message = refusalOf([&] {
    SliceRequest all;
    all.timeIndex = std::nullopt;
    loadFlowField(path, all);
  });
  EXPECT_NE(message.find("more than the limit of 512 MiB: refused"), std::string::npos) << message;
}

// Under the default limit (no OCEANRL_READ_MEMORY_MB), a read within the limit is still
// refused when it would inflate the file's bytes on disk more than 256 times: the sparse file
// and the bomb would each take gigabytes from a file of kilobytes.
TEST_F(HostileFile, UnderTheDefaultLimitASparseFileOrABombIsRefusedByItsInflation) {
  if (std::getenv("OCEANRL_READ_MEMORY_MB") != nullptr) GTEST_SKIP() << "a limit is chosen";
  const std::string sparse = file("sparse-default.nc");
  writeSparseClassic(sparse, 2000, 1500, 10);  // 720 MB of slice from a file of kilobytes
  SliceRequest all;
  all.timeIndex = std::nullopt;
  std::string message = refusalOf([&] { loadFlowField(sparse, all); });
  EXPECT_TRUE(std::regex_search(
      message, std::regex("^" + sparse +
                          ": reading the slice \\(10 times of 2000 x 1500 points\\) needs "
                          "[0-9.]+ MiB from [0-9.]+ KiB on disk, [0-9]+ times as much \\(a "
                          "deflate bomb, or a sparse file whose holes read as zeros\\): refused")))
      << message;
  const std::string bomb = file("bomb-default.nc");
  writeDeflateBomb(bomb, 16384, 8192);
  const auto start = std::chrono::steady_clock::now();
  message = refusalOf([&] { loadFlowField(bomb, SliceRequest{}); });
  EXPECT_LT(secondsSince(start), 30.0);
  EXPECT_NE(message.find("times as much (a deflate bomb, or a sparse file"), std::string::npos)
      << message;
  // A real field is read: the largest bundled file inflates far less.
  EXPECT_NO_THROW(loadFlowField(
      (kData / "roms_arctic20km_zlevels_polarstereo_20160201.nc").string(), SliceRequest{}));
}

TEST_F(HostileFile, ADeflateBombIsRefusedAtTheMemoryLimit) {
  const std::string path = file("bomb.nc");
  writeDeflateBomb(path, 16384, 8192);  // 1 GiB of zeros in u and v
  EXPECT_LT(fs::file_size(path), 3u << 20);
  // Refused from the dimensions, before anything inflates, whatever the limit below 3 GiB.
  for (const std::uint64_t mb : {256u, 2048u}) {
    SCOPED_TRACE(mb);
    const Limits limit(60, mb);
    const auto start = std::chrono::steady_clock::now();
    const std::string message = refusalOf([&] { loadFlowField(path, SliceRequest{}); });
    EXPECT_LT(secondsSince(start), 30.0);
    EXPECT_TRUE(std::regex_search(message,
                                  std::regex("^" + path + ": reading .*more than (the limit of )?" +
                                             std::to_string(mb) + " MiB: refused")))
        << message;
  }
}
