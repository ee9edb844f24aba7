// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTest>
#include <functional>
#include <memory>
#include <string>

#include "ocean/OceanReader.h"

namespace oceanrl::ui::test {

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

}  // namespace oceanrl::ui::test
