// SPDX-License-Identifier: GPL-3.0-or-later
// A build without Qt (OCEANRL_GUI=OFF): the desktop app, `render` and the plots are refused
// with one message and exit 1 (a feature this build lacks, not a mistyped command line).
#include <cstdio>

#include "Commands.h"
#include "Errors.h"
#include "Pictures.h"

namespace oceanrl::cli {

bool havePictures() { return false; }

bool writeTrainingPictures(const std::vector<EpisodeStats>&, const std::string&,
                           std::string* error) {
  if (error) *error = withoutPicturesMessage("the learning curves are in episodes.csv");
  return false;
}

std::unique_ptr<StudyFigure> makeSweepPictures(const StudyFigureLayout&, const std::string&,
                                               const std::string&, int) {
  throw SettingsError("plots: " + withoutPicturesMessage("the curves are in curves.csv"));
}

int runDesktop(int, char**) {
  std::fprintf(stderr, "oceanrl: %s\n",
               withoutPicturesMessage("`oceanrl --help` lists the commands it has").c_str());
  return 1;
}

int runRender(int, char**) {
  std::fprintf(
      stderr, "oceanrl render: %s\n",
      withoutPicturesMessage("draw the map with a full build, or load greedy_path.geojson in a GIS")
          .c_str());
  return 1;
}

}  // namespace oceanrl::cli
