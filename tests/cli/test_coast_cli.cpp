// SPDX-License-Identifier: GPL-3.0-or-later
// The real coast and the clearance as the user meets them: the default mission's greedy
// (--preset best) and time-optimal paths checked against GSHHG at full resolution by GMT
// (`gmt select -Ns/k -Df`, an independent reader), the settings recorded in summary.json and
// config.json, and the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "CliRunner.h"

namespace oceanrl {
namespace {

using namespace testing;  // CliRunner.h

bool haveGmt() {
  return runShell(
             "command -v gmt >/dev/null 2>&1 && test -f "
             "/usr/share/gmt-gshhg/binned_GSHHS_f.nc && echo yes")
             .output.find("yes") != std::string::npos;
}

#define REQUIRE_GMT()                                                                    \
  if (!haveGmt())                                                                        \
  GTEST_SKIP() << "gmt and gmt-gshhg-full are not installed (packaging/install-deps.sh " \
                  "installs them); this test checks the paths with GMT"

// lon,lat of a path CSV with columns named lon and lat, with points every ~20 m between
// them (linear in lon/lat, as the local plane is).
std::vector<std::pair<double, double>> densePath(const std::string& csv) {
  std::istringstream in(csv);
  std::string header;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string n; std::getline(hs, n, ',');) names.push_back(n);
  size_t lonAt = names.size(), latAt = names.size();
  for (size_t k = 0; k < names.size(); ++k) {
    if (names[k] == "lon") lonAt = k;
    if (names[k] == "lat") latAt = k;
  }
  std::vector<std::pair<double, double>> points;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    if (cells.size() <= std::max(lonAt, latAt)) continue;
    const std::pair<double, double> p{std::stod(cells[lonAt]), std::stod(cells[latAt])};
    if (!points.empty()) {
      const auto q = points.back();
      const double metres =
          std::hypot((p.first - q.first) * 93000.0, (p.second - q.second) * 111000.0);
      const int n = static_cast<int>(metres / 20.0) + 1;
      for (int m = 1; m < n; ++m) {
        const double w = static_cast<double>(m) / n;
        points.push_back({q.first + w * (p.first - q.first), q.second + w * (p.second - q.second)});
      }
    }
    points.push_back(p);
  }
  return points;
}

// The points GMT puts on GSHHG land (full resolution).
size_t pointsOnLand(const std::vector<std::pair<double, double>>& points, const TempDir& tmp,
                    std::string* first) {
  const std::string file = tmp / "points.txt";
  {
    std::ofstream out(file);
    out.precision(10);
    for (const auto& [lon, lat] : points) out << lon << " " << lat << "\n";
  }
  const CliResult r = runShell("gmt select " + file + " -Ns/k -Df -fg 2>/dev/null");
  std::istringstream in(r.output);
  size_t n = 0;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) {
      if (n == 0) *first = line;
      ++n;
    }
  return n;
}

TEST(CliCoast, TheDefaultMissionsPathsStayOffGshhgLand) {
  REQUIRE_GMT();
  TempDir tmp("coast_paths");
  const auto train = runCli("train --preset best --quiet --out " + (tmp / "run"));
  ASSERT_EQ(train.exitCode, 0) << train.output;
  const auto opt = runCli("optimal --quiet --out " + (tmp / "opt"));
  ASSERT_EQ(opt.exitCode, 0) << opt.output;
  for (const std::string file : {tmp / "run/greedy_path.csv", tmp / "opt/optimal_path.csv"}) {
    const auto points = densePath(readFile(file));
    ASSERT_GT(points.size(), 1000u) << file;
    std::string first;
    EXPECT_EQ(pointsOnLand(points, tmp, &first), 0u) << file << ": first on land " << first;
  }
  const auto s = nlohmann::json::parse(readFile(tmp / "run/summary.json"));
  // Whether the greedy path reaches the goal is the learner's affair (with the real coast the
  // `best` preset's greedy path of seed 1 is pinned south of Catalina); the path, wherever it
  // ends, stays off land and keeps the clearance.
  EXPECT_EQ(s["obstacles"]["coast"], "gshhg");
  EXPECT_EQ(s["obstacles"]["coast_resolution"], "f");
  EXPECT_EQ(s["obstacles"]["clearance_m"], 200.0);
  EXPECT_GE(s["greedy"]["clearance"]["min_clearance_m"].get<double>(), 200.0);
  EXPECT_GE(s["optimal_clearance"]["min_clearance_m"].get<double>(), 200.0);
  // The exports a vehicle is sent record the obstacles and the path's least clearance.
  const std::string gpx = readFile(tmp / "run/greedy_path.gpx");
  EXPECT_NE(gpx.find("<desc>obstacles: GSHHG full resolution (binned_GSHHS_f.nc), clearance 200 m"),
            std::string::npos)
      << gpx.substr(0, 800);
  EXPECT_NE(gpx.find("least clearance of the path"), std::string::npos);
  const auto plan = nlohmann::json::parse(readFile(tmp / "run/mission.plan"));
  EXPECT_GE(plan["oceanrl"]["min_clearance_m"].get<double>(), 200.0);
  EXPECT_NE(plan["oceanrl"]["obstacles"].get<std::string>().find("clearance 200 m"),
            std::string::npos);
  const auto geojson = nlohmann::json::parse(readFile(tmp / "opt/optimal_path.geojson"));
  bool recorded = false;
  for (const auto& f : geojson["features"])
    recorded |= f["properties"].contains("min_clearance_m") &&
                f["properties"]["min_clearance_m"].get<double>() >= 200.0;
  EXPECT_TRUE(recorded);
  const auto config = nlohmann::json::parse(readFile(tmp / "run/config.json"));
  EXPECT_EQ(config["environment"]["coast"], "gshhg");
  EXPECT_EQ(config["environment"]["clearance_m"], 200.0);
}

