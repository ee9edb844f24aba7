// SPDX-License-Identifier: GPL-3.0-or-later
// The files of a run folder: episodes.csv (written and read), paths as CSV and GeoJSON,
// JSON and text.
#include "io/RunFolder.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "Errors.h"
#include "io/InputFile.h"
#include "io/MissionExport.h"

namespace oceanrl {
namespace fs = std::filesystem;

void writeTextFile(const fs::path& file, const std::string& text) {
  writeBytesAtomically(file, text);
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
    if (const double gap = optimalityGap(e.steps, e.reachedGoal, optimalSteps); gap > 0)
      std::snprintf(line + n, sizeof line - n, "%.4f", gap);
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
                  p.elapsed, p.position.lon, p.position.lat, p.x, p.y, compassBearingDeg(p.heading),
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
  json headings = json::array();  // compass bearings, as heading_deg everywhere
  for (const PathPoint& p : path) {
    headings.push_back(std::round(compassBearingDeg(p.heading) * 100) / 100);
    coords.push_back(
        {std::stod(fmt("%.6f", p.position.lon)), std::stod(fmt("%.6f", p.position.lat))});
    times.push_back(p.elapsed);
  }
  json lineProps = properties;
  lineProps["name"] = "path";
  lineProps["time_s"] = times;
  lineProps["heading_deg"] = headings;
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

namespace {

std::vector<std::string> splitCsvLine(std::string line) {
  while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
  std::vector<std::string> cells;
  size_t k = 0;
  while (true) {
    const size_t comma = line.find(',', k);
    cells.push_back(line.substr(k, comma == std::string::npos ? std::string::npos : comma - k));
    if (comma == std::string::npos) return cells;
    k = comma + 1;
  }
}

// The whole cell as a finite number.
bool cellNumber(const std::vector<std::string>& cells, size_t column, double* out) {
  if (column >= cells.size() || cells[column].empty()) return false;
  const char* text = cells[column].c_str();
  char* end = nullptr;
  *out = std::strtod(text, &end);
  return end == text + cells[column].size() && std::isfinite(*out);
}

}  // namespace

std::vector<EpisodeStats> readEpisodesCsv(const fs::path& file) {
  // Refused unless a regular file (a FIFO would block); at most 1 GiB.
  std::istringstream in(readDataFile(file.string(), std::uint64_t(1) << 30));
  std::string line;
  if (!std::getline(in, line)) throw DataError(file.string() + ": empty episodes file");
  const std::vector<std::string> header = splitCsvLine(line);
  size_t column[6];
  const char* names[6] = {"episode", "steps", "return", "reached_goal", "end_lon", "end_lat"};
  for (int c = 0; c < 6; ++c) {
    const auto it = std::find(header.begin(), header.end(), names[c]);
    if (it == header.end()) throw DataError(file.string() + ": no column " + names[c]);
    column[c] = static_cast<size_t>(it - header.begin());
  }
  std::vector<EpisodeStats> out;
  for (int lineNo = 2; std::getline(in, line); ++lineNo) {
    const std::vector<std::string> cells = splitCsvLine(line);
    if (cells.size() == 1 && cells[0].empty()) continue;
    const auto bad = [&](const std::string& what) {
      return DataError(file.string() + ": line " + std::to_string(lineNo) +
                       " is not a valid episode row (" + what + ")");
    };
    if (cells.size() < header.size())
      throw bad(std::to_string(cells.size()) + " cells, " + std::to_string(header.size()) +
                " columns");
    double v[6];
    for (int c = 0; c < 6; ++c) {
      const bool whole = c < 2 || c == 3;  // episode, steps, reached_goal
      if (!cellNumber(cells, column[c], &v[c]) ||
          (whole && (v[c] != std::floor(v[c]) || std::fabs(v[c]) > 2e9)) || (c == 1 && v[c] < 0) ||
          (c == 3 && v[c] != 0.0 && v[c] != 1.0))
        throw bad(std::string(names[c]) + " '" + cells[column[c]] + "'");
    }
    EpisodeStats e;
    e.episode = static_cast<int>(v[0]);
    e.steps = static_cast<int>(v[1]);
    e.ret = v[2];
    e.reachedGoal = v[3] != 0.0;
    e.end = {v[4], v[5]};
    out.push_back(e);
  }
  return out;
}

}  // namespace oceanrl
