// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <deque>
#include <vector>

#include "map/CachedItem.h"
#include "rl/Trainer.h"

namespace oceanrl::ui {

// End points of past episodes (paper Fig. 5): white = reached the goal, red = did not. Small
// and translucent, drawn under the paths, so the end of the latest path stays visible. The
// most recent 20000 are kept. New points are added to the cached image, so a frame costs
// O(new episodes), not O(all episodes).
class EndPointsItem : public CachedItem {
 public:
  explicit EndPointsItem(QCustomPlot* plot);
  void add(const std::vector<EpisodeStats>& e);
  void clear();
  bool empty() const { return points_.empty(); }
  // How many points lie in the pixel rectangle (for placing the legend).
  int countIn(const QRectF& pixels) const;
  // Draws one end point centred on `c` (the legend shows them too).
  static void paintDot(QPainter* painter, QPointF c, bool reached);
  // Paints of the whole set or of new points into the screen cache (not exports).
  int screenPaints() const { return screenPaints_; }

 protected:
  void paintAll(QCPPainter* painter) override;
  bool hasIncrement() const override { return drawn_ < points_.size(); }
  void paintIncrement(QCPPainter* painter) override;
  void draw(QCPPainter* painter) override;

 private:
  struct Point {
    LonLat at;
    bool reached;
  };
  QPointF pixel(const Point& p) const;
  void paintRange(QCPPainter* painter, size_t from);
  std::deque<Point> points_;
  size_t drawn_ = 0;
  QImage hit_, miss_;
  int screenPaints_ = 0;
};

}  // namespace oceanrl::ui
