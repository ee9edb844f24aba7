// SPDX-License-Identifier: GPL-3.0-or-later
// The pictures drawn with Qt and QCustomPlot (ui/), for builds with OCEANRL_GUI=ON.
#include <QString>

#include "Pictures.h"
#include "PlotExport.h"
#include "SweepPlots.h"

namespace oceanrl::cli {

bool havePictures() { return true; }

bool writeTrainingPictures(const std::vector<EpisodeStats>& episodes, const std::string& dir,
                           std::string* error) {
  QString e;
  const bool ok = writeTrainingPlots(episodes, QString::fromStdString(dir), &e);
  if (!ok && error) *error = e.toStdString();
  return ok;
}

std::unique_ptr<StudyFigure> makeSweepPictures(const StudyFigureLayout& layout,
                                               const std::string& basePath,
                                               const std::string& title, int smoothing) {
  return std::make_unique<SweepFigure>(layout, QString::fromStdString(basePath),
                                       QString::fromStdString(title), smoothing);
}

}  // namespace oceanrl::cli
