// SPDX-License-Identifier: GPL-3.0-or-later
#include "MapView.h"

#include <QMouseEvent>
#include <QResizeEvent>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>

#include "map/ArrowItems.h"
#include "map/CoastItem.h"
#include "map/EndPointsItem.h"
#include "map/MapCaption.h"
#include "map/MapLegend.h"
#include "map/VectorColorMap.h"

namespace oceanrl::ui {
namespace {

constexpr double kPickRadiusPx = 12.0;
constexpr int kLegendMargin = 8;

// The speed of a node for the raster: its own over water; elsewhere the mean of its water
// neighbours, so the raster reaches under the coastline polygons (which cut cells at 45
// degrees), and NaN (transparent) away from water.
double rasterSpeed(const FlowField& f, int t, int j, int i) {
  if (f.waterNode(j, i)) return std::hypot(f.u(t, j, i), f.v(t, j, i));
  double sum = 0.0;
  int n = 0;
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      const int jj = j + dj, ii = i + di;
      if (jj < 0 || ii < 0 || jj >= f.ny() || ii >= f.nx() || !f.waterNode(jj, ii)) continue;
      sum += std::hypot(f.u(t, jj, ii), f.v(t, jj, ii));
      ++n;
    }
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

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
  speedGradient_.setNanHandling(QCPColorGradient::nhTransparent);  // land: the coast item
  speedGradient_.setLevelCount(350);

  colorScale_ = new QCPColorScale(this);
  colorScale_->setType(QCPAxis::atRight);
  colorScale_->setBarWidth(14);
  colorScale_->axis()->setLabel(QStringLiteral("Current speed (m/s)"));
  plotLayout()->addElement(0, 1, colorScale_);
  // Rasters, coast and arrows on one buffered layer, paths and markers on another above it:
  // a training refresh redraws the paths layer alone.
  addLayer(QStringLiteral("field"), layer(QStringLiteral("main")), limAbove);
  // The moving particles between the field and the paths, on a layer a frame repaints alone.
  addLayer(QStringLiteral("flow"), layer(QStringLiteral("field")), limAbove);
  addLayer(QStringLiteral("paths"), layer(QStringLiteral("flow")), limAbove);
  layer(QStringLiteral("field"))->setMode(QCPLayer::lmBuffered);
  layer(QStringLiteral("flow"))->setMode(QCPLayer::lmBuffered);
  layer(QStringLiteral("paths"))->setMode(QCPLayer::lmBuffered);
  setCurrentLayer(QStringLiteral("field"));
  auto* group = new QCPMarginGroup(this);
  axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, group);
  colorScale_->setMarginGroup(QCP::msBottom | QCP::msTop, group);

  speedMap_ = new VectorColorMap(xAxis, yAxis);
  speedMap_->setInterpolate(false);
  speedMap_->setTightBoundary(false);
  speedMap_->setGradient(speedGradient_);
  speedMap_->setColorScale(colorScale_);
  speedMap_->setSelectable(QCP::stNone);

  valueMap_ = new VectorColorMap(xAxis, yAxis);
  valueMap_->setInterpolate(false);
  QCPColorGradient valueGradient(QCPColorGradient::gpThermal);
  valueGradient.setNanHandling(QCPColorGradient::nhTransparent);
  valueMap_->setGradient(valueGradient);
  valueMap_->setVisible(false);
  valueMap_->setSelectable(QCP::stNone);

  coast_ = new CoastItem(this);
  currents_ = new VectorFieldItem(this);
  streamlines_ = new StreamlinesItem(this);
  streamlines_->setVisible(false);
  particles_ = new ParticlesItem(this);
  particles_->setLayer(QStringLiteral("flow"));
  particles_->setVisible(false);
  policyArrows_ = new PolicyArrowsItem(this);
  policyArrows_->setVisible(false);

  setCurrentLayer(QStringLiteral("paths"));
  endPoints_ = new EndPointsItem(this);

