// SPDX-License-Identifier: GPL-3.0-or-later
#include "MapView.h"

#include <QMouseEvent>
#include <QResizeEvent>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace oceanrl::ui {
namespace {

constexpr double kArrowSpacingPx = 32.0;
constexpr int kMaxEndPoints = 20000;
constexpr double kPickRadiusPx = 12.0;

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

}  // namespace

// An item drawn into a cached image of the map area, redrawn in full only when the view
// (ranges, size) or the content changes; subclasses may add to the cache incrementally.
// Exports (PNG/PDF/SVG) bypass the cache and draw directly, so vector output stays vector.
class CachedItem : public QCPAbstractItem {
 public:
  explicit CachedItem(QCustomPlot* plot) : QCPAbstractItem(plot) { setSelectable(false); }
  double selectTest(const QPointF&, bool, QVariant*) const override { return -1; }
  void invalidate() { dirty_ = true; }

 protected:
  virtual void paintAll(QCPPainter* p) = 0;
  virtual bool hasIncrement() const { return false; }
  virtual void paintIncrement(QCPPainter*) {}

  void draw(QCPPainter* painter) override {
    const QRect r = clipRect();
    if (painter->modes() & (QCPPainter::pmVectorized | QCPPainter::pmNoCaching) || r.isEmpty()) {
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

 private:
  QImage cache_;
  QRect rect_;
  QCPRange xRange_, yRange_;
  double dpr_ = 1.0;
  bool dirty_ = true;
};

// Current direction arrows on a pixel grid across the visible map. Each arrow's length is
// its speed relative to the field's top speed; the grid is laid in pixels at every view
// change, so the density stays ~kArrowSpacingPx whatever the zoom.
class VectorFieldItem : public CachedItem {
 public:
  explicit VectorFieldItem(QCustomPlot* plot) : CachedItem(plot) {}
  void setField(std::shared_ptr<const FlowField> f, int t, double maxSpeed) {
    field_ = std::move(f);
    t_ = t;
    maxSpeed_ = maxSpeed;
    invalidate();
  }

 protected:
  void paintAll(QCPPainter* painter) override {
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

 private:
  std::shared_ptr<const FlowField> field_;
  int t_ = 0;
  double maxSpeed_ = 0.0;
};

// Greedy-action arrows of the learned policy (computed on the worker thread).
class PolicyArrowsItem : public CachedItem {
 public:
  explicit PolicyArrowsItem(QCustomPlot* plot) : CachedItem(plot) {}
  void setArrows(std::vector<PolicyArrow> a) {
    arrows_ = std::move(a);
    invalidate();
  }

 protected:
  void paintAll(QCPPainter* painter) override {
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

 private:
  std::vector<PolicyArrow> arrows_;
};

// End points of past episodes (paper Fig. 5): white = reached the goal, red = did not. The
// most recent kMaxEndPoints are kept. New points are added to the cached image, so a frame
// costs O(new episodes), not O(all episodes).
class EndPointsItem : public CachedItem {
 public:
  explicit EndPointsItem(QCustomPlot* plot) : CachedItem(plot) {
    hit_ = sprite(QColor(255, 255, 255));
    miss_ = sprite(QColor(235, 40, 40));
  }
  void add(const std::vector<EpisodeStats>& e) {
    for (const EpisodeStats& s : e) points_.push_back({s.end, s.reachedGoal});
    if (points_.size() > static_cast<size_t>(kMaxEndPoints)) {
      // Drop the oldest tenth at once, so the full redraw this needs is rare.
      const size_t drop = points_.size() - kMaxEndPoints * 9 / 10;
      points_.erase(points_.begin(), points_.begin() + static_cast<long>(drop));
      invalidate();
    }
  }
  void clear() {
    points_.clear();
    invalidate();
  }

 protected:
  void paintAll(QCPPainter* painter) override {
    if (painter->modes() & QCPPainter::pmVectorized) {
      painter->setAntialiasing(true);
      for (const Point& p : points_) {
        painter->setPen(QPen(QColor(0, 0, 0, 200), 1.0));
        painter->setBrush(p.reached ? QColor(255, 255, 255) : QColor(235, 40, 40));
        painter->drawEllipse(pixel(p), 3.0, 3.0);
      }
    } else {
      paintRange(painter, 0);
    }
    // Only a paint into the screen cache counts as drawn (exports paint separately).
    if (!(painter->modes() & (QCPPainter::pmVectorized | QCPPainter::pmNoCaching)))
      drawn_ = points_.size();
  }
  bool hasIncrement() const override { return drawn_ < points_.size(); }
  void paintIncrement(QCPPainter* painter) override {
    paintRange(painter, drawn_);
    drawn_ = points_.size();
  }

 private:
  struct Point {
    LonLat at;
    bool reached;
  };
  static QImage sprite(const QColor& fill) {
    QImage img(9, 9, QImage::Format_ARGB32_Premultiplied);
    img.fill(Qt::transparent);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(0, 0, 0, 200), 1.2));
    p.setBrush(fill);
    p.drawEllipse(QPointF(4.5, 4.5), 3.3, 3.3);
    return img;
  }
  QPointF pixel(const Point& p) const {
    return QPointF(parentPlot()->xAxis->coordToPixel(p.at.lon),
                   parentPlot()->yAxis->coordToPixel(p.at.lat));
  }
  void paintRange(QCPPainter* painter, size_t from) {
    for (size_t k = from; k < points_.size(); ++k)
      painter->drawImage(pixel(points_[k]) - QPointF(4.5, 4.5), points_[k].reached ? hit_ : miss_);
  }
  std::deque<Point> points_;
  size_t drawn_ = 0;
  QImage hit_, miss_;
};

MapView::MapView(QWidget* parent) : QCustomPlot(parent) {
  setMouseTracking(true);
  setMinimumSize(320, 240);
  setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  axisRect()->setRangeDrag(Qt::Horizontal | Qt::Vertical);
  axisRect()->setRangeZoom(Qt::Horizontal | Qt::Vertical);
  axisRect()->setBackground(outsideColor());
  setBackground(palette().color(QPalette::Base));
  xAxis->setLabel(QStringLiteral("Longitude (°E)"));
  yAxis->setLabel(QStringLiteral("Latitude (°N)"));
  xAxis2->setVisible(true);
  yAxis2->setVisible(true);
  xAxis2->setTickLabels(false);
  yAxis2->setTickLabels(false);
  connect(xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), xAxis2,
          qOverload<const QCPRange&>(&QCPAxis::setRange));
  connect(yAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), yAxis2,
          qOverload<const QCPRange&>(&QCPAxis::setRange));
  // The true aspect is restored after every layout pass, i.e. on each replot after a resize,
  // a zoom, a pan or a range set in code, before anything is drawn.
  connect(this, &QCustomPlot::afterLayout, this, [this] {
    if (inAspect_ || !field_) return;
    inAspect_ = true;
    const QRect r = axisRect()->rect();
    if (r.width() > 0 && r.height() > 0) {
      const double now = (yAxis->range().size() / r.height()) / (xAxis->range().size() / r.width());
      if (std::abs(now / aspectRatio() - 1.0) > 1e-4) {
        enforceAspect();
        updateLayout();  // tick labels of the new range may change the margins
        enforceAspect();
      }
    }
    inAspect_ = false;
  });
  for (QCPAxis* a : {xAxis, yAxis}) {
    a->grid()->setPen(QPen(QColor(255, 255, 255, 70), 1, Qt::DotLine));
    a->grid()->setLayer("overlay");
  }

