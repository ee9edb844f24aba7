// SPDX-License-Identifier: GPL-3.0-or-later
// An exported map's caption (file, hour, depth, mission, optimality gap) is whole in PNG, PDF
// and SVG: laid out for the export, its text's bounding box lies inside its row and the row
// inside the image, however narrow the image.
#include <gtest/gtest.h>
#include <qcustomplot.h>

#include <QFontMetrics>
#include <QTemporaryDir>

#include "MainWindow.h"
#include "MapView.h"
#include "PlotExport.h"
#include "UiTestSupport.h"

namespace oceanrl::ui {
namespace {

struct CaptionSeen {
  bool found = false;
  QRect viewport, outer, rect, text;
  QString caption;
};

// Exports the map at w x h to `path`, noting the caption's layout as the export lays it out.
CaptionSeen exportAndWatch(MapView* map, const QString& path, int w, int h) {
  CaptionSeen seen;
  const QMetaObject::Connection c = QObject::connect(map, &QCustomPlot::afterLayout, [&] {
    for (QCPLayoutElement* e : map->plotLayout()->elements(true)) {
      auto* t = qobject_cast<QCPTextElement*>(e);
      if (!t || !t->text().contains("gap")) continue;
      seen.found = true;
      seen.viewport = map->viewport();
      seen.outer = t->outerRect();
      seen.rect = t->rect();
      seen.caption = t->text();
      seen.text = QFontMetrics(t->font()).boundingRect(t->rect(), t->textFlags(), t->text());
    }
  });
  QString error;
  EXPECT_TRUE(savePlot(map, path, &error, w, h)) << error.toStdString();
  QObject::disconnect(c);
  return seen;
}

TEST(ExportCaption, TheCaptionIsInsideTheImageInEveryFormat) {
  auto window = test::firstStartWindow<MainWindow>();
  ASSERT_TRUE(window->field()) << window->lastError().toStdString();
  MapView* map = window->map();
  const QString note = "optimality gap 1.024 (greedy 169 steps / time-optimal 165 steps)";
  map->setCaptionNote(note);
  QTemporaryDir dir;
  for (const char* suffix : {"png", "pdf", "svg"})
    for (const QSize size : {QSize(640, 480), QSize(1200, 800)}) {
      SCOPED_TRACE(std::string(suffix) + " " + std::to_string(size.width()));
      const CaptionSeen seen =
          exportAndWatch(map, dir.filePath(QString("map.") + suffix), size.width(), size.height());
      ASSERT_TRUE(seen.found) << "the export has its caption";
      EXPECT_EQ(seen.viewport, QRect(QPoint(0, 0), size));
      EXPECT_TRUE(seen.viewport.contains(seen.outer)) << "row inside the image";
      EXPECT_TRUE(seen.rect.contains(seen.text))
          << "text " << seen.text.width() << "x" << seen.text.height() << " in a row "
          << seen.rect.width() << "x" << seen.rect.height();
      // Nothing left out: the file name first, the gap last.
      const QString whole = QString(seen.caption).replace('\n', "  ·  ");
      EXPECT_EQ(whole, map->caption());
      EXPECT_TRUE(seen.caption.endsWith(note));
      EXPECT_TRUE(seen.caption.startsWith("caroms_scb"));
    }
}

}  // namespace
}  // namespace oceanrl::ui
