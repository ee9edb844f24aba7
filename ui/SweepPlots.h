// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <vector>

#include "experiments/SweepResults.h"

namespace oceanrl {

// The figure of a parameter study in the style of Padrao et al. Fig. 7: one column per
// swept parameter, and per condition (surface, 5 m, ...) a row of steps per episode and a
// row of return per episode; in each panel one curve per value, the mean over seeds with a
// band of +-1 standard deviation, both smoothed over `smoothing` episodes.
// Writes <basePath>.png, .svg and .pdf. Creates an offscreen QApplication if the process
// has none (see ui::OffscreenApplication). Main thread only. Returns false with *error set.
bool writeSweepPlots(const std::vector<SweepCurve>& curves, const QString& basePath,
                     const QString& title, QString* error, int smoothing = 50);

}  // namespace oceanrl
