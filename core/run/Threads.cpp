// SPDX-License-Identifier: GPL-3.0-or-later
#include "run/Threads.h"

namespace oceanrl {

std::string cannotStartThreadMessage(const std::system_error& e) {
  return "cannot start a thread: " + e.code().message() +
         "; the process is under a memory or thread limit (ulimit -v, ulimit -u): raise it, "
         "or use fewer threads";
}

}  // namespace oceanrl
