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

// The GSHHG shoreline (ocean/Shoreline.h) over the field's lon/lat box, from the installed
// file that suits its size; empty when none is installed or the file cannot be read, and
// then `*source` says why. `*source` names the file otherwise.
std::vector<QPolygonF> gshhgShorelineOf(const FlowField& field, QString* source);

// Land as filled coastline polygons in the land colour, and the nodes without data as grey
// hatching, drawn over the current raster (whose cells without data are transparent).
// Threading: GUI thread only.
class CoastItem : public QCPAbstractItem {
 public:
  explicit CoastItem(QCustomPlot* plot);
  void setField(const FlowField* field);  // nullptr: nothing; reads the masks at once
  // A real shoreline (lon/lat polylines, e.g. GSHHG's) drawn as a line over the model's
  // land, clipped to the grid; empty: none.
  void setShoreline(std::vector<QPolygonF> lines) { shoreline_ = std::move(lines); }
  const std::vector<QPolygonF>& shoreline() const { return shoreline_; }
  void setShorelineVisible(bool on) { shorelineVisible_ = on; }
  // No-go areas (--no-go): each its outer ring and holes in lon/lat, hatched in red.
  void setNoGo(std::vector<std::vector<QPolygonF>> areas) { noGo_ = std::move(areas); }
  const std::vector<std::vector<QPolygonF>>& noGo() const { return noGo_; }
  static QColor noGoColor() { return QColor(196, 32, 38); }
  bool shorelineShown() const { return shorelineVisible_ && !shoreline_.empty(); }
  double selectTest(const QPointF&, bool, QVariant*) const override { return -1; }
  // Paints into the screen buffer (not exports): the field layer's redraws.
  int screenPaints() const { return screenPaints_; }

  static QColor landColor() { return QColor(214, 196, 152); }
  static QColor coastColor() { return QColor(150, 128, 84); }
  static QColor noDataColor() { return QColor(226, 228, 232); }
  static QColor hatchColor() { return QColor(150, 154, 162); }
  static QColor shorelineColor() { return QColor(38, 52, 74); }
  // The no-data look in any rectangle (the legend draws it too).
  static void paintNoData(QPainter* p, const QPainterPath& area);

 protected:
  void draw(QCPPainter* painter) override;

 private:
  QPainterPath toPixels(const std::vector<QPolygonF>& loops) const;
  std::vector<QPolygonF> land_, noData_;      // in lon/lat
  std::vector<QPolygonF> shoreline_;          // open polylines, lon/lat
  std::vector<std::vector<QPolygonF>> noGo_;  // rings per area, lon/lat
  bool shorelineVisible_ = false;             // View > GSHHG shoreline
  QRectF bounds_;                             // lon/lat of the half-cell border
  int screenPaints_ = 0;
};

}  // namespace oceanrl::ui
