// SPDX-License-Identifier: GPL-3.0-or-later
// No-go polygons (--no-go, ocean/NoGoAreas read by GDAL/OGR) as obstacles: hand-made boxes,
// holes and rings on a field of still water, in GeoJSON, KML and a GeoPackage in Web
// Mercator; the refusals naming the area and its file; bad files as one message.
#include <gtest/gtest.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "CoreTestSupport.h"
#include "Errors.h"
#include "SyntheticFields.h"
#include "plan/OptimalPlanner.h"
#include "sim/Environment.h"
#include "sim/ObstacleMap.h"
#include "sim/ObstacleReport.h"

namespace oceanrl {
namespace {

using testing::makeField;
using testing::missionOnField;
using testing::Scratch;

// 40 km of still water in the open Pacific, nodes every 500 m, no land.
std::shared_ptr<FlowField> openField() {
  return makeField(81, 81, 500.0, 1, testing::stillWater, {}, -140.0, 30.0);
}

using Ring = std::vector<Vec2>;  // metres in the field's plane

Ring box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}};
}

std::string geojsonRing(const FlowField& f, const Ring& ring) {
  std::string s = "[";
  char buffer[64];
  for (size_t k = 0; k < ring.size(); ++k) {
    const LonLat p = f.projection().toLonLat(ring[k]);
    std::snprintf(buffer, sizeof buffer, "%s[%.10f,%.10f]", k ? "," : "", p.lon, p.lat);
    s += buffer;
  }
  return s + "]";
}

// A GeoJSON file of one polygon named `name`: its outer ring, then its holes.
std::string writeGeojson(const Scratch& dir, const std::string& file, const FlowField& f,
                         const std::string& name, const std::vector<Ring>& rings) {
  std::string coordinates;
  for (const Ring& r : rings) coordinates += (coordinates.empty() ? "" : ",") + geojsonRing(f, r);
  const std::string path = (dir / file).string();
  std::ofstream(path) << R"({"type":"FeatureCollection","features":[{"type":"Feature",)"
                      << R"("properties":{"name":")" << name << R"("},"geometry":{"type":)"
                      << R"("Polygon","coordinates":[)" << coordinates << "]}}]}";
  return path;
}

std::string writeText(const Scratch& dir, const std::string& file, const std::string& text) {
  const std::string path = (dir / file).string();
  std::ofstream(path) << text;
  return path;
}

EnvironmentSettings withNoGo(const std::string& files, double clearance = 0.0) {
  EnvironmentSettings s;
  s.coast = "none";
  s.clearanceMetres = clearance;
  s.noGo = files;
  return s;
}

TEST(NoGo, ABoxBlocksItsInsideAndItsHoleStaysOpen) {
  const auto f = openField();
  Scratch dir("nogo_box");
  const std::string file =
      writeGeojson(dir, "box.geojson", *f, "exercise area",
                   {box(-5000, -5000, 5000, 5000), box(-2000, -2000, 2000, 2000)});
  const ObstacleMap map(*f, withNoGo(file));
  ASSERT_EQ(map.noGoAreas().size(), 1u);
  EXPECT_EQ(map.noGoAreas()[0].name, "exercise area");
  EXPECT_EQ(map.kindAt(3500, 0), ObstacleKind::NoGo);
  EXPECT_EQ(map.kindAt(-4800, 4800), ObstacleKind::NoGo);
  EXPECT_EQ(map.kindAt(0, 0), ObstacleKind::Clear);  // the hole
  EXPECT_EQ(map.kindAt(7000, 0), ObstacleKind::Clear);
  EXPECT_FALSE(map.segmentIsClear(-10000, 3500, 10000, 3500));
  EXPECT_FALSE(map.segmentIsClear(0, 0, 0, 9000));  // out of the hole through the ring
  EXPECT_TRUE(map.segmentIsClear(-10000, 8000, 10000, 8000));
  EXPECT_TRUE(map.segmentIsClear(-1000, -1000, 1000, 1000));
  // Inside, the area is the one that holds the point; outside, the nearest.
  ASSERT_NE(map.noGoAreaNear(3500, 0), nullptr);
  EXPECT_EQ(map.noGoAreaNear(3500, 0)->name, "exercise area");
  EXPECT_NE(map.describe().find("1 no-go area (box.geojson)"), std::string::npos) << map.describe();
  const auto j = obstaclesToJson(map, withNoGo(file));
  EXPECT_EQ(j["no_go_areas"][0]["name"], "exercise area");
  EXPECT_EQ(j["no_go_files"][0], file);
}

