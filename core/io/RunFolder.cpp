#include "io/RunFolder.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

namespace oceanrl {
namespace fs = std::filesystem;

OutputFolder::OutputFolder(fs::path target, bool overwrite)
    : target_(std::move(target)), overwrite_(overwrite) {
  std::error_code ec;
  if (target_.empty()) throw SettingsError("--out needs a folder name");
  if (fs::exists(target_, ec)) {
    if (!fs::is_directory(target_, ec))
      throw SettingsError("output " + target_.string() + " exists and is not a folder");
    if (!fs::is_empty(target_, ec) && !overwrite_)
      throw SettingsError("output folder " + target_.string() +
                          " already holds files; choose another --out or pass --overwrite");
  }
  fs::path parent = target_.parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec))
    throw SettingsError("cannot create output folder " + target_.string() + ": " + parent.string() +
                        " does not exist");
  staging_ =
      parent / ("." + target_.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec))
    throw SettingsError("cannot create output folder in " + parent.string() + ": " + ec.message());
}

OutputFolder::~OutputFolder() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void OutputFolder::commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(target_, ec)) {
    old = target_.parent_path() /
          ("." + target_.filename().string() + ".old-" + std::to_string(::getpid()));
    fs::rename(target_, old, ec);
    if (ec) throw SettingsError("cannot replace " + target_.string() + ": " + ec.message());
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    if (!old.empty()) fs::rename(old, target_, ec);
    throw SettingsError("cannot move results into " + target_.string() + ": " + ec.message());
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

void writeTextFile(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw SettingsError("cannot write " + file.string());
}

namespace {

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

void writeEpisodesCsv(const fs::path& file, const std::vector<EpisodeStats>& episodes,
                      int optimalSteps) {
  std::string s = "episode,steps,return,reached_goal,end_lon,end_lat,optimality_gap\n";
  s.reserve(episodes.size() * 56 + 64);
  char line[160];
  for (const EpisodeStats& e : episodes) {
    const int n = std::snprintf(line, sizeof line, "%d,%d,%.10g,%d,%.6f,%.6f,", e.episode, e.steps,
                                e.ret, e.reachedGoal ? 1 : 0, e.end.lon, e.end.lat);
    if (e.reachedGoal && optimalSteps > 0)
      std::snprintf(line + n, sizeof line - n, "%.4f", static_cast<double>(e.steps) / optimalSteps);
    s += line;
    s += '\n';
  }
  writeTextFile(file, s);
}

void writePathCsv(const fs::path& file, const std::vector<PathPoint>& path) {
  std::string s = "step,time_s,lon,lat,x_m,y_m,heading_deg,speed_mps,action\n";
  char line[200];
  for (const PathPoint& p : path) {
    std::snprintf(line, sizeof line, "%d,%.1f,%.6f,%.6f,%.2f,%.2f,%.2f,%.3f,%d\n", p.step,
                  p.elapsed, p.position.lon, p.position.lat, p.x, p.y, p.heading / kDegToRad,
                  p.speedThroughWater, p.action);
    s += line;
  }
  writeTextFile(file, s);
}

void writePathGeoJson(const fs::path& file, const std::vector<PathPoint>& path,
                      const MissionSettings& mission, const nlohmann::json& properties,
                      const std::string& startTimeIso) {
  using nlohmann::json;
  json coords = json::array();
  json times = json::array();
  for (const PathPoint& p : path) {
    coords.push_back(
        {std::stod(fmt("%.6f", p.position.lon)), std::stod(fmt("%.6f", p.position.lat))});
    times.push_back(p.elapsed);
  }
  json lineProps = properties;
  lineProps["name"] = "path";
  lineProps["time_s"] = times;
  if (!startTimeIso.empty()) lineProps["start_time"] = startTimeIso;
  json fc = {{"type", "FeatureCollection"}, {"features", json::array()}};
  fc["features"].push_back({{"type", "Feature"},
                            {"geometry", {{"type", "LineString"}, {"coordinates", coords}}},
                            {"properties", lineProps}});
  fc["features"].push_back(
      {{"type", "Feature"},
       {"geometry", {{"type", "Point"}, {"coordinates", {mission.start.lon, mission.start.lat}}}},
       {"properties", {{"name", "start"}}}});
  fc["features"].push_back(
      {{"type", "Feature"},
       {"geometry", {{"type", "Point"}, {"coordinates", {mission.goal.lon, mission.goal.lat}}}},
       {"properties", {{"name", "goal"}}}});
  writeTextFile(file, fc.dump(1) + "\n");
}

void writeJson(const fs::path& file, const nlohmann::json& j) {
  writeTextFile(file, j.dump(2) + "\n");
}

}  // namespace oceanrl
