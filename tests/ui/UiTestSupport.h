// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSettings>
#include <QTest>
#include <functional>
#include <memory>
#include <string>

#include "ocean/IsolatedRead.h"
#include "ocean/OceanReader.h"

namespace oceanrl::ui::test {

// The window reads files in a child process, where a file that crashes or hangs the library
// is refused; under AddressSanitizer it reads in its own (ocean/IsolatedRead.h), and a test
// of such a file is skipped there.
inline bool windowReadsInChildProcess() {
  readInProcessUnderAddressSanitizer();
  return readsInChildProcess();
}
#define OCEANRL_SKIP_WITHOUT_READER_PROCESS()                                              \
  if (!::oceanrl::ui::test::windowReadsInChildProcess())                                   \
  GTEST_SKIP() << "the window reads in its own process in this build (AddressSanitizer's " \
                  "allocator cannot fork while the GUI thread allocates)"

inline std::string bundledPath() {
  return std::string(OCEANRL_SOURCE_DIR) + "/data/caroms_scb_san_pedro_bay_surface_20220101.nc";
}

inline std::shared_ptr<const FlowField> bundledField() {
  static std::shared_ptr<const FlowField> f =
      std::make_shared<FlowField>(loadFlowField(bundledPath(), SliceRequest{}));
  return f;
}

// Processes events until `done` or the timeout; returns done().
inline bool waitFor(const std::function<bool()>& done, int timeoutMs = 20000) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > timeoutMs) return false;
    QTest::qWait(5);
  }
  return true;
}

// A window (MainWindow) as on a first start: no saved settings, errors to the status bar
// only, 1400x900, settings loaded and the bundled field read (on the best preset).
template <class Window>
std::unique_ptr<Window> firstStartWindow() {
  QSettings().clear();
  auto window = std::make_unique<Window>();
  window->setQuietErrors(true);
  window->resize(1400, 900);
  window->loadSettings();
  waitFor([&] { return !window->restoring(); });
  return window;
}

}  // namespace oceanrl::ui::test