  // Created first, so drawn under the learned paths; dashed, in a colour the speed map never
  // uses.
  optimalPath_ = new QCPCurve(xAxis, yAxis);
  optimalPath_->setPen(QPen(QColor(0, 229, 255), 2.5, Qt::DashLine));
  optimalPath_->setName(QStringLiteral("Time-optimal path"));
  optimalPath_->setSelectable(QCP::stNone);
  // A path File > Check a path read (another tool's route): black, dotted.
  checkedPath_ = new QCPCurve(xAxis, yAxis);
  checkedPath_->setPen(QPen(QColor(20, 20, 20), 2.0, Qt::DotLine));
  checkedPath_->setName(QStringLiteral("Checked path"));
  checkedPath_->setSelectable(QCP::stNone);
  currentPath_ = new QCPCurve(xAxis, yAxis);
  currentPath_->setPen(QPen(QColor(255, 159, 28), 2.0));
  currentPath_->setName(QStringLiteral("Latest episode"));
  currentPath_->setSelectable(QCP::stNone);
  greedyPath_ = new QCPCurve(xAxis, yAxis);
  greedyPath_->setPen(QPen(QColor(255, 0, 110), 3.0));
  greedyPath_->setName(QStringLiteral("Greedy path"));
  greedyPath_->setSelectable(QCP::stNone);
  // The ends of the latest and the greedy path, above the end points of past episodes.
  auto makeEnd = [this](QCPCurve* curve) {
    auto* t = new QCPItemTracer(this);
    t->setStyle(QCPItemTracer::tsCircle);
    t->setSize(9);
    t->setPen(QPen(QColor(20, 20, 20), 1.5));
    t->setBrush(curve->pen().color());
    t->setSelectable(false);
    t->position->setType(QCPItemPosition::ptPlotCoords);
    t->setVisible(false);
    return t;
  };
  currentEnd_ = makeEnd(currentPath_);
  greedyEnd_ = makeEnd(greedyPath_);

  // Legend: the paths only (not the colour maps), shown while at least one is drawn.
  legend->clearItems();
  legend->setBrush(QColor(255, 255, 255, 225));
  legend->setBorderPen(QPen(QColor(150, 150, 150)));
  legend->setSelectableParts(QCPLegend::spNone);
  axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
  legend->setVisible(false);
  // Every full redraw (a view change too) puts the legend where it covers least.
  connect(this, &QCustomPlot::beforeReplot, this, &MapView::placeLegend);
  connect(this, &QCustomPlot::afterReplot, this, [this] {
    staticDirty_ = false;
    shownX_ = xAxis->range();
    shownY_ = yAxis->range();
    shownRect_ = axisRect()->rect();
  });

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
  setCurrentLayer(QStringLiteral("main"));
  setMissionVisible(false);
}

MapView::~MapView() = default;

QColor MapView::landColor() { return CoastItem::landColor(); }
QColor MapView::noDataColor() { return CoastItem::noDataColor(); }

MapView::Redraws MapView::redraws() const {
  return {coast_->screenPaints(), endPoints_->screenPaints()};
}

void MapView::replot(QCustomPlot::RefreshPriority priority) {
  const bool viewSame =
      xAxis->range() == shownX_ && yAxis->range() == shownY_ && axisRect()->rect() == shownRect_;
  if (priority == rpQueuedReplot || staticDirty_ || !viewSame) {
    QCustomPlot::replot(priority);
    return;
  }
  layer(QStringLiteral("paths"))->replot();  // a full redraw if the buffers were invalidated
  if (priority == rpImmediateRefresh) repaint();
}

QString MapView::caption() const {
  return mapCaption(field_.get(), timeIndex_,
                    missionVisible_ ? std::optional(std::pair(start_, goal_)) : std::nullopt,
                    captionNote_);
}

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
  coast_->setField(field_.get());
  shorelineSource_.clear();
  coast_->setShoreline(field_ ? gshhgShorelineOf(*field_, &shorelineSource_)
                              : std::vector<QPolygonF>{});
  updateLegend();
  rebuildSpeedMap();
  userNavigated_ = false;
  fitToField();
}

void MapView::setTimeIndex(int timeIndex) {
  if (!field_) return;
  timeIndex_ = std::clamp(timeIndex, 0, field_->nt() - 1);
  rebuildSpeedMap();
  QCustomPlot::replot(rpQueuedReplot);
}

