// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <memory>
#include <vector>

#include "PlotExport.h"
#include "experiments/Study.h"
#include "experiments/SweepResults.h"

class QCustomPlot;

namespace oceanrl {

// The figure of a parameter study in the style of Padrao et al. Fig. 7: one column per
// swept parameter, and per condition (surface, 5 m, ...) a row of steps per episode and a
// row of return per episode; in each panel one curve per value, the mean over seeds with a
// band of +-1 standard deviation, both smoothed over `smoothing` episodes.
// Each panel is drawn as it is added, at once into the PNG image, the SVG and the PDF held
// in memory; write() writes <basePath>.png, .svg and .pdf. Creates an offscreen
// QApplication if the process has none (see ui::OffscreenApplication). Main thread only.
// Throws SettingsError "plots: REASON".
class SweepFigure final : public StudyFigure {
 public:
  SweepFigure(const StudyFigureLayout& layout, const QString& basePath, const QString& title,
              int smoothing = 50);
  ~SweepFigure() override;
  SweepFigure(const SweepFigure&) = delete;
  SweepFigure& operator=(const SweepFigure&) = delete;
  void addPanel(int condition, int parameter, const std::vector<SweepCurve>& curves) override;
  void write() override;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Canvas;
  // Draws `plot` at (x, y), w x h pixels, on the three pictures.
  void paint(QCustomPlot* plot, int x, int y, int w, int h);
  ui::OffscreenApplication app_;
  StudyFigureLayout layout_;
  QString basePath_;
  int smoothing_ = 50;
  int width_ = 0, height_ = 0, headerHeight_ = 0;
  std::unique_ptr<Canvas> canvas_;  // null once written
};

// The whole figure of these curves at once (a SweepFigure). Returns false with *error set.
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
