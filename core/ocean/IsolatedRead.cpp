// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/IsolatedRead.h"

#include <fcntl.h>
#include <malloc.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <new>
#include <stdexcept>

#include "Errors.h"
#include "ocean/NcVariable.h"
#include "ocean/NetcdfErrors.h"
#include "sim/Settings.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define OCEANRL_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define OCEANRL_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_THREAD__)
#define OCEANRL_THREAD_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define OCEANRL_THREAD_SANITIZER 1
#endif
#endif

// The inline 8-bit coverage counters of a libFuzzer build (-fsanitize=fuzzer-no-link):
// absent (null) in every other build.
extern "C" {
__attribute__((weak)) extern std::uint8_t __start___sancov_cntrs[];
__attribute__((weak)) extern std::uint8_t __stop___sancov_cntrs[];
// A sanitizer's hook run before it ends a process (libFuzzer saves its input there).
__attribute__((weak)) void __sanitizer_set_death_callback(void (*callback)(void));
}

namespace oceanrl {
namespace {

std::atomic<bool> inChild{false};
std::atomic<bool> inProcess{false};  // readInProcessUnderAddressSanitizer()
thread_local const std::atomic<bool>* readCancelled = nullptr;  // ReadCancellation

std::mutex& limitsMutex() {
  static std::mutex m;
  return m;
}
// The limits a reading child was started with. The child reads these without a lock: the
// lock is the parent's, and another thread may have held it at the fork.
ReadLimits childLimits;
std::optional<ReadLimits>& limitsOverride() {
  static std::optional<ReadLimits> limits;
  return limits;
}

std::optional<double> positiveEnv(const char* name) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v) || v <= 0) return std::nullopt;
  return v;
}

ReadLimits defaultLimits() {
  ReadLimits limits;
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && pageSize > 0)
    limits.memoryBytes =
        std::min<std::uint64_t>(limits.memoryBytes, std::uint64_t(pages) * pageSize / 2);
  if (const auto s = positiveEnv("OCEANRL_READ_TIMEOUT_S")) limits.seconds = std::min(*s, 1e6);
  if (const auto mb = positiveEnv("OCEANRL_READ_MEMORY_MB")) {
    limits.memoryBytes = std::uint64_t(std::min(*mb, 1e9) * 1024 * 1024);
    limits.memoryChosen = true;
  }
  return limits;
}

std::string megabytes(std::uint64_t bytes) {
  return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB";
}

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

