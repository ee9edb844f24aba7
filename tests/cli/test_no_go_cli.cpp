// SPDX-License-Identifier: GPL-3.0-or-later
// No-go polygons as the user meets them: a shipping lane across the default mission's way
// south of Catalina, from the island's south shore to the edge of the field. The greedy (--preset
// best) and time-optimal paths are checked against the polygon by OGR's own geometry test (GEOS),
// an independent client; the areas are recorded in summary.json and config.json; a start inside one
// is refused naming it.
#include <gtest/gtest.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "CliRunner.h"

namespace oceanrl {
namespace {

using namespace testing;  // CliRunner.h

constexpr const char* kLane =
    R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{"name":"shipping lane"},)"
    R"("geometry":{"type":"Polygon","coordinates":[[[-118.45,33.2],[-118.35,33.2],[-118.35,33.31],)"
    R"([-118.45,33.31],[-118.45,33.2]]]}}]})";

// Whether OGR finds the line of a path GeoJSON (its LineString feature) meeting the polygon.
bool pathMeetsPolygon(const std::string& pathFile, const std::string& polygonFile) {
  GDALAllRegister();
  auto geometryOf = [](const std::string& file, OGRwkbGeometryType type) {
    std::unique_ptr<OGRGeometry> found;
    GDALDatasetUniquePtr ds(GDALDataset::Open(file.c_str(), GDAL_OF_VECTOR));
    if (!ds) return found;
    for (OGRLayer* layer : ds->GetLayers())
      for (const auto& feature : layer)
        if (feature->GetGeometryRef() &&
            wkbFlatten(feature->GetGeometryRef()->getGeometryType()) == type && !found)
          found.reset(feature->GetGeometryRef()->clone());
    return found;
  };
  const auto line = geometryOf(pathFile, wkbLineString);
  const auto polygon = geometryOf(polygonFile, wkbPolygon);
  EXPECT_TRUE(line && polygon) << pathFile;
  return line && polygon && line->Intersects(polygon.get());
}

TEST(CliNoGo, TheDefaultMissionsPathsKeepOutOfALaneAndTheAreasAreRecorded) {
  TempDir tmp("no_go_paths");
  const std::string lane = tmp / "lane.geojson";
  std::ofstream(lane) << kLane;
  // Without the lane, the way south of Catalina crosses it.
  const auto bare = runCli("optimal --quiet --out " + (tmp / "bare"));
  ASSERT_EQ(bare.exitCode, 0) << bare.output;
  EXPECT_TRUE(pathMeetsPolygon(tmp / "bare/optimal_path.geojson", lane));

  const auto train =
      runCli("train --preset best --quiet --no-go " + lane + " --out " + (tmp / "run"));
  ASSERT_EQ(train.exitCode, 0) << train.output;
  const auto opt = runCli("optimal --quiet --no-go " + lane + " --out " + (tmp / "opt"));
  ASSERT_EQ(opt.exitCode, 0) << opt.output;
  EXPECT_FALSE(pathMeetsPolygon(tmp / "run/greedy_path.geojson", lane));
  EXPECT_FALSE(pathMeetsPolygon(tmp / "opt/optimal_path.geojson", lane));

  const auto s = nlohmann::json::parse(readFile(tmp / "run/summary.json"));
  EXPECT_EQ(s["obstacles"]["no_go_areas"][0]["name"], "shipping lane");
  EXPECT_EQ(s["obstacles"]["no_go_files"][0], lane);
  const auto config = nlohmann::json::parse(readFile(tmp / "run/config.json"));
  EXPECT_EQ(config["environment"]["no_go"], lane);

  const auto inside =
      runCli("optimal --quiet --no-go " + lane + " --start -118.4,33.28 --out " + (tmp / "inside"));
  EXPECT_EQ(inside.exitCode, 1);
  EXPECT_NE(inside.output.find("start -118.4,33.28 is inside the no-go area 'shipping lane' (" +
                               lane + ")"),
            std::string::npos)
      << inside.output;
  const auto bad =
      runCli("optimal --quiet --no-go " + (tmp / "none.kml") + " --out " + (tmp / "bad"));
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.output.find("none.kml: file not found"), std::string::npos) << bad.output;
}

