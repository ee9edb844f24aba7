// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "CoreTestSupport.h"
#include "io/MissionExport.h"
#include "io/RunFolder.h"
#include "ocean/OceanReader.h"
#include "rl/Trainer.h"
#include "sim/Environment.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;

const std::string& kScb = testing::kScbPath;
using testing::readText;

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

// heading_deg is a compass bearing everywhere: 0 north, 90 east, clockwise.
TEST(Heading, CompassBearingOfMathematicalAngles) {
  EXPECT_DOUBLE_EQ(compassBearingDeg(0.0), 90.0);              // east
  EXPECT_DOUBLE_EQ(compassBearingDeg(kPi / 2), 0.0);           // north
  EXPECT_DOUBLE_EQ(compassBearingDeg(kPi), 270.0);             // west
  EXPECT_DOUBLE_EQ(compassBearingDeg(-kPi / 2), 180.0);        // south
  EXPECT_NEAR(compassBearingDeg(kPi / 4), 45.0, 1e-12);        // north-east
  EXPECT_NEAR(compassBearingDeg(-3 * kPi / 4), 225.0, 1e-12);  // south-west
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double b = compassBearingDeg(a);
    EXPECT_GE(b, 0.0);
    EXPECT_LT(b, 360.0);
  }
}

TEST(Heading, EastboundPathIsNinetyDegreesInCsvGeoJsonAndWaypoints) {
  const fs::path dir =
      fs::temp_directory_path() / ("oceanrl_test_export_east_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::vector<PathPoint> path = {point(0, 0, 0), point(1, 300, 300), point(2, 600, 600)};
  writePathCsv(dir / "greedy_path.csv", path);
  std::stringstream csv(readText(dir / "greedy_path.csv"));
  std::string line;
  std::getline(csv, line);
  ASSERT_EQ(line, "step,time_s,lon,lat,x_m,y_m,heading_deg,speed_mps,action");
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 9u) << line;
    EXPECT_NEAR(std::stod(cells[6]), 90.0, 1e-9) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 3);
  writePathGeoJson(dir / "p.geojson", path, MissionSettings{}, {}, "");
  const auto j = nlohmann::json::parse(readText(dir / "p.geojson"));
  const auto& headings = j["features"][0]["properties"].at("heading_deg");
  ASSERT_EQ(headings.size(), 3u);
  for (const auto& h : headings) EXPECT_NEAR(h.get<double>(), 90.0, 1e-9);
  writeWaypointsCsv(dir / "w.csv", waypointsAlongPath(path, 200.0), 0.0);
  std::stringstream w(readText(dir / "w.csv"));
  std::getline(w, line);
  while (std::getline(w, line)) {
    // index,lon,lat,time_utc,time_s,distance_m,heading_deg,speed_mps
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 8u);
    EXPECT_NEAR(std::stod(cells[6]), 90.0, 1e-9) << line;
  }
  fs::remove_all(dir);
}

