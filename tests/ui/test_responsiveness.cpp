// SPDX-License-Identifier: GPL-3.0-or-later
// The window answers while it shows a lot: an hour change with a greedy path on the map (and
// its ETA table) and a study's progress updates in the Experiments table. The bounds are
// generous (1 s; the ETA and study tables resized to their contents on every update took
// 2.7-4.7 s per hour change and stalled a study's window for 10 s); the figures themselves
// come from the app-throughput bench (ui/bench/app_throughput.cpp).
#include <gtest/gtest.h>

#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QHeaderView>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QThread>
#include <QTimer>
#include <algorithm>

#include "ExperimentsPanel.h"
#include "MainWindow.h"
#include "MissionActions.h"
#include "MissionPanel.h"
#include "TrainingPanel.h"
#include "UiTestSupport.h"

namespace oceanrl::ui {
namespace {

// Handles posted events until `done`, without waiting in poll; false after 10 s.
bool drain(const std::function<bool()>& done) {
  QElapsedTimer t;
  t.start();
  do {
    for (int k = 0; k < 3; ++k) QApplication::processEvents();
    if (done()) return true;
    QThread::usleep(200);
  } while (t.elapsed() < 10000);
  return false;
}

TEST(Responsiveness, AnHourChangeWithAGreedyPathTakesUnderASecond) {
  auto window = test::firstStartWindow<MainWindow>();
  ASSERT_TRUE(window->field()) << window->lastError().toStdString();
  window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  if (auto* dock = window->findChild<QDockWidget*>("missionDock")) dock->raise();
  window->panel()->episodesBox()->setValue(300);
  QSignalSpy done(window.get(), &MainWindow::trainingFinished);
  ASSERT_TRUE(window->startTraining());
  ASSERT_TRUE(done.count() == 1 || done.wait(300000));
  ASSERT_TRUE(window->lastGreedy());
  ASSERT_TRUE(test::waitFor([&] { return !window->baselinePending(); }));
  const QTableWidget* eta = window->missions()->panel()->etaTable();
  ASSERT_GT(eta->rowCount(), 10) << "a greedy path with its ETA table";

  const int hours = window->timeSlider()->maximum() + 1;
  ASSERT_GT(hours, 3);
  std::vector<qint64> ms;
  for (int k = 0; k < 5; ++k) {
    const int next = (window->timeSlider()->value() + 1) % hours;
    QElapsedTimer t;
    t.start();
    window->setTimeIndex(next);
    ASSERT_TRUE(drain([&] { return !window->baselinePending(); }));
    ms.push_back(t.elapsed());
    EXPECT_EQ(window->timeSlider()->value(), next);
    EXPECT_GT(eta->rowCount(), 0) << "the greedy path stays on the map";
  }
  std::sort(ms.begin(), ms.end());
  EXPECT_LT(ms[ms.size() / 2], 1000) << "median ms of an hour change, slowest " << ms.back();
  // The table's columns keep the widths they were given: no size hint per cell and update.
  for (int c = 0; c < eta->columnCount(); ++c)
    EXPECT_NE(eta->horizontalHeader()->sectionResizeMode(c), QHeaderView::ResizeToContents);
}

TEST(Responsiveness, TheStudyTableAnswersWithinASecondWhileAStudyRuns) {
  QTemporaryDir dir;
  ExperimentsPanel panel;  // the bundled Fig. 7 study: 72 runs
  panel.setQuietErrors(true);
  panel.resize(1400, 400);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  ASSERT_GE(panel.table()->rowCount(), 24);
  panel.setOutputFolder(dir.path());
  panel.setEpisodesOverride(300);
  panel.setThreads(2);
  ASSERT_TRUE(panel.start()) << panel.lastError().toStdString();

  QElapsedTimer tick;
  tick.start();
  qint64 last = 0, gap = 0;
  QTimer probe;  // the longest wait between its ticks: how long a click would wait
  probe.setInterval(5);
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const qint64 now = tick.elapsed();
    gap = std::max(gap, now - last);
    last = now;
  });
  probe.start();
  int changes = 0;
  QObject::connect(panel.table()->model(), &QAbstractItemModel::dataChanged,
                   [&changes] { ++changes; });
  QTest::qWait(6000);
  probe.stop();
  panel.cancel();
  ASSERT_TRUE(test::waitFor([&] { return !panel.isRunning(); }, 60000));
  EXPECT_GT(changes, 20) << "the table shows the study's progress";
  EXPECT_LT(gap, 1000) << "longest event-loop stall in ms";
  for (int c = 1; c < panel.table()->columnCount(); ++c)
    EXPECT_NE(panel.table()->horizontalHeader()->sectionResizeMode(c),
              QHeaderView::ResizeToContents);
}

}  // namespace
}  // namespace oceanrl::ui