  // Perceptually ordered blue-green-yellow ramp (viridis stops): land is never one of these.
  speedGradient_.clearColorStops();
  speedGradient_.setColorStopAt(0.00, QColor(68, 1, 84));
  speedGradient_.setColorStopAt(0.25, QColor(59, 82, 139));
  speedGradient_.setColorStopAt(0.50, QColor(33, 145, 140));
  speedGradient_.setColorStopAt(0.75, QColor(94, 201, 98));
  speedGradient_.setColorStopAt(1.00, QColor(253, 231, 37));
  speedGradient_.setNanHandling(QCPColorGradient::nhNanColor);
  speedGradient_.setNanColor(landColor());
  speedGradient_.setLevelCount(350);

  colorScale_ = new QCPColorScale(this);
  colorScale_->setType(QCPAxis::atRight);
  colorScale_->setBarWidth(14);
  colorScale_->axis()->setLabel(QStringLiteral("Current speed (m/s)"));
  plotLayout()->addElement(0, 1, colorScale_);
  auto* group = new QCPMarginGroup(this);
  axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, group);
  colorScale_->setMarginGroup(QCP::msBottom | QCP::msTop, group);

  speedMap_ = new QCPColorMap(xAxis, yAxis);
  speedMap_->setInterpolate(false);
  speedMap_->setTightBoundary(false);
  speedMap_->setGradient(speedGradient_);
  speedMap_->setColorScale(colorScale_);
  speedMap_->setSelectable(QCP::stNone);

  valueMap_ = new QCPColorMap(xAxis, yAxis);
  valueMap_->setInterpolate(false);
  QCPColorGradient valueGradient(QCPColorGradient::gpThermal);
  valueGradient.setNanHandling(QCPColorGradient::nhNanColor);
  valueGradient.setNanColor(landColor());
  valueMap_->setGradient(valueGradient);
  valueMap_->setVisible(false);
  valueMap_->setSelectable(QCP::stNone);

  currents_ = new VectorFieldItem(this);
  endPoints_ = new EndPointsItem(this);
  policyArrows_ = new PolicyArrowsItem(this);
  policyArrows_->setVisible(false);

  // Created first, so drawn under the learned paths; dashed, in a colour the speed map never
  // uses.
  optimalPath_ = new QCPCurve(xAxis, yAxis);
  optimalPath_->setPen(QPen(QColor(0, 229, 255), 2.5, Qt::DashLine));
  optimalPath_->setName(QStringLiteral("Time-optimal path"));
  optimalPath_->setSelectable(QCP::stNone);
  currentPath_ = new QCPCurve(xAxis, yAxis);
  currentPath_->setPen(QPen(QColor(255, 159, 28), 2.0));
  currentPath_->setName(QStringLiteral("Latest episode"));
  currentPath_->setSelectable(QCP::stNone);
  greedyPath_ = new QCPCurve(xAxis, yAxis);
  greedyPath_->setPen(QPen(QColor(255, 0, 110), 3.0));
  greedyPath_->setName(QStringLiteral("Greedy path"));
  greedyPath_->setSelectable(QCP::stNone);

  // Legend: the paths only (not the colour maps), shown while at least one is drawn.
  legend->clearItems();
  legend->setBrush(QColor(255, 255, 255, 225));
  legend->setBorderPen(QPen(QColor(150, 150, 150)));
  legend->setSelectableParts(QCPLegend::spNone);
  axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
  legend->setVisible(false);

  goalCircle_ = new QCPItemEllipse(this);
  goalCircle_->setPen(QPen(QColor(220, 20, 30), 2.0, Qt::DashLine));
  goalCircle_->setBrush(Qt::NoBrush);
  goalCircle_->setSelectable(false);
  auto makeMarker = [this](const QColor& c) {
    auto* t = new QCPItemTracer(this);
    t->setStyle(QCPItemTracer::tsCircle);
    t->setSize(14);
    t->setPen(QPen(Qt::white, 2.5));
    t->setBrush(c);
    t->setSelectable(false);
    t->position->setType(QCPItemPosition::ptPlotCoords);
    return t;
  };
  auto makeLabel = [this](QCPItemTracer* anchor, const QString& text) {
    auto* l = new QCPItemText(this);
    l->setText(text);
    l->position->setParentAnchor(anchor->position);
    l->position->setCoords(0, -16);
    l->setPositionAlignment(Qt::AlignHCenter | Qt::AlignBottom);
    l->setColor(Qt::black);
    l->setBrush(QColor(255, 255, 255, 215));
    l->setPadding(QMargins(4, 1, 4, 1));
    QFont f = font();
    f.setBold(true);
    l->setFont(f);
    l->setSelectable(false);
    return l;
  };
  startMarker_ = makeMarker(QColor(30, 170, 60));
  goalMarker_ = makeMarker(QColor(220, 20, 30));
  startLabel_ = makeLabel(startMarker_, tr("Start"));
  goalLabel_ = makeLabel(goalMarker_, tr("Goal"));
  setMissionVisible(false);
}

