// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <qcustomplot.h>

#include <QImage>

namespace oceanrl::ui {

// A line from `from` to `to` with an open arrow head of length `head` (at most 0.6 of the
// line) appended to `p`.
void arrowPath(QPainterPath* p, QPointF from, QPointF to, double head);

// An item drawn into a cached image of the map area, redrawn in full only when the view
// (ranges, size) or the content changes; subclasses may add to the cache incrementally.
// Exports (PNG/PDF/SVG) bypass the cache and draw directly, so vector output stays vector.
// Threading: GUI thread only.
class CachedItem : public QCPAbstractItem {
 public:
  explicit CachedItem(QCustomPlot* plot) : QCPAbstractItem(plot) { setSelectable(false); }
  double selectTest(const QPointF&, bool, QVariant*) const override { return -1; }
  void invalidate() { dirty_ = true; }

 protected:
  virtual void paintAll(QCPPainter* p) = 0;
  virtual bool hasIncrement() const { return false; }
  virtual void paintIncrement(QCPPainter*) {}
  void draw(QCPPainter* painter) override;
  // A paint into the screen buffer (not an export).
  static bool onScreen(const QCPPainter* p) {
    return !(p->modes() & (QCPPainter::pmVectorized | QCPPainter::pmNoCaching));
  }

 private:
  QImage cache_;
  QRect rect_;
  QCPRange xRange_, yRange_;
  double dpr_ = 1.0;
  bool dirty_ = true;
};

}  // namespace oceanrl::ui
