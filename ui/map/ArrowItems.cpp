// SPDX-License-Identifier: GPL-3.0-or-later
#include "map/ArrowItems.h"

#include <algorithm>
#include <cmath>

namespace oceanrl::ui {
namespace {
constexpr double kArrowSpacingPx = 32.0;
}

void VectorFieldItem::setField(std::shared_ptr<const FlowField> f, int t, double maxSpeed) {
  field_ = std::move(f);
  t_ = t;
  maxSpeed_ = maxSpeed;
  invalidate();
}

void VectorFieldItem::paintAll(QCPPainter* painter) {
  if (!field_ || !(maxSpeed_ > 0.0)) return;
  QCPAxis* xa = parentPlot()->xAxis;
  QCPAxis* ya = parentPlot()->yAxis;
  const QRect r = clipRect();
  const LocalProjection& proj = field_->projection();
  QPainterPath path;
  const double maxLen = 0.9 * kArrowSpacingPx;
  // Anchor the grid to the map so arrows do not shimmer while panning.
  const double ox = std::fmod(xa->coordToPixel(proj.lon0()) - r.left(), kArrowSpacingPx);
  const double oy = std::fmod(ya->coordToPixel(proj.lat0()) - r.top(), kArrowSpacingPx);
  for (double py = r.top() + (oy < 0 ? oy + kArrowSpacingPx : oy); py < r.bottom();
       py += kArrowSpacingPx) {
    for (double px = r.left() + (ox < 0 ? ox + kArrowSpacingPx : ox); px < r.right();
         px += kArrowSpacingPx) {
      const LonLat ll{xa->pixelToCoord(px), ya->pixelToCoord(py)};
      const Vec2 xy = proj.toXY(ll);
      if (!field_->isWater(xy.x, xy.y)) continue;
      const Vec2 v = field_->velocity(xy.x, xy.y, t_);
      const double speed = std::hypot(v.x, v.y);
      if (speed <= 0.0) continue;
      const double len = std::max(4.0, maxLen * std::min(1.0, speed / maxSpeed_));
      const QPointF dir(v.x / speed, -v.y / speed);  // screen y grows downwards
      const QPointF from = QPointF(px, py) - dir * (0.5 * len);
      arrowPath(&path, from, from + dir * len, 6.0);
    }
  }
  painter->setAntialiasing(true);
  painter->setBrush(Qt::NoBrush);
  painter->setPen(QPen(QColor(20, 20, 30, 170), 3.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  painter->drawPath(path);
  painter->setPen(
      QPen(QColor(255, 255, 255, 235), 1.3, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  painter->drawPath(path);
}

void PolicyArrowsItem::setArrows(std::vector<PolicyArrow> a) {
  arrows_ = std::move(a);
  invalidate();
}

void PolicyArrowsItem::paintArrows(QCPPainter* painter, const QPainterPath& path,
                                   const QPainterPath& stays) {
  painter->setAntialiasing(true);
  painter->setBrush(Qt::NoBrush);
  painter->setPen(QPen(QColor(40, 0, 30, 200), 3.4, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  painter->drawPath(path);
  painter->drawPath(stays);
  painter->setPen(QPen(QColor(255, 80, 220), 1.6, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  painter->drawPath(path);
  painter->setBrush(QColor(255, 80, 220));
  painter->drawPath(stays);
}

void PolicyArrowsItem::paintAll(QCPPainter* painter) {
  QCPAxis* xa = parentPlot()->xAxis;
  QCPAxis* ya = parentPlot()->yAxis;
  QPainterPath path, stays;
  constexpr double kLen = 16.0;
  for (const PolicyArrow& a : arrows_) {
    const QPointF c(xa->coordToPixel(a.at.lon), ya->coordToPixel(a.at.lat));
    const double m = std::hypot(a.east, a.north);
    if (m < 1e-9) {
      stays.addEllipse(c, 2.5, 2.5);
      continue;
    }
    const QPointF dir(a.east / m, -a.north / m);
    const double len = kLen * std::max(0.5, m);
    const QPointF from = c - dir * (0.5 * len);
    arrowPath(&path, from, from + dir * len, 6.0);
  }
  paintArrows(painter, path, stays);
}

}  // namespace oceanrl::ui