void MapView::rebuildSpeedMap() {
  markStaticChanged();
  if (!field_ || field_->nx() < 1 || field_->ny() < 1) {
    speedMap_->data()->clear();
    currents_->setField(nullptr, 0, 0.0);
    streamlines_->setField(nullptr, 0, 0.0);
    particles_->setField(nullptr, 0, 0.0);
    return;
  }
  const FlowField& f = *field_;
  const LonLat lo = f.projection().toLonLat({f.xMin(), f.yMin()});
  const LonLat hi = f.projection().toLonLat({f.xMax(), f.yMax()});
  auto* d = new QCPColorMapData(f.nx(), f.ny(), QCPRange(lo.lon, hi.lon), QCPRange(lo.lat, hi.lat));
  for (int j = 0; j < f.ny(); ++j)
    for (int i = 0; i < f.nx(); ++i) d->setCell(i, j, rasterSpeed(f, timeIndex_, j, i));
  speedMap_->setData(d, false);
  speedMap_->setDataRange(QCPRange(0.0, speedScaleMax_));
  currents_->setField(field_, timeIndex_, speedScaleMax_);
  streamlines_->setField(field_, timeIndex_, speedScaleMax_);
  particles_->setField(field_, timeIndex_, speedScaleMax_);
  applyFlow();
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

void MapView::setPathData(QCPCurve* curve, QCPItemTracer* end, const std::vector<LonLat>& points) {
  QVector<double> t(static_cast<int>(points.size())), x(t.size()), y(t.size());
  for (int k = 0; k < t.size(); ++k) {
    t[k] = k;
    x[k] = points[k].lon;
    y[k] = points[k].lat;
  }
  const bool wasEmpty = curve->data()->isEmpty();
  curve->setData(t, x, y, true);
  if (end) {
    end->setVisible(!points.empty() && curve->visible());
    if (!points.empty()) end->position->setCoords(points.back().lon, points.back().lat);
  }
  if (wasEmpty != points.empty()) updateLegend();
}

void MapView::setCurrentPath(const std::vector<PathPoint>& path) {
  std::vector<LonLat> p(path.size());
  for (size_t k = 0; k < path.size(); ++k) p[k] = path[k].position;
  setPathData(currentPath_, currentEnd_, p);
}

void MapView::setGreedyPath(const std::vector<PathPoint>& path) {
  std::vector<LonLat> p(path.size());
  for (size_t k = 0; k < path.size(); ++k) p[k] = path[k].position;
  setPathData(greedyPath_, greedyEnd_, p);
}

void MapView::setOptimalPath(const std::vector<PlanPoint>& path) {
  std::vector<LonLat> p(path.size());
  for (size_t k = 0; k < path.size(); ++k) p[k] = {path[k].lon, path[k].lat};
  setPathData(optimalPath_, nullptr, p);
}

void MapView::setCheckedPath(const std::vector<LonLat>& points) {
  setPathData(checkedPath_, nullptr, points);
  QCustomPlot::replot(rpQueuedReplot);
}

int MapView::checkedPathPoints() const { return checkedPath_->data()->size(); }

void MapView::setOptimalPathVisible(bool on) {
  optimalPathVisible_ = on;
  optimalPath_->setVisible(on);
  updateLegend();
  QCustomPlot::replot(rpQueuedReplot);
}

void MapView::updateLegend() {
  // Only what is drawn is listed.
  markStaticChanged();
  legend->clearItems();
  for (QCPCurve* c : {optimalPath_, greedyPath_, currentPath_, checkedPath_})
    if (c->visible() && !c->data()->isEmpty()) c->addToLegend();
  if (!endPoints_->empty()) addEndPointEntries(legend);
  if (policyArrows_->visible() && !policyArrows_->empty()) addGreedyActionEntries(legend);
  addObstacleEntries(legend, *coast_);
  legend->setVisible(legend->itemCount() > 0);
}

void MapView::placeLegend() {
  if (!legend->visible() || !field_) return;
  const FlowField& f = *field_;
  auto score = [&](const QRectF& r) {
    double s = coveredData(this, r, f, {optimalPath_, greedyPath_, currentPath_});
    s += endPoints_->countIn(r);
    if (missionVisible_)
      for (LonLat m : {start_, goal_}) s += r.contains(lonLatToPixel(m)) ? 100.0 : 0.0;
    return s;
  };
  axisRect()->insetLayout()->setInsetAlignment(
      0, emptiestCorner(axisRect()->rect(), legend->minimumOuterSizeHint(), kLegendMargin, score));
}

void MapView::addEndPoints(const std::vector<EpisodeStats>& episodes) {
  const bool wasEmpty = endPoints_->empty();
  endPoints_->add(episodes);
  if (wasEmpty && !endPoints_->empty()) updateLegend();
}

void MapView::clearTrainingResults() {
  currentPath_->data()->clear();
  greedyPath_->data()->clear();
  currentEnd_->setVisible(false);
  greedyEnd_->setVisible(false);
  endPoints_->clear();
  policyArrows_->setArrows({});
  updateLegend();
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
  overlayEpisode_ = o.episode;
  markStaticChanged();
  if (policyArrows_->visible()) updateLegend();
  if (valueMapVisible_) setValueMapVisible(true);
}

void MapView::setCurrentArrowsVisible(bool on) {
  currentsOn_ = on;
  applyFlow();
  redrawField();
}

void MapView::setFlowStyle(FlowStyle style) {
  flowStyle_ = style;
  applyFlow();
  redrawField();
}

void MapView::applyFlow() {
  currents_->setVisible(currentsOn_ && flowStyle_ == FlowStyle::Arrows);
  streamlines_->setVisible(currentsOn_ && flowStyle_ == FlowStyle::Streamlines);
  const bool particles = currentsOn_ && flowStyle_ == FlowStyle::Particles;
  particles_->setVisible(particles);
  // Moving only while seen: the map shown and the style chosen.
  particles_->setRunning(particles && isVisible());
}

void MapView::showEvent(QShowEvent* event) {
  QCustomPlot::showEvent(event);
  applyFlow();
}

void MapView::hideEvent(QHideEvent* event) {
  QCustomPlot::hideEvent(event);
  particles_->setRunning(false);
}

void MapView::setShorelineVisible(bool on) {
  coast_->setShorelineVisible(on);
  updateLegend();
  redrawField();
}

bool MapView::hasShoreline() const { return !coast_->shoreline().empty(); }

void MapView::setObstacles(std::shared_ptr<const ObstacleOutlines> obstacles) {
  if (obstacles.get() == coast_->obstacles()) return;
  coast_->setObstacles(std::move(obstacles));
  updateLegend();
  redrawField();
}

void MapView::setObstaclesVisible(bool on) {
  coast_->setObstaclesVisible(on);
  updateLegend();
  redrawField();
}

const CoastItem& MapView::coastLayer() const { return *coast_; }

int MapView::noGoAreasShown() const { return coast_->noGoShown(); }

void MapView::setPolicyArrowsVisible(bool on) {
  policyArrows_->setVisible(on);
  updateLegend();
  QCustomPlot::replot(rpQueuedReplot);
}

void MapView::setValueMapVisible(bool on) {
  valueMapVisible_ = on;
  const bool showValue = on && hasOverlay_;
  valueMap_->setVisible(showValue);
  speedMap_->setVisible(!showValue);
  if (showValue) {
    // setColorScale gives the map the scale's range and gradient (the current speed's):
    // the value map's own are given back to both.
    const QCPRange range = valueMap_->dataRange();
    const QCPColorGradient gradient = valueMap_->gradient();
    speedMap_->setColorScale(nullptr);
    valueMap_->setColorScale(colorScale_);
    colorScale_->setGradient(gradient);
    colorScale_->setDataRange(range);
    colorScale_->axis()->setLabel(tr("State value max\u2090 Q(s, a)"));
  } else {
    valueMap_->setColorScale(nullptr);
    speedMap_->setColorScale(colorScale_);
    colorScale_->setGradient(speedGradient_);
    colorScale_->setDataRange(QCPRange(0.0, speedScaleMax_));
    colorScale_->axis()->setLabel(tr("Current speed (m/s)"));
  }
  redrawField();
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
  switch (field_->kindAt(xy.x, xy.y)) {
    case FlowField::NodeKind::Land:
      return s + tr("   land");
    case FlowField::NodeKind::NoData:
      return s + tr("   no data");
    case FlowField::NodeKind::Water:
      break;
  }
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
