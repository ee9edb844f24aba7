// SPDX-License-Identifier: GPL-3.0-or-later
#include "map/CoastItem.h"

#include <QFileInfo>
#include <algorithm>
#include <exception>
#include <unordered_map>

#include "ocean/Shoreline.h"

namespace oceanrl::ui {

namespace {

// Marching squares over the nodes where inside(k) holds for the node's index k = j * nx + i.
template <class Inside>
std::vector<QPolygonF> outlinesWhere(int nx, int ny, Inside inside) {
  // Nodes outside the grid count as outside the region, so every outline closes. Edge
  // midpoints are keyed in doubled coordinates shifted by 2: (2i+1, 2j) lies between nodes
  // (i, j) and (i+1, j), (2i, 2j+1) between (i, j) and (i, j+1).
  auto in = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < nx && j < ny && inside(static_cast<size_t>(j) * nx + i);
  };
  const long width = 2L * nx + 6;
  auto key = [&](int X, int Y) { return static_cast<long>(Y + 2) * width + (X + 2); };
  std::unordered_map<long, std::pair<long, long>> links;  // midpoint -> its two neighbours
  auto link = [&](long a, long b) {
    for (auto [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
      auto [it, fresh] = links.try_emplace(from, to, -1);
      if (!fresh) it->second.second = to;
    }
  };
  for (int j = -1; j < ny; ++j)
    for (int i = -1; i < nx; ++i) {
      const bool bl = in(i, j), br = in(i + 1, j), tr = in(i + 1, j + 1), tl = in(i, j + 1);
      const long bottom = key(2 * i + 1, 2 * j), right = key(2 * i + 2, 2 * j + 1);
      const long top = key(2 * i + 1, 2 * j + 2), left = key(2 * i, 2 * j + 1);
      const int n = bl + br + tr + tl;
      if (n == 0 || n == 4) continue;
      if (n == 2 && bl == tr) {  // saddle: cut off the two inside corners separately
        if (bl) {
          link(bottom, left);
          link(top, right);
        } else {
          link(bottom, right);
          link(top, left);
        }
        continue;
      }
      long ends[2];
      int e = 0;
      if (bl != br) ends[e++] = bottom;
      if (br != tr) ends[e++] = right;
      if (tr != tl) ends[e++] = top;
      if (tl != bl) ends[e++] = left;
      link(ends[0], ends[1]);
    }
  std::vector<QPolygonF> loops;
  auto point = [&](long k) {
    return QPointF(0.5 * static_cast<double>(k % width - 2),
                   0.5 * static_cast<double>(k / width - 2));
  };
  while (!links.empty()) {
    const long first = links.begin()->first;
    QPolygonF loop;
    long prev = -1, at = first;
    do {
      loop << point(at);
      const auto it = links.find(at);
      if (it == links.end()) break;
      const long next = it->second.first != prev ? it->second.first : it->second.second;
      links.erase(it);
      prev = at;
      at = next;
    } while (at != first && at >= 0);
    if (loop.size() >= 3) loops.push_back(loop);
  }
  return loops;
}

}  // namespace

std::vector<QPolygonF> maskOutlines(const std::vector<std::uint8_t>& mask, int nx, int ny) {
  return outlinesWhere(nx, ny, [&](size_t k) { return mask[k] != 0; });
}

std::vector<QPolygonF> valueOutlines(const std::vector<std::uint8_t>& values, int nx, int ny,
                                     std::uint8_t value) {
  std::vector<QPolygonF> loops =
      outlinesWhere(nx, ny, [&](size_t k) { return values[k] == value; });
  // Straight runs (along a row, a column or a 45-degree stair) as one edge: the vertices
  // are half-integers, so collinearity is exact.
  for (QPolygonF& loop : loops) {
    QPolygonF kept;
    const int n = loop.size();
    for (int k = 0; k < n; ++k) {
      const QPointF a = loop[(k + n - 1) % n], b = loop[k], c = loop[(k + 1) % n];
      const double cross = (b.x() - a.x()) * (c.y() - b.y()) - (b.y() - a.y()) * (c.x() - b.x());
      if (cross != 0.0) kept << b;
    }
    if (kept.size() >= 3) loop = std::move(kept);
  }
  return loops;
}

std::vector<QPolygonF> gshhgShorelineOf(const FlowField& f, QString* source) {
  GeoBox box{1e300, -1e300, 1e300, -1e300};
  for (const double x : {f.xMin(), f.xMax()})
    for (const double y : {f.yMin(), f.yMax()}) {
      const LonLat p = f.projection().toLonLat({x, y});
      box.lonMin = std::min(box.lonMin, p.lon);
      box.lonMax = std::max(box.lonMax, p.lon);
      box.latMin = std::min(box.latMin, p.lat);
      box.latMax = std::max(box.latMax, p.lat);
    }
  const std::string file = findGshhgFile(box);
  if (file.empty()) {
    *source = QObject::tr("no GSHHG shoreline installed (Debian: gmt-gshhg-low)");
    return {};
  }
  std::vector<QPolygonF> lines;
  try {
    for (const std::vector<LonLat>& line : readGshhgShoreline(file, box).lines) {
      QPolygonF poly;
      poly.reserve(static_cast<int>(line.size()));
      for (const LonLat& p : line) poly << QPointF(p.lon, p.lat);
      lines.push_back(std::move(poly));
    }
  } catch (const std::exception& e) {
    *source = QString::fromStdString(e.what());
    return {};
  }
  *source =
      QObject::tr("GSHHG shoreline, %1").arg(QFileInfo(QString::fromStdString(file)).fileName());
  return lines;
}

CoastItem::CoastItem(QCustomPlot* plot) : QCPAbstractItem(plot) { setSelectable(false); }

void CoastItem::setField(const FlowField* f) {
  land_.clear();
  noData_.clear();
  if (!f) return;
  const int nx = f->nx(), ny = f->ny();
  std::vector<std::uint8_t> land(static_cast<size_t>(nx) * ny), noData(land.size());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const FlowField::NodeKind k = f->nodeKind(j, i);
      land[static_cast<size_t>(j) * nx + i] = k == FlowField::NodeKind::Land;
      noData[static_cast<size_t>(j) * nx + i] = k == FlowField::NodeKind::NoData;
    }
  const LonLat lo = f->projection().toLonLat({f->xMin(), f->yMin()});
  const LonLat hi = f->projection().toLonLat({f->xMax(), f->yMax()});
  const double dLon = (hi.lon - lo.lon) / (nx - 1), dLat = (hi.lat - lo.lat) / (ny - 1);
  auto toLonLat = [&](std::vector<QPolygonF> loops) {
    for (QPolygonF& loop : loops)
      for (QPointF& p : loop) p = QPointF(lo.lon + p.x() * dLon, lo.lat + p.y() * dLat);
    return loops;
  };
  land_ = toLonLat(maskOutlines(land, nx, ny));
  noData_ = toLonLat(maskOutlines(noData, nx, ny));
  bounds_ = QRectF(QPointF(lo.lon - 0.5 * dLon, lo.lat - 0.5 * dLat),
                   QPointF(hi.lon + 0.5 * dLon, hi.lat + 0.5 * dLat));
}

