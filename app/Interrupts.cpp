// SPDX-License-Identifier: GPL-3.0-or-later
#include "Interrupts.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <vector>

#include "io/LiveOutputs.h"

namespace oceanrl::cli {
namespace fs = std::filesystem;

namespace {

std::atomic<bool> gFlag{false};
std::atomic<int> gSignal{0};
int gPipe[2] = {-1, -1};
pid_t gOwner = 0;
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free);

struct State {
  std::mutex mutex;
  std::condition_variable changed;
  int polling = 0;
  bool handling = false;  // a polling phase saw the flag: the command ends itself
  std::string command;
  std::string keptLine;
};

State& state() {
  static State* s = new State;  // never destroyed: the watcher may use it until _exit
  return *s;
}

pthread_t gWatcher{};
bool gWatching = false;

extern "C" void onSignal(int signo) {
  if (::getpid() != gOwner) {
    // A child forked from this process (without exec) has no watcher: it ends as by default.
    ::signal(signo, SIG_DFL);
    ::raise(signo);
    return;
  }
  const int saved = errno;
  const unsigned char byte = static_cast<unsigned char>(signo);
  [[maybe_unused]] const ssize_t n = ::write(gPipe[1], &byte, 1);
  errno = saved;
}

void writeLine(const std::string& line) {
  size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(STDERR_FILENO, line.data() + done, line.size() - done);
    if (n <= 0 && errno != EINTR) return;
    if (n > 0) done += static_cast<size_t>(n);
  }
}

// Ends the process now: its leftovers removed, one line, 128 + signal.
[[noreturn]] void endOnSignal() {
  const std::vector<fs::path> kept = liveOutputs::removeAllForExit();
  std::string command, keptLine;
  {
    const std::lock_guard<std::mutex> lock(state().mutex);
    command = state().command;
    keptLine = state().keptLine;
  }
  std::string line = "oceanrl " + command + ": interrupted; ";
  if (kept.empty()) {
    line += "nothing written";
  } else if (!keptLine.empty()) {
    line += keptLine;
  } else {
    line += "written whole before it: ";
    for (size_t k = 0; k < kept.size() && k < 3; ++k) line += (k ? ", " : "") + kept[k].string();
    if (kept.size() > 3) line += " and " + std::to_string(kept.size() - 3) + " more";
    line += "; nothing else written";
  }
  writeLine(line + "\n");
  ::_exit(interruptExitCode());
}

void* watch(void*) {
  while (true) {
    unsigned char byte = 0;
    const ssize_t n = ::read(gPipe[0], &byte, 1);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0 || byte == 0) return nullptr;  // the command is over
    std::unique_lock<std::mutex> lock(state().mutex);
    int expected = 0;
    gSignal.compare_exchange_strong(expected, byte);
    gFlag.store(true);
    if (state().handling) continue;  // the command is already ending itself
    if (state().polling > 0) {
      // The polling code ends the command itself; if it does not within a few seconds
      // (waiting for a plan, a slow disk), the process ends here.
      if (state().changed.wait_for(lock, std::chrono::seconds(5),
                                   [] { return state().handling || state().polling == 0; }) &&
          state().handling)
        continue;
    }
    lock.unlock();
    endOnSignal();
  }
}

}  // namespace

std::atomic<bool>& interruptFlag() { return gFlag; }

int interruptExitCode() {
  const int s = gSignal.load();
  return 128 + (s > 0 ? s : SIGINT);
}

void setInterruptKeptLine(std::string line) {
  const std::lock_guard<std::mutex> lock(state().mutex);
  state().keptLine = std::move(line);
}

InterruptHandling::InterruptHandling(const char* command) {
  {
    const std::lock_guard<std::mutex> lock(state().mutex);
    state().command = command;
  }
  if (::pipe2(gPipe, O_CLOEXEC) != 0) return;
  gOwner = ::getpid();
  // A small stack: the watcher must start even under a tight memory limit (ulimit -v).
  pthread_attr_t attr;
  ::pthread_attr_init(&attr);
  ::pthread_attr_setstacksize(&attr, 256 * 1024);
  gWatching = ::pthread_create(&gWatcher, &attr, watch, nullptr) == 0;
  ::pthread_attr_destroy(&attr);
  if (!gWatching) return;  // no thread at all: signals keep their default (the process ends)
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

InterruptHandling::~InterruptHandling() {
  if (!gWatching) return;
  // The command's work is done and written: a signal from here to the end of the process
  // changes nothing, and is ignored rather than ending it as killed (exit status -15).
  ::signal(SIGINT, SIG_IGN);
  ::signal(SIGTERM, SIG_IGN);
  const unsigned char stop = 0;
  [[maybe_unused]] const ssize_t n = ::write(gPipe[1], &stop, 1);
  ::pthread_join(gWatcher, nullptr);  // a signal being handled ends the process first
  gWatching = false;
}

PollingInterrupts::PollingInterrupts() {
  const std::lock_guard<std::mutex> lock(state().mutex);
  ++state().polling;
}

PollingInterrupts::~PollingInterrupts() {
  {
    const std::lock_guard<std::mutex> lock(state().mutex);
    --state().polling;
    // A signal arrived (not only a failure that set the flag to stop the workers).
    if (gSignal.load() != 0) state().handling = true;
  }
  state().changed.notify_all();
}

}  // namespace oceanrl::cli