// Pages resident in process `pid` (/proc/PID/statm), in bytes; 0 when unreadable.
std::uint64_t residentBytes(const char* statmPath) {
  const int fd = ::open(statmPath, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char text[128];
  const ssize_t n = ::read(fd, text, sizeof text - 1);
  ::close(fd);
  if (n <= 0) return 0;
  text[n] = '\0';
  unsigned long long size = 0, resident = 0;
  if (std::sscanf(text, "%llu %llu", &size, &resident) != 2) return 0;
  return resident * std::uint64_t(::sysconf(_SC_PAGESIZE));
}

std::uint64_t ownAddressSpace() {
  const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char text[128];
  const ssize_t n = ::read(fd, text, sizeof text - 1);
  ::close(fd);
  if (n <= 0) return 0;
  text[n] = '\0';
  unsigned long long size = 0;
  if (std::sscanf(text, "%llu", &size) != 1) return 0;
  return size * std::uint64_t(::sysconf(_SC_PAGESIZE));
}

void writeAll(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw std::bad_alloc();  // the shared memory is full
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

// The child's message in place of whatever part of a result it had written.
void report(int fd, const std::string& message) {
  if (::ftruncate(fd, 0) != 0 || ::lseek(fd, 0, SEEK_SET) != 0) throw std::bad_alloc();
  ResultWriter out(fd);
  out.text(message);
  out.flush();
}

// What the child reports in the shared control block.
enum Status : std::uint32_t {
  kNone = 0,  // never reported: the child died first
  kOk = 1,
  kDataError = 2,
  kSettingsError = 3,
  kNoMemory = 4,
  kOtherError = 5,
};

struct Control {
  std::atomic<std::uint32_t> status;
  std::atomic<std::uint64_t> resident;  // the child's resident bytes before it reads
  std::uint64_t payload;                // bytes written to the memfd
};

std::string memoryMessage(const std::string& file, std::uint64_t limit) {
  return file + ": reading needs more than " + megabytes(limit) +
         ": refused (OCEANRL_READ_MEMORY_MB sets the limit)";
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

class Mapping {
 public:
  Mapping(void* p, std::size_t n) : p_(p), n_(n) {}
  ~Mapping() {
    if (p_ != MAP_FAILED && n_ > 0) ::munmap(p_, n_);
  }
  Mapping(const Mapping&) = delete;
  Mapping& operator=(const Mapping&) = delete;
  void* get() const { return p_; }

 private:
  void* p_;
  std::size_t n_;
};

std::size_t counterBytes() {
  if (__start___sancov_cntrs == nullptr || __stop___sancov_cntrs == nullptr) return 0;
  return static_cast<std::size_t>(__stop___sancov_cntrs - __start___sancov_cntrs);
}

// The child: runs `work`, reports, and leaves with _exit (no atexit handlers, no static
// destructors, nothing of the parent's flushed twice).
[[noreturn]] void childMain(pid_t parent, const std::string& file, int fd, Control* control,
                            std::uint8_t* counters, const ReadLimits& limits,
                            const std::function<void(ResultWriter&)>& work) {
  childLimits = limits;
  inChild = true;
  // The child ends with the thread that started it: a parent that dies (a test that timed
  // out, a killed app) leaves no reader behind holding its pipes.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);
  resetNetcdfLockAfterFork();
  // The parent's handlers (a command's cleanup on Ctrl-C, a fuzzer's crash report) are not
  // the child's: it dies of the signal, and the parent reports it.
  for (const int s :
       {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT})
    ::signal(s, SIG_DFL);
  if (__sanitizer_set_death_callback != nullptr) __sanitizer_set_death_callback(nullptr);
  const rlimit noCore{0, 0};
  ::setrlimit(RLIMIT_CORE, &noCore);
#ifndef OCEANRL_SANITIZED
  // The address space the child inherits, plus the limit: an allocation past it fails
  // (std::bad_alloc, or an error of the library) instead of taking the machine's memory.
  const std::uint64_t space = ownAddressSpace() + limits.memoryBytes;
  const rlimit as{space, space};
  ::setrlimit(RLIMIT_AS, &as);
#else
  (void)limits;
#endif
  // The parent's free heap is resident in the child too, and reusing it would not show in
  // the resident size: give it back, so what the child allocates is what it touches anew.
  ::malloc_trim(0);
  control->resident.store(residentBytes("/proc/self/statm"), std::memory_order_release);
  std::uint32_t status = kOk;
  try {
    ResultWriter out(fd);
    try {
      work(out);
      out.flush();
    } catch (const DataError& e) {
      status = kDataError;
      report(fd, e.what());
    } catch (const SettingsError& e) {
      status = kSettingsError;
      report(fd, e.what());
    } catch (const std::bad_alloc&) {
      status = kNoMemory;
    } catch (const std::exception& e) {
      const std::string problem = netcdfProblemOf(e);
      status = problem.empty() ? kOtherError : kDataError;
      report(fd, problem.empty() ? std::string(e.what()) : file + ": " + problem);
    } catch (...) {
      status = kOtherError;
      report(fd, file + ": unexpected failure while reading");
    }
  } catch (const std::bad_alloc&) {
    status = kNoMemory;
  } catch (...) {
    status = kNoMemory;  // the report itself could not be written: out of memory
  }
  if (const std::size_t n = counterBytes(); n > 0 && counters != nullptr)
    std::memcpy(counters, __start___sancov_cntrs, n);
  struct stat st {};
  control->payload = ::fstat(fd, &st) == 0 ? std::uint64_t(st.st_size) : 0;
  control->status.store(status, std::memory_order_release);
  ::_exit(0);
}

int openPidFd(pid_t pid) {
#ifdef SYS_pidfd_open
  return static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));
#else
  (void)pid;
  return -1;
#endif
}

}  // namespace

ReadCancellation::ReadCancellation(const std::atomic<bool>& cancelled) : previous_(readCancelled) {
  readCancelled = &cancelled;
}

ReadCancellation::~ReadCancellation() { readCancelled = previous_; }

ReadLimits readLimits() {
  if (inChild.load()) return childLimits;
  {
    const std::lock_guard<std::mutex> lock(limitsMutex());
    if (limitsOverride()) return *limitsOverride();
  }
  return defaultLimits();
}

void setReadLimits(std::optional<ReadLimits> limits) {
  const std::lock_guard<std::mutex> lock(limitsMutex());
  limitsOverride() = limits;
}

bool readsInChildProcess() {
#ifdef OCEANRL_THREAD_SANITIZER
  return false;
#else
  return !inChild.load() && !inProcess.load();
#endif
}

void readInProcessUnderAddressSanitizer() {
#if defined(OCEANRL_SANITIZED) && !defined(OCEANRL_THREAD_SANITIZER)
  inProcess = true;
#endif
}

