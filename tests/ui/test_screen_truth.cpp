// SPDX-License-Identifier: GPL-3.0-or-later
// What a person sees is true: the hover readout under the cursor is visible and wide enough
// for its text (at the default size and on a small screen), and after Load policy the value
// function's colour bar spans the loaded values, not the current speed's range.
#include <gtest/gtest.h>
#include <qcustomplot.h>

#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <cmath>
#include <limits>

#include "MainWindow.h"
#include "MapView.h"
#include "TrainingPanel.h"
#include "UiTestSupport.h"

namespace oceanrl::ui {
namespace {

// Moves the mouse (no button) to the map's centre, as a person hovering over the water.
void hoverMapCentre(MapView* map) {
  const QPointF pos(map->width() / 2.0, map->height() / 2.0);
  QMouseEvent move(QEvent::MouseMove, pos, map->mapToGlobal(pos), Qt::NoButton, Qt::NoButton,
                   Qt::NoModifier);
  QApplication::sendEvent(map, &move);
  QApplication::processEvents();
}

void expectReadoutSeen(MainWindow& window, const char* size) {
  SCOPED_TRACE(size);
  hoverMapCentre(window.map());
  QLabel* label = window.hoverLabel();
  ASSERT_FALSE(label->text().isEmpty()) << "the readout describes the point under the cursor";
  EXPECT_TRUE(label->text().startsWith("lon ")) << label->text().toStdString();
  EXPECT_TRUE(label->isVisible());
  EXPECT_GE(label->width(), label->fontMetrics().horizontalAdvance(label->text()))
      << "the label holds its text: " << label->text().toStdString();
  // Inside the status bar and the window, where it can be seen.
  const QRect inBar(label->mapTo(window.statusBar(), QPoint(0, 0)), label->size());
  EXPECT_TRUE(window.statusBar()->rect().contains(inBar)) << size;
  const QRect inWindow(label->mapTo(&window, QPoint(0, 0)), label->size());
  EXPECT_TRUE(window.rect().contains(inWindow)) << size;
  EXPECT_FALSE(label->visibleRegion().isEmpty());
  // A status message beside it does not squeeze it away.
  window.statusBar()->showMessage(QString("A long message, ").repeated(6));
  QApplication::processEvents();
  EXPECT_GE(label->width(), label->fontMetrics().horizontalAdvance(label->text()));
  window.statusBar()->clearMessage();
}

TEST(ScreenTruth, TheHoverReadoutIsVisibleAndHoldsItsText) {
  auto window = test::firstStartWindow<MainWindow>();
  ASSERT_TRUE(window->field()) << window->lastError().toStdString();
  window->resize(1600, 1000);
  window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  QApplication::processEvents();
  expectReadoutSeen(*window, "1600x1000");
  window->resize(1024, 700);
  QApplication::processEvents();
  expectReadoutSeen(*window, "1024x700");
}

// The range of the finite cells of the visible value map.
QCPRange valueCells(MapView* map) {
  for (int k = 0; k < map->plottableCount(); ++k) {
    auto* m = qobject_cast<QCPColorMap*>(map->plottable(k));
    if (!m || !m->visible() || m->colorScale() == nullptr) continue;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    QCPColorMapData* d = m->data();
    for (int i = 0; i < d->keySize(); ++i)
      for (int j = 0; j < d->valueSize(); ++j)
        if (const double v = d->cell(i, j); std::isfinite(v)) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
    return QCPRange(lo, hi);
  }
  return QCPRange(0, 0);
}

TEST(ScreenTruth, AfterLoadPolicyTheColourBarSpansTheValueFunction) {
  QTemporaryDir dir;
  const QString file = dir.filePath("policy.nc");
  {
    auto trained = test::firstStartWindow<MainWindow>();
    ASSERT_TRUE(trained->field());
    trained->panel()->episodesBox()->setValue(60);
    QSignalSpy done(trained.get(), &MainWindow::trainingFinished);
    ASSERT_TRUE(trained->startTraining());
    ASSERT_TRUE(done.count() == 1 || done.wait(300000));
    QString error;
    ASSERT_TRUE(trained->savePolicy(file, &error)) << error.toStdString();
  }
  auto window = test::firstStartWindow<MainWindow>();
  ASSERT_TRUE(window->field());
  // View > Value function, as a person turns it on.
  QAction* value = nullptr;
  for (QAction* a : window->findChildren<QAction*>())
    if (a->text() == "&Value function") value = a;
  ASSERT_TRUE(value);
  if (!value->isChecked()) value->trigger();
  ASSERT_TRUE(window->map()->valueMapVisible());
  ASSERT_TRUE(window->loadPolicy(file)) << window->lastError().toStdString();
  QApplication::processEvents();
  MapView* map = window->map();
  auto* scale = qobject_cast<QCPColorScale*>(map->plotLayout()->element(0, 1));
  ASSERT_TRUE(scale);
  EXPECT_TRUE(scale->axis()->label().contains("value")) << scale->axis()->label().toStdString();
  const QCPRange cells = valueCells(map);
  ASSERT_LT(cells.lower, cells.upper) << "a value map is shown";
  EXPECT_NEAR(scale->dataRange().lower, cells.lower, 1e-6 * (1 + std::abs(cells.lower)));
  EXPECT_NEAR(scale->dataRange().upper, cells.upper, 1e-6 * (1 + std::abs(cells.upper)));
  // Not all one colour: the lowest and highest cells get different colours.
  QCPColorGradient g = scale->gradient();
  EXPECT_NE(g.color(cells.lower, scale->dataRange()), g.color(cells.upper, scale->dataRange()));
  // The map is drawn with the scale's range.
  for (int k = 0; k < map->plottableCount(); ++k)
    if (auto* m = qobject_cast<QCPColorMap*>(map->plottable(k)); m && m->visible())
      EXPECT_EQ(m->dataRange(), scale->dataRange());
}

}  // namespace
}  // namespace oceanrl::ui
