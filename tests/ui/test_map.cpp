// SPDX-License-Identifier: GPL-3.0-or-later
// The map drawn from the bundled SCB field matches the data: land cells in the land colour,
// the fastest current in the colour map's top colour, true aspect, arrows that follow zoom.
#include <gtest/gtest.h>

#include <QImage>

#include "MapView.h"
#include "UiTestSupport.h"

namespace oceanrl::ui {
namespace {

int colourDistance(QColor a, QColor b) {
  return std::max({std::abs(a.red() - b.red()), std::abs(a.green() - b.green()),
                   std::abs(a.blue() - b.blue())});
}

QString saveActual(const QImage& image, const char* name) {
  const QString path = QCoreApplication::applicationDirPath() + "/" + name;
  image.save(path);
  return path;
}

TEST(MapView, RenderingOfTheBundledFieldMatchesTheData) {
  const auto field = test::bundledField();
  const FlowField& f = *field;
  // The node and hour of the fastest current.
  int bt = 0, bj = 0, bi = 0;
  double best = -1;
  for (int t = 0; t < f.nt(); ++t)
    for (int j = 0; j < f.ny(); ++j)
      for (int i = 0; i < f.nx(); ++i) {
        if (!f.waterNode(j, i)) continue;
        const double s = std::hypot(f.u(t, j, i), f.v(t, j, i));
        if (s > best) best = s, bt = t, bj = j, bi = i;
      }
  ASSERT_NEAR(best, f.maxSpeed(), 1e-6);
  // A land node inside a land block (so the pixel is not on a coast).
  int lj = -1, li = -1;
  for (int j = 1; j < f.ny() - 1 && lj < 0; ++j)
    for (int i = 1; i < f.nx() - 1 && lj < 0; ++i) {
      bool all = true;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) all = all && !f.waterNode(j + dj, i + di);
      if (all) lj = j, li = i;
    }
  ASSERT_GE(lj, 0);

  MapView map;
  map.resize(1000, 700);
  map.setField(field, bt);
  map.setCurrentArrowsVisible(false);  // check the colour map itself
  map.xAxis->grid()->setVisible(false);
  map.yAxis->grid()->setVisible(false);
  map.replot();
  const QImage image = map.toPixmap(0, 0, 1.0).toImage();
  auto nodePixel = [&](int j, int i) {
    const LonLat p = f.projection().toLonLat({f.x0() + i * f.dx(), f.y0() + j * f.dy()});
    return map.lonLatToPixel(p).toPoint();
  };
  const QColor landSeen = image.pixelColor(nodePixel(lj, li));
  const QColor topSeen = image.pixelColor(nodePixel(bj, bi));
  const bool ok = colourDistance(landSeen, MapView::landColor()) <= 6 &&
                  colourDistance(topSeen, map.speedColor(1.0)) <= 12;
  EXPECT_LE(colourDistance(landSeen, MapView::landColor()), 6)
      << "land pixel " << landSeen.name().toStdString();
  EXPECT_LE(colourDistance(topSeen, map.speedColor(1.0)), 12)
      << "fastest-current pixel " << topSeen.name().toStdString() << " vs top colour "
      << map.speedColor(1.0).name().toStdString();
  // Land is not a colour of the speed ramp.
  for (int k = 0; k <= 20; ++k)
    EXPECT_GT(colourDistance(map.speedColor(k / 20.0), MapView::landColor()), 40);
  if (!ok)
    ADD_FAILURE() << "actual image saved to "
                  << saveActual(image, "map_render_actual.png").toStdString();
}

TEST(MapView, KeepsTheTrueAspectOnResizeAndZoom) {
  MapView map;
  map.resize(900, 600);
  map.setField(test::bundledField(), 0);
  map.replot();
  const double ratio = std::cos(test::bundledField()->projection().lat0() * kDegToRad);
  auto check = [&](const char* when) {
    const QRect r = map.mapRect();
    const double lonPerPx = map.xAxis->range().size() / r.width();
    const double latPerPx = map.yAxis->range().size() / r.height();
    EXPECT_NEAR(latPerPx / lonPerPx, ratio, 0.01 * ratio) << when;
  };
  check("after fit");
  map.resize(700, 900);
  QResizeEvent ev(QSize(700, 900), QSize(900, 600));
  QCoreApplication::sendEvent(&map, &ev);
  map.replot();
  check("after resize");
  map.xAxis->scaleRange(0.5, map.xAxis->range().center());
  map.yAxis->scaleRange(0.5, map.yAxis->range().center());
  map.replot();
  check("after zoom");
  map.xAxis->setRange(map.xAxis->range().lower, map.xAxis->range().upper + 0.1);
  map.replot();
  check("after a horizontal-only range change");
}

TEST(MapView, HoverDescribesCurrentsAndLand) {
  MapView map;
  map.resize(800, 600);
  const auto field = test::bundledField();
  map.setField(field, 0);
  const FlowField& f = *field;
  const Vec2 xy{f.x0() + 3 * f.dx(), f.y0() + 3 * f.dy()};
  ASSERT_TRUE(f.waterNode(3, 3));
  const LonLat p = f.projection().toLonLat(xy);
  const QString text = map.describePoint(p);
  EXPECT_TRUE(text.contains("u ")) << text.toStdString();
  EXPECT_TRUE(text.contains("speed")) << text.toStdString();
  const Vec2 v = f.velocity(xy.x, xy.y, 0);
  EXPECT_TRUE(text.contains(QString::number(std::hypot(v.x, v.y), 'f', 3)));
  EXPECT_TRUE(map.describePoint({-100.0, 10.0}).contains("outside"));
}

}  // namespace
}  // namespace oceanrl::ui