// `render` draws what the run kept out of: the GSHHG shoreline (unless its coast was none) and
// its no-go areas, in their colours in the SVG (the shoreline #26344a, no-go areas #c42026).
TEST(CliNoGo, RenderDrawsTheShorelineAndTheRunsNoGoAreas) {
  TempDir tmp("no_go_render");
  const std::string lane = tmp / "lane.geojson";
  std::ofstream(lane) << kLane;
  const auto run =
      runCli("train --episodes 20 --quiet --no-go " + lane + " --out " + (tmp / "run"));
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto drawn = runCli("render --run " + (tmp / "run") + " --out " + (tmp / "map.svg"));
  ASSERT_EQ(drawn.exitCode, 0) << drawn.output;
  const std::string svg = readFile(tmp / "map.svg");
  EXPECT_NE(svg.find("#c42026"), std::string::npos) << "no no-go area drawn";
  const bool gshhg = readFile(tmp / "run/summary.json").find("binned_GSHHS") != std::string::npos;
  if (gshhg) EXPECT_NE(svg.find("#26344a"), std::string::npos) << "no shoreline drawn";
  const auto bare = runCli("train --episodes 20 --quiet --coast none --out " + (tmp / "bare"));
  ASSERT_EQ(bare.exitCode, 0) << bare.output;
  const auto plain = runCli("render --run " + (tmp / "bare") + " --out " + (tmp / "plain.svg"));
  ASSERT_EQ(plain.exitCode, 0) << plain.output;
  const std::string plainSvg = readFile(tmp / "plain.svg");
  EXPECT_EQ(plainSvg.find("#26344a"), std::string::npos);
  EXPECT_EQ(plainSvg.find("#c42026"), std::string::npos);
}

// A bathymetry grid (tests/support/bathymetry-scb-bank.nc: 500 m deep, a bank 3 m deep
// within 0.03 degrees of -118.0, 33.5): a mission across the bank goes round it, checked
// against the bank's nodes by hand; a start on it is refused naming the depth.
TEST(CliShallow, AMissionAcrossABankGoesRoundItAndAStartOnItIsRefused) {
  TempDir tmp("shallow_bank");
  const std::string bank =
      std::string(OCEANRL_SOURCE_DIR) + "/tests/support/bathymetry-scb-bank.nc";
  const std::string mission = " --start -118.12,33.5 --goal -117.88,33.5 --goal-radius 500";
  const auto bare = runCli("optimal --quiet" + mission + " --out " + (tmp / "bare"));
  ASSERT_EQ(bare.exitCode, 0) << bare.output;
  const auto opt =
      runCli("optimal --quiet --bathymetry " + bank + mission + " --out " + (tmp / "opt"));
  ASSERT_EQ(opt.exitCode, 0) << opt.output;
  auto nearestToBank = [](const std::string& csv) {
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);  // index,time_s,lon,lat,...
    double least = 1e9;
    while (std::getline(in, line)) {
      double index, time, lon, lat;
      char c;
      std::istringstream row(line);
      if (row >> index >> c >> time >> c >> lon >> c >> lat)
        least = std::min(least, std::hypot((lon + 118.0) * 0.834, lat - 33.5));  // cos 33.5
    }
    return least;
  };
  // Without the bathymetry the straight way crosses the bank; with it, the path keeps out of
  // every node 3 m deep (0.02 degrees of longitude from the centre at the nearest).
  EXPECT_LT(nearestToBank(readFile(tmp / "bare/optimal_path.csv")), 0.02 * 0.834);
  EXPECT_GT(nearestToBank(readFile(tmp / "opt/optimal_path.csv")), 0.02 * 0.834);
  const auto s = nlohmann::json::parse(readFile(tmp / "opt/summary.json"));
  EXPECT_EQ(s["obstacles"]["bathymetry"], bank);
  EXPECT_EQ(s["obstacles"]["shallow_limit_m"], 5.0);

  const auto on = runCli("optimal --quiet --bathymetry " + bank +
                         " --start -118.0,33.5 --goal -117.88,33.5 --out " + (tmp / "on"));
  EXPECT_EQ(on.exitCode, 1);
  EXPECT_NE(on.output.find("start -118,33.5 is in water 3 m deep by " + bank +
                           ", shallower than the 5 m the vehicle needs"),
            std::string::npos)
      << on.output;
}

}  // namespace
}  // namespace oceanrl
