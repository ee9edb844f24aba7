#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/MissionExport.h"
#include "io/RunFolder.h"
#include "ocean/OceanReader.h"
#include "sim/Environment.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;

const std::string kScb =
    std::string(OCEANRL_SOURCE_DIR) + "/data/caroms_scb_san_pedro_bay_surface_20220101.nc";

// A trained run's greedy path on the bundled field.
struct Fixture {
  std::shared_ptr<const FlowField> field;
  RunSettings settings;
  RolloutResult rollout;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    x.field = std::make_shared<const FlowField>(loadFlowField(kScb, SliceRequest{}));
    x.settings.learner.episodes = 150;
    x.settings.environment.maxSteps = 500;
    Trainer t(x.field, x.settings);
    t.run();
    x.rollout = t.greedyRollout();
    return x;
  }();
  return f;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path exportAll(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("oceanrl_test_export_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  writePathExports(dir, fixture().rollout, *fixture().field, fixture().settings,
                   RunExportOptions{});
  return dir;
}

PathPoint point(int step, double x, double t) {
  PathPoint p;
  p.step = step;
  p.x = x;
  p.y = 0;
  p.elapsed = t;
  p.position = {x / 1000.0, 0.0};  // 1 degree per km, enough to check interpolation
  p.heading = 0.0;                 // east
  p.speedThroughWater = 1.0;
  p.action = step == 0 ? -1 : 0;
  return p;
}

TEST(Waypoints, SpacedAlongTheTrackKeepingStartAndEnd) {
  const std::vector<PathPoint> path = {point(0, 0, 0), point(1, 300, 300), point(2, 600, 600),
                                       point(3, 900, 900), point(4, 1150, 1150)};
  const auto w = waypointsAlongPath(path, 250.0);
  ASSERT_EQ(w.size(), 6u);  // 0, 250, 500, 750, 1000 and the end at 1150
  EXPECT_DOUBLE_EQ(w.front().position.lon, 0.0);
  EXPECT_DOUBLE_EQ(w[1].distanceMetres, 250.0);
  EXPECT_NEAR(w[1].position.lon, 0.25, 1e-12);
  EXPECT_NEAR(w[1].elapsed, 250.0, 1e-9);
  EXPECT_DOUBLE_EQ(w.back().position.lon, 1.15);
  EXPECT_DOUBLE_EQ(w.back().distanceMetres, 1150.0);
  for (const Waypoint& p : w) {
    EXPECT_DOUBLE_EQ(p.headingDeg, 90.0);  // compass: east
    EXPECT_DOUBLE_EQ(p.speedMps, 1.0);
  }
  // An end that falls on a spaced waypoint is not repeated.
  EXPECT_EQ(waypointsAlongPath(path, 1150.0).size(), 2u);
  EXPECT_THROW(waypointsAlongPath(path, 0.0), SettingsError);
}

TEST(Waypoints, CsvHasIsoTimesFromTheStartHour) {
  const fs::path dir = exportAll("csv");
  const std::string csv = readText(dir / "waypoints.csv");
  EXPECT_EQ(csv.rfind("index,lon,lat,time_utc,time_s,distance_m,heading_deg,speed_mps\n", 0), 0u);
  EXPECT_NE(csv.find("0,-118.700000,33.380000,2022-01-01T19:00:00Z,0.0,0.0,"), std::string::npos)
      << csv.substr(0, 300);
  fs::remove_all(dir);
}

TEST(GeoJson, FollowsRfc7946Structure) {
  const fs::path dir = exportAll("geojson");
  const auto j = nlohmann::json::parse(readText(dir / "greedy_path.geojson"));
  ASSERT_EQ(j.at("type"), "FeatureCollection");
  ASSERT_TRUE(j.at("features").is_array());
  ASSERT_EQ(j["features"].size(), 3u);
  const auto& line = j["features"][0];
  EXPECT_EQ(line.at("type"), "Feature");
  EXPECT_EQ(line.at("geometry").at("type"), "LineString");
  const auto& coords = line["geometry"].at("coordinates");
  ASSERT_EQ(coords.size(), fixture().rollout.path.size());
  for (const auto& c : coords) {
    ASSERT_EQ(c.size(), 2u);
    // [lon, lat] order: the SCB is at about -118.4 E, 33.5 N.
    EXPECT_GT(c[0].get<double>(), -119.0);
    EXPECT_LT(c[0].get<double>(), -117.5);
    EXPECT_GT(c[1].get<double>(), 33.0);
    EXPECT_LT(c[1].get<double>(), 34.0);
  }
  for (int k : {1, 2}) {
    EXPECT_EQ(j["features"][k]["geometry"]["type"], "Point");
    EXPECT_EQ(j["features"][k]["geometry"]["coordinates"].size(), 2u);
  }
  EXPECT_EQ(j["features"][1]["properties"]["name"], "start");
  EXPECT_EQ(j["features"][2]["properties"]["name"], "goal");
  fs::remove_all(dir);
}

TEST(Kml, IsWellFormedWithDocumentPlacemarksAndCoordinates) {
  const fs::path dir = exportAll("kml");
  const fs::path kml = dir / "greedy_path.kml";
  const std::string text = readText(kml);
  EXPECT_NE(text.find("<kml xmlns=\"http://www.opengis.net/kml/2.2\""), std::string::npos);
  if (std::system("command -v xmllint >/dev/null 2>&1") != 0) GTEST_SKIP() << "xmllint missing";
  EXPECT_EQ(std::system(("xmllint --noout " + kml.string()).c_str()), 0);
  auto count = [&](const std::string& xpath) {
    const std::string cmd =
        "xmllint --xpath \"count(" + xpath + ")\" " + kml.string() + " 2>/dev/null";
    FILE* p = popen(cmd.c_str(), "r");
    char buf[64] = {};
    const size_t n = fread(buf, 1, sizeof buf - 1, p);
    pclose(p);
    return std::stoi(std::string(buf, n));
  };
  const std::string ns =
      "/*[local-name()='kml' and namespace-uri()='http://www.opengis.net/kml/2.2']";
  EXPECT_EQ(count(ns), 1);
  EXPECT_EQ(count(ns + "/*[local-name()='Document']"), 1);
  EXPECT_EQ(count(ns + "/*[local-name()='Document']/*[local-name()='Placemark']"), 4);
  EXPECT_EQ(count("//*[local-name()='LineString']/*[local-name()='coordinates']"), 1);
  EXPECT_EQ(count("//*[local-name()='Track']/*[local-name()='when']"),
            static_cast<int>(fixture().rollout.path.size()));
  // lon,lat,0 tuples, longitude first.
  const auto start = text.find("<coordinates>\n") + 14;
  std::stringstream first(text.substr(start, text.find('\n', start) - start));
  double lon = 0, lat = 0, alt = 1;
  char comma;
  first >> lon >> comma >> lat >> comma >> alt;
  EXPECT_DOUBLE_EQ(lon, -118.7);
  EXPECT_DOUBLE_EQ(lat, 33.38);
  EXPECT_EQ(alt, 0.0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace oceanrl