MapView::~MapView() = default;

double MapView::aspectRatio() const {
  if (!field_) return 1.0;
  return std::cos(field_->projection().lat0() * kDegToRad);
}

QColor MapView::speedColor(double fraction) const {
  QRgb out;
  const double v = std::clamp(fraction, 0.0, 1.0);
  QCPColorGradient g = speedGradient_;
  g.colorize(&v, QCPRange(0.0, 1.0), &out, 1);
  return QColor::fromRgb(out);
}

void MapView::setField(std::shared_ptr<const FlowField> field, int timeIndex) {
  field_ = std::move(field);
  optimalPath_->data()->clear();
  timeIndex_ = std::clamp(timeIndex, 0, field_ ? field_->nt() - 1 : 0);
  speedScaleMax_ = field_ ? field_->maxSpeed() : 1.0;
  if (!(speedScaleMax_ > 0.0)) speedScaleMax_ = 1.0;
  clearTrainingResults();
  hasOverlay_ = false;
  valueMap_->data()->clear();
  rebuildSpeedMap();
  userNavigated_ = false;
  fitToField();
}

void MapView::setTimeIndex(int timeIndex) {
  if (!field_) return;
  timeIndex_ = std::clamp(timeIndex, 0, field_->nt() - 1);
  rebuildSpeedMap();
  replot(rpQueuedReplot);
}