void requireReadMemory(const std::string& file, double bytes, const std::string& what) {
  const ReadLimits limits = readLimits();
  const std::uint64_t limit = limits.memoryBytes;
  if (!(bytes <= double(limit)))
    throw DataError(file + ": reading " + what + " needs " + formatBytes(bytes) +
                    ", more than the limit of " + megabytes(limit) +
                    ": refused (OCEANRL_READ_MEMORY_MB sets the limit)");
  struct stat st {};
  if (limits.memoryChosen || bytes <= double(256u << 20) || ::stat(file.c_str(), &st) != 0 ||
      !S_ISREG(st.st_mode))
    return;
  // What the file holds on disk: its allocated blocks (a sparse file's holes hold none).
  const double onDisk = std::min(double(st.st_blocks) * 512.0, double(st.st_size));
  if (bytes > kMaxInflation * onDisk)
    throw DataError(file + ": reading " + what + " needs " + formatBytes(bytes) + " from " +
                    formatBytes(onDisk) + " on disk, " +
                    std::to_string(std::llround(bytes / std::max(onDisk, 1.0))) +
                    " times as much (a deflate bomb, or a sparse file whose holes read as "
                    "zeros): refused (OCEANRL_READ_MEMORY_MB=N reads it within N MiB)");
}

void ResultWriter::text(const std::string& s) {
  value<std::uint64_t>(s.size());
  bytes(s.data(), s.size());
}

void ResultWriter::texts(const std::vector<std::string>& v) {
  value<std::uint64_t>(v.size());
  for (const auto& s : v) text(s);
}

void ResultWriter::bytes(const void* data, std::size_t n) {
  if (n < 4096) {
    small_.append(static_cast<const char*>(data), n);
    if (small_.size() >= 65536) flush();
    return;
  }
  flush();
  writeAll(fd_, data, n);
}

void ResultWriter::flush() {
  if (small_.empty()) return;
  writeAll(fd_, small_.data(), small_.size());
  small_.clear();
}

std::string ResultReader::text() {
  const auto n = value<std::uint64_t>();
  if (n > bytes_.size() - pos_) damaged();
  return std::string(take(n), n);
}

std::vector<std::string> ResultReader::texts() {
  const auto n = value<std::uint64_t>();
  if (n > bytes_.size() - pos_) damaged();
  std::vector<std::string> v;
  v.reserve(n);
  for (std::uint64_t k = 0; k < n; ++k) v.push_back(text());
  return v;
}

void ResultReader::damaged() {
  throw std::runtime_error("the reading process returned an incomplete result");
}

const char* ResultReader::take(std::size_t n) {
  if (n > bytes_.size() - pos_) damaged();
  const char* p = bytes_.data() + pos_;
  pos_ += n;
  return p;
}

