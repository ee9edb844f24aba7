// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <qcustomplot.h>

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>
#include <algorithm>
#include <deque>
#include <vector>

#include "rl/Episode.h"

namespace oceanrl::ui {

// Trailing moving average over the last `window` values (fewer at the start).
class MovingAverage {
 public:
  explicit MovingAverage(int window = 50) : window_(window) {}
  double push(double v);
  void clear();
  int window() const { return window_; }

 private:
  int window_;
  std::deque<double> values_;
  double sum_ = 0.0;
};

// One learning curve: per-episode values (thin, light) and their moving average (bold), with
// axis ranges tracked incrementally so a replot never rescans a million points.
// Threading: GUI thread (or any single thread that owns the QCustomPlot).
class LearningCurve {
 public:
  LearningCurve(QCustomPlot* plot, const QString& title, const QString& yLabel, const QColor& color,
                int window = 50);
  void clear();
  void append(double episode, double value);
  // Sizes the average to the run: a window of max(50, n/200) episodes (so it stays a readable
  // trend over long runs), and at most ~2000 drawn points of it (the per-episode line keeps
  // every point). Call before appending.
  void setExpectedEpisodes(int n);
  // The x axis ends at the last episode drawn, no longer at the episodes expected (a stop).
  void endAtLastEpisode() { expected_ = 0; }
  void updateRanges();  // fit the axes to the data (unless the user zoomed)
  // A dashed horizontal reference line at `value` named `label` in the legend (kept by
  // clear()); the fitted y range includes it. clearReference() removes it.
  void setReference(double value, const QString& label);
  void clearReference();
  bool hasReference() const { return hasReference_; }
  double referenceValue() const { return reference_; }
  QCPGraph* referenceGraph() const { return ref_; }
  QCustomPlot* plot() const { return plot_; }
  QCPGraph* raw() const { return raw_; }
  QCPGraph* average() const { return avg_; }
  bool autoRange = true;

 private:
  QCustomPlot* plot_;
  QCPGraph* raw_;
  QCPGraph* avg_;
  QCPGraph* ref_;
  MovingAverage ma_;
  double reference_ = 0.0;
  bool hasReference_ = false;
  void placeReference(double xMax);
  double lo_ = 0.0, hi_ = 0.0, last_ = 0.0;
  bool any_ = false;
  int expected_ = 0;
  int stride_ = 1;
  long count_ = 0;
};

// The two live plots of the paper: steps per episode and return per episode, the steps plot
// with the time-optimal step count of the mission as a dashed line when it is known.
// Threading: GUI thread only; fed with copies of EpisodeStats from TrainingSnapshot.
class TrainingPlots : public QWidget {
  Q_OBJECT

 public:
  explicit TrainingPlots(QWidget* parent = nullptr);

  void clear();
  void setExpectedEpisodes(int n);
  // After a stop: the x axes end at the last episode run (LearningCurve::endAtLastEpisode).
  void endAtLastEpisode();
  void append(const std::vector<EpisodeStats>& episodes);
  // Fits the ranges now and redraws at most every kMinRedrawMs: a call sooner after the last
  // redraw is drawn once when the interval is over (the curves move little in 100 ms, and
  // two plots of many thousand points redrawn 30 times a second cost more than learning).
  void replot();
  static constexpr int kMinRedrawMs = 100;
  int redraws() const { return redraws_; }
  // The time-optimal decision steps of the mission; <= 0 removes the line.
  void setOptimalSteps(int steps);
  int optimalSteps() const;

  QCustomPlot* stepsPlot() const { return steps_.plot(); }
  QCustomPlot* returnPlot() const { return return_.plot(); }
  LearningCurve& stepsCurve() { return steps_; }
  LearningCurve& returnCurve() { return return_; }
  int pointCount() const { return stepsPlot()->graph(0)->dataCount(); }

 private:
  void redraw();
  LearningCurve steps_;
  LearningCurve return_;
  QTimer* redrawTimer_;  // owned by this widget
  QElapsedTimer sinceRedraw_;
  int redraws_ = 0;
};

// Styles `plot` as a learning-curve plot (fonts, grid, labels, legend).
void styleLearningPlot(QCustomPlot* plot, const QString& title, const QString& yLabel);

}  // namespace oceanrl::ui