void MapView::rebuildSpeedMap() {
  if (!field_ || field_->nx() < 1 || field_->ny() < 1) {
    speedMap_->data()->clear();
    currents_->setField(nullptr, 0, 0.0);
    return;
  }
  const FlowField& f = *field_;
  const LonLat lo = f.projection().toLonLat({f.xMin(), f.yMin()});
  const LonLat hi = f.projection().toLonLat({f.xMax(), f.yMax()});
  auto* d = new QCPColorMapData(f.nx(), f.ny(), QCPRange(lo.lon, hi.lon), QCPRange(lo.lat, hi.lat));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int j = 0; j < f.ny(); ++j)
    for (int i = 0; i < f.nx(); ++i)
      d->setCell(
          i, j, f.waterNode(j, i) ? std::hypot(f.u(timeIndex_, j, i), f.v(timeIndex_, j, i)) : nan);
  speedMap_->setData(d, false);
  speedMap_->setDataRange(QCPRange(0.0, speedScaleMax_));
  currents_->setField(field_, timeIndex_, speedScaleMax_);
}

QRect MapView::mapRect() const { return axisRect()->rect(); }

void MapView::enforceAspect() {
  if (!field_) return;
  yAxis->setScaleRatio(xAxis, aspectRatio());
}

void MapView::fitToField() {
  if (!field_) return;
  updateLayout();
  const FlowField& f = *field_;
  // Cells are drawn centred on the nodes: include the half cell around the outer nodes.
  const LonLat lo = f.projection().toLonLat({f.xMin() - 0.5 * f.dx(), f.yMin() - 0.5 * f.dy()});
  const LonLat hi = f.projection().toLonLat({f.xMax() + 0.5 * f.dx(), f.yMax() + 0.5 * f.dy()});
  const QRect r = axisRect()->rect();
  const double w = std::max(10, r.width()), h = std::max(10, r.height());
  const double ratio = aspectRatio();
  const double lonPerPx = std::max((hi.lon - lo.lon) / w, (hi.lat - lo.lat) / (h * ratio)) * 1.02;
  const double cLon = 0.5 * (lo.lon + hi.lon), cLat = 0.5 * (lo.lat + hi.lat);
  yAxis->setRange(cLat, lonPerPx * ratio * h, Qt::AlignCenter);
  xAxis->setRange(cLon, lonPerPx * w, Qt::AlignCenter);
  enforceAspect();
  replot(rpQueuedReplot);
}

void MapView::resizeEvent(QResizeEvent* event) {
  QCustomPlot::resizeEvent(event);
  if (!userNavigated_) fitToField();  // else the next layout pass restores the aspect
}

void MapView::setMission(LonLat start, LonLat goal, double goalRadiusMetres) {
  start_ = start;
  goal_ = goal;
  goalRadius_ = goalRadiusMetres;
  updateMissionItems();
  replot(rpQueuedReplot);
}

void MapView::setMissionVisible(bool visible) {
  missionVisible_ = visible;
  for (QCPAbstractItem* i : std::initializer_list<QCPAbstractItem*>{
           startMarker_, goalMarker_, startLabel_, goalLabel_, goalCircle_})
    i->setVisible(visible);
  updateMissionItems();
}