TEST(Gpx, TrackWithATimePerPointAndStartGoalWaypoints) {
  const fs::path dir = exportAll("gpx");
  const std::string text = readText(dir / "greedy_path.gpx");
  EXPECT_EQ(text.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<gpx version=\"1.1\"", 0), 0u);
  EXPECT_NE(text.find("xmlns=\"http://www.topografix.com/GPX/1/1\""), std::string::npos);
  auto count = [&](const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  const size_t points = fixture().rollout.path.size();
  EXPECT_EQ(count("<trkpt "), points);
  EXPECT_EQ(count("<wpt "), 2u);
  EXPECT_EQ(count("<time>"), points + 1);  // every point and the metadata
  EXPECT_EQ(count("<ele>"), 0u);           // at the surface
  EXPECT_NE(text.find("<wpt lat=\"33.380000\" lon=\"-118.700000\">\n    <name>start</name>"),
            std::string::npos);
  EXPECT_NE(text.find("<wpt lat=\"33.360000\" lon=\"-118.170000\">\n    <name>goal</name>"),
            std::string::npos);
  // The schema's order: waypoints before the track; first point at the start hour.
  EXPECT_LT(text.rfind("<wpt "), text.find("<trk>"));
  EXPECT_NE(text.find("<trkpt lat=\"33.380000\" lon=\"-118.700000\"><time>2022-01-01T19:00:00Z"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(Gpx, BelowTheSurfaceEveryPointHasNegativeElevation) {
  const fs::path dir =
      fs::temp_directory_path() / ("oceanrl_test_export_gpxdepth_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::vector<PathPoint> path = {point(0, 0, 0), point(1, 300, 300)};
  writePathGpx(dir / "p.gpx", path, MissionSettings{}, 0.0, 5.0, "a & b");
  const std::string text = readText(dir / "p.gpx");
  EXPECT_NE(text.find("<trkpt lat=\"0.000000\" lon=\"0.300000\"><ele>-5.00</ele>"
                      "<time>1970-01-01T00:05:00Z</time></trkpt>"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("<name>a &amp; b</name>"), std::string::npos);
  fs::remove_all(dir);
}

TEST(MissionPlan, QGroundControlPlanWithOneWaypointItemPerWaypoint) {
  const fs::path dir = exportAll("plan");
  const auto plan = nlohmann::json::parse(readText(dir / "mission.plan"));
  EXPECT_EQ(plan.at("fileType"), "Plan");
  EXPECT_EQ(plan.at("version"), 1);
  EXPECT_TRUE(plan.at("groundStation").is_string());
  EXPECT_TRUE(plan.at("geoFence").is_object());
  EXPECT_TRUE(plan.at("rallyPoints").at("points").is_array());
  const auto& m = plan.at("mission");
  EXPECT_EQ(m.at("version"), 2);
  EXPECT_EQ(m.at("firmwareType"), 3);  // ArduPilot
  EXPECT_EQ(m.at("vehicleType"), 12);  // MAV_TYPE_SUBMARINE
  EXPECT_DOUBLE_EQ(m.at("cruiseSpeed").get<double>(), fixture().settings.vehicle.vmax);
  EXPECT_TRUE(m.at("hoverSpeed").is_number());
  const auto waypoints = waypointsAlongPath(fixture().rollout.path, 1000.0);
  const auto& items = m.at("items");
  ASSERT_EQ(items.size(), waypoints.size());
  const auto& home = m.at("plannedHomePosition");
  ASSERT_EQ(home.size(), 3u);
  EXPECT_NEAR(home[0].get<double>(), 33.38, 1e-7);  // lat first
  EXPECT_NEAR(home[1].get<double>(), -118.70, 1e-7);
  for (size_t k = 0; k < items.size(); ++k) {
    const auto& it = items[k];
    EXPECT_EQ(it.at("type"), "SimpleItem");
    EXPECT_EQ(it.at("command"), 16);  // MAV_CMD_NAV_WAYPOINT
    EXPECT_EQ(it.at("frame"), 3);     // MAV_FRAME_GLOBAL_RELATIVE_ALT
    EXPECT_EQ(it.at("doJumpId"), static_cast<int>(k) + 1);
    const auto& p = it.at("params");
    ASSERT_EQ(p.size(), 7u);
    EXPECT_NEAR(p[3].get<double>(), waypoints[k].headingDeg, 0.05);
    EXPECT_NEAR(p[4].get<double>(), waypoints[k].position.lat, 1e-7);
    EXPECT_NEAR(p[5].get<double>(), waypoints[k].position.lon, 1e-7);
    EXPECT_EQ(p[6].get<double>(), 0.0);  // at the surface
  }
  EXPECT_DOUBLE_EQ(items[0]["params"][1].get<double>(), 500.0);  // half the spacing
  const double goalRadius = resolveMission(*fixture().field, fixture().settings.mission).goalRadius;
  EXPECT_NEAR(items.back()["params"][1].get<double>(), goalRadius, 0.05);
  fs::remove_all(dir);
}

TEST(MissionPlan, DepthIsNegativeAltitudeRelativeToTheSurface) {
  std::vector<Waypoint> w(2);
  w[0].position = {-118.5, 33.4};
  w[1].position = {-118.4, 33.5};
  VehiclePlanOptions options;
  options.depthMetres = 5.0;
  const auto plan = missionPlanJson(w, options);
  for (const auto& it : plan["mission"]["items"]) {
    EXPECT_EQ(it["params"][6].get<double>(), -5.0);
    EXPECT_EQ(it["Altitude"].get<double>(), -5.0);
  }
  EXPECT_EQ(plan["mission"]["plannedHomePosition"][2].get<double>(), 0.0);
  EXPECT_TRUE(missionPlanJson({}, options)["mission"]["items"].empty());
}

}  // namespace
}  // namespace oceanrl
