#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rl/Trainer.h"

namespace oceanrl {

// An output folder that appears whole or not at all: files are written into a hidden
// sibling folder, which commit() renames into place. If the object dies uncommitted
// (an error, a cancel), the partial folder is removed and an existing folder is untouched.
class OutputFolder {
 public:
  // Throws SettingsError if `target` exists and is not empty, unless `overwrite`.
  OutputFolder(std::filesystem::path target, bool overwrite);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Where to write `name` now (inside the staging folder).
  std::filesystem::path file(const std::string& name) const { return staging_ / name; }
  const std::filesystem::path& target() const { return target_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool overwrite_;
  bool committed_ = false;
};

// episode,steps,return,reached_goal,end_lon,end_lat,optimality_gap (steps / optimalSteps for
// episodes that reach the goal; empty otherwise or when optimalSteps <= 0).
void writeEpisodesCsv(const std::filesystem::path& file, const std::vector<EpisodeStats>& episodes,
                      int optimalSteps = -1);
// step,time_s,lon,lat,x_m,y_m,heading_deg,speed_mps,action
void writePathCsv(const std::filesystem::path& file, const std::vector<PathPoint>& path);
// A FeatureCollection: the path as a LineString ([lon, lat], RFC 7946) with per-point times
// in its properties, and Point features for start and goal.
void writePathGeoJson(const std::filesystem::path& file, const std::vector<PathPoint>& path,
                      const MissionSettings& mission, const nlohmann::json& properties,
                      const std::string& startTimeIso);
void writeJson(const std::filesystem::path& file, const nlohmann::json& j);
// Writes any text file; throws SettingsError naming the file on failure.
void writeTextFile(const std::filesystem::path& file, const std::string& text);

}  // namespace oceanrl
