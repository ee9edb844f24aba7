// SPDX-License-Identifier: GPL-3.0-or-later
// The value and greedy-action overlays outside training: computed when a run pauses and
// after Load policy, not only while a run goes with the layers on.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTemporaryDir>

#include "MainWindow.h"
#include "MapView.h"
#include "TrainingController.h"
#include "WindowTest.h"

namespace oceanrl::ui {
namespace {

using OverlayTest = test::BundledWindowTest;

TEST_F(OverlayTest, APausedRunShowsThePolicyLearnedSoFar) {
  window->training()->setOverlaysWanted(false);  // no overlays while it runs
  setSmallRun(10000000, 200);
  QSignalSpy paused(window->training(), &TrainingController::paused);
  ASSERT_TRUE(window->startTraining());
  ASSERT_TRUE(test::waitFor([&] { return window->history().size() >= 20; }));
  EXPECT_EQ(window->map()->policyOverlayEpisode(), -1);
  window->pauseTraining();
  ASSERT_TRUE(paused.count() == 1 || paused.wait(20000));
  const int episodes = paused.takeFirst().at(0).toInt();
  ASSERT_TRUE(test::waitFor([&] { return window->map()->policyOverlayEpisode() >= 0; }));
  EXPECT_EQ(window->map()->policyOverlayEpisode(), episodes);
  window->stopTraining();
  ASSERT_TRUE(test::waitFor([&] { return !window->isTraining(); }));
}

TEST_F(OverlayTest, ALoadedPolicyShowsItsOverlays) {
  setSmallRun(60, 200);
  QSignalSpy done(window.get(), &MainWindow::trainingFinished);
  ASSERT_TRUE(window->startTraining());
  ASSERT_TRUE(done.count() == 1 || done.wait(60000));
  QTemporaryDir dir;
  const QString file = dir.filePath("policy.nc");
  QString error;
  ASSERT_TRUE(window->savePolicy(file, &error)) << error.toStdString();

  MainWindow fresh;
  fresh.setQuietErrors(true);
  ASSERT_TRUE(fresh.openFile(QString::fromStdString(test::bundledPath())));
  EXPECT_EQ(fresh.map()->policyOverlayEpisode(), -1);
  ASSERT_TRUE(fresh.loadPolicy(file)) << fresh.lastError().toStdString();
  EXPECT_EQ(fresh.map()->policyOverlayEpisode(), 60);
}

}  // namespace
}  // namespace oceanrl::ui
