// SPDX-License-Identifier: GPL-3.0-or-later
#include "TrainingPlots.h"

#include <QHBoxLayout>
#include <algorithm>

namespace oceanrl::ui {

double MovingAverage::push(double v) {
  values_.push_back(v);
  sum_ += v;
  if (static_cast<int>(values_.size()) > window_) {
    sum_ -= values_.front();
    values_.pop_front();
  }
  return sum_ / static_cast<double>(values_.size());
}

void MovingAverage::clear() {
  values_.clear();
  sum_ = 0.0;
}

void styleLearningPlot(QCustomPlot* plot, const QString& title, const QString& yLabel) {
  plot->plotLayout()->insertRow(0);
  auto* t = new QCPTextElement(
      plot, title, QFont(plot->font().family(), plot->font().pointSize() + 1, QFont::Bold));
  plot->plotLayout()->addElement(0, 0, t);
  plot->xAxis->setLabel(QObject::tr("Episode"));
  plot->yAxis->setLabel(yLabel);
  plot->legend->setVisible(true);
  plot->legend->setBrush(QColor(255, 255, 255, 220));
  plot->legend->setBorderPen(QPen(QColor(180, 180, 180)));
  plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
  for (QCPAxis* a : {plot->xAxis, plot->yAxis}) a->grid()->setPen(QPen(QColor(225, 225, 225)));
  plot->xAxis->ticker()->setTickCount(6);
  plot->setMinimumSize(200, 120);
}

LearningCurve::LearningCurve(QCustomPlot* plot, const QString& title, const QString& yLabel,
                             const QColor& color, int window)
    : plot_(plot), ma_(window) {
  styleLearningPlot(plot, title, yLabel);
  raw_ = plot->addGraph();
  raw_->setName(QObject::tr("per episode"));
  QColor light = color;
  light.setAlpha(90);
  raw_->setPen(QPen(light, 1.0));
  raw_->setAntialiased(false);  // thousands of points: crisp and cheap
  avg_ = plot->addGraph();
  avg_->setName(QObject::tr("moving average (%1)").arg(window));
  // One pixel wide: a wider antialiased pen on a jagged line costs ~50x more per redraw.
  avg_->setPen(QPen(color.darker(150), 1.0));
  // Two points across the x range, moved with it; a graph so the legend names it.
  ref_ = plot->addGraph();
  ref_->setPen(QPen(QColor(20, 20, 20), 1.5, Qt::DashLine));
  ref_->setVisible(false);
  ref_->removeFromLegend();
  plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  QObject::connect(plot, &QCustomPlot::mousePress, plot,
                   [this](QMouseEvent*) { autoRange = false; });
  QObject::connect(plot, &QCustomPlot::mouseWheel, plot,
                   [this](QWheelEvent*) { autoRange = false; });
  QObject::connect(plot, &QCustomPlot::mouseDoubleClick, plot, [this](QMouseEvent*) {
    autoRange = true;
    updateRanges();
    plot_->replot();
  });
  updateRanges();
}

void LearningCurve::setExpectedEpisodes(int n) {
  expected_ = n;
  stride_ = std::max(1, n / 2000);
  const int window = std::max(50, n / 200);
  if (window != ma_.window()) {
    ma_ = MovingAverage(window);
    avg_->setName(QObject::tr("moving average (%1)").arg(window));
  }
}

void LearningCurve::setReference(double value, const QString& label) {
  reference_ = value;
  hasReference_ = true;
  ref_->setName(label);
  ref_->setVisible(true);
  if (!plot_->legend->hasItemWithPlottable(ref_)) ref_->addToLegend();
  placeReference(std::max({last_, static_cast<double>(expected_), 1.0}) * 1.01);
}

void LearningCurve::clearReference() {
  hasReference_ = false;
  ref_->data()->clear();
  ref_->setVisible(false);
  ref_->removeFromLegend();
}

void LearningCurve::placeReference(double xMax) {
  if (!hasReference_) return;
  ref_->setData(QVector<double>{0.0, xMax}, QVector<double>{reference_, reference_}, true);
}

void LearningCurve::clear() {
  raw_->data()->clear();
  avg_->data()->clear();
  ma_.clear();
  any_ = false;
  lo_ = hi_ = last_ = 0.0;
  count_ = 0;
  expected_ = 0;  // a Reset's plot starts again from the empty range
  autoRange = true;
}

void LearningCurve::append(double episode, double value) {
  raw_->addData(episode, value);
  const double mean = ma_.push(value);
  if (count_++ % stride_ == 0) avg_->addData(episode, mean);
  if (!any_) {
    lo_ = hi_ = value;
    any_ = true;
  } else {
    lo_ = std::min(lo_, value);
    hi_ = std::max(hi_, value);
  }
  last_ = episode;
}

void LearningCurve::updateRanges() {
  if (!autoRange) return;
  const double xMax = std::max({last_, static_cast<double>(expected_), 1.0});
  plot_->xAxis->setRange(0.0, xMax * 1.01);
  placeReference(xMax * 1.01);
  double lo = lo_, hi = hi_;
  if (!any_) {
    if (!hasReference_) {
      plot_->yAxis->setRange(0.0, 1.0);
      return;
    }
    // Before the first episode: the reference line in the lower half of a range from zero.
    lo = std::min(0.0, reference_);
    hi = std::max(0.0, 2.0 * reference_);
  } else if (hasReference_) {
    lo = std::min(lo, reference_);
    hi = std::max(hi, reference_);
  }
  const double pad = std::max(1e-9, (hi - lo) * 0.05);
  plot_->yAxis->setRange(lo - pad, hi + (hi > lo ? pad : 1.0));
}

TrainingPlots::TrainingPlots(QWidget* parent)
    : QWidget(parent),
      steps_(new QCustomPlot(this), tr("Steps per episode"), tr("Steps (decisions)"),
             QColor(31, 119, 180)),
      return_(new QCustomPlot(this), tr("Return per episode"), tr("Return (reward sum)"),
              QColor(44, 160, 44)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(steps_.plot());
  layout->addWidget(return_.plot());
  redrawTimer_ = new QTimer(this);
  redrawTimer_->setSingleShot(true);
  connect(redrawTimer_, &QTimer::timeout, this, &TrainingPlots::redraw);
}

void TrainingPlots::clear() {
  steps_.clear();
  return_.clear();
  replot();
}

void TrainingPlots::setExpectedEpisodes(int n) {
  steps_.setExpectedEpisodes(n);
  return_.setExpectedEpisodes(n);
}

void TrainingPlots::endAtLastEpisode() {
  steps_.endAtLastEpisode();
  return_.endAtLastEpisode();
  replot();
}

void TrainingPlots::append(const std::vector<EpisodeStats>& episodes) {
  for (const EpisodeStats& e : episodes) {
    steps_.append(e.episode, e.steps);
    return_.append(e.episode, e.ret);
  }
}

void TrainingPlots::setOptimalSteps(int steps) {
  if (steps > 0)
    steps_.setReference(steps, tr("time-optimal (%1 steps)").arg(steps));
  else
    steps_.clearReference();
}

int TrainingPlots::optimalSteps() const {
  return steps_.hasReference() ? static_cast<int>(steps_.referenceValue()) : -1;
}

void TrainingPlots::replot() {
  steps_.updateRanges();
  return_.updateRanges();
  if (redrawTimer_->isActive()) return;
  const qint64 since = sinceRedraw_.isValid() ? sinceRedraw_.elapsed() : kMinRedrawMs;
  if (since >= kMinRedrawMs)
    redraw();
  else
    redrawTimer_->start(static_cast<int>(kMinRedrawMs - since));
}

void TrainingPlots::redraw() {
  ++redraws_;
  sinceRedraw_.start();
  steps_.updateRanges();
  return_.updateRanges();
  steps_.plot()->replot(QCustomPlot::rpQueuedReplot);
  return_.plot()->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace oceanrl::ui
