// SPDX-License-Identifier: GPL-3.0-or-later
// View > Flow as a user meets it: the current drawn as arrows, streamlines or particles that
// move with it; one style at a time, the particles moving only while seen, carried the way
// the current goes and never on land; exports draw what the map shows; the choice is kept.
#include <gtest/gtest.h>

#include <QFile>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "MainWindow.h"
#include "MapView.h"
#include "WindowTest.h"

namespace oceanrl::ui {
namespace {

class FlowTest : public test::BundledWindowTest {
 protected:
  // The View > Flow entry with this text (the menus a user opens).
  QAction* flowAction(const QString& text) const {
    for (QMenu* m : window->menuBar()->findChildren<QMenu*>())
      if (m->title() == QObject::tr("&Flow"))
        for (QAction* a : m->actions())
          if (a->text() == text) return a;
    return nullptr;
  }
  QAction* currentsToggle() const {
    for (QMenu* m : window->menuBar()->findChildren<QMenu*>())
      for (QAction* a : m->actions())
        if (a->text() == QObject::tr("&Currents")) return a;
    return nullptr;
  }
  QImage mapImage() const { return window->map()->grab().toImage(); }
};

TEST_F(FlowTest, StreamlinesReplaceTheArrowsAndFollowTheCurrent) {
  QAction* lines = flowAction(QObject::tr("&Streamlines"));
  QAction* arrows = flowAction(QObject::tr("&Arrows"));
  ASSERT_TRUE(lines && arrows);
  EXPECT_TRUE(arrows->isChecked());
  const QImage before = mapImage();
  lines->trigger();
  EXPECT_TRUE(lines->isChecked());
  EXPECT_FALSE(arrows->isChecked());
  window->map()->replot();
  EXPECT_EQ(window->map()->flowStyle(), FlowStyle::Streamlines);
  EXPECT_TRUE(window->map()->streamlines()->visible());
  EXPECT_GT(window->map()->streamlines()->lineCount(), 20);
  EXPECT_NE(mapImage(), before) << "the map looks the same";
  // The Currents toggle takes them off, and back.
  QAction* currents = currentsToggle();
  ASSERT_TRUE(currents);
  currents->setChecked(false);
  EXPECT_FALSE(window->map()->streamlines()->visible());
  currents->setChecked(true);
  EXPECT_TRUE(window->map()->streamlines()->visible());
}

TEST_F(FlowTest, ParticlesMoveWithTheCurrentOnWaterOnlyWhileSeen) {
  QAction* particles = flowAction(QObject::tr("&Particles"));
  ASSERT_TRUE(particles);
  particles->trigger();
  ParticlesItem* item = window->map()->particles();
  EXPECT_TRUE(item->running());
  const int frames = item->framesDrawn();
  QTest::qWait(400);
  EXPECT_GE(item->framesDrawn(), frames + 3) << "the particles do not move";
  EXPECT_GT(item->particleCount(), 100);
  const FlowField& field = *window->field();
  const int t = window->map()->timeIndex();
  // Every particle is on water; one frame on, each has moved the way the current goes there.
  const std::vector<Vec2> before = item->positions();
  ASSERT_GT(before.size(), 100u);
  for (const Vec2& p : before) ASSERT_TRUE(field.isWater(p.x, p.y)) << p.x << ", " << p.y;
  item->setRunning(false);
  const std::vector<Vec2> start = item->positions();
  item->advance();
  const std::vector<Vec2> after = item->positions();
  int along = 0, compared = 0;
  for (size_t k = 0; k < std::min(start.size(), after.size()); ++k) {
    const Vec2 d{after[k].x - start[k].x, after[k].y - start[k].y};
    const double moved = std::hypot(d.x, d.y);
    if (moved == 0.0 || moved > 5000.0) continue;  // sown again elsewhere
    const Vec2 v = field.velocity(start[k].x, start[k].y, t);
    if (std::hypot(v.x, v.y) < 0.02) continue;
    ++compared;
    if (d.x * v.x + d.y * v.y > 0.9 * moved * std::hypot(v.x, v.y)) ++along;
  }
  ASSERT_GT(compared, 50);
  EXPECT_GE(along, compared * 95 / 100) << along << " of " << compared << " went with the current";
  // Hidden, they stop; another style stops them too.
  item->setRunning(true);
  window->map()->hide();
  EXPECT_FALSE(item->running());
  window->map()->show();
  EXPECT_TRUE(item->running());
  flowAction(QObject::tr("&Arrows"))->trigger();
  EXPECT_FALSE(item->running());
  EXPECT_FALSE(item->visible());
}

TEST_F(FlowTest, ExportsDrawTheFlowTheMapShows) {
  QTemporaryDir dir;
  auto svgPaths = [&](const QString& name) {
    const QString path = dir.filePath(name);
    QString error;
    EXPECT_TRUE(window->exportMap(path, &error)) << error.toStdString();
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    return QString::fromUtf8(f.readAll()).count(QStringLiteral("<path"));
  };
  QAction* currents = currentsToggle();
  ASSERT_TRUE(currents);
  currents->setChecked(false);
  const int bare = svgPaths("bare.svg");
  currents->setChecked(true);
  flowAction(QObject::tr("&Streamlines"))->trigger();
  EXPECT_GT(svgPaths("lines.svg"), bare) << "the streamlines are not in the SVG";
  flowAction(QObject::tr("&Particles"))->trigger();
  QTest::qWait(300);
  EXPECT_GT(svgPaths("particles.svg"), bare) << "the particles are not in the SVG";
  const QString png = dir.filePath("particles.png");
  QString error;
  ASSERT_TRUE(window->exportMap(png, &error)) << error.toStdString();
  EXPECT_FALSE(QImage(png).isNull());
}

TEST_F(FlowTest, TheChosenStyleIsKeptForTheNextStart) {
  flowAction(QObject::tr("&Streamlines"))->trigger();
  window->close();
  window.reset();
  MainWindow again;
  again.setQuietErrors(true);
  again.loadSettings();  // as the app starts
  EXPECT_EQ(again.map()->flowStyle(), FlowStyle::Streamlines);
  test::waitFor([&] { return !again.restoring(); });
  QSettings().remove("view/flow");
}

}  // namespace
}  // namespace oceanrl::ui
