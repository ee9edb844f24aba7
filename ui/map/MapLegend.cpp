// SPDX-License-Identifier: GPL-3.0-or-later
#include "map/MapLegend.h"

#include "map/ArrowItems.h"
#include "map/CoastItem.h"
#include "map/EndPointsItem.h"

namespace oceanrl::ui {

SymbolLegendItem::SymbolLegendItem(QCPLegend* legend, const QString& name, Icon icon)
    : QCPAbstractLegendItem(legend), name_(name), icon_(std::move(icon)) {
  setSelectable(false);
}

void SymbolLegendItem::draw(QCPPainter* painter) {
  painter->setFont(mFont);
  painter->setPen(QPen(mTextColor));
  const QSize icon = mParentLegend->iconSize();
  const QRect text =
      painter->fontMetrics().boundingRect(0, 0, 0, icon.height(), Qt::TextDontClip, name_);
  const QRect iconRect(mRect.topLeft(), icon);
  const int textY = mRect.y() + qMax(0, (icon.height() - text.height()) / 2);
  painter->drawText(mRect.x() + icon.width() + mParentLegend->iconTextPadding(), textY,
                    text.width(), text.height(), Qt::TextDontClip, name_);
  painter->save();
  painter->setClipRect(iconRect, Qt::IntersectClip);
  icon_(painter, iconRect);
  painter->restore();
}

QSize SymbolLegendItem::minimumOuterSizeHint() const {
  const QSize icon = mParentLegend->iconSize();
  const QRect text =
      QFontMetrics(mFont).boundingRect(0, 0, 0, icon.height(), Qt::TextDontClip, name_);
  return QSize(icon.width() + mParentLegend->iconTextPadding() + text.width() + mMargins.left() +
                   mMargins.right(),
               qMax(text.height(), icon.height()) + mMargins.top() + mMargins.bottom());
}

Qt::Alignment emptiestCorner(const QRect& area, const QSize& size, int margin,
                             const std::function<double(const QRectF&)>& score) {
  const Qt::Alignment corners[4] = {Qt::AlignTop | Qt::AlignLeft, Qt::AlignTop | Qt::AlignRight,
                                    Qt::AlignBottom | Qt::AlignLeft,
                                    Qt::AlignBottom | Qt::AlignRight};
  Qt::Alignment best = corners[0];
  double bestScore = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double x = corners[k] & Qt::AlignLeft ? area.left() + margin
                                                : area.right() + 1 - margin - size.width();
    const double y = corners[k] & Qt::AlignTop ? area.top() + margin
                                               : area.bottom() + 1 - margin - size.height();
    const double s = score(QRectF(x, y, size.width(), size.height()));
    if (k == 0 || s < bestScore - 1e-9) {
      best = corners[k];
      bestScore = s;
    }
  }
  return best;
}

namespace {
void addSymbol(QCPLegend* legend, const char* name, SymbolLegendItem::Icon icon) {
  legend->addItem(
      new SymbolLegendItem(legend, QCoreApplication::translate("MapView", name), std::move(icon)));
}
// An entry whose name has one number: `name` with %1 for it.
void addSymbol(QCPLegend* legend, const char* name, double number, SymbolLegendItem::Icon icon) {
  legend->addItem(new SymbolLegendItem(
      legend, QCoreApplication::translate("MapView", name).arg(number, 0, 'f', 0),
      std::move(icon)));
}
}  // namespace

void addEndPointEntries(QCPLegend* legend) {
  addSymbol(legend, "End: goal reached",
            [](QCPPainter* p, const QRectF& r) { EndPointsItem::paintDot(p, r.center(), true); });
  addSymbol(legend, "End: goal missed",
            [](QCPPainter* p, const QRectF& r) { EndPointsItem::paintDot(p, r.center(), false); });
}

void addObstacleEntries(QCPLegend* legend, const CoastItem& coast) {
  if (coast.shorelineShown())
    addSymbol(legend, "Shoreline (GSHHG)", [](QCPPainter* p, const QRectF& r) {
      p->setPen(QPen(CoastItem::shorelineColor(), 1.2));
      p->drawLine(QPointF(r.left() + 2, r.center().y()), QPointF(r.right() - 2, r.center().y()));
    });
  const ObstacleOutlines* o = coast.obstacles();
  auto box = [](const QRectF& r) { return r.adjusted(3, 2, -3, -2); };
  if (coast.clearanceShown())
    addSymbol(legend, "Clearance (%1 m)", o->clearanceMetres,
              [box](QCPPainter* p, const QRectF& r) {
                p->setPen(Qt::NoPen);
                p->setBrush(CoastItem::clearanceColor());
                p->drawRect(box(r));
              });
  if (coast.shallowShown())
    addSymbol(legend, "Shallower than %1 m", o->shallowLimitMetres,
              [box](QCPPainter* p, const QRectF& r) {
                QPainterPath area;
                area.addRect(box(r));
                CoastItem::paintShallow(p, area);
              });
  if (coast.noGoShown() > 0)
    addSymbol(legend, "No-go area", [box](QCPPainter* p, const QRectF& r) {
      QPainterPath area;
      area.addRect(box(r));
      CoastItem::paintNoGo(p, area);
    });
}

void addGreedyActionEntries(QCPLegend* legend) {
  addSymbol(legend, "Greedy action", [](QCPPainter* p, const QRectF& r) {
    QPainterPath arrow;
    arrowPath(&arrow, QPointF(r.left() + 3, r.center().y()), QPointF(r.right() - 3, r.center().y()),
              6.0);
    PolicyArrowsItem::paintArrows(p, arrow, {});
  });
  addSymbol(legend, "Greedy action: hold still", [](QCPPainter* p, const QRectF& r) {
    QPainterPath dot;
    dot.addEllipse(r.center(), 2.5, 2.5);
    PolicyArrowsItem::paintArrows(p, {}, dot);
  });
}

double coveredData(const QCustomPlot* plot, const QRectF& r, const FlowField& f,
                   std::initializer_list<const QCPCurve*> curves) {
  const QCPAxis* xa = plot->xAxis;
  const QCPAxis* ya = plot->yAxis;
  double s = 0.0;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 6; ++b) {
      const LonLat ll{xa->pixelToCoord(r.left() + (a + 0.5) * r.width() / 8),
                      ya->pixelToCoord(r.top() + (b + 0.5) * r.height() / 6)};
      const Vec2 xy = f.projection().toXY(ll);
      s += f.isWater(xy.x, xy.y) ? 1.0 : 0.0;
    }
  for (const QCPCurve* c : curves) {
    if (!c->visible()) continue;
    const int n = c->data()->size(), step = std::max(1, n / 200);
    for (int k = 0; k < n; k += step) {
      const QCPCurveData& d = *(c->data()->constBegin() + k);
      s += r.contains(QPointF(xa->coordToPixel(d.key), ya->coordToPixel(d.value))) ? 4.0 * step
                                                                                   : 0.0;
    }
  }
  return s;
}

}  // namespace oceanrl::ui
