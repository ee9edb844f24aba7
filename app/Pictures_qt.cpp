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

bool writeSweepPictures(const std::vector<SweepCurve>& curves, const std::string& basePath,
                        const std::string& title, std::string* error, int smoothing) {
  QString e;
  const bool ok = writeSweepPlots(curves, QString::fromStdString(basePath),
                                  QString::fromStdString(title), &e, smoothing);
  if (!ok && error) *error = e.toStdString();
  return ok;
}

}  // namespace oceanrl::cli