TEST(NoGo, KmlAndAGeoPackageInWebMercatorGiveTheSameCells) {
  const auto f = openField();
  Scratch dir("nogo_formats");
  const Ring ring = box(-4100, -2900, 4300, 3100);
  const std::string json = writeGeojson(dir, "a.geojson", *f, "lane", {ring});
  std::string coordinates;
  for (const Vec2& v : ring) {
    const LonLat p = f->projection().toLonLat(v);
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.10f,%.10f,0 ", p.lon, p.lat);
    coordinates += buffer;
  }
  const std::string kml = writeText(
      dir, "a.kml",
      R"(<?xml version="1.0" encoding="UTF-8"?><kml xmlns="http://www.opengis.net/kml/2.2"><Document><Placemark><name>lane</name><Polygon><outerBoundaryIs><LinearRing><coordinates>)" +
          coordinates +
          "</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark></Document></kml>");
  // The same ring in EPSG:3857 (spherical Mercator metres), written by OGR itself.
  const std::string gpkg = (dir / "a.gpkg").string();
  {
    GDALAllRegister();
    GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GPKG");
    ASSERT_NE(driver, nullptr);
    GDALDatasetUniquePtr ds(driver->Create(gpkg.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
    ASSERT_TRUE(ds);
    OGRSpatialReference mercator;
    mercator.importFromEPSG(3857);
    OGRLayer* layer = ds->CreateLayer("areas", &mercator, wkbPolygon, nullptr);
    ASSERT_NE(layer, nullptr);
    OGRFieldDefn name("name", OFTString);
    layer->CreateField(&name);
    OGRLinearRing r;
    constexpr double R = 6378137.0, kPi = 3.141592653589793;
    for (const Vec2& v : ring) {
      const LonLat p = f->projection().toLonLat(v);
      r.addPoint(R * p.lon * kPi / 180, R * std::log(std::tan(kPi / 4 + p.lat * kPi / 360)));
    }
    OGRPolygon polygon;
    polygon.addRing(&r);
    OGRFeature feature(layer->GetLayerDefn());
    feature.SetField("name", "lane");
    feature.SetGeometry(&polygon);
    ASSERT_EQ(layer->CreateFeature(&feature), OGRERR_NONE);
  }
  const ObstacleMap fromJson(*f, withNoGo(json)), fromKml(*f, withNoGo(kml)),
      fromGpkg(*f, withNoGo(gpkg));
  ASSERT_GT(fromJson.noGoCells(), 1000);
  for (const ObstacleMap* other : {&fromKml, &fromGpkg}) {
    ASSERT_EQ(other->noGoAreas().size(), 1u);
    EXPECT_EQ(other->noGoAreas()[0].name, "lane");
    long differ = 0;
    for (size_t k = 0; k < fromJson.kinds().size(); ++k)
      differ += fromJson.kinds()[k] != other->kinds()[k];
    EXPECT_LE(differ, fromJson.noGoCells() / 100) << other->noGoAreas()[0].file;
  }
  // Two files at once: both areas.
  const std::string second =
      writeGeojson(dir, "b.geojson", *f, "reserve", {box(8000, 8000, 12000, 12000)});
  const ObstacleMap both(*f, withNoGo(json + "," + second));
  ASSERT_EQ(both.noGoAreas().size(), 2u);
  EXPECT_EQ(both.kindAt(10000, 10000), ObstacleKind::NoGo);
  EXPECT_EQ(both.kindAt(0, 0), ObstacleKind::NoGo);
}

TEST(NoGo, RefusalsNameTheAreaAndItsFile) {
  const auto f = openField();
  Scratch dir("nogo_refusals");
  const std::string file =
      writeGeojson(dir, "zones.geojson", *f, "marine reserve", {box(-3000, -3000, 3000, 3000)});
  RunSettings inside = missionOnField(*f, {0, 0}, {15000, 0});
  inside.environment.noGo = file;
  try {
    Environment env(f, inside);
    FAIL() << "a start inside a no-go area";
  } catch (const SettingsError& e) {
    EXPECT_NE(
        std::string(e.what()).find("is inside the no-go area 'marine reserve' (" + file + ")"),
        std::string::npos)
        << e.what();
  }
  RunSettings near = missionOnField(*f, {-15000, 0}, {3600, 0});
  near.environment.noGo = file;
  near.environment.clearanceMetres = 1000.0;
  try {
    Environment env(f, near);
    FAIL() << "a goal 600 m from a no-go area inside a 1000 m clearance";
  } catch (const SettingsError& e) {
    EXPECT_NE(std::string(e.what()).find("within the clearance of 1000 m of the no-go area "
                                         "'marine reserve'"),
              std::string::npos)
        << e.what();
  }
}

TEST(NoGo, ThePlanGoesRoundAWallAndAGoalInsideARingIsNotConnected) {
  const auto f = openField();
  Scratch dir("nogo_plan");
  const std::string wall =
      writeGeojson(dir, "wall.geojson", *f, "wall", {box(-1000, -12000, 1000, 12000)});
  RunSettings s = missionOnField(*f, {-10000, 0}, {10000, 0});
  s.environment.noGo = wall;
  s.environment.clearanceMetres = 500.0;
  const Environment env(f, s);
  const OptimalPath plan = planTimeOptimal(env);
  ASSERT_TRUE(plan.reachable);
  double farthest = 0;
  for (size_t k = 0; k + 1 < plan.path.size(); ++k) {
    // Checked by hand, not by the obstacle set: no point of a leg within the wall plus
    // the clearance (less one raster cell).
    const PlanPoint& a = plan.path[k];
    const PlanPoint& b = plan.path[k + 1];
    for (int t = 0; t <= 50; ++t) {
      const double x = a.x + (b.x - a.x) * t / 50.0, y = a.y + (b.y - a.y) * t / 50.0;
      const double margin = 500.0 - env.obstacles().grid().cell;
      EXPECT_FALSE(std::fabs(x) < 1000 + margin && std::fabs(y) < 12000 + margin) << x << "," << y;
      farthest = std::max(farthest, std::fabs(y));
    }
  }
  EXPECT_GT(farthest, 12000.0);  // round an end of the wall

  const std::string ring =
      writeGeojson(dir, "ring.geojson", *f, "ring",
                   {box(-8000, -8000, 8000, 8000), box(-4000, -4000, 4000, 4000)});
  RunSettings closed = missionOnField(*f, {15000, 0}, {0, 0});
  closed.environment.noGo = ring;
  const Environment enclosed(f, closed);
  EXPECT_FALSE(enclosed.obstacles().connected(enclosed.mission().start, enclosed.mission().goal));
  try {
    requireConnected(enclosed);
    FAIL() << "a goal inside a closed ring";
  } catch (const SettingsError& e) {
    EXPECT_NE(std::string(e.what()).find("not connected"), std::string::npos) << e.what();
  }
}

TEST(NoGo, ABadFileIsOneMessageNamingIt) {
  const auto f = openField();
  Scratch dir("nogo_bad");
  const std::string point = writeText(
      dir, "point.geojson",
      R"({"type":"Feature","properties":{"name":"buoy"},"geometry":{"type":"Point","coordinates":[-140,30]}})");
  const std::string line = writeText(
      dir, "line.geojson",
      R"({"type":"Feature","properties":{},"geometry":{"type":"LineString","coordinates":[[-140,30],[-139.9,30.1]]}})");
  const std::string garbage = writeText(dir, "garbage.geojson", "this is not a polygon file\n");
  const std::string empty =
      writeText(dir, "empty.geojson", R"({"type":"FeatureCollection","features":[]})");
  const std::string metres = writeText(
      dir, "metres.geojson",
      R"({"type":"Feature","properties":{},"geometry":{"type":"Polygon","coordinates":[[[500000,4000000],[510000,4000000],[510000,4010000],[500000,4000000]]]}})");
  const struct {
    std::string file, says;
  } cases[] = {
      {point, ": buoy is a point, not a polygon: a no-go area must be a polygon"},
      {line, " is a line, not a polygon"},
      {garbage, ": not a polygon file GDAL/OGR can read"},
      {empty, ": holds no polygon"},
      {metres, "which is not a longitude and latitude"},
      {(dir / "missing.kml").string(), ": file not found"},
  };
  for (const auto& c : cases) {
    try {
      ObstacleMap map(*f, withNoGo(c.file));
      ADD_FAILURE() << c.file << " was accepted";
    } catch (const DataError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(c.file, 0), 0u) << m;
      EXPECT_NE(m.find(c.says), std::string::npos) << m;
      EXPECT_EQ(m.find("ERROR"), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
}

}  // namespace
}  // namespace oceanrl
