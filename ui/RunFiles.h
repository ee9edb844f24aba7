// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <optional>
#include <vector>

#include "rl/Episode.h"
#include "sim/Settings.h"

namespace oceanrl::ui {

// What a run folder written by `oceanrl train` holds that the map can draw.
struct RunOverlay {
  std::vector<EpisodeStats> episodes;   // from episodes.csv (episode, steps, return, ends)
  std::vector<PathPoint> greedyPath;    // from greedy_path.csv (lon, lat; step and time)
  std::optional<RunSettings> settings;  // from config.json, when present
};

// Reads DIR/episodes.csv, DIR/greedy_path.csv and DIR/config.json (each optional, but at
// least one CSV must be there). Columns are found by their header names. Returns false with
// *error naming the file and line on a malformed file.
bool readRunFolder(const QString& dir, RunOverlay* out, QString* error);

}  // namespace oceanrl::ui
