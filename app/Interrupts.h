// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <atomic>
#include <string>

namespace oceanrl::cli {

// Ctrl-C (SIGINT) and SIGTERM for the headless commands. A signal handler only writes the
// signal's number into a pipe; a watcher thread takes it from there:
// - while a phase that polls interruptFlag() runs (training, a study: PollingInterrupts),
//   it sets the flag and the command ends itself: it removes its staging folder and claim,
//   prints one line ("interrupted; nothing written to DIR") and returns interruptExitCode();
// - anywhere else (loading a file, planning, writing), or if the polling phase does not end
//   within a few seconds, it ends the process itself: every staging folder, claim file and
//   temporary of this process is removed (io/LiveOutputs.h), one line says what was kept,
//   and the process exits with 128 + the signal's number (130 for SIGINT, 143 for SIGTERM).
// dispatch() installs it for every command but the desktop window.
class InterruptHandling {
 public:
  explicit InterruptHandling(const char* command);
  ~InterruptHandling();
  InterruptHandling(const InterruptHandling&) = delete;
  InterruptHandling& operator=(const InterruptHandling&) = delete;
};

// Set by a signal (for code that polls it: training loops, studies).
std::atomic<bool>& interruptFlag();
// 128 + the number of the signal that arrived (130 for SIGINT, 143 for SIGTERM); 130 if
// none did.
int interruptExitCode();
// The line printed when the process ends on a signal after a folder was moved into place
// (default: the folders written whole are named), e.g. sweep's "--resume" hint.
void setInterruptKeptLine(std::string line);

// While alive, a signal only sets interruptFlag(): the code inside polls it and ends the
// command itself when the scope ends with the flag set.
class PollingInterrupts {
 public:
  PollingInterrupts();
  ~PollingInterrupts();
  PollingInterrupts(const PollingInterrupts&) = delete;
  PollingInterrupts& operator=(const PollingInterrupts&) = delete;
};

}  // namespace oceanrl::cli
