// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <gtest/gtest.h>

#include <QSpinBox>
#include <QTest>
#include <memory>

#include "MainWindow.h"
#include "TrainingPanel.h"
#include "UiTestSupport.h"

namespace oceanrl::ui::test {

// A fixture with the main window open on the bundled SCB field, shown and exposed, as a
// user first sees it after opening the file.
class BundledWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window = std::make_unique<MainWindow>();
    window->setQuietErrors(true);
    window->resize(1400, 900);
    ASSERT_TRUE(window->openFile(QString::fromStdString(bundledPath())))
        << window->lastError().toStdString();
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  }
  void TearDown() override { window.reset(); }

  // Sets the panel's episodes and steps per episode for a short run.
  void setSmallRun(int episodes, int maxSteps) {
    window->panel()->episodesBox()->setValue(episodes);
    window->panel()->maxStepsBox()->setValue(maxSteps);
  }
  // Waits until the time-optimal plan of the current mission is shown.
  bool waitForBaseline() {
    return waitFor([&] { return !window->baselinePending() && window->baseline(); });
  }

  std::unique_ptr<MainWindow> window;
};

}  // namespace oceanrl::ui::test
