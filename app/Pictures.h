// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "experiments/Study.h"
#include "experiments/SweepResults.h"
#include "rl/Episode.h"

// The pictures of the command line: the learning curves of `train --plots` and the figure of
// a study (`sweep`, `merge`). CMake compiles one implementation: Pictures_qt.cpp (Qt and
// QCustomPlot through ui/) or, with OCEANRL_GUI=OFF, Pictures_none.cpp, which also stands in
// for the desktop app and `render`. A build without Qt refuses every picture with exit 1
// before any work is done, and does everything else as the full build does.
namespace oceanrl::cli {

// False in a build without the desktop app (OCEANRL_GUI=OFF).
bool havePictures();

// The one message of every refused picture, with what to do instead.
inline std::string withoutPicturesMessage(const std::string& instead) {
  return "this oceanrl was built without the desktop app (OCEANRL_GUI=OFF); " + instead;
}

// What a study without pictures can do instead (`sweep`, `merge`).
inline constexpr const char* kNoPicturesHint =
    "pass --no-plots for the tables (summary.csv, curves.csv) and draw the figure later with "
    "`oceanrl merge DIR` of a full build";

// DIR/steps.png, return.png (and .svg, .pdf), as ui/PlotExport.h writeTrainingPlots.
bool writeTrainingPictures(const std::vector<EpisodeStats>& episodes, const std::string& dir,
                           std::string* error);

// The figure of a study, <basePath>.png, .svg and .pdf, drawn panel by panel (ui/SweepPlots.h
// SweepFigure). Throws SettingsError "plots: REASON" (in a build without Qt, always).
std::unique_ptr<StudyFigure> makeSweepPictures(const StudyFigureLayout& layout,
                                               const std::string& basePath,
                                               const std::string& title, int smoothing);

}  // namespace oceanrl::cli
