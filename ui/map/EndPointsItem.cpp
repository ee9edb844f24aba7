// SPDX-License-Identifier: GPL-3.0-or-later
#include "map/EndPointsItem.h"

namespace oceanrl::ui {
namespace {

constexpr int kMaxEndPoints = 20000;
constexpr double kRadius = 2.6;
constexpr double kHalfSprite = 3.5;

QColor fillOf(bool reached) {
  return reached ? QColor(255, 255, 255, 190) : QColor(235, 40, 40, 190);
}

QImage sprite(bool reached) {
  QImage img(7, 7, QImage::Format_ARGB32_Premultiplied);
  img.fill(Qt::transparent);
  QPainter p(&img);
  EndPointsItem::paintDot(&p, QPointF(kHalfSprite, kHalfSprite), reached);
  return img;
}

}  // namespace

EndPointsItem::EndPointsItem(QCustomPlot* plot)
    : CachedItem(plot), hit_(sprite(true)), miss_(sprite(false)) {}

void EndPointsItem::paintDot(QPainter* p, QPointF c, bool reached) {
  p->setRenderHint(QPainter::Antialiasing);
  p->setPen(QPen(QColor(0, 0, 0, 130), 1.0));
  p->setBrush(fillOf(reached));
  p->drawEllipse(c, kRadius, kRadius);
}

void EndPointsItem::add(const std::vector<EpisodeStats>& e) {
  for (const EpisodeStats& s : e) points_.push_back({s.end, s.reachedGoal});
  if (points_.size() > static_cast<size_t>(kMaxEndPoints)) {
    // Drop the oldest tenth at once, so the full redraw this needs is rare.
    const size_t drop = points_.size() - kMaxEndPoints * 9 / 10;
    points_.erase(points_.begin(), points_.begin() + static_cast<long>(drop));
    invalidate();
  }
}

void EndPointsItem::clear() {
  points_.clear();
  invalidate();
}

int EndPointsItem::countIn(const QRectF& r) const {
  int n = 0;
  for (const Point& p : points_) n += r.contains(pixel(p));
  return n;
}

void EndPointsItem::draw(QCPPainter* painter) {
  if (onScreen(painter)) ++screenPaints_;
  CachedItem::draw(painter);
}

void EndPointsItem::paintAll(QCPPainter* painter) {
  if (painter->modes() & QCPPainter::pmVectorized) {
    for (const Point& p : points_) paintDot(painter, pixel(p), p.reached);
  } else {
    paintRange(painter, 0);
  }
  // Only a paint into the screen cache counts as drawn (exports paint separately).
  if (onScreen(painter)) drawn_ = points_.size();
}

void EndPointsItem::paintIncrement(QCPPainter* painter) {
  paintRange(painter, drawn_);
  drawn_ = points_.size();
}

QPointF EndPointsItem::pixel(const Point& p) const {
  return QPointF(parentPlot()->xAxis->coordToPixel(p.at.lon),
                 parentPlot()->yAxis->coordToPixel(p.at.lat));
}

void EndPointsItem::paintRange(QCPPainter* painter, size_t from) {
  for (size_t k = from; k < points_.size(); ++k)
    painter->drawImage(pixel(points_[k]) - QPointF(kHalfSprite, kHalfSprite),
                       points_[k].reached ? hit_ : miss_);
}

}  // namespace oceanrl::ui