QPainterPath CoastItem::toPixels(const std::vector<QPolygonF>& loops) const {
  QPainterPath path;
  path.setFillRule(Qt::OddEvenFill);
  QCPAxis* xa = parentPlot()->xAxis;
  QCPAxis* ya = parentPlot()->yAxis;
  for (const QPolygonF& loop : loops) {
    QPolygonF px(loop.size());
    for (int k = 0; k < loop.size(); ++k)
      px[k] = QPointF(xa->coordToPixel(loop[k].x()), ya->coordToPixel(loop[k].y()));
    path.addPolygon(px);
    path.closeSubpath();
  }
  return path;
}

void CoastItem::paintNoData(QPainter* p, const QPainterPath& area) {
  p->setPen(Qt::NoPen);
  p->setBrush(noDataColor());
  p->drawPath(area);
  p->setBrush(QBrush(hatchColor(), Qt::BDiagPattern));
  p->drawPath(area);
}

void CoastItem::paintNoGo(QPainter* p, const QPainterPath& area) {
  QColor fill = noGoColor();
  fill.setAlpha(100);
  p->setPen(Qt::NoPen);
  p->setBrush(fill);
  p->drawPath(area);
  p->setBrush(QBrush(noGoColor(), Qt::BDiagPattern));
  p->drawPath(area);
  p->setPen(QPen(noGoColor(), 1.6));
  p->setBrush(Qt::NoBrush);
  p->drawPath(area);
}

void CoastItem::paintShallow(QPainter* p, const QPainterPath& area) {
  p->setPen(Qt::NoPen);
  p->setBrush(shallowColor());
  p->drawPath(area);
  QColor dots = shallowColor();
  dots.setAlpha(220);
  p->setBrush(QBrush(dots, Qt::Dense6Pattern));
  p->drawPath(area);
}

void CoastItem::draw(QCPPainter* painter) {
  if (!(painter->modes() & (QCPPainter::pmVectorized | QCPPainter::pmNoCaching))) ++screenPaints_;
  if (land_.empty() && noData_.empty() && !shorelineShown() && !shown()) return;
  // The outlines close on the half-cell border around the grid: clip there.
  QCPAxis* xa = parentPlot()->xAxis;
  QCPAxis* ya = parentPlot()->yAxis;
  const QRectF clip =
      QRectF(QPointF(xa->coordToPixel(bounds_.left()), ya->coordToPixel(bounds_.top())),
             QPointF(xa->coordToPixel(bounds_.right()), ya->coordToPixel(bounds_.bottom())))
          .normalized();
  painter->save();
  painter->setClipRect(clip, Qt::IntersectClip);
  painter->setAntialiasing(true);
  if (!noData_.empty()) paintNoData(painter, toPixels(noData_));
  if (!land_.empty()) {
    painter->setPen(QPen(coastColor(), 1.0));
    painter->setBrush(landColor());
    painter->drawPath(toPixels(land_));
  }
  if (shown()) {
    const ObstacleOutlines& o = *obstacles_;
    if (!o.coast.empty()) {
      painter->setPen(Qt::NoPen);
      painter->setBrush(landColor());
      painter->drawPath(toPixels(o.coast));
    }
    if (!o.shallow.empty()) paintShallow(painter, toPixels(o.shallow));
    if (!o.clearance.empty()) {
      painter->setPen(Qt::NoPen);
      painter->setBrush(clearanceColor());
      painter->drawPath(toPixels(o.clearance));
    }
  }
  if (shorelineShown()) {
    painter->setPen(QPen(shorelineColor(), 1.2));
    painter->setBrush(Qt::NoBrush);
    for (const QPolygonF& line : shoreline_) {
      QPolygonF px(line.size());
      for (int k = 0; k < line.size(); ++k)
        px[k] = QPointF(xa->coordToPixel(line[k].x()), ya->coordToPixel(line[k].y()));
      painter->drawPolyline(px);
    }
  }
  if (shown())
    for (const auto& area : obstacles_->noGo)
      paintNoGo(painter, toPixels(area));  // odd-even: holes stay open
  painter->restore();
}

}  // namespace oceanrl::ui
