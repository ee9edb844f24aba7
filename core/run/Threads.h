// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "Errors.h"
#include "ocean/IsolatedRead.h"

namespace oceanrl {

// std::thread's constructor throws std::system_error when the system cannot start a thread
// (a memory limit such as `ulimit -v`, a thread limit). A thread object that is destroyed
// unjoined ends the process ("terminate called without an active exception"), so every
// place that starts threads goes through these: the failure becomes one SettingsError,
// "cannot start a thread: Resource temporarily unavailable; ...", after the threads that did
// start are joined.

// The message for a thread that could not start.
std::string cannotStartThreadMessage(const std::system_error& e);

// A thread running `f(args...)`; throws SettingsError (cannotStartThreadMessage) if the
// system cannot start one.
template <typename F, typename... A>
std::thread startThread(F&& f, A&&... args) {
  try {
    return std::thread(std::forward<F>(f), std::forward<A>(args)...);
  } catch (const std::system_error& e) {
    throw SettingsError(cannotStartThreadMessage(e));
  }
}

// Threads that are joined when the object dies, also when an exception passes: the owner
// first makes them stop (a cancel flag, a closed queue) if they wait on it.
class JoinedThreads {
 public:
  JoinedThreads() = default;
  ~JoinedThreads() { join(); }
  JoinedThreads(const JoinedThreads&) = delete;
  JoinedThreads& operator=(const JoinedThreads&) = delete;

  // Starts `f(args...)`; throws SettingsError if the system cannot start a thread (the
  // threads started before are kept: join them).
  template <typename F, typename... A>
  void start(F&& f, A&&... args) {
    readInProcessUnderAddressSanitizer();  // workers allocate while others read (IsolatedRead.h)
    threads_.push_back(startThread(std::forward<F>(f), std::forward<A>(args)...));
  }
  size_t size() const { return threads_.size(); }
  void join() {
    for (std::thread& t : threads_)
      if (t.joinable()) t.join();
    threads_.clear();
  }

 private:
  std::vector<std::thread> threads_;
};

}  // namespace oceanrl
