// SPDX-License-Identifier: GPL-3.0-or-later
// `oceanrl check`'s two halves: a path read from the files other tools write (GPX routes and
// tracks, GeoJSON, KML, waypoint CSV, QGroundControl plans), and the check of a path against
// hand-made obstacles and currents with closed-form travel times.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "CoreTestSupport.h"
#include "Errors.h"
#include "SyntheticFields.h"
#include "io/PathFile.h"
#include "plan/PathCheck.h"

namespace oceanrl {
namespace {

using testing::makeField;
using testing::Scratch;

std::string write(const Scratch& dir, const std::string& name, const std::string& text) {
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

const std::vector<LonLat> kPoints = {{-118.7, 33.38}, {-118.45, 33.42}, {-118.17, 33.36}};

void expectPoints(const PathFile& p, const std::string& format) {
  EXPECT_EQ(p.format, format);
  ASSERT_EQ(p.points.size(), kPoints.size()) << format;
  for (size_t k = 0; k < kPoints.size(); ++k) {
    EXPECT_NEAR(p.points[k].lon, kPoints[k].lon, 1e-9) << format;
    EXPECT_NEAR(p.points[k].lat, kPoints[k].lat, 1e-9) << format;
  }
}

TEST(PathFile, ReadsThePathOfEveryToolsFormat) {
  Scratch dir("path_formats");
  const std::string gpxHead =
      R"(<?xml version="1.0"?><gpx version="1.1" creator="x" xmlns="http://www.topografix.com/GPX/1/1">)";
  expectPoints(readPathFile(write(dir, "route.gpx",
                                  gpxHead + R"(<rte><rtept lat="33.38" lon="-118.7"/>)"
                                            R"(<rtept lat="33.42" lon="-118.45"/>)"
                                            R"(<rtept lat="33.36" lon="-118.17"/></rte></gpx>)")),
               "GPX line");
  expectPoints(
      readPathFile(write(dir, "track.gpx",
                         gpxHead + R"(<trk><trkseg><trkpt lat="33.38" lon="-118.7"/>)"
                                   R"(<trkpt lat="33.42" lon="-118.45"/></trkseg><trkseg>)"
                                   R"(<trkpt lat="33.36" lon="-118.17"/></trkseg></trk></gpx>)")),
      "GPX track");
  expectPoints(readPathFile(write(dir, "points.gpx",
                                  gpxHead + R"(<wpt lat="33.38" lon="-118.7"/>)"
                                            R"(<wpt lat="33.42" lon="-118.45"/>)"
                                            R"(<wpt lat="33.36" lon="-118.17"/></gpx>)")),
               "GPX points");
  expectPoints(
      readPathFile(write(dir, "line.geojson",
                         R"({"type":"Feature","properties":{},"geometry":{"type":"LineString",)"
                         R"("coordinates":[[-118.7,33.38],[-118.45,33.42],[-118.17,33.36]]}})")),
      "GeoJSON line");
  expectPoints(readPathFile(write(
                   dir, "line.kml",
                   R"(<?xml version="1.0"?><kml xmlns="http://www.opengis.net/kml/2.2"><Placemark>)"
                   R"(<LineString><coordinates>-118.7,33.38,0 -118.45,33.42,0 -118.17,33.36,0)"
                   R"(</coordinates></LineString></Placemark></kml>)")),
               "LIBKML line");
  expectPoints(readPathFile(write(dir, "w.csv",
                                  "name,Latitude,Longitude\r\na,33.38,-118.7\r\nb,33.42,-118.45\r\n"
                                  "c,33.36,-118.17\r\n")),
               "waypoint CSV");
  // QGroundControl: a takeoff, waypoints, a command without a position (speed change).
  expectPoints(
      readPathFile(write(
          dir, "m.plan",
          R"({"fileType":"Plan","mission":{"items":[)"
          R"({"type":"SimpleItem","command":16,"frame":3,"params":[0,0,0,0,33.38,-118.7,0]},)"
          R"({"type":"SimpleItem","command":178,"frame":2,"params":[1,2,-1,0,0,0,0]},)"
          R"({"type":"SimpleItem","command":16,"frame":3,"params":[0,0,0,0,33.42,-118.45,0]},)"
          R"({"type":"SimpleItem","command":16,"frame":3,"params":[0,0,0,0,33.36,-118.17,0]}]}})")),
      "QGroundControl plan");
}

TEST(PathFile, ABadPathFileIsOneMessageNamingIt) {
  Scratch dir("path_bad");
  const struct {
    std::string file, says;
  } cases[] = {
      {write(
           dir, "one.geojson",
           R"({"type":"Feature","properties":{},"geometry":{"type":"Point","coordinates":[-118.7,33.38]}})"),
       "holds 1 point; a path needs at least two"},
      {write(dir, "garbage.gpx", "not a path\n"), "not a path file oceanrl can read"},
      {write(dir, "nocolumns.csv", "a,b\n1,2\n3,4\n"), "needs a header naming its longitude"},
      {write(dir, "text.csv", "lon,lat\n-118.7,33.38\nwest,north\n"),
       "row 3: 'west', 'north' is not a longitude and latitude"},
      {write(dir, "noitems.plan", R"({"fileType":"Plan"})"), "not a QGroundControl plan"},
      {write(dir, "broken.plan", R"({"fileType":)"), "is not valid JSON"},
      {write(dir, "far.csv", "lon,lat\n-118.7,33.38\n-118.45,133.42\n"),
       "point 2 (-118.450000, 133.420000) is not a longitude and latitude"},
      {(dir / "missing.gpx").string(), "file not found"},
  };
  for (const auto& c : cases) {
    try {
      readPathFile(c.file);
      ADD_FAILURE() << c.file << " was read";
    } catch (const DataError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(c.file, 0), 0u) << m;
      EXPECT_NE(m.find(c.says), std::string::npos) << m;
      EXPECT_EQ(m.find("ERROR"), std::string::npos) << m;
    }
  }
}

// 40 km of water at (-140, 30) with a wall along x = 0 for y < 0; currents `c` everywhere.
std::shared_ptr<FlowField> wallIn(Vec2 c) {
  return makeField(
      81, 81, 500.0, 1, [c](double, double, int) { return c; },
      [](double x, double y) { return std::fabs(x) < 1.0 && y < 0; }, -140.0, 30.0);
}

RunSettings noCoast(double clearance) {
  RunSettings s;
  s.environment.coast = "none";
  s.environment.clearanceMetres = clearance;
  s.vehicle.vmax = 1.0;
  return s;
}

std::vector<LonLat> lonLat(const FlowField& f, const std::vector<Vec2>& xy) {
  std::vector<LonLat> out;
  for (const Vec2& p : xy) out.push_back(f.projection().toLonLat(p));
  return out;
}

TEST(PathCheck, ACrossingIsReportedFromWhereItEntersToWhereItLeaves) {
  const auto f = wallIn({0, 0});
  const RunSettings s = noCoast(1000.0);
  const PathCheck through = checkPath(f, s, lonLat(*f, {{-8000, -5000}, {8000, -5000}}));
  ASSERT_EQ(through.crossings.size(), 1u);
  const PathCrossing& c = through.crossings[0];
  EXPECT_EQ(c.kind, ObstacleKind::Model);
  EXPECT_EQ(c.what.find("the model's land"), 0u) << c.what;
  // The wall's cells span |x| <= 250 m, and the clearance 1000 m beyond: the run is about
  // 2500 m long, centred on the wall (to within the raster's cells).
  const double cell = ObstacleMap::forMission(f, s.environment)->grid().cell;
  EXPECT_NEAR(c.fromAlong, 8000 - 1250, 3 * cell);
  EXPECT_NEAR(c.toAlong, 8000 + 1250, 3 * cell);
  EXPECT_NEAR(c.metres, 2500, 6 * cell);
  EXPECT_EQ(c.leg, 0);
  EXPECT_FALSE(through.clear());
  EXPECT_EQ(through.minClearance, 0.0);
  // Round the end of the wall, outside the clearance: clear, the least clearance at least it.
  const PathCheck round =
      checkPath(f, s, lonLat(*f, {{-8000, -5000}, {-8000, 3000}, {8000, 3000}, {8000, -5000}}));
  EXPECT_TRUE(round.clear());
  EXPECT_GE(round.minClearance, 1000.0);
  EXPECT_NEAR(round.lengthMetres, 8000 + 16000 + 8000, 1.0);
  const std::string text = pathCheckText(through);
  EXPECT_NE(text.find("crossings: 1"), std::string::npos) << text;
  EXPECT_NE(text.find("result: the path crosses 1 obstacle"), std::string::npos) << text;
}

TEST(PathCheck, TravelTimesInAUniformCurrentAreTheClosedForm) {
  const double vmax = 1.0, c = 0.4, length = 16000.0;
  // With the current: length / (vmax + c); across it: length / sqrt(vmax^2 - c^2).
  const auto east = wallIn({c, 0});
  const RunSettings s = noCoast(0.0);
  const auto along = checkPath(east, s, lonLat(*east, {{-8000, 5000}, {8000, 5000}}));
  ASSERT_TRUE(along.travelSeconds);
  EXPECT_NEAR(*along.travelSeconds, length / (vmax + c), 1e-3 * length / (vmax + c));
  const auto north = wallIn({0, c});
  const auto across = checkPath(north, s, lonLat(*north, {{-8000, 5000}, {8000, 5000}}));
  ASSERT_TRUE(across.travelSeconds);
  EXPECT_NEAR(*across.travelSeconds, length / std::sqrt(vmax * vmax - c * c), 1e-3 * length);
  // A current across the leg stronger than the vehicle: no time, and why.
  const auto strong = wallIn({0, 1.5});
  const auto cannot = checkPath(strong, s, lonLat(*strong, {{-8000, 5000}, {8000, 5000}}));
  EXPECT_FALSE(cannot.travelSeconds);
  EXPECT_NE(cannot.travelProblem.find("stronger than the vehicle"), std::string::npos);
  EXPECT_TRUE(pathCheckJson(cannot)["travel_time_s"].is_null());
}

}  // namespace
}  // namespace oceanrl
