// SPDX-License-Identifier: GPL-3.0-or-later
// The window on a 1024x700 screen: the run controls stay in view before and after a run,
// the settings scroll inside the panel, and the map keeps room to work in; a first start
// opens the window within the screen.
#include <gtest/gtest.h>

#include <QApplication>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTest>
#include <QToolBar>
#include <algorithm>

#include "MainWindow.h"
#include "MapView.h"
#include "TrainingPanel.h"
#include "WindowTest.h"

namespace oceanrl::ui {
namespace {

class SmallScreenTest : public test::BundledWindowTest {
 protected:
  void SetUp() override {
    BundledWindowTest::SetUp();
    if (HasFatalFailure()) return;
    window->resize(1024, 700);
    QTest::qWait(50);
  }
  // Shown whole: not clipped by a scroll area or the window's edge.
  bool shownWhole(const QWidget* w) const {
    const QRect inWindow(w->mapTo(window.get(), QPoint(0, 0)), w->size());
    return w->isVisible() && w->visibleRegion().boundingRect().size() == w->size() &&
           window->rect().contains(inWindow);
  }
  QScrollArea* settingsScroll() const { return window->panel()->findChild<QScrollArea*>(); }
};

TEST_F(SmallScreenTest, RunControlsAndMapFitAndStayInViewAfterARun) {
  EXPECT_LE(window->width(), 1024);
  EXPECT_LE(window->height(), 700);
  TrainingPanel* panel = window->panel();
  ASSERT_TRUE(settingsScroll());
  const QWidget* controls[] = {panel->startButton(), panel->pauseButton(), panel->stopButton(),
                               panel->presetBox()};
  for (const QWidget* w : controls) EXPECT_TRUE(shownWhole(w)) << w->objectName().toStdString();
  EXPECT_GE(settingsScroll()->viewport()->height(), 80);  // a few settings at once
  EXPECT_GE(window->map()->width(), 400);
  EXPECT_GE(window->map()->height(), 250);

  setSmallRun(20, 200);
  panel->startButton()->setFocus();
  QSignalSpy done(window.get(), &MainWindow::trainingFinished);
  QTest::mouseClick(panel->startButton(), Qt::LeftButton);
  ASSERT_TRUE(done.count() == 1 || done.wait(60000));
  EXPECT_TRUE(shownWhole(panel->startButton()));
  EXPECT_TRUE(panel->startButton()->hasFocus());                 // ready for the next run
  EXPECT_EQ(settingsScroll()->verticalScrollBar()->value(), 0);  // the settings did not move
}

// Every tool bar button and box is on the bar, none behind the overflow "»" (the map layer
// toggles were), and the panel shows about five settings rows at once, not two.
TEST_F(SmallScreenTest, EveryToolBarControlIsOnItsBarAndFiveSettingsRowsShow) {
  window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  QTest::qWait(50);
  for (QToolBar* bar : window->findChildren<QToolBar*>()) {
    if (!bar->isVisible()) continue;
    for (QAction* a : bar->actions()) {
      if (a->isSeparator() || !a->isVisible()) continue;
      const QWidget* w = bar->widgetForAction(a);
      ASSERT_TRUE(w) << bar->objectName().toStdString();
      EXPECT_TRUE(w->isVisible() && bar->rect().contains(QRect(w->pos(), w->size())))
          << bar->objectName().toStdString() << ": " << a->text().toStdString()
          << " is behind the overflow";
    }
  }
  const int row = window->panel()->fontMetrics().height() + 10;
  EXPECT_GE(settingsScroll()->viewport()->height(), 5 * row)
      << settingsScroll()->viewport()->height() << " px for rows of " << row << " px";
  EXPECT_GE(window->map()->height(), 250);
}

// A first start on a screen smaller than the usual 1500x950 opens the window at the screen's
// free area (as small as the window's layout allows), never larger, so nothing is clipped.
TEST(FirstStart, TheWindowOpensWithinTheScreen) {
  MainWindow window;
  ASSERT_TRUE(window.screen());
  const QRect free = window.screen()->availableGeometry();
  EXPECT_LE(window.width(), std::max({free.width(), window.minimumSizeHint().width(), 0}))
      << "screen " << free.width() << "x" << free.height();
  EXPECT_LE(window.height(), std::max({free.height(), window.minimumSizeHint().height(), 0}));
  EXPECT_LE(window.width(), 1500);
  EXPECT_LE(window.height(), 950);
}

// A window whose frame reaches past the screen's free area (sized to the area without its
// title bar, or restored from a larger screen) is shrunk and moved into it, so the status bar
// at its foot stays on the screen; one that fits is left alone.
TEST(FirstStart, AWindowWhoseFramePassesTheScreenIsFittedIntoIt) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  const QRect free = window.screen()->availableGeometry();
  const QSize least = window.minimumSizeHint();
  window.resize(free.width() + 300, free.height() + 200);
  window.move(free.left() + 50, free.top() + 40);
  QApplication::processEvents();
  ASSERT_FALSE(free.contains(window.frameGeometry()));
  window.fitFrameToScreen();
  QApplication::processEvents();
  const QRect frame = window.frameGeometry();
  if (least.width() <= free.width() && least.height() <= free.height())
    EXPECT_TRUE(free.contains(frame))
        << frame.x() << "," << frame.y() << " " << frame.width() << "x" << frame.height();
  EXPECT_LE(window.height(), std::max(free.height(), least.height()));
  const QRect fitted = window.geometry();
  window.fitFrameToScreen();  // fits already: unchanged
  EXPECT_EQ(window.geometry(), fitted);
}

}  // namespace
}  // namespace oceanrl::ui
