// SPDX-License-Identifier: GPL-3.0-or-later
// The run folder's geodata as the field's own tools read it: GDAL/OGR (gdalinfo, ogrinfo)
// and xarray. A test whose client is not installed is skipped and says which one to install
// (packaging/install-deps.sh installs them all).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "CliRunner.h"
#include "io/MissionExport.h"
#include "ocean/OceanReader.h"

namespace oceanrl {
namespace {

using namespace testing;  // CliRunner.h
namespace fs = std::filesystem;

// A client run with its stdout captured (stderr dropped).
CliResult shell(const std::string& command) { return runShell(command + " 2>/dev/null"); }

bool haveCommand(const std::string& name) { return shell("command -v " + name).exitCode == 0; }

// A Python that imports `modules`: Debian's own (where apt installs python3-xarray) before
// whatever python3 comes first on PATH; "" if none does.
std::string pythonWith(const std::string& modules) {
  for (const char* python : {"/usr/bin/python3", "python3"})
    if (shell(std::string(python) + " -c 'import " + modules + "'").exitCode == 0) return python;
  return "";
}

#define REQUIRE_CLIENT(have, what)                                                      \
  if (!(have))                                                                          \
  GTEST_SKIP() << what << " is not installed (packaging/install-deps.sh installs it); " \
               << "this test reads the files with it and checks nothing without it"

// One training run for every test here (40 episodes on the bundled field).
const fs::path& runFolder() {
  static TempDir dir("gis");
  static const fs::path run = [] {
    const fs::path r = dir.path() / "run";
    const auto result = runCli("train --data " + dataFile(kScb) +
                               " --episodes 40 --max-steps 400 --quiet --out " + r.string());
    EXPECT_EQ(result.exitCode, 0) << result.output;
    return r;
  }();
  return run;
}

std::vector<std::vector<std::string>> csvRows(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(readFile(file.string()));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

// The raster grid of policy.nc: the nodes of the field it was trained on.
struct Grid {
  int nx = 0, ny = 0;
  double lon0 = 0, dlon = 0, lat0 = 0, dlat = 0;  // first node and spacing
};

Grid scbGrid() {
  const FlowField f = loadFlowField(dataFile(kScb), SliceRequest{});
  Grid g;
  g.nx = f.nx();
  g.ny = f.ny();
  g.lon0 = f.projection().toLonLat({f.x0(), 0.0}).lon;
  g.dlon = f.projection().toLonLat({f.x0() + f.dx(), 0.0}).lon - g.lon0;
  g.lat0 = f.projection().toLonLat({0.0, f.y0()}).lat;
  g.dlat = f.projection().toLonLat({0.0, f.y0() + f.dy()}).lat - g.lat0;
  return g;
}

TEST(GisGdal, PolicyRastersAreWgs84WithTheGridsGeotransform) {
  REQUIRE_CLIENT(haveCommand("gdalinfo"), "gdalinfo (gdal-bin)");
  const fs::path policy = runFolder() / "policy.nc";
  ASSERT_TRUE(fs::exists(policy));
  const Grid g = scbGrid();
  for (const char* variable : {"greedy_action", "value", "greedy_heading"}) {
    const CliResult r =
        shell("gdalinfo -json 'NETCDF:\"" + policy.string() + "\":" + variable + "'");
    ASSERT_EQ(r.exitCode, 0) << variable;
    const auto info = nlohmann::json::parse(r.output);
    EXPECT_EQ(info.at("size"), nlohmann::json({g.nx, g.ny})) << variable;
    const std::string wkt = info.at("coordinateSystem").at("wkt");
    EXPECT_NE(wkt.find("WGS 84"), std::string::npos) << wkt;
    EXPECT_NE(wkt.find("ID[\"EPSG\",4326]"), std::string::npos) << wkt;
    // North up: the origin is the north-west corner of the north-west cell.
    const auto& gt = info.at("geoTransform");
    ASSERT_EQ(gt.size(), 6u);
    EXPECT_NEAR(gt[0].get<double>(), g.lon0 - g.dlon / 2, 1e-6) << variable;
    EXPECT_NEAR(gt[1].get<double>(), g.dlon, 1e-9);
    EXPECT_NEAR(gt[2].get<double>(), 0.0, 1e-12);
    EXPECT_NEAR(gt[3].get<double>(), g.lat0 + (g.ny - 0.5) * g.dlat, 1e-6) << variable;
    EXPECT_NEAR(gt[4].get<double>(), 0.0, 1e-12);
    EXPECT_NEAR(gt[5].get<double>(), -g.dlat, 1e-9);
  }
}

TEST(GisXarray, PolicyTimeDecodesAndRastersHaveLonLatCoordinates) {
  const std::string python = pythonWith("xarray, netCDF4");
  REQUIRE_CLIENT(!python.empty(), "python3-xarray with python3-netcdf4");
  const fs::path policy = runFolder() / "policy.nc";
  const std::string script = R"(
import json, sys
import numpy as np
import xarray as xr
ds = xr.open_dataset(sys.argv[1])
g = ds["greedy_action"]
h = ds["greedy_heading"]
print(json.dumps({
  "time": str(np.datetime_as_string(ds["time"].values, unit="s")),
  "time_dtype": str(ds["time"].dtype),
  "greedy_dims": list(g.dims),
  "greedy_coords": sorted(g.coords),
  "grid_mapping": g.attrs.get("grid_mapping", g.encoding.get("grid_mapping")),
  "crs": {k: (v if isinstance(v, str) else float(v)) for k, v in ds["crs"].attrs.items()},
  "lon_units": ds["lon"].attrs["units"], "lat_units": ds["lat"].attrs["units"],
  "lon_first": float(ds["lon"][0]), "lat_first": float(ds["lat"][0]),
  "heading_min": float(h.min()), "heading_max": float(h.max()),
  "history": ds.attrs["history"]}))
)";
  const fs::path py = runFolder().parent_path() / "read_policy.py";
  std::ofstream(py) << script;
  const CliResult r = shell(python + " " + py.string() + " " + policy.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["time"], "2022-01-01T19:00:00");  // the bundled file's first hour
  EXPECT_EQ(j["time_dtype"].get<std::string>().rfind("datetime64", 0), 0u) << j["time_dtype"];
  EXPECT_EQ(j["greedy_dims"], nlohmann::json({"lat", "lon"}));
  EXPECT_EQ(j["greedy_coords"], nlohmann::json({"lat", "lon", "time"}));
  EXPECT_EQ(j["grid_mapping"], "crs");
  EXPECT_EQ(j["crs"]["grid_mapping_name"], "latitude_longitude");
  EXPECT_DOUBLE_EQ(j["crs"]["semi_major_axis"].get<double>(), 6378137.0);
  EXPECT_DOUBLE_EQ(j["crs"]["inverse_flattening"].get<double>(), 298.257223563);
  EXPECT_NE(j["crs"]["crs_wkt"].get<std::string>().find("4326"), std::string::npos);
  EXPECT_NE(j["crs"]["spatial_ref"].get<std::string>().find("WGS 84"), std::string::npos);
  EXPECT_EQ(j["lon_units"], "degrees_east");
  EXPECT_EQ(j["lat_units"], "degrees_north");
  const Grid g = scbGrid();
  EXPECT_NEAR(j["lon_first"].get<double>(), g.lon0, 1e-9);
  EXPECT_NEAR(j["lat_first"].get<double>(), g.lat0, 1e-9);
  EXPECT_GE(j["heading_min"].get<double>(), 0.0);
  EXPECT_LT(j["heading_max"].get<double>(), 360.0);
  // The data file by name, no folder of the machine the run was made on.
  const std::string history = j["history"];
  EXPECT_NE(history.find(kScb), std::string::npos) << history;
  EXPECT_EQ(history.find('/'), std::string::npos) << history;
}

// A layer's block of `ogrinfo -al` text, from its "Layer name:" line to the next one.
std::string layerText(const std::string& all, const std::string& layer) {
  const size_t at = all.find("Layer name: " + layer + "\n");
  if (at == std::string::npos) return "";
  const size_t end = all.find("Layer name: ", at + 12);
  return all.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

int featureCount(const std::string& layer) {
  std::smatch m;
  return std::regex_search(layer, m, std::regex("Feature Count: (\\d+)")) ? std::stoi(m[1]) : -1;
}

TEST(GisOgr, GpxTrackHasEveryPointWithItsTime) {
  REQUIRE_CLIENT(haveCommand("ogrinfo"), "ogrinfo (gdal-bin)");
  const fs::path gpx = runFolder() / "greedy_path.gpx";
  const CliResult r = shell("ogrinfo -ro -al " + gpx.string());
  ASSERT_EQ(r.exitCode, 0);
  EXPECT_NE(r.output.find("using driver `GPX'"), std::string::npos) << r.output.substr(0, 400);
  const auto path = csvRows(runFolder() / "greedy_path.csv");  // step,time_s,lon,lat,...
  ASSERT_GT(path.size(), 1u);
  const std::string points = layerText(r.output, "track_points");
  EXPECT_EQ(featureCount(points), static_cast<int>(path.size()));
  // ogrinfo prints "time (DateTime) = 2022/01/01 19:05:00+00" for every point, in order.
  const std::regex timeLine(
      "  time \\(DateTime\\) = (\\d{4})/(\\d\\d)/(\\d\\d) (\\d\\d):(\\d\\d):(\\d\\d)");
  std::vector<double> seconds;
  for (auto it = std::sregex_iterator(points.begin(), points.end(), timeLine);
       it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    EXPECT_EQ(m[1].str() + "-" + m[2].str(), "2022-01");
    const int day = std::stoi(m[3]);
    seconds.push_back((day - 1) * 86400.0 + std::stoi(m[4]) * 3600.0 + std::stoi(m[5]) * 60.0 +
                      std::stoi(m[6]) - 19 * 3600.0);  // since the start, 2022-01-01 19:00
  }
  ASSERT_EQ(seconds.size(), path.size());
  for (size_t k = 0; k < path.size(); ++k)
    EXPECT_NEAR(seconds[k], std::stod(path[k][1]), 0.51) << "point " << k;
  // Start and goal as waypoints; one track.
  const std::string waypoints = layerText(r.output, "waypoints");
  EXPECT_EQ(featureCount(waypoints), 2);
  EXPECT_NE(waypoints.find("name (String) = start"), std::string::npos);
  EXPECT_NE(waypoints.find("name (String) = goal"), std::string::npos);
  EXPECT_NE(waypoints.find("POINT (-118.7 33.38)"), std::string::npos) << waypoints;
  EXPECT_EQ(featureCount(layerText(r.output, "tracks")), 1);
}

TEST(GisOgr, GeoJsonAndKmlOpenWithThePathAndItsEnds) {
  REQUIRE_CLIENT(haveCommand("ogrinfo"), "ogrinfo (gdal-bin)");
  const size_t points = csvRows(runFolder() / "greedy_path.csv").size();
  const CliResult geo = shell("ogrinfo -ro -al " + (runFolder() / "greedy_path.geojson").string());
  ASSERT_EQ(geo.exitCode, 0);
  EXPECT_NE(geo.output.find("using driver `GeoJSON'"), std::string::npos);
  EXPECT_EQ(featureCount(geo.output), 3);
  // Found by hand, not std::regex: libstdc++'s regex recurses per character and a path of a
  // few hundred points overflows the stack under AddressSanitizer.
  const size_t open = geo.output.find("LINESTRING (");
  ASSERT_NE(open, std::string::npos);
  const size_t close = geo.output.find(')', open);
  ASSERT_NE(close, std::string::npos);
  const std::string coords = geo.output.substr(open + 12, close - open - 12);
  EXPECT_EQ(static_cast<size_t>(std::count(coords.begin(), coords.end(), ',')) + 1, points);
  EXPECT_NE(geo.output.find("heading_deg (RealList)"), std::string::npos);
  EXPECT_NE(geo.output.find("POINT (-118.7 33.38)"), std::string::npos);
  EXPECT_NE(geo.output.find("POINT (-118.17 33.36)"), std::string::npos);

  const CliResult kml = shell("ogrinfo -ro -al " + (runFolder() / "greedy_path.kml").string());
  ASSERT_EQ(kml.exitCode, 0);
  EXPECT_NE(kml.output.find("LINESTRING"), std::string::npos) << kml.output.substr(0, 600);
  EXPECT_NE(kml.output.find("start"), std::string::npos);
  EXPECT_NE(kml.output.find("goal"), std::string::npos);
  EXPECT_NE(kml.output.find("POINT"), std::string::npos);
}

TEST(GisPlan, MissionPlanHasOneWaypointItemPerWaypointRow) {
  const auto rows = csvRows(runFolder() / "waypoints.csv");  // index,lon,lat,...,heading_deg
  const auto plan = nlohmann::json::parse(readFile((runFolder() / "mission.plan").string()));
  EXPECT_EQ(plan.at("fileType"), "Plan");
  const auto& items = plan.at("mission").at("items");
  ASSERT_EQ(items.size(), rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(items[k]["command"], 16);
    EXPECT_NEAR(items[k]["params"][4].get<double>(), std::stod(rows[k][2]), 1e-6);  // lat
    EXPECT_NEAR(items[k]["params"][5].get<double>(), std::stod(rows[k][1]), 1e-6);  // lon
    EXPECT_NEAR(items[k]["params"][3].get<double>(), std::stod(rows[k][6]), 0.06);  // heading
  }
}

}  // namespace
}  // namespace oceanrl
