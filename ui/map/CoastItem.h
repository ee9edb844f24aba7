// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <qcustomplot.h>

#include <QPolygonF>
#include <cstdint>
#include <vector>

#include "ocean/FlowField.h"

namespace oceanrl::ui {

// The closed outlines of the nodes where mask[j * nx + i] != 0, by marching squares at the
// grid resolution: each outline vertex lies half way between a node inside and one outside
// (or on the half-cell border around the grid), so a coast runs straight or at 45 degrees
// instead of along cell blocks. Saddles keep diagonal inside nodes apart. Vertices are in
// node units (node (i, j) at (i, j)). Filled with the odd-even rule, the loops give the
// region with its holes (lakes, islands).
std::vector<QPolygonF> maskOutlines(const std::vector<std::uint8_t>& mask, int nx, int ny);

// Land as filled coastline polygons in the land colour, and the nodes without data as grey
// hatching, drawn over the current raster (whose cells without data are transparent).
// Threading: GUI thread only.
class CoastItem : public QCPAbstractItem {
 public:
  explicit CoastItem(QCustomPlot* plot);
  void setField(const FlowField* field);  // nullptr: nothing; reads the masks at once
  double selectTest(const QPointF&, bool, QVariant*) const override { return -1; }
  // Paints into the screen buffer (not exports): the field layer's redraws.
  int screenPaints() const { return screenPaints_; }

  static QColor landColor() { return QColor(214, 196, 152); }
  static QColor coastColor() { return QColor(150, 128, 84); }
  static QColor noDataColor() { return QColor(226, 228, 232); }
  static QColor hatchColor() { return QColor(150, 154, 162); }
  // The no-data look in any rectangle (the legend draws it too).
  static void paintNoData(QPainter* p, const QPainterPath& area);

 protected:
  void draw(QCPPainter* painter) override;

 private:
  QPainterPath toPixels(const std::vector<QPolygonF>& loops) const;
  std::vector<QPolygonF> land_, noData_;  // in lon/lat
  QRectF bounds_;                         // lon/lat of the half-cell border
  int screenPaints_ = 0;
};

}  // namespace oceanrl::ui
