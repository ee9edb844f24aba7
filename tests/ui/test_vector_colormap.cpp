// SPDX-License-Identifier: GPL-3.0-or-later
// The map's colour map in a vector export (PDF) is its cell image drawn straight onto the
// page, not a bitmap of three times the page: the same colour at every node as the screen
// image, and memory that follows the grid, not the page.
#include <gtest/gtest.h>

#include <QFile>
#include <QImage>
#include <QTemporaryDir>

#include "MapView.h"
#include "PlotExport.h"
#include "UiTestSupport.h"
#include "map/VectorColorMap.h"

namespace oceanrl::ui {
namespace {

int colourDistance(QColor a, QColor b) {
  return std::max({std::abs(a.red() - b.red()), std::abs(a.green() - b.green()),
                   std::abs(a.blue() - b.blue())});
}

TEST(VectorColorMap, AVectorPaintShowsTheSameCellsAsTheScreen) {
  const auto field = test::bundledField();
  const FlowField& f = *field;
  MapView map;
  map.resize(900, 700);
  map.setField(field, 0);
  map.setCurrentArrowsVisible(false);  // the colour map itself
  map.xAxis->grid()->setVisible(false);
  map.yAxis->grid()->setVisible(false);
  map.replot();
  const QImage screen = map.toPixmap(0, 0, 1.0).toImage();
  // The same plot through a painter in vector mode, as a PDF export paints it.
  QImage vector(screen.size(), QImage::Format_ARGB32_Premultiplied);
  vector.fill(Qt::white);
  {
    QCPPainter painter(&vector);
    painter.setMode(QCPPainter::pmVectorized);
    map.toPainter(&painter, screen.width(), screen.height());
  }
  int compared = 0, differ = 0;
  for (int j = 1; j < f.ny() - 1; j += 3)
    for (int i = 1; i < f.nx() - 1; i += 3) {
      const LonLat p = f.projection().toLonLat({f.x0() + i * f.dx(), f.y0() + j * f.dy()});
      const QPoint px = map.lonLatToPixel(p).toPoint();
      if (!screen.rect().contains(px)) continue;
      ++compared;
      if (colourDistance(screen.pixelColor(px), vector.pixelColor(px)) > 8) ++differ;
    }
  ASSERT_GT(compared, 50);
  EXPECT_EQ(differ, 0) << differ << " of " << compared << " nodes differ";
  if (differ > 0) {
    screen.save(QCoreApplication::applicationDirPath() + "/colormap_screen.png");
    vector.save(QCoreApplication::applicationDirPath() + "/colormap_vector.png");
  }
  EXPECT_FALSE(map.property(kDrawingIncomplete).toBool());
}

TEST(VectorColorMap, ALargePdfTakesLittleMemoryAndSpace) {
  QTemporaryDir dir;
  MapView map;
  map.resize(6000, 6000);
  map.setField(test::bundledField(), 0);
  map.replot();
  const QString path = dir.filePath("big.pdf");
  QString error;
  ASSERT_TRUE(savePlot(&map, path, &error, 6000, 6000)) << error.toStdString();
  // The old export embedded an 18000 x 18000 bitmap (about 1.3 GB to draw); the images in
  // the file now are the grid's cells and the colour bar, none near the page's size.
  QFile file(path);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QByteArray pdf = file.readAll();
  int images = 0;
  for (qsizetype at = pdf.indexOf("/Subtype /Image"); at >= 0;
       at = pdf.indexOf("/Subtype /Image", at + 1)) {
    ++images;
    const qsizetype w = pdf.indexOf("/Width ", at);
    ASSERT_GE(w, 0);
    EXPECT_LT(pdf.mid(w + 7, 8).split('\n').front().trimmed().toInt(), 1000);
  }
  EXPECT_GE(images, 1);
}

}  // namespace
}  // namespace oceanrl::ui
