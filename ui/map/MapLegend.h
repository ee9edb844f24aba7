// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <qcustomplot.h>

#include <functional>
#include <initializer_list>

#include "ocean/FlowField.h"

namespace oceanrl::ui {

// A legend entry for what is not a plottable (end points, greedy-action arrows and dots,
// land, no data): an icon drawn by a function and a name, laid out like QCustomPlot's own.
class SymbolLegendItem : public QCPAbstractLegendItem {
 public:
  using Icon = std::function<void(QCPPainter*, const QRectF&)>;
  SymbolLegendItem(QCPLegend* legend, const QString& name, Icon icon);
  const QString& name() const { return name_; }

 protected:
  void draw(QCPPainter* painter) override;
  QSize minimumOuterSizeHint() const override;

 private:
  QString name_;
  Icon icon_;
};

// The corner of `area` (pixels) for a box of `size` whose `score` (how much it would cover:
// data, paths, markers) is lowest; ties keep the earlier of top left, top right, bottom left,
// bottom right.
Qt::Alignment emptiestCorner(const QRect& area, const QSize& size, int margin,
                             const std::function<double(const QRectF&)>& score);

// The legend entries of the end points of past episodes and of the greedy-action overlay
// (arrows, and the dots where the greedy action is to hold still).
void addEndPointEntries(QCPLegend* legend);
void addGreedyActionEntries(QCPLegend* legend);
class CoastItem;
// The obstacles drawn besides the model's land: the real shoreline, the clearance band,
// shallow water and the no-go areas, those that `coast` shows.
void addObstacleEntries(QCPLegend* legend, const CoastItem& coast);

// How much data a box at `r` (pixels) would cover on `plot`: 1 per water sample of an 8x6
// grid (land and no data count nothing) and 4 per point of the visible `curves`.
double coveredData(const QCustomPlot* plot, const QRectF& r, const FlowField& field,
                   std::initializer_list<const QCPCurve*> curves);

}  // namespace oceanrl::ui