void runIsolated(const std::string& file, const std::function<void(ResultWriter&)>& work,
                 const std::function<void(ResultReader&)>& decode) {
  const ReadLimits limits = readLimits();
  if (!readsInChildProcess()) {
    try {
      ResultWriter unused(-1);
      work(unused);
    } catch (const std::bad_alloc&) {
      throw DataError(memoryMessage(file, limits.memoryBytes));
    }
    return;
  }

  const Fd memfd(::memfd_create("oceanrl-read", MFD_CLOEXEC));
  if (memfd.get() < 0) throw DataError(file + ": cannot make shared memory for reading");
  const std::size_t counters = counterBytes();
  const std::size_t controlBytes = (sizeof(Control) + 63) / 64 * 64;
  const std::size_t shared = controlBytes + counters;
  const Mapping control(
      ::mmap(nullptr, shared, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0), shared);
  if (control.get() == MAP_FAILED) throw DataError(file + ": cannot make shared memory");
  auto* block = new (control.get()) Control{};
  block->status.store(kNone);
  block->resident.store(0);
  std::uint8_t* childCounters = static_cast<std::uint8_t*>(control.get()) + controlBytes;

  // No other thread may be inside netCDF-C or HDF5 while the process is copied: the child
  // must find their state whole. The lock is taken like any other netCDF use, with the
  // other lock the child's reading takes (lockNetcdfForFork; the child makes them anew).
  const std::uint64_t parentResident = residentBytes("/proc/self/statm");
  pid_t pid = -1;
  {
    const auto locks = lockNetcdfForFork();
    const pid_t parent = ::getpid();
    pid = ::fork();
    if (pid == 0) childMain(parent, file, memfd.get(), block, childCounters, limits, work);
  }
  if (pid < 0) throw DataError(file + ": cannot start the reading process");

  const Fd pidfd(openPidFd(pid));
  char statm[64];
  std::snprintf(statm, sizeof statm, "/proc/%d/statm", static_cast<int>(pid));
#ifdef OCEANRL_SANITIZED
  // A sanitizer's shadow memory and quarantine come on top of what the reader allocates.
  const std::uint64_t extra = 2 * limits.memoryBytes + (512u << 20);
#else
  const std::uint64_t extra = limits.memoryBytes;
#endif
  // Until the child has measured itself, the parent's size bounds where it starts.
  auto allowance = [&] {
    const std::uint64_t start = block->resident.load(std::memory_order_acquire);
    return (start > 0 ? start : parentResident) + extra;
  };
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(limits.seconds));
  enum class Ending { Exited, TimedOut, TooBig, Cancelled } ending = Ending::Exited;
  const std::atomic<bool>* cancelled = readCancelled;
  int waitStatus = 0;
  auto tick = std::chrono::microseconds(100);
  for (;;) {
    const pid_t r = ::waitpid(pid, &waitStatus, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) break;
    const auto now = Clock::now();
    if (cancelled != nullptr && cancelled->load()) {
      ending = Ending::Cancelled;
    } else if (now >= deadline) {
      ending = Ending::TimedOut;
    } else if (residentBytes(statm) > allowance()) {
      ending = Ending::TooBig;
    }
    if (ending != Ending::Exited) {
      ::kill(pid, SIGKILL);
      while (::waitpid(pid, &waitStatus, 0) < 0 && errno == EINTR) {
      }
      break;
    }
    const auto wait = std::min<Clock::duration>(tick, deadline - now);
    if (pidfd.get() >= 0) {
      pollfd p{pidfd.get(), POLLIN, 0};
      ::poll(&p, 1,
             std::max(1, int(std::chrono::duration_cast<std::chrono::milliseconds>(wait).count())));
    } else {
      const auto us = std::chrono::duration_cast<std::chrono::microseconds>(wait).count();
      ::usleep(static_cast<useconds_t>(std::max<long long>(us, 50)));
    }
    tick = std::min<std::chrono::microseconds>(tick * 2, std::chrono::milliseconds(20));
  }

  if (counters > 0)
    for (std::size_t k = 0; k < counters; ++k) {
      const unsigned sum = unsigned(__start___sancov_cntrs[k]) + childCounters[k];
      __start___sancov_cntrs[k] = static_cast<std::uint8_t>(std::min(sum, 255u));
    }

  if (ending == Ending::Cancelled) throw DataError(file + ": the read was cancelled");
  if (ending == Ending::TimedOut)
    throw DataError(file + ": reading took longer than " + seconds(limits.seconds) +
                    ": refused (OCEANRL_READ_TIMEOUT_S sets the limit)");
  if (ending == Ending::TooBig) throw DataError(memoryMessage(file, limits.memoryBytes));
  const std::uint32_t status = block->status.load(std::memory_order_acquire);
  if (status == kNone) {
    if (WIFSIGNALED(waitStatus)) {
      const int sig = WTERMSIG(waitStatus);
      if (sig == SIGINT || sig == SIGTERM || sig == SIGHUP)
        throw DataError(file + ": reading was interrupted (signal " + std::to_string(sig) + ")");
      if (sig == SIGKILL)  // not by this process: the system's out-of-memory killer
        throw DataError(memoryMessage(file, limits.memoryBytes));
      throw DataError(file + ": the NetCDF/HDF5 library crashed reading this file (signal " +
                      std::to_string(sig) + "): it is damaged or hostile");
    }
    throw DataError(file +
                    ": the NetCDF/HDF5 library failed reading this file (its reading process "
                    "ended with code " +
                    std::to_string(WIFEXITED(waitStatus) ? WEXITSTATUS(waitStatus) : -1) +
                    "): it is damaged or hostile");
  }
  if (status == kNoMemory) throw DataError(memoryMessage(file, limits.memoryBytes));

  const std::size_t size = static_cast<std::size_t>(block->payload);
  void* bytes =
      size > 0 ? ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, memfd.get(), 0) : MAP_FAILED;
  if (size > 0 && bytes == MAP_FAILED)
    throw DataError(file + ": cannot map the result of reading (" + megabytes(size) + ")");
  const Mapping result(bytes, size);
  ResultReader in(size > 0 ? std::string_view(static_cast<const char*>(bytes), size)
                           : std::string_view());
  if (status == kOk) {
    try {
      decode(in);
    } catch (const DataError&) {
      throw;
    } catch (const std::bad_alloc&) {
      throw DataError(memoryMessage(file, limits.memoryBytes));
    } catch (const std::exception& e) {
      throw DataError(file + ": " + e.what());
    }
    return;
  }
  const std::string message = in.text();
  if (status == kDataError) throw DataError(message);
  if (status == kSettingsError) throw SettingsError(message);
  throw std::runtime_error(message);
}

}  // namespace oceanrl
