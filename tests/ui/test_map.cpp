// SPDX-License-Identifier: GPL-3.0-or-later
// The map drawn from the bundled SCB field matches the data: land cells in the land colour,
// the fastest current in the colour map's top colour, true aspect, arrows that follow zoom.
#include <gtest/gtest.h>

#include <QImage>
#include <QTemporaryDir>

#include "MapView.h"
#include "PlotExport.h"
#include "UiTestSupport.h"
#include "map/CoastItem.h"
#include "map/MapLegend.h"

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

// 24 x 14 nodes, 1 km apart: land where i < 6, no data where i >= 18, water between with a
// uniform eastward current of 0.5 m/s.
std::shared_ptr<const FlowField> threeKindField() {
  auto f = std::make_shared<FlowField>(24, 14, 2, -11500.0, -6500.0, 1000.0, 1000.0,
                                       LocalProjection(-120.0, 34.0));
  for (int j = 0; j < f->ny(); ++j)
    for (int i = 0; i < f->nx(); ++i) {
      const bool water = i >= 6 && i < 18;
      f->setWaterNode(j, i, water);
      f->setNoDataNode(j, i, i >= 18);
      for (int t = 0; t < f->nt(); ++t) f->u(t, j, i) = water ? 0.5f : 0.0f;
    }
  return f;
}

std::vector<PathPoint> pathAcross(const FlowField& f, int j, int iFrom, int iTo) {
  std::vector<PathPoint> path;
  for (int i = iFrom; i <= iTo; ++i) {
    PathPoint p;
    p.position = f.projection().toLonLat({f.x0() + i * f.dx(), f.y0() + j * f.dy()});
    path.push_back(p);
  }
  return path;
}

// The map at 900 x 600 px with a path across the water of `field`.
void showWithPath(MapView& map, const std::shared_ptr<const FlowField>& field) {
  map.resize(900, 600);
  map.setField(field, 0);
  map.setCurrentPath(pathAcross(*field, 7, 7, 16));
}

int pixelsNear(const QImage& image, QColor c, int tolerance, QRect within = {}) {
  const QRect r = within.isNull() ? image.rect() : within.intersected(image.rect());
  int n = 0;
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x)
      n += colourDistance(image.pixelColor(x, y), c) <= tolerance;
  return n;
}

TEST(MapView, ExportedImageShowsLandNoDataWaterAndThePathApart) {
  const auto field = threeKindField();
  MapView map;
  map.resize(900, 600);
  map.setField(field, 0);
  map.setCurrentArrowsVisible(false);
  map.xAxis->grid()->setVisible(false);
  map.yAxis->grid()->setVisible(false);
  map.setCurrentPath(pathAcross(*field, 7, 7, 16));
  map.replot();
  QTemporaryDir dir;
  const QString file = dir.filePath("map.png");
  QString error;
  ASSERT_TRUE(savePlot(&map, file, &error, 0, 0, 1.0)) << error.toStdString();
  QImage image(file);
  ASSERT_FALSE(image.isNull());
  image = image.convertToFormat(QImage::Format_RGB32);
  // The columns of the map (the export adds a caption row, so find them by colour).
  const QColor water = map.speedColor(1.0), path(255, 159, 28);
  const int landPx = pixelsNear(image, MapView::landColor(), 6);
  const int waterPx = pixelsNear(image, water, 12);
  const int noDataPx = pixelsNear(image, CoastItem::noDataColor(), 4) +
                       pixelsNear(image, CoastItem::hatchColor(), 4);
  const int pathPx = pixelsNear(image, path, 20);
  EXPECT_GT(landPx, 5000) << "land";
  EXPECT_GT(waterPx, 5000) << "water";
  EXPECT_GT(noDataPx, 5000) << "no data";
  EXPECT_GT(pathPx, 100) << "path";
  // Land on the left third, no data on the right third, never the other way round.
  const QRect left(0, 0, image.width() / 3, image.height());
  const QRect right(2 * image.width() / 3, 0, image.width() / 3, image.height());
  EXPECT_GT(pixelsNear(image, MapView::landColor(), 6, left), landPx * 9 / 10);
  EXPECT_EQ(pixelsNear(image, MapView::landColor(), 6, right), 0);
  EXPECT_EQ(pixelsNear(image, CoastItem::hatchColor(), 4, left), 0);
  EXPECT_GT(pixelsNear(image, CoastItem::hatchColor(), 4, right), 500);
  if (HasFailure())
    ADD_FAILURE() << "actual image saved to "
                  << saveActual(image, "map_kinds_actual.png").toStdString();
}

