// SPDX-License-Identifier: GPL-3.0-or-later
// Shallow water as an obstacle (--bathymetry, ocean/Bathymetry): hand-made bathymetry grids
// (elevation positive up as GEBCO writes it, depth positive down on a descending latitude
// axis) on a field of still water; the refusal naming the depth and the file; a shallow bar
// that cuts the goal off; a bad file as one message.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <netcdf>
#include <string>
#include <vector>

#include "CoreTestSupport.h"
#include "Errors.h"
#include "SyntheticFields.h"
#include "sim/Environment.h"
#include "sim/ObstacleMap.h"
#include "sim/ObstacleReport.h"

namespace oceanrl {
namespace {

using testing::makeField;
using testing::missionOnField;
using testing::Scratch;

// 40 km of still water at (-140, 30), nodes every 500 m.
std::shared_ptr<FlowField> openField() {
  return makeField(81, 81, 500.0, 1, testing::stillWater, {}, -140.0, 30.0);
}

// A bathymetry file over the field, 0.002 degree nodes, of `depthAt(x, y)` metres (positive
// down) at the nodes' plane coordinates, written as `variable`.
std::string writeBathymetry(const Scratch& dir, const std::string& name, const FlowField& f,
                            const std::function<double(double x, double y)>& depthAt,
                            const std::string& variable, bool positiveUp, bool descendingLat) {
  const std::string path = (dir / name).string();
  const LonLat lo = f.projection().toLonLat({f.xMin() - 2000, f.yMin() - 2000});
  const LonLat hi = f.projection().toLonLat({f.xMax() + 2000, f.yMax() + 2000});
  std::vector<double> lon, lat;
  for (double x = lo.lon; x <= hi.lon; x += 0.002) lon.push_back(x);
  for (double y = lo.lat; y <= hi.lat; y += 0.002) lat.push_back(y);
  if (descendingLat) std::reverse(lat.begin(), lat.end());
  std::vector<float> values(lon.size() * lat.size());
  for (size_t j = 0; j < lat.size(); ++j)
    for (size_t i = 0; i < lon.size(); ++i) {
      const Vec2 p = f.projection().toXY({lon[i], lat[j]});
      const double d = depthAt(p.x, p.y);
      values[j * lon.size() + i] = static_cast<float>(positiveUp ? -d : d);
    }
  netCDF::NcFile nc(path, netCDF::NcFile::replace, netCDF::NcFile::nc4);
  const auto lonDim = nc.addDim("lon", lon.size());
  const auto latDim = nc.addDim("lat", lat.size());
  auto lonVar = nc.addVar("lon", netCDF::ncDouble, lonDim);
  lonVar.putAtt("units", "degrees_east");
  auto latVar = nc.addVar("lat", netCDF::ncDouble, latDim);
  latVar.putAtt("units", "degrees_north");
  auto var = nc.addVar(variable, netCDF::ncFloat, {latDim, lonDim});
  lonVar.putVar(lon.data());
  latVar.putVar(lat.data());
  var.putVar(values.data());
  return path;
}

// 100 m deep west of x = 5000, rising to 0 m at x = 15000.
double ramp(double x, double) {
  return x < 5000 ? 100.0 : std::max(0.0, 100.0 * (15000 - x) / 10000);
}

EnvironmentSettings withBathymetry(const std::string& file, double bottomClearance = 5.0) {
  EnvironmentSettings s;
  s.coast = "none";
  s.clearanceMetres = 0.0;
  s.bathymetry = file;
  s.bottomClearanceMetres = bottomClearance;
  return s;
}

TEST(Shallow, WaterShallowerThanTheVehicleNeedsIsBlockedInEitherConvention) {
  const auto f = openField();
  Scratch dir("shallow_ramp");
  const std::string up = writeBathymetry(dir, "gebco.nc", *f, ramp, "elevation", true, false);
  const std::string down = writeBathymetry(dir, "depth.nc", *f, ramp, "depth", false, true);
  for (const std::string& file : {up, down}) {
    SCOPED_TRACE(file);
    const ObstacleMap map(*f, withBathymetry(file, 5.0));
    // 5 m of water at x = 14500: the surface vehicle needs 0 + 5 m.
    EXPECT_EQ(map.kindAt(0, 0), ObstacleKind::Clear);
    EXPECT_EQ(map.kindAt(12000, 0), ObstacleKind::Clear);    // 30 m
    EXPECT_EQ(map.kindAt(14200, 0), ObstacleKind::Clear);    // 8 m
    EXPECT_EQ(map.kindAt(14800, 0), ObstacleKind::Shallow);  // 2 m
    EXPECT_EQ(map.kindAt(18000, 0), ObstacleKind::Shallow);  // dry
    EXPECT_DOUBLE_EQ(map.shallowLimit(), 5.0);
    EXPECT_GT(map.shallowCells(), 0);
    EXPECT_FALSE(map.segmentIsClear(0, 0, 16000, 0));
    // A bottom clearance of 40 m moves the edge to 45 m of water, at x = 10500.
    const ObstacleMap deeper(*f, withBathymetry(file, 40.0));
    EXPECT_EQ(deeper.kindAt(10000, 0), ObstacleKind::Clear);
    EXPECT_EQ(deeper.kindAt(11000, 0), ObstacleKind::Shallow);
  }
  const auto j = obstaclesToJson(ObstacleMap(*f, withBathymetry(up)), withBathymetry(up));
  EXPECT_EQ(j["bathymetry"], up);
  EXPECT_EQ(j["shallow_limit_m"], 5.0);
}

TEST(Shallow, AStartInShallowWaterIsRefusedNamingTheDepthAndAShallowBarCutsTheGoalOff) {
  const auto f = openField();
  Scratch dir("shallow_refusal");
  const std::string file = writeBathymetry(dir, "gebco.nc", *f, ramp, "elevation", true, false);
  RunSettings s = missionOnField(*f, {16000, 0}, {-10000, 0});
  s.environment = withBathymetry(file);
  try {
    Environment env(f, s);
    FAIL() << "a start in 0 m of water";
  } catch (const SettingsError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("m deep by " + file + ", shallower than the 5 m the vehicle needs"),
              std::string::npos)
        << m;
  }
  // A bar 2 m deep from south to north at x = 0: the goal beyond it is not connected.
  const std::string bar = writeBathymetry(
      dir, "bar.nc", *f, [](double x, double) { return std::fabs(x) < 1500 ? 2.0 : 60.0; },
      "elevation", true, false);
  RunSettings across = missionOnField(*f, {-10000, 0}, {10000, 0});
  across.environment = withBathymetry(bar);
  const Environment env(f, across);
  try {
    requireConnected(env);
    FAIL() << "a goal behind a shallow bar";
  } catch (const SettingsError& e) {
    EXPECT_NE(std::string(e.what()).find("not connected"), std::string::npos) << e.what();
  }
}

TEST(Shallow, ABadBathymetryFileIsOneMessageNamingIt) {
  const auto f = openField();
  Scratch dir("shallow_bad");
  const std::string noVariable =
      writeBathymetry(dir, "temperature.nc", *f, ramp, "temperature", true, false);
  for (const auto& [file, says] : std::vector<std::pair<std::string, std::string>>{
           {noVariable, "no bathymetry variable over longitude and latitude"},
           {(dir / "missing.nc").string(), "file not found"}}) {
    try {
      ObstacleMap map(*f, withBathymetry(file));
      ADD_FAILURE() << file << " was accepted";
    } catch (const DataError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(file, 0), 0u) << m;
      EXPECT_NE(m.find(says), std::string::npos) << m;
    }
  }
}

}  // namespace
}  // namespace oceanrl