TEST(CliCoast, RefusalsNameThePart) {
  TempDir tmp("coast_refusals");
  // On Santa Catalina Island, where the model has water.
  const auto onIsland = runCli("optimal --quiet --start -118.58,33.46 --out " + (tmp / "a"));
  if (haveGmt()) {
    EXPECT_EQ(onIsland.exitCode, 1) << onIsland.output;
    EXPECT_NE(onIsland.output.find("start -118.58,33.46 is on land by the GSHHG shoreline"),
              std::string::npos)
        << onIsland.output;
  }
  // Within the clearance of the model's land.
  const auto near = runCli("optimal --quiet --clearance 20000 --out " + (tmp / "b"));
  EXPECT_EQ(near.exitCode, 1) << near.output;
  EXPECT_NE(near.output.find("within the clearance of 20000 m"), std::string::npos) << near.output;
  const auto badCoast = runCli("optimal --quiet --coast gshhg:x --out " + (tmp / "c"));
  EXPECT_EQ(badCoast.exitCode, 1) << badCoast.output;
  EXPECT_NE(badCoast.output.find("coast must be none, gshhg or gshhg:R"), std::string::npos)
      << badCoast.output;
  const auto negative = runCli("optimal --quiet --clearance -5 --out " + (tmp / "d"));
  EXPECT_EQ(negative.exitCode, 1) << negative.output;
  EXPECT_NE(negative.output.find("clearance"), std::string::npos) << negative.output;
  // Without the coast and the clearance the start on the island is the model's water.
  const auto bare = runCli(
      "optimal --quiet --coast none --clearance 0 --start -118.58,33.46 --out " + (tmp / "e"));
  EXPECT_EQ(bare.exitCode, 0) << bare.output;
}

// `oceanrl check` on a path another tool drew straight across Catalina: exit 1, and every
// point GMT puts on GSHHG land lies inside a crossing it reports. The time-optimal path passes,
// and check times it as the planner did.
TEST(CliCheck, APathAcrossCatalinaFailsAndEveryLandPointGmtFindsIsInACrossing) {
  REQUIRE_GMT();
  TempDir tmp("check_catalina");
  const std::string gpx = tmp / "across.gpx";
  std::ofstream(gpx) << R"(<?xml version="1.0"?>
<gpx version="1.1" creator="another tool" xmlns="http://www.topografix.com/GPX/1/1">
<rte><name>straight across</name><rtept lat="33.38" lon="-118.70"/>
<rtept lat="33.42" lon="-118.45"/><rtept lat="33.36" lon="-118.17"/></rte></gpx>)";
  const auto r = runCli("check --json " + gpx);
  ASSERT_EQ(r.exitCode, 1) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  EXPECT_EQ(j["format"], "GPX line");
  ASSERT_GE(j["crossings"].size(), 1u);
  EXPECT_FALSE(j["clear"].get<bool>());
  bool coast = false;
  for (const auto& c : j["crossings"])
    coast |= c["what"].get<std::string>().find("GSHHG") != std::string::npos;
  EXPECT_TRUE(coast) << j["crossings"].dump();
  // The path runs east all the way: a land point is inside a crossing when its longitude
  // lies between the crossing's ends.
  std::ofstream(tmp / "across.csv") << "lon,lat\n-118.70,33.38\n-118.45,33.42\n-118.17,33.36\n";
  const auto points = densePath(readFile(tmp / "across.csv"));
  std::string first;
  ASSERT_GT(pointsOnLand(points, tmp, &first), 10u);
  const CliResult land =
      runShell("gmt select " + (tmp / "points.txt") + " -Ns/k -Df -fg 2>/dev/null");
  std::istringstream in(land.output);
  int outside = 0;
  for (double lon, lat; in >> lon >> lat;) {
    bool inside = false;
    for (const auto& c : j["crossings"])
      inside |= lon >= c["from"][0].get<double>() - 1e-4 && lon <= c["to"][0].get<double>() + 1e-4;
    outside += !inside;
  }
  EXPECT_EQ(outside, 0);

  const auto opt = runCli("optimal --quiet --out " + (tmp / "opt"));
  ASSERT_EQ(opt.exitCode, 0) << opt.output;
  const auto plan = runCli("check --json " + (tmp / "opt/optimal_path.geojson"));
  ASSERT_EQ(plan.exitCode, 0) << plan.output;
  const auto p = nlohmann::json::parse(plan.output.substr(plan.output.find('{')));
  const auto s = nlohmann::json::parse(readFile(tmp / "opt/summary.json"));
  EXPECT_NEAR(p["travel_time_s"].get<double>(), s["optimal_travel_time_s"].get<double>(),
              0.01 * s["optimal_travel_time_s"].get<double>());
  EXPECT_GE(p["min_clearance_m"].get<double>(), 200.0 - 40.0);
}

}  // namespace
}  // namespace oceanrl
