// SPDX-License-Identifier: GPL-3.0-or-later
#include "map/CachedItem.h"

#include <algorithm>
#include <cmath>

namespace oceanrl::ui {

void arrowPath(QPainterPath* p, QPointF from, QPointF to, double head) {
  const QPointF d = to - from;
  const double len = std::hypot(d.x(), d.y());
  p->moveTo(from);
  p->lineTo(to);
  if (len < 1e-6) return;
  const QPointF u = d / len;
  const QPointF n(-u.y(), u.x());
  const double h = std::min(head, 0.6 * len);
  p->moveTo(to - u * h + n * (0.5 * h));
  p->lineTo(to);
  p->lineTo(to - u * h - n * (0.5 * h));
}

void CachedItem::draw(QCPPainter* painter) {
  const QRect r = clipRect();
  if (!onScreen(painter) || r.isEmpty()) {
    paintAll(painter);
    return;
  }
  const double dpr = parentPlot()->bufferDevicePixelRatio();
  const QCPRange xr = parentPlot()->xAxis->range(), yr = parentPlot()->yAxis->range();
  const bool same =
      !dirty_ && !cache_.isNull() && r == rect_ && xr == xRange_ && yr == yRange_ && dpr == dpr_;
  if (!same) {
    cache_ = QImage((QSizeF(r.size()) * dpr).toSize(), QImage::Format_ARGB32_Premultiplied);
    cache_.setDevicePixelRatio(dpr);
    cache_.fill(Qt::transparent);
    QCPPainter cp(&cache_);
    cp.translate(-r.topLeft());
    paintAll(&cp);
    rect_ = r;
    xRange_ = xr;
    yRange_ = yr;
    dpr_ = dpr;
    dirty_ = false;
  } else if (hasIncrement()) {
    QCPPainter cp(&cache_);
    cp.translate(-r.topLeft());
    paintIncrement(&cp);
  }
  painter->drawImage(r.topLeft(), cache_);
}

}  // namespace oceanrl::ui