void MapView::updateMissionItems() {
  startMarker_->position->setCoords(start_.lon, start_.lat);
  goalMarker_->position->setCoords(goal_.lon, goal_.lat);
  if (!field_) return;
  const LocalProjection& p = field_->projection();
  const double dLon = goalRadius_ / p.metresPerDegLon(), dLat = goalRadius_ / p.metresPerDegLat();
  goalCircle_->topLeft->setCoords(goal_.lon - dLon, goal_.lat + dLat);
  goalCircle_->bottomRight->setCoords(goal_.lon + dLon, goal_.lat - dLat);
  goalCircle_->setVisible(missionVisible_ && goalRadius_ > 0.0);
}

void MapView::setCurrentPath(const std::vector<PathPoint>& path) {
  QVector<double> t, x, y;
  t.reserve(static_cast<int>(path.size()));
  x.reserve(t.capacity());
  y.reserve(t.capacity());
  for (size_t k = 0; k < path.size(); ++k) {
    t.push_back(static_cast<double>(k));
    x.push_back(path[k].position.lon);
    y.push_back(path[k].position.lat);
  }
  const bool wasEmpty = currentPath_->data()->isEmpty();
  currentPath_->setData(t, x, y, true);
  if (wasEmpty != path.empty()) updateLegend();
}

void MapView::setGreedyPath(const std::vector<PathPoint>& path) {
  QVector<double> t, x, y;
  for (size_t k = 0; k < path.size(); ++k) {
    t.push_back(static_cast<double>(k));
    x.push_back(path[k].position.lon);
    y.push_back(path[k].position.lat);
  }
  greedyPath_->setData(t, x, y, true);
  updateLegend();
}

void MapView::setOptimalPath(const std::vector<PlanPoint>& path) {
  QVector<double> t, x, y;
  for (size_t k = 0; k < path.size(); ++k) {
    t.push_back(static_cast<double>(k));
    x.push_back(path[k].lon);
    y.push_back(path[k].lat);
  }
  optimalPath_->setData(t, x, y, true);
  updateLegend();
}

void MapView::setOptimalPathVisible(bool on) {
  optimalPathVisible_ = on;
  optimalPath_->setVisible(on);
  updateLegend();
  replot(rpQueuedReplot);
}

void MapView::updateLegend() {
  // Only the paths that are drawn are listed.
  legend->clearItems();
  for (QCPCurve* c : {optimalPath_, greedyPath_, currentPath_})
    if (c->visible() && !c->data()->isEmpty()) c->addToLegend();
  legend->setVisible(legend->itemCount() > 0);
}

void MapView::addEndPoints(const std::vector<EpisodeStats>& episodes) { endPoints_->add(episodes); }

void MapView::clearTrainingResults() {
  currentPath_->data()->clear();
  greedyPath_->data()->clear();
  updateLegend();
  endPoints_->clear();
  policyArrows_->setArrows({});
  hasOverlay_ = false;
  valueMap_->data()->clear();
  setValueMapVisible(valueMapVisible_);
}

void MapView::setPolicyOverlay(const PolicyOverlay& o) {
  if (o.nx < 1 || o.ny < 1) return;
  auto* d =
      new QCPColorMapData(o.nx, o.ny, QCPRange(o.lonMin, o.lonMax), QCPRange(o.latMin, o.latMax));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int j = 0; j < o.ny; ++j)
    for (int i = 0; i < o.nx; ++i) {
      const double v = o.value[static_cast<size_t>(j) * o.nx + i];
      d->setCell(i, j, v);
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  valueMap_->setData(d, false);
  if (std::isfinite(lo)) valueMap_->setDataRange(QCPRange(lo, hi > lo ? hi : lo + 1e-9));
  policyArrows_->setArrows(o.arrows);
  hasOverlay_ = true;
  if (valueMapVisible_) setValueMapVisible(true);
}

void MapView::setCurrentArrowsVisible(bool on) {
  currents_->setVisible(on);
  replot(rpQueuedReplot);
}

void MapView::setPolicyArrowsVisible(bool on) {
  policyArrows_->setVisible(on);
  replot(rpQueuedReplot);
}

