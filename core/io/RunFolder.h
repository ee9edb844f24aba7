// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/AtomicFile.h"
#include "rl/Episode.h"
#include "sim/Environment.h"

namespace oceanrl {

// The hidden file by which oceanrl recognises a folder it wrote itself: JSON with "kind"
// ("run" for a run folder, "study" for a study folder, "partial" for a folder being
// staged), "oceanrl_version", and for a finished run folder "files", every file written
// into it (relative paths). --overwrite replaces only such a folder, and only if it holds
// nothing else: a file oceanrl did not write is never deleted.
inline constexpr const char* kFolderMarker = ".oceanrl-run";

// Throws SettingsError naming `folder` unless it is a run folder oceanrl wrote that holds
// only files oceanrl wrote (so replacing it loses nothing of the user's).
void requireReplaceable(const std::filesystem::path& folder);

// After oceanrl wrote `file` into a finished run folder (e.g. `render --out RUN/map.png`),
// lists it in the folder's marker, so a later --overwrite of that run still replaces the
// folder whole. Does nothing when the file's folder is not an oceanrl run folder.
void recordFileInRunFolder(const std::filesystem::path& file);

// `--out dir/`, `--out ./dir` and `--out dir` are the same folder; "." and ".." become the
// absolute folder. Throws SettingsError for an empty path or the root.
std::filesystem::path normaliseFolderPath(const std::filesystem::path& folder);

// One process (and one object in it) at a time writes a folder: an flock-ed file
// ".NAME.lock" beside it holds the writer's PID. The lock dies with its process, even on
// kill -9, so a claim is never stale; the file is removed when the claim is released.
class FolderClaim {
 public:
  // Throws SettingsError "FOLDER is being written by another oceanrl run (pid N)".
  explicit FolderClaim(const std::filesystem::path& folder);
  ~FolderClaim();
  FolderClaim(const FolderClaim&) = delete;
  FolderClaim& operator=(const FolderClaim&) = delete;

 private:
  std::filesystem::path lockFile_;
  int fd_ = -1;
};

// An output folder that appears whole or not at all: files are written into a hidden
// sibling folder (".NAME.partial-PID"), which commit() renames into place. If the object
// dies uncommitted (an error, a cancel), the partial folder is removed and an existing
// folder is untouched. The target is claimed (FolderClaim) for the object's lifetime, so a
// second run into the same place is refused at once. Leftovers of runs into the same
// place that were killed (partial and ".NAME.old-PID" folders of dead processes) are
// cleaned up; an old folder whose replacement never arrived is put back.
class OutputFolder {
 public:
  // Throws SettingsError if `target` exists and is not empty, unless `overwrite`; with
  // `overwrite`, if it is not a run folder oceanrl wrote (requireReplaceable).
  OutputFolder(std::filesystem::path target, bool overwrite);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Where to write `name` now (inside the staging folder).
  std::filesystem::path file(const std::string& name) const { return staging_ / name; }
  const std::filesystem::path& target() const { return target_; }
  void commit();

 private:
  // Throws SettingsError unless `target_` is absent, empty, or (with overwrite_) a run
  // folder oceanrl wrote that holds only its own files.
  void requireTargetMayBeReplaced() const;

  std::filesystem::path target_;
  std::unique_ptr<FolderClaim> claim_;  // released last
  std::filesystem::path staging_;
  std::unique_ptr<DisplayAlias> alias_;
  bool overwrite_;
  bool committed_ = false;
};

// episode,steps,return,reached_goal,end_lon,end_lat,optimality_gap (steps / optimalSteps for
// episodes that reach the goal; empty otherwise or when optimalSteps <= 0).
void writeEpisodesCsv(const std::filesystem::path& file, const std::vector<EpisodeStats>& episodes,
                      int optimalSteps = -1);
// The one reader of episodes.csv (the app, `render` and the studies' tables): columns found by
// their header names (episode, steps, return, reached_goal, end_lon, end_lat; others are
// ignored), blank lines skipped. endXY is left at 0. Throws DataError naming the file, and the
// line of a malformed row.
std::vector<EpisodeStats> readEpisodesCsv(const std::filesystem::path& file);
// step,time_s,lon,lat,x_m,y_m,heading_deg,speed_mps,action; heading_deg is the compass
// bearing (degrees clockwise from north) of the heading steered into the point.
void writePathCsv(const std::filesystem::path& file, const std::vector<PathPoint>& path);
// A FeatureCollection: the path as a LineString ([lon, lat], RFC 7946) with per-point times
// (time_s) and compass headings (heading_deg) in its properties, and Point features for start and
// goal.
void writePathGeoJson(const std::filesystem::path& file, const std::vector<PathPoint>& path,
                      const MissionSettings& mission, const nlohmann::json& properties,
                      const std::string& startTimeIso);
void writeJson(const std::filesystem::path& file, const nlohmann::json& j);
// Writes any text file atomically (writeBytesAtomically); throws SettingsError naming the
// file and the reason on failure.
void writeTextFile(const std::filesystem::path& file, const std::string& text);

}  // namespace oceanrl
