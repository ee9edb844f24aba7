// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <mutex>
#include <utility>

namespace oceanrl::ui {

// Worker threads report to the GUI thread by queued signals with value arguments: Qt copies
// the values in the emitting thread, and the slot reads them in the GUI thread, ordered by
// the lock of Qt's event queue. That lock is built on raw futexes, which the thread checkers
// (ThreadSanitizer) cannot see, so they would report every such copy as a race. The
// hand-over is therefore also ordered by a lock they see: a worker emits inside handOver(),
// and an application-wide event filter takes the same lock before the GUI thread delivers a
// queued call. The lock is held only while Qt copies and posts, and while the filter passes.
std::recursive_mutex& handOverMutex();

// Installs the filter on the application once; call on the GUI thread before a worker starts
// (each worker's constructor does).
void orderHandOvers();

// Takes the lock once, on the GUI thread: whatever a worker handed over before is ordered
// before what follows. A receiver whose worker has ended calls it in its destructor, where
// queued calls never delivered are destroyed with it, values and all, past the filter.
void settleHandOvers();

// Runs `emitSignal` (a lambda that emits) under the hand-over lock; on a worker thread.
template <class Emit>
void handOver(Emit&& emitSignal) {
  std::lock_guard<std::recursive_mutex> lock(handOverMutex());
  std::forward<Emit>(emitSignal)();
}

}  // namespace oceanrl::ui