void MapView::setValueMapVisible(bool on) {
  valueMapVisible_ = on;
  const bool showValue = on && hasOverlay_;
  valueMap_->setVisible(showValue);
  speedMap_->setVisible(!showValue);
  if (showValue) {
    speedMap_->setColorScale(nullptr);
    valueMap_->setColorScale(colorScale_);
    colorScale_->setGradient(valueMap_->gradient());
    colorScale_->setDataRange(valueMap_->dataRange());
    colorScale_->axis()->setLabel(tr("State value max\u2090 Q(s, a)"));
  } else {
    valueMap_->setColorScale(nullptr);
    speedMap_->setColorScale(colorScale_);
    colorScale_->setGradient(speedGradient_);
    colorScale_->setDataRange(QCPRange(0.0, speedScaleMax_));
    colorScale_->axis()->setLabel(tr("Current speed (m/s)"));
  }
  replot(rpQueuedReplot);
}

QPointF MapView::lonLatToPixel(LonLat p) const {
  return QPointF(xAxis->coordToPixel(p.lon), yAxis->coordToPixel(p.lat));
}

LonLat MapView::pixelToLonLat(QPointF px) const {
  return {xAxis->pixelToCoord(px.x()), yAxis->pixelToCoord(px.y())};
}

QString MapView::describePoint(LonLat p) const {
  QString s = QStringLiteral("lon %1°, lat %2°").arg(p.lon, 0, 'f', 4).arg(p.lat, 0, 'f', 4);
  if (!field_) return s;
  const Vec2 xy = field_->projection().toXY(p);
  if (!field_->inside(xy.x, xy.y)) return s + tr("   outside the data");
  if (!field_->isWater(xy.x, xy.y)) return s + tr("   land");
  const Vec2 v = field_->velocity(xy.x, xy.y, timeIndex_);
  return s + QStringLiteral("   u %1 m/s   v %2 m/s   speed %3 m/s")
                 .arg(v.x, 0, 'f', 3)
                 .arg(v.y, 0, 'f', 3)
                 .arg(std::hypot(v.x, v.y), 0, 'f', 3);
}

void MapView::mousePressEvent(QMouseEvent* event) {
  const QPointF pos = event->position();
  pressPos_ = event->pos();
  pressed_ = true;
  if (editable_ && missionVisible_ && event->button() == Qt::LeftButton) {
    const auto near = [&](LonLat p) {
      const QPointF d = lonLatToPixel(p) - pos;
      return std::hypot(d.x(), d.y()) <= kPickRadiusPx;
    };
    // The goal is drawn on top, so it wins when both are under the cursor.
    drag_ = near(goal_) ? Drag::Goal : near(start_) ? Drag::Start : Drag::None;
    if (drag_ != Drag::None) {
      setCursor(Qt::ClosedHandCursor);
      event->accept();
      return;
    }
  }
  QCustomPlot::mousePressEvent(event);
}

void MapView::mouseMoveEvent(QMouseEvent* event) {
  const LonLat p = pixelToLonLat(event->position());
  emit hovered(describePoint(p));
  if (drag_ != Drag::None) {
    QCPItemTracer* m = drag_ == Drag::Start ? startMarker_ : goalMarker_;
    m->position->setCoords(p.lon, p.lat);
    if (drag_ == Drag::Goal) {
      const LonLat keep = goal_;
      goal_ = p;
      updateMissionItems();
      goal_ = keep;
    }
    replot(rpQueuedReplot);
    event->accept();
    return;
  }
  if (pressed_ && (event->pos() - pressPos_).manhattanLength() > 4) userNavigated_ = true;
  QCustomPlot::mouseMoveEvent(event);
}

void MapView::mouseReleaseEvent(QMouseEvent* event) {
  const LonLat p = pixelToLonLat(event->position());
  const bool wasPressed = pressed_;
  pressed_ = false;
  if (drag_ != Drag::None) {
    const Drag d = drag_;
    drag_ = Drag::None;
    unsetCursor();
    updateMissionItems();  // snap back until the owner accepts the new position
    if (d == Drag::Start)
      emit startPicked(p);
    else
      emit goalPicked(p);
    replot(rpQueuedReplot);
    event->accept();
    return;
  }
  QCustomPlot::mouseReleaseEvent(event);
  const bool click = wasPressed && (event->pos() - pressPos_).manhattanLength() <= 4;
  if (!click || !axisRect()->rect().contains(event->pos())) return;
  if (event->button() == Qt::LeftButton)
    emit startPicked(p);
  else if (event->button() == Qt::RightButton)
    emit goalPicked(p);
}

void MapView::wheelEvent(QWheelEvent* event) {
  userNavigated_ = true;
  QCustomPlot::wheelEvent(event);
}

}  // namespace oceanrl::ui