// View > GSHHG shoreline draws the real coast as a line over the model's land, and only
// when asked: the exported map gains the shoreline colour along the coast.
TEST(MapView, TheGshhgShorelineIsDrawnOverTheLandWhenAskedFor) {
  MapView map;
  map.resize(900, 600);
  map.setField(test::bundledField(), 0);
  if (!map.hasShoreline())
    GTEST_SKIP() << map.shorelineSource().toStdString()
                 << " (packaging/install-deps.sh installs it)";
  EXPECT_TRUE(map.shorelineSource().contains("binned_GSHHS_"))
      << map.shorelineSource().toStdString();
  map.setCurrentArrowsVisible(false);
  auto shorelinePixels = [&](const char* name) {
    map.replot();
    QTemporaryDir dir;
    const QString file = dir.filePath(name);
    QString error;
    EXPECT_TRUE(savePlot(&map, file, &error, 0, 0, 1.0)) << error.toStdString();
    return pixelsNear(QImage(file).convertToFormat(QImage::Format_RGB32),
                      CoastItem::shorelineColor(), 10);
  };
  const int hidden = shorelinePixels("hidden.png");
  map.setShorelineVisible(true);
  const int shown = shorelinePixels("shown.png");
  EXPECT_GT(shown, hidden + 300) << "hidden " << hidden << ", shown " << shown;
}

TEST(MapView, HoverSaysNoDataWhereTheFileHasNone) {
  const auto field = threeKindField();
  MapView map;
  map.resize(800, 600);
  map.setField(field, 0);
  const FlowField& f = *field;
  auto at = [&](int i, int j) {
    return f.projection().toLonLat({f.x0() + i * f.dx(), f.y0() + j * f.dy()});
  };
  EXPECT_TRUE(map.describePoint(at(2, 5)).endsWith("land"))
      << map.describePoint(at(2, 5)).toStdString();
  EXPECT_TRUE(map.describePoint(at(20, 5)).endsWith("no data"));
  EXPECT_TRUE(map.describePoint(at(10, 5)).contains("speed 0.500"));
}

TEST(MapView, RotatedRomsGridIsNoDataOutsideAndLandOnTheMask) {
  // DOPPIO's grid is rotated ~36 degrees: the corners of its bounding box hold no data.
  const FlowField f = loadFlowField(
      std::string(OCEANRL_SOURCE_DIR) + "/data/roms_doppio_gulf_of_maine_his_20171101.nc",
      SliceRequest{});
  EXPECT_EQ(f.nodeKind(0, 0), FlowField::NodeKind::NoData);
  EXPECT_EQ(f.nodeKind(f.ny() - 1, f.nx() - 1), FlowField::NodeKind::NoData);
  int land = 0, water = 0;
  for (int j = 0; j < f.ny(); ++j)
    for (int i = 0; i < f.nx(); ++i) {
      land += f.nodeKind(j, i) == FlowField::NodeKind::Land;
      water += f.nodeKind(j, i) == FlowField::NodeKind::Water;
    }
  EXPECT_GT(land, 0);
  EXPECT_GT(water, land);
  MapView map;
  map.resize(800, 600);
  map.setField(std::make_shared<FlowField>(f), 0);
  const LonLat corner = f.projection().toLonLat({f.x0(), f.y0()});
  EXPECT_TRUE(map.describePoint(corner).endsWith("no data"))
      << map.describePoint(corner).toStdString();
}

TEST(MapView, LegendNamesEndPointsAndGreedyActions) {
  const auto field = threeKindField();
  MapView map;
  map.resize(900, 600);
  map.setField(field, 0);
  PolicyOverlay o;
  o.nx = o.ny = 2;
  o.lonMin = o.latMin = 0;
  o.lonMax = o.latMax = 1;
  o.value = {0, 1, 2, 3};
  const LonLat c = field->projection().toLonLat({0.0, 0.0});
  o.arrows = {{c, 1.0, 0.0}, {c, 0.0, 0.0}};
  map.setPolicyOverlay(o);
  map.setPolicyArrowsVisible(true);
  EpisodeStats e;
  e.end = c;
  e.reachedGoal = true;
  map.addEndPoints({e});
  QStringList names;
  for (int k = 0; k < map.legend->itemCount(); ++k)
    if (auto* item = dynamic_cast<const SymbolLegendItem*>(map.legend->item(k)))
      names << item->name();
  EXPECT_TRUE(names.contains("Greedy action")) << names.join(", ").toStdString();
  EXPECT_TRUE(names.contains("Greedy action: hold still"));
  EXPECT_TRUE(names.contains("End: goal reached"));
  EXPECT_TRUE(names.contains("End: goal missed"));
}

