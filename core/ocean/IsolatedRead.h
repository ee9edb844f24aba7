// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

// netCDF-C and HDF5 are not safe on hostile files: a damaged netCDF-4 file can crash them,
// recurse without end or loop forever. Every open and decode of a user's NetCDF file runs in
// a child process (fork, without exec) with a wall-time limit and a memory limit; the decoded
// result comes back through shared memory (a memfd the parent maps), and a crash, hang or
// memory blow-up in the child becomes one DataError naming the file. See docs/ARCHITECTURE.md
// ("Reading untrusted files").
namespace oceanrl {

struct ReadLimits {
  double seconds = 60.0;                   // wall time of one read
  std::uint64_t memoryBytes = 4ull << 30;  // the reading process's memory
  // True when the user chose the memory limit (OCEANRL_READ_MEMORY_MB, setReadLimits): then
  // any read within it is allowed, however small the file it inflates from.
  bool memoryChosen = false;
};

// The limits in force: OCEANRL_READ_TIMEOUT_S and OCEANRL_READ_MEMORY_MB from the
// environment when set (a value that is not a positive number is ignored), else 60 s and
// half the physical memory, at most 4 GiB. setReadLimits overrides both (tests).
ReadLimits readLimits();
void setReadLimits(std::optional<ReadLimits> limits);

// True when reads run in a child process: not in a ThreadSanitizer build (fork from a
// multithreaded process is outside what it checks), not inside the child itself, and not
// after readInProcessUnderAddressSanitizer() in an AddressSanitizer build.
bool readsInChildProcess();
// In an AddressSanitizer build, reads from now on run in this process: that sanitizer's
// allocator (GCC 12) is not fork-safe, so a child copied while another thread allocates
// (the desktop window's GUI thread) can hang in its first allocation. The window calls
// this; elsewhere (and in every other build) it does nothing.
void readInProcessUnderAddressSanitizer();

// While one lives, reads on this thread watch `cancelled`: once it is set, the reading child
// is killed at once and the read throws DataError "FILE: the read was cancelled" (the app's
// Cancel while a file loads). Reads in this process (sanitizer builds) are not stopped.
class ReadCancellation {
 public:
  explicit ReadCancellation(const std::atomic<bool>& cancelled);
  ~ReadCancellation();
  ReadCancellation(const ReadCancellation&) = delete;
  ReadCancellation& operator=(const ReadCancellation&) = delete;

 private:
  const std::atomic<bool>* previous_;
};

// Throws DataError "FILE: reading needs N, more than the limit of M: refused" when
// `bytes` (what a read is about to allocate, from a file's dimensions) exceeds the memory
// limit. `what` says what the bytes are for ("variable 'u' (12 x 400 x 600 values)").
// Under the default limit a read of more than 256 MiB is refused too when it is more than
// kMaxInflation times the bytes the file holds on disk: a deflate bomb, or a sparse file
// whose holes read as zeros (real ocean fields deflate by a factor of 2 to 20).
inline constexpr double kMaxInflation = 256;
void requireReadMemory(const std::string& file, double bytes, const std::string& what);

// The byte stream a child writes its result into (a memfd) and the parent reads it from
// (the memfd mapped). Arrays are written in one piece from their own memory and read with
// one copy; the reader checks every length against what is there.
class ResultWriter {
 public:
  explicit ResultWriter(int fd) : fd_(fd) {}
  ~ResultWriter() = default;
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    small_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void text(const std::string& s);
  template <class T>
  void array(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    value<std::uint64_t>(v.size());
    bytes(v.data(), v.size() * sizeof(T));
  }
  // `n` values at `data`, read back with ResultReader::spanInto.
  template <class T>
  void span(const T* data, std::size_t n) {
    static_assert(std::is_trivially_copyable_v<T>);
    value<std::uint64_t>(n);
    bytes(data, n * sizeof(T));
  }
  void texts(const std::vector<std::string>& v);
  void flush();

 private:
  void bytes(const void* data, std::size_t n);
  int fd_;
  std::string small_;
};

class ResultReader {
 public:
  explicit ResultReader(std::string_view bytes) : bytes_(bytes) {}
  template <class T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    std::memcpy(&v, take(sizeof v), sizeof v);
    return v;
  }
  std::string text();
  template <class T>
  std::vector<T> array() {
    const auto n = value<std::uint64_t>();
    if (n > (bytes_.size() - pos_) / sizeof(T)) damaged();
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), take(n * sizeof(T)), n * sizeof(T));
    return v;
  }
  // Exactly `n` values into `out` (one copy), as ResultWriter::span wrote them.
  template <class T>
  void spanInto(T* out, std::size_t n) {
    if (value<std::uint64_t>() != n || n > (bytes_.size() - pos_) / sizeof(T)) damaged();
    if (n > 0) std::memcpy(out, take(n * sizeof(T)), n * sizeof(T));
  }
  std::vector<std::string> texts();

 private:
  [[noreturn]] static void damaged();
  const char* take(std::size_t n);
  std::string_view bytes_;
  std::size_t pos_ = 0;
};

// Runs `work` for `file` (the name messages give) in a child process and returns what
// `decode` makes of the bytes `encode` wrote there. DataError, SettingsError and a memory
// shortage thrown by `work` come back as the same error; a crash, a timeout or the memory
// limit become one DataError naming `file`. Without a child process (readsInChildProcess()
// false) `work` runs here, and std::bad_alloc still becomes the memory message.
void runIsolated(const std::string& file, const std::function<void(ResultWriter&)>& work,
                 const std::function<void(ResultReader&)>& decode);

template <class T, class Work, class Encode, class Decode>
T isolatedRead(const std::string& file, Work work, Encode encode, Decode decode) {
  if (!readsInChildProcess()) {
    std::optional<T> result;
    runIsolated(
        file, [&](ResultWriter&) { result.emplace(work()); }, [](ResultReader&) {});
    return std::move(*result);
  }
  std::optional<T> result;
  runIsolated(
      file, [&](ResultWriter& out) { encode(out, work()); },
      [&](ResultReader& in) { result.emplace(decode(in)); });
  return std::move(*result);
}

}  // namespace oceanrl
