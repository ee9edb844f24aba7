// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <vector>

#include "experiments/SweepResults.h"

class QCustomPlot;

namespace oceanrl {

// The figure of a parameter study in the style of Padrao et al. Fig. 7: one column per
// swept parameter, and per condition (surface, 5 m, ...) a row of steps per episode and a
// row of return per episode; in each panel one curve per value, the mean over seeds with a
// band of +-1 standard deviation, both smoothed over `smoothing` episodes.
// Writes <basePath>.png, .svg and .pdf. Creates an offscreen QApplication if the process
// has none (see ui::OffscreenApplication). Main thread only. Returns false with *error set.
bool writeSweepPlots(const std::vector<SweepCurve>& curves, const QString& basePath,
                     const QString& title, QString* error, int smoothing = 50);

// A run's learning curve while it trains: mean steps of its last 100 episodes.
struct LiveSample {
  int episode = 0;
  double meanSteps = 0.0;
};

// "surface: epsilon": the name of the plot panel a point belongs to.
QString studyPanelLabel(const SweepPoint& point);

// Draws one panel of a study into `plot` (the Experiments tab): per point of the panel one
// curve, the mean over seeds per episode (smoothed as the figure) for points in `finished`,
// else the mean of its runs' live samples (`live`, by run).
void drawStudyPanel(QCustomPlot* plot, const SweepPlan& plan, const QString& panel,
                    const std::vector<SweepCurve>& finished,
                    const std::vector<std::vector<LiveSample>>& live);

}  // namespace oceanrl
