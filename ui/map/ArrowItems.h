// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <vector>

#include "TrainingWorker.h"
#include "map/CachedItem.h"
#include "ocean/FlowField.h"

namespace oceanrl::ui {

// Current direction arrows on a pixel grid across the visible map. Each arrow's length is
// its speed relative to the field's top speed; the grid is laid in pixels at every view
// change, so the density stays the same whatever the zoom.
class VectorFieldItem : public CachedItem {
 public:
  explicit VectorFieldItem(QCustomPlot* plot) : CachedItem(plot) {}
  void setField(std::shared_ptr<const FlowField> f, int t, double maxSpeed);

 protected:
  void paintAll(QCPPainter* painter) override;

 private:
  std::shared_ptr<const FlowField> field_;
  int t_ = 0;
  double maxSpeed_ = 0.0;
};

// Greedy-action arrows of the learned policy (computed on the worker thread); a dot where the
// greedy action is to hold still (no thrust).
class PolicyArrowsItem : public CachedItem {
 public:
  explicit PolicyArrowsItem(QCustomPlot* plot) : CachedItem(plot) {}
  void setArrows(std::vector<PolicyArrow> a);
  bool empty() const { return arrows_.empty(); }
  // The look of one arrow and of one hold dot (the legend draws them too).
  static void paintArrows(QCPPainter* painter, const QPainterPath& arrows,
                          const QPainterPath& dots);

 protected:
  void paintAll(QCPPainter* painter) override;

 private:
  std::vector<PolicyArrow> arrows_;
};

}  // namespace oceanrl::ui
