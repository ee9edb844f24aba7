// SPDX-License-Identifier: GPL-3.0-or-later
#include "map/FlowItems.h"

#include <algorithm>
#include <cmath>

namespace oceanrl::ui {
namespace {

constexpr double kSeedSpacingPx = 26.0;    // a streamline is started on this pixel grid
constexpr double kLineSeparationPx = 8.0;  // and stops this close to another one
constexpr double kStreamStepPx = 2.0;
constexpr int kMaxStreamSteps = 300;     // each way
constexpr double kSlackFraction = 0.02;  // of the top speed: a line ends in slack water
constexpr int kSpeedBins = 4;

// Pixel <-> the field's metres through the map's axes (lon/lat).
struct MapPixels {
  const LocalProjection& proj;
  const QCPAxis* xa;
  const QCPAxis* ya;
  QPointF toPixel(Vec2 xy) const {
    const LonLat ll = proj.toLonLat(xy);
    return {xa->coordToPixel(ll.lon), ya->coordToPixel(ll.lat)};
  }
  Vec2 toXY(QPointF px) const {
    return proj.toXY({xa->pixelToCoord(px.x()), ya->pixelToCoord(px.y())});
  }
  double metresPerPixel(QPointF at) const {
    const Vec2 a = toXY(at), b = toXY(at + QPointF(1.0, 0.0)), c = toXY(at + QPointF(0.0, 1.0));
    return 0.5 * (std::hypot(b.x - a.x, b.y - a.y) + std::hypot(c.x - a.x, c.y - a.y));
  }
};

// One second-order Runge-Kutta step of `length` metres along (sign +1) or against (-1) the
// current; false in slack water.
bool streamStep(const FlowField& f, int t, Vec2* p, double length, double sign, double slack,
                double* speed) {
  const Vec2 v0 = f.velocity(p->x, p->y, t);
  const double s0 = std::hypot(v0.x, v0.y);
  if (!(s0 > slack)) return false;
  const Vec2 mid{p->x + sign * 0.5 * length * v0.x / s0, p->y + sign * 0.5 * length * v0.y / s0};
  if (!f.isWater(mid.x, mid.y)) return false;
  const Vec2 v1 = f.velocity(mid.x, mid.y, t);
  const double s1 = std::hypot(v1.x, v1.y);
  if (!(s1 > slack)) return false;
  p->x += sign * length * v1.x / s1;
  p->y += sign * length * v1.y / s1;
  *speed = s1;
  return true;
}

}  // namespace

void StreamlinesItem::setField(std::shared_ptr<const FlowField> f, int t, double maxSpeed) {
  field_ = std::move(f);
  t_ = t;
  maxSpeed_ = maxSpeed;
  invalidate();
}

void StreamlinesItem::paintAll(QCPPainter* painter) {
  lines_ = 0;
  if (!field_ || !(maxSpeed_ > 0.0)) return;
  const FlowField& f = *field_;
  const QRect r = clipRect();
  if (r.isEmpty()) return;
  const MapPixels map{f.projection(), parentPlot()->xAxis, parentPlot()->yAxis};
  const double mpp = map.metresPerPixel(QRectF(r).center());
  if (!(mpp > 0.0)) return;
  const double slack = kSlackFraction * maxSpeed_;
  // Which line holds each cell of a grid of the separation's size (0: none).
  const int cols = static_cast<int>(r.width() / kLineSeparationPx) + 1;
  const int rows = static_cast<int>(r.height() / kLineSeparationPx) + 1;
  std::vector<int> owner(static_cast<size_t>(cols) * rows, 0);
  auto cellOf = [&](QPointF px) -> long {
    const int c = static_cast<int>((px.x() - r.left()) / kLineSeparationPx);
    const int w = static_cast<int>((px.y() - r.top()) / kLineSeparationPx);
    if (c < 0 || w < 0 || c >= cols || w >= rows) return -1;
    return static_cast<long>(w) * cols + c;
  };
  QPainterPath bins[kSpeedBins];
  QPainterPath heads;
  struct Point {
    QPointF px;
    double speed;
  };
  std::vector<Point> back, ahead;
  std::vector<long> cells;
  // Seeds anchored to the map, so lines do not shimmer while panning.
  const QPointF anchor = map.toPixel({0.0, 0.0});
  const double ox = std::fmod(anchor.x() - r.left(), kSeedSpacingPx);
  const double oy = std::fmod(anchor.y() - r.top(), kSeedSpacingPx);
  for (double py = r.top() + (oy < 0 ? oy + kSeedSpacingPx : oy); py < r.bottom();
       py += kSeedSpacingPx)
    for (double px = r.left() + (ox < 0 ? ox + kSeedSpacingPx : ox); px < r.right();
         px += kSeedSpacingPx) {
      const long seedCell = cellOf({px, py});
      if (seedCell < 0 || owner[static_cast<size_t>(seedCell)] != 0) continue;
      const Vec2 seed = map.toXY({px, py});
      if (!f.isWater(seed.x, seed.y)) continue;
      const int id = lines_ + 1;
      cells.clear();
      // Follows the line one way; the cells it enters are its own from then on.
      auto trace = [&](double sign, std::vector<Point>* out) {
        out->clear();
        Vec2 p = seed;
        long last = seedCell;
        for (int k = 0; k < kMaxStreamSteps; ++k) {
          double speed = 0.0;
          if (!streamStep(f, t_, &p, kStreamStepPx * mpp, sign, slack, &speed)) break;
          if (!f.isWater(p.x, p.y)) break;
          const QPointF at = map.toPixel(p);
          const long cell = cellOf(at);
          if (cell < 0) break;
          if (cell != last) {
            const int o = owner[static_cast<size_t>(cell)];
            if (o != 0 && o != id) break;
            // Its own cell again: a closed eddy; stop after one turn.
            if (o == id && std::find(cells.end() - std::min<long>(cells.size(), 4), cells.end(),
                                     cell) == cells.end())
              break;
            owner[static_cast<size_t>(cell)] = id;
            cells.push_back(cell);
            last = cell;
          }
          out->push_back({at, speed});
        }
      };
      owner[static_cast<size_t>(seedCell)] = id;
      cells.push_back(seedCell);
      trace(-1.0, &back);
      trace(+1.0, &ahead);
      if (back.size() + ahead.size() < 6) {  // too short to read: give its cells back
        for (const long c : cells) owner[static_cast<size_t>(c)] = 0;
        continue;
      }
      ++lines_;
      std::vector<Point> line(back.rbegin(), back.rend());
      const Vec2 v = f.velocity(seed.x, seed.y, t_);
      line.push_back({QPointF(px, py), std::hypot(v.x, v.y)});
      line.insert(line.end(), ahead.begin(), ahead.end());
      for (size_t k = 1; k < line.size(); ++k) {
        const double s = 0.5 * (line[k - 1].speed + line[k].speed) / maxSpeed_;
        const int bin = std::clamp(static_cast<int>(s * kSpeedBins), 0, kSpeedBins - 1);
        bins[bin].moveTo(line[k - 1].px);
        bins[bin].lineTo(line[k].px);
      }
      // A head at the middle, pointing downstream.
      const size_t m = line.size() / 2;
      if (m >= 2 && m + 1 < line.size()) arrowPath(&heads, line[m - 2].px, line[m + 1].px, 6.0);
    }
  painter->setAntialiasing(true);
  painter->setBrush(Qt::NoBrush);
  for (int b = 0; b < kSpeedBins; ++b) {
    const double w = 0.9 + 0.5 * b;
    painter->setPen(
        QPen(QColor(20, 20, 30, 110), w + 1.6, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter->drawPath(bins[b]);
  }
  painter->setPen(QPen(QColor(20, 20, 30, 150), 3.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  painter->drawPath(heads);
  for (int b = 0; b < kSpeedBins; ++b) {
    const double w = 0.9 + 0.5 * b;
    painter->setPen(
        QPen(QColor(255, 255, 255, 150 + 30 * b), w, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter->drawPath(bins[b]);
  }
  painter->setPen(
      QPen(QColor(255, 255, 255, 240), 1.4, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  painter->drawPath(heads);
}

ParticlesItem::ParticlesItem(QCustomPlot* plot) : QCPAbstractItem(plot) {
  setSelectable(false);
  timer_.setInterval(50);
  QObject::connect(&timer_, &QTimer::timeout, [this] {
    advance();
    if (layer()) layer()->replot();
  });
}

void ParticlesItem::setField(std::shared_ptr<const FlowField> f, int t, double maxSpeed) {
  const bool sameField = f == field_;
  field_ = std::move(f);
  t_ = t;
  maxSpeed_ = maxSpeed;
  if (!sameField) particles_.clear();  // another field: sown anew (another hour keeps them)
  if (!field_) timer_.stop();
}

void ParticlesItem::setRunning(bool on) {
  if (on && field_ && maxSpeed_ > 0.0) {
    if (!timer_.isActive()) timer_.start();
  } else {
    timer_.stop();
  }
}

double ParticlesItem::metresPerPixel() const {
  const MapPixels map{field_->projection(), parentPlot()->xAxis, parentPlot()->yAxis};
  return map.metresPerPixel(QRectF(clipRect()).center());
}

QRectF ParticlesItem::viewInMetres() const {
  const MapPixels map{field_->projection(), parentPlot()->xAxis, parentPlot()->yAxis};
  const QRectF r = clipRect();
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const QPointF c : {r.topLeft(), r.topRight(), r.bottomLeft(), r.bottomRight()}) {
    const Vec2 p = map.toXY(c);
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  // Within the field: particles are sown where there is data.
  x0 = std::max(x0, field_->xMin()), x1 = std::min(x1, field_->xMax());
  y0 = std::max(y0, field_->yMin()), y1 = std::min(y1, field_->yMax());
  return x1 > x0 && y1 > y0 ? QRectF(x0, y0, x1 - x0, y1 - y0) : QRectF();
}

void ParticlesItem::sow(Particle& p, const QRectF& view, bool randomAge) {
  std::uniform_real_distribution<double> ux(view.left(), view.right()),
      uy(view.top(), view.bottom());
  p.life = std::uniform_int_distribution<int>(50, 110)(rng_);
  p.length = 0;
  p.head = 0;
  p.age = randomAge ? std::uniform_int_distribution<int>(0, p.life - 1)(rng_) : 0;
  if (view.isEmpty()) return;
  for (int attempt = 0; attempt < 30; ++attempt) {
    const Vec2 at{ux(rng_), uy(rng_)};
    if (!field_->isWater(at.x, at.y)) continue;
    p.trail[0] = at;
    p.length = 1;
    return;
  }
}

void ParticlesItem::advance() {
  if (!field_ || !(maxSpeed_ > 0.0)) return;
  const QRect r = clipRect();
  if (r.isEmpty()) return;
  const QRectF view = viewInMetres();
  const double mpp = metresPerPixel();
  if (view.isEmpty() || !(mpp > 0.0)) return;
  const size_t wanted =
      static_cast<size_t>(std::clamp(r.width() * r.height() / (26 * 26), 150, 2000));
  if (particles_.size() != wanted) {
    const size_t had = std::min(particles_.size(), wanted);
    particles_.resize(wanted);
    for (size_t k = had; k < wanted; ++k) sow(particles_[k], view, true);
  }
  // Model seconds per frame: the fastest water moves 1.6 pixels.
  const double dt = 1.6 * mpp / maxSpeed_;
  for (Particle& p : particles_) {
    if (p.length == 0 || ++p.age >= p.life) {
      sow(p, view, false);
      continue;
    }
    const Vec2 at = p.trail[p.head];
    const Vec2 v0 = field_->velocity(at.x, at.y, t_);
    const Vec2 mid{at.x + 0.5 * dt * v0.x, at.y + 0.5 * dt * v0.y};
    const Vec2 v1 = field_->isWater(mid.x, mid.y) ? field_->velocity(mid.x, mid.y, t_) : v0;
    const Vec2 next{at.x + dt * v1.x, at.y + dt * v1.y};
    if (!field_->isWater(next.x, next.y) || !view.contains(next.x, next.y)) {
      sow(p, view, false);
      continue;
    }
    p.head = (p.head + 1) % kTrail;
    p.trail[p.head] = next;
    p.length = std::min(p.length + 1, kTrail);
  }
  ++frames_;
}

std::vector<Vec2> ParticlesItem::positions() const {
  std::vector<Vec2> at;
  for (const Particle& p : particles_)
    if (p.length > 0) at.push_back(p.trail[p.head]);
  return at;
}

void ParticlesItem::draw(QCPPainter* painter) {
  if (!field_ || particles_.empty()) return;
  const MapPixels map{field_->projection(), parentPlot()->xAxis, parentPlot()->yAxis};
  // Three paths by the age of a trail's part: bright at the head, faint at the tail. Each
  // part is one connected line (no caps between its segments: the stroker's cost).
  constexpr int kParts = 3;
  QPainterPath ages[kParts];
  QPointF points[kTrail];
  for (const Particle& p : particles_) {
    if (p.length < 2) continue;
    for (int k = 0; k < p.length; ++k)
      points[k] = map.toPixel(p.trail[(p.head - k + kTrail) % kTrail]);
    for (int part = 0; part < kParts; ++part) {
      const int from = part * (kTrail - 1) / kParts, to = (part + 1) * (kTrail - 1) / kParts;
      if (from + 1 >= p.length) break;
      QPainterPath& path = ages[part];
      path.moveTo(points[from]);
      for (int k = from + 1; k <= std::min(to, p.length - 1); ++k) path.lineTo(points[k]);
    }
  }
  painter->setAntialiasing(true);
  painter->setBrush(Qt::NoBrush);
  const int alpha[kParts] = {245, 150, 70};
  const double width[kParts] = {1.7, 1.0, 1.0};
  for (int a = kParts - 1; a >= 0; --a) {
    QPen pen(QColor(255, 255, 255, alpha[a]), width[a], Qt::SolidLine, Qt::FlatCap, Qt::BevelJoin);
    pen.setCosmetic(width[a] <= 1.0);  // the raster engine's fast lines
    painter->setPen(pen);
    painter->drawPath(ages[a]);
  }
}

}  // namespace oceanrl::ui