TEST(MapView, LegendGoesToTheCornerThatCoversLeastData) {
  // Land on the left: the legend sits over land, not over the water on the right.
  const auto field = threeKindField();
  MapView map;
  showWithPath(map, field);
  map.replot();
  EXPECT_TRUE(map.axisRect()->insetLayout()->insetAlignment(0) & Qt::AlignLeft);
}

TEST(MapView, PathOnlyUpdatesDoNotRedrawTheFieldLayer) {
  const auto field = threeKindField();
  MapView map;
  showWithPath(map, field);
  EpisodeStats first;
  first.end = field->projection().toLonLat({0.0, 0.0});
  map.addEndPoints({first});  // the legend gains its entries: a full redraw
  map.replot();
  const MapView::Redraws before = map.redraws();
  for (int k = 0; k < 5; ++k) {
    map.setCurrentPath(pathAcross(*field, 5 + k, 7, 12 + k));
    EpisodeStats e;
    e.end = field->projection().toLonLat({0.0, 0.0});
    map.addEndPoints({e});
    map.replot(QCustomPlot::rpImmediateRefresh);
  }
  const MapView::Redraws after = map.redraws();
  EXPECT_EQ(after.field, before.field);
  EXPECT_EQ(after.paths, before.paths + 5);
  map.setTimeIndex(1);
  map.replot();
  EXPECT_EQ(map.redraws().field, after.field + 1);  // a new hour redraws the field
}

TEST(MapView, CaptionNamesFileHourDepthMissionAndNote) {
  MapView map;
  map.resize(800, 600);
  map.setField(test::bundledField(), 3);
  map.setMission({-118.3, 33.6}, {-118.2, 33.65}, 500.0);
  map.setMissionVisible(true);
  map.setCaptionNote("optimality gap 1.042");
  const QString c = map.caption();
  EXPECT_TRUE(c.contains("caroms_scb_san_pedro_bay_surface_20220101.nc")) << c.toStdString();
  EXPECT_TRUE(c.contains("hour 3"));
  EXPECT_TRUE(c.contains("UTC"));
  EXPECT_TRUE(c.contains("surface"));
  EXPECT_TRUE(c.contains("-118.3000, 33.6000"));
  EXPECT_TRUE(c.contains("optimality gap 1.042"));
}

}  // namespace
}  // namespace oceanrl::ui

namespace oceanrl::ui {
namespace {

// The outlines of one value of a raster (the obstacle set's kinds): a 3 x 3 block of the
// value is one loop with its corners cut (8 vertices, every straight run one edge), a second
// value beside it is not included, and a hole of another value inside a block is a second
// loop (odd-even).
TEST(MapView, ValueOutlinesAreTheCellsOfOneValueWithStraightRunsMerged) {
  const int nx = 9, ny = 7;
  std::vector<std::uint8_t> v(nx * ny, 0);
  auto at = [&](int i, int j) -> std::uint8_t& { return v[static_cast<size_t>(j) * nx + i]; };
  for (int j = 1; j <= 3; ++j)
    for (int i = 1; i <= 3; ++i) at(i, j) = 3;
  at(4, 2) = 5;  // another kind beside the block
  std::vector<QPolygonF> loops = valueOutlines(v, nx, ny, 3);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 8);
  // The area of the loop: the 3 x 3 square of half-cell borders, less four corner triangles.
  auto area = [](const QPolygonF& p) {
    double s = 0;
    for (int k = 0; k < p.size(); ++k) {
      const QPointF a = p[k], b = p[(k + 1) % p.size()];
      s += a.x() * b.y() - b.x() * a.y();
    }
    return std::abs(s) / 2;
  };
  EXPECT_DOUBLE_EQ(area(loops[0]), 9.0 - 4 * 0.125);
  for (const QPointF& p : loops[0]) {
    EXPECT_GE(p.x(), 0.5);
    EXPECT_LE(p.x(), 3.5);
  }
  // A 5 x 5 block with its centre of another value: an outer loop and a hole.
  std::fill(v.begin(), v.end(), 0);
  for (int j = 1; j <= 5; ++j)
    for (int i = 2; i <= 6; ++i) at(i, j) = 3;
  at(4, 3) = 1;
  loops = valueOutlines(v, nx, ny, 3);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(valueOutlines(v, nx, ny, 1).size(), 1u);
  EXPECT_TRUE(valueOutlines(v, nx, ny, 7).empty());
}

}  // namespace
}  // namespace oceanrl::ui
