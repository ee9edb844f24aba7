// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <qcustomplot.h>

#include <QPolygonF>
#include <cstdint>
#include <vector>

#include "map/ObstacleOutlines.h"
#include "ocean/FlowField.h"

namespace oceanrl::ui {

// The closed outlines of the nodes where mask[j * nx + i] != 0, by marching squares at the
// grid resolution: each outline vertex lies half way between a node inside and one outside
// (or on the half-cell border around the grid), so a coast runs straight or at 45 degrees
// instead of along cell blocks. Saddles keep diagonal inside nodes apart. Vertices are in
// node units (node (i, j) at (i, j)). Filled with the odd-even rule, the loops give the
// region with its holes (lakes, islands).
std::vector<QPolygonF> maskOutlines(const std::vector<std::uint8_t>& mask, int nx, int ny);
// The same outlines for the nodes where values[j * nx + i] == value, with the vertices of
// straight runs dropped (one edge per run).
std::vector<QPolygonF> valueOutlines(const std::vector<std::uint8_t>& values, int nx, int ny,
                                     std::uint8_t value);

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
  // The mission's obstacles beyond the model's land (sim/ObstacleMap, as outlines): land by
  // the real shoreline filled like land, the clearance band in orange, shallow water in blue,
  // the no-go areas hatched in red; nullptr: none. View > Obstacles shows or hides them.
  void setObstacles(std::shared_ptr<const ObstacleOutlines> o) { obstacles_ = std::move(o); }
  const ObstacleOutlines* obstacles() const { return obstacles_.get(); }
  void setObstaclesVisible(bool on) { obstaclesVisible_ = on; }
  // What is drawn of them.
  bool coastLandShown() const { return shown() && !obstacles_->coast.empty(); }
  bool clearanceShown() const { return shown() && !obstacles_->clearance.empty(); }
  bool shallowShown() const { return shown() && !obstacles_->shallow.empty(); }
  int noGoShown() const { return shown() ? static_cast<int>(obstacles_->noGo.size()) : 0; }
  static QColor noGoColor() { return QColor(196, 32, 38); }
  static QColor clearanceColor() { return QColor(236, 140, 30, 110); }
  static QColor shallowColor() { return QColor(40, 120, 200, 90); }
  static void paintNoGo(QPainter* p, const QPainterPath& area);
  static void paintShallow(QPainter* p, const QPainterPath& area);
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
  std::vector<QPolygonF> land_, noData_;  // in lon/lat
  std::vector<QPolygonF> shoreline_;      // open polylines, lon/lat
  bool shown() const { return obstaclesVisible_ && obstacles_; }
  std::shared_ptr<const ObstacleOutlines> obstacles_;
  bool obstaclesVisible_ = true;   // View > Obstacles
  bool shorelineVisible_ = false;  // View > GSHHG shoreline
  QRectF bounds_;                  // lon/lat of the half-cell border
  int screenPaints_ = 0;
};

}  // namespace oceanrl::ui
