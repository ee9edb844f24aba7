// SPDX-License-Identifier: GPL-3.0-or-later
#include <netcdf.h>
#include <netcdf_mem.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <netcdf>

#include "io/AtomicFile.h"
#include "io/ConfigJson.h"
#include "io/MissionExport.h"
#include "io/PolicyFile.h"
#include "io/PolicyText.h"
#include "io/Sha256.h"
#include "ocean/CfTime.h"
#include "ocean/NcVariable.h"
#include "ocean/OceanReader.h"

#ifndef OCEANRL_VERSION
#define OCEANRL_VERSION "0.1.0"
#endif

namespace oceanrl {
namespace fs = std::filesystem;
using netCDF::NcFile;
using netCDF::NcVar;

namespace {

// The seven actions of Environment, in their order, as CF flag meanings.
constexpr const char* kActionMeanings =
    "full_speed_straight half_speed_straight full_speed_turn_right full_speed_turn_left "
    "half_speed_turn_right half_speed_turn_left drift";
constexpr float kValueFill = 9.96921e36f;  // netCDF's default float fill
constexpr signed char kActionFill = -1;

std::string nowIso() {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return isoUtc(static_cast<double>(std::chrono::duration_cast<std::chrono::seconds>(now).count()));
}

// WGS 84 geographic coordinates (EPSG:4326), as GDAL and CF readers expect them.
constexpr const char* kWgs84Wkt =
    "GEOGCRS[\"WGS 84\",ENSEMBLE[\"World Geodetic System 1984 ensemble\","
    "MEMBER[\"World Geodetic System 1984 (Transit)\"],MEMBER[\"World Geodetic System 1984 "
    "(G730)\"],MEMBER[\"World Geodetic System 1984 (G873)\"],MEMBER[\"World Geodetic System "
    "1984 (G1150)\"],MEMBER[\"World Geodetic System 1984 (G1674)\"],MEMBER[\"World Geodetic "
    "System 1984 (G1762)\"],MEMBER[\"World Geodetic System 1984 (G2139)\"],"
    "ELLIPSOID[\"WGS 84\",6378137,298.257223563,LENGTHUNIT[\"metre\",1]],"
    "ENSEMBLEACCURACY[2.0]],PRIMEM[\"Greenwich\",0,ANGLEUNIT[\"degree\",0.0174532925199433]],"
    "CS[ellipsoidal,2],AXIS[\"geodetic latitude (Lat)\",north,ORDER[1],"
    "ANGLEUNIT[\"degree\",0.0174532925199433]],AXIS[\"geodetic longitude (Lon)\",east,ORDER[2],"
    "ANGLEUNIT[\"degree\",0.0174532925199433]],USAGE[SCOPE[\"Horizontal component of 3D "
    "system.\"],AREA[\"World.\"],BBOX[-90,-180,90,180]],ID[\"EPSG\",4326]]";
// The same as WKT 1, which GDAL before 3 and most other GIS tools read.
constexpr const char* kWgs84Wkt1 =
    "GEOGCS[\"WGS 84\",DATUM[\"WGS_1984\",SPHEROID[\"WGS 84\",6378137,298.257223563,"
    "AUTHORITY[\"EPSG\",\"7030\"]],AUTHORITY[\"EPSG\",\"6326\"]],PRIMEM[\"Greenwich\",0,"
    "AUTHORITY[\"EPSG\",\"8901\"]],UNIT[\"degree\",0.0174532925199433,AUTHORITY[\"EPSG\","
    "\"9122\"]],AXIS[\"Latitude\",NORTH],AXIS[\"Longitude\",EAST],AUTHORITY[\"EPSG\","
    "\"4326\"]]";

// The history line without the folders of the machine it ran on: the field's path and any
// other absolute path become their file names.
std::string historyWithoutFolders(std::string text, const std::string& fieldPath) {
  const std::string name = fs::path(fieldPath).filename().string();
  if (!fieldPath.empty() && fieldPath != name)
    for (size_t at = text.find(fieldPath); at != std::string::npos;
         at = text.find(fieldPath, at + name.size()))
      text.replace(at, fieldPath.size(), name);
  std::string out;
  size_t k = 0;
  while (k < text.size()) {
    const size_t end = std::min(text.find(' ', k), text.size());
    const std::string word = text.substr(k, end - k);
    out += word.find('/') != std::string::npos ? fs::path(word).filename().string() : word;
    if (end < text.size()) out += ' ';
    k = end + 1;
  }
  return out;
}

const char* dimensionName(size_t k, const RunSettings& s) {
  if (k == 0) return "x";
  if (k == 1) return "y";
  if (k == 2 && tiledStateOf(s).heading) return "heading";
  return "elapsed_time";
}

// A netCDF-4 file held in memory; closed (and its memory freed) on every path.
class InMemoryNetcdf {
 public:
  explicit InMemoryNetcdf(const std::string& name) {
    const int status = nc_create_mem(name.c_str(), NC_NETCDF4, 1 << 20, &id_);
    if (status != NC_NOERR) {
      id_ = -1;
      throw netCDF::exceptions::NcException(nc_strerror(status), __FILE__, __LINE__);
    }
  }
  ~InMemoryNetcdf() {
    if (id_ < 0) return;
    NC_memio memio{};
    nc_close_memio(id_, &memio);  // an error path: only the memory matters
    std::free(memio.memory);
  }
  InMemoryNetcdf(const InMemoryNetcdf&) = delete;
  InMemoryNetcdf& operator=(const InMemoryNetcdf&) = delete;
  int id() const { return id_; }
  // Finishes the file and returns its bytes.
  std::string close() {
    NC_memio memio{};
    const int status = nc_close_memio(id_, &memio);
    id_ = -1;
    std::string bytes;
    if (status == NC_NOERR && memio.memory)
      bytes.assign(static_cast<const char*>(memio.memory), memio.size);
    std::free(memio.memory);
    if (status != NC_NOERR)
      throw netCDF::exceptions::NcException(nc_strerror(status), __FILE__, __LINE__);
    return bytes;
  }

 private:
  int id_ = -1;
};

}  // namespace

void writePolicyFile(const fs::path& file, const Trainer& trainer, const std::string& history,
                     std::string sourceSha256) {
  const FlowField& field = trainer.environment().field();
  const RunSettings& s = trainer.settings();
  const TileCoder& coder = trainer.tileCoder();
  const std::vector<double> weights = trainer.learner().weights();
  const int numActions = trainer.learner().numActions();
  const int numFeatures = coder.numFeatures();
  if (sourceSha256.empty()) {
    try {
      sourceSha256 = sha256OfFile(field.origin().path);
    } catch (const DataError&) {
      sourceSha256 = "";  // an in-memory or moved field: the checksum is simply unknown
    }
  }
  nlohmann::json config = settingsToJson(s);
  config["version"] = 1;
  // The file is built in memory (HDF5's core driver) and written by writeBytesAtomically:
  // netCDF and HDF5 never touch the disk, so a full disk or a kill cannot leave a
  // half-written file, an HDF5 file open at exit, or a destroyed previous policy.
  std::string image;
  try {
    const auto netcdfLock = lockNetcdf();
    InMemoryNetcdf inMemory(file.string());
    netCDF::NcGroup nc(inMemory.id());
    nc.putAtt("Conventions", "CF-1.8");
    nc.putAtt("title", "oceanrl SARSA(lambda) AUV navigation policy");
    nc.putAtt("institution", "oceanrl");
    nc.putAtt("source", "oceanrl " OCEANRL_VERSION);
    nc.putAtt("oceanrl_policy_version", netCDF::ncInt, kPolicyFileVersion);
    // Text that may be long (a series of 10,000 files) goes where any length fits.
    putPolicyText(nc, "source_data_file", sourceFileNames(field.origin().path));
    nc.putAtt("source_data_sha256", sourceSha256);
    nc.putAtt("source_data_layer", field.origin().verticalLabel);
    putPolicyText(nc, "history",
                  nowIso() + " " + historyWithoutFolders(history, field.origin().path));
    nc.putAtt("episodes_trained", netCDF::ncInt, trainer.episodesBefore() + trainer.episodesDone());
    putPolicyText(nc, "config_json", config.dump());
    nc.putAtt("comment",
              "weights(feature, action) of a linear action-value function over tile-coded "
              "(x, y[, heading][, elapsed time]) states; greedy_action, greedy_heading and value "
              "are evaluated at each grid node at the mission start, heading for the goal.");

    const auto featureDim = nc.addDim("feature", static_cast<size_t>(numFeatures));
    const auto actionDim = nc.addDim("action", static_cast<size_t>(numActions));
    const auto tileDim = nc.addDim("tile_dimension", coder.dimensions().size());
    const auto lonDim = nc.addDim("lon", static_cast<size_t>(field.nx()));
    const auto latDim = nc.addDim("lat", static_cast<size_t>(field.ny()));

    // Coordinates. The field's plane is equirectangular, so its nodes form a regular lon/lat
    // grid and the rasters need no resampling.
    std::vector<double> lon(field.nx()), lat(field.ny());
    for (int i = 0; i < field.nx(); ++i)
      lon[i] = field.projection().toLonLat({field.x0() + i * field.dx(), 0.0}).lon;
    for (int j = 0; j < field.ny(); ++j)
      lat[j] = field.projection().toLonLat({0.0, field.y0() + j * field.dy()}).lat;
    NcVar lonVar = nc.addVar("lon", netCDF::ncDouble, lonDim);
    lonVar.putAtt("standard_name", "longitude");
    lonVar.putAtt("long_name", "longitude");
    lonVar.putAtt("units", "degrees_east");
    lonVar.putAtt("axis", "X");
    NcVar latVar = nc.addVar("lat", netCDF::ncDouble, latDim);
    latVar.putAtt("standard_name", "latitude");
    latVar.putAtt("long_name", "latitude");
    latVar.putAtt("units", "degrees_north");
    latVar.putAtt("axis", "Y");

    // The grid mapping of the rasters: WGS 84 longitude/latitude.
    NcVar crsVar = nc.addVar("crs", netCDF::ncInt);
    crsVar.putAtt("grid_mapping_name", "latitude_longitude");
    crsVar.putAtt("long_name", "CRS definition");
    crsVar.putAtt("semi_major_axis", netCDF::ncDouble, 6378137.0);
    crsVar.putAtt("inverse_flattening", netCDF::ncDouble, 298.257223563);
    crsVar.putAtt("longitude_of_prime_meridian", netCDF::ncDouble, 0.0);
    crsVar.putAtt("crs_wkt", kWgs84Wkt);
    crsVar.putAtt("spatial_ref", kWgs84Wkt1);
    crsVar.putAtt("epsg_code", "EPSG:4326");

    // The model time the rasters stand for: the hour the policy was trained from.
    NcVar timeVar = nc.addVar("time", netCDF::ncDouble);
    timeVar.putAtt("standard_name", "time");
    timeVar.putAtt("long_name", "model time of the mission start the policy was trained on");
    timeVar.putAtt("units", "seconds since 1970-01-01 00:00:00");
    timeVar.putAtt("calendar", "proleptic_gregorian");
    timeVar.putAtt("axis", "T");
    const double trainedTime = field.times().empty() ? 0.0 : missionStartTime(field, s);

    NcVar actionVar = nc.addVar("action", netCDF::ncByte, actionDim);
    actionVar.putAtt("long_name", "action index");
    std::vector<signed char> actionIndex(numActions);
    for (int a = 0; a < numActions; ++a) actionIndex[a] = static_cast<signed char>(a);
    actionVar.putAtt("flag_values", netCDF::ncByte, actionIndex.size(), actionIndex.data());
    actionVar.putAtt("flag_meanings", kActionMeanings);

    NcVar weightVar = nc.addVar("weights", netCDF::ncDouble, {featureDim, actionDim});
    weightVar.putAtt("long_name", "SARSA(lambda) weights of the linear action-value function");
    weightVar.putAtt("units", "1");
    weightVar.putAtt("comment", "q(s, a) = sum over the active tiles f of s of weights(f, a)");

    NcVar greedyVar = nc.addVar("greedy_action", netCDF::ncByte, {latDim, lonDim});
    greedyVar.putAtt("long_name", "greedy action of the learned policy");
    greedyVar.putAtt("_FillValue", netCDF::ncByte, kActionFill);
    greedyVar.putAtt("flag_values", netCDF::ncByte, actionIndex.size(), actionIndex.data());
    greedyVar.putAtt("flag_meanings", kActionMeanings);
    greedyVar.putAtt("coordinates", "time lat lon");
    greedyVar.putAtt("grid_mapping", "crs");

    NcVar headingVar = nc.addVar("greedy_heading", netCDF::ncFloat, {latDim, lonDim});
    headingVar.putAtt("long_name", "compass heading commanded by the greedy action");
    headingVar.putAtt("units", "degree");
    headingVar.putAtt("comment",
                      "heading_deg as in every oceanrl output: degrees clockwise from north "
                      "(0 north, 90 east); fill over land and where the greedy action is drift");
    headingVar.putAtt("valid_min", netCDF::ncFloat, 0.0f);
    headingVar.putAtt("valid_max", netCDF::ncFloat, 360.0f);
    headingVar.putAtt("_FillValue", netCDF::ncFloat, kValueFill);
    headingVar.putAtt("coordinates", "time lat lon");
    headingVar.putAtt("grid_mapping", "crs");

    NcVar valueVar = nc.addVar("value", netCDF::ncFloat, {latDim, lonDim});
    valueVar.putAtt("long_name", "state value, max over actions of q(s, a)");
    valueVar.putAtt("units", "1");
    valueVar.putAtt("_FillValue", netCDF::ncFloat, kValueFill);
    valueVar.putAtt("coordinates", "time lat lon");
    valueVar.putAtt("grid_mapping", "crs");

    NcVar coderVar = nc.addVar("tile_coder", netCDF::ncInt);
    coderVar.putAtt("long_name", "tile coder: tilings over the dimensions listed");
    coderVar.putAtt("tilings", netCDF::ncInt, coder.numTilings());
    std::string names;
    std::vector<double> lo, hi;
    std::vector<int> tiles, wrap;
    for (size_t k = 0; k < coder.dimensions().size(); ++k) {
      const TileCoder::Dimension& d = coder.dimensions()[k];
      names += (k ? " " : "") + std::string(dimensionName(k, s));
      lo.push_back(d.lo);
      hi.push_back(d.hi);
      tiles.push_back(d.tiles);
      wrap.push_back(d.wrap ? 1 : 0);
    }
    coderVar.putAtt("dimension_names", names);
    coderVar.putAtt("dimension_units", "x, y: m in the local plane; heading: rad; time: s");
    coderVar.putAtt("lo", netCDF::ncDouble, lo.size(), lo.data());
    coderVar.putAtt("hi", netCDF::ncDouble, hi.size(), hi.data());
    coderVar.putAtt("tiles", netCDF::ncInt, tiles.size(), tiles.data());
    coderVar.putAtt("wrap", netCDF::ncInt, wrap.size(), wrap.data());
    coderVar.putAtt("projection_lon0", netCDF::ncDouble, field.projection().lon0());
    coderVar.putAtt("projection_lat0", netCDF::ncDouble, field.projection().lat0());
    coderVar.putAtt("projection", "equirectangular local tangent plane about (lon0, lat0)");

    NcVar learnerVar = nc.addVar("learner", netCDF::ncInt);
    learnerVar.putAtt("long_name", "SARSA(lambda) settings");
    learnerVar.putAtt("episodes", netCDF::ncInt, s.learner.episodes);
    learnerVar.putAtt("epsilon", netCDF::ncDouble, s.learner.epsilon);
    learnerVar.putAtt("alpha", netCDF::ncDouble, s.learner.alpha);
    learnerVar.putAtt("lambda", netCDF::ncDouble, s.learner.lambda);
    learnerVar.putAtt("gamma", netCDF::ncDouble, s.learner.gamma);
    learnerVar.putAtt("seed", std::to_string(s.learner.seed));
    learnerVar.putAtt("initial_value", netCDF::ncDouble, s.learner.initialValue);

    NcVar missionVar = nc.addVar("mission", netCDF::ncInt);
    missionVar.putAtt("long_name", "mission");
    missionVar.putAtt("start_lon", netCDF::ncDouble, s.mission.start.lon);
    missionVar.putAtt("start_lat", netCDF::ncDouble, s.mission.start.lat);
    missionVar.putAtt("goal_lon", netCDF::ncDouble, s.mission.goal.lon);
    missionVar.putAtt("goal_lat", netCDF::ncDouble, s.mission.goal.lat);
    missionVar.putAtt("goal_radius_m", netCDF::ncDouble,
                      trainer.environment().mission().goalRadius);

    NcVar vehicleVar = nc.addVar("vehicle", netCDF::ncInt);
    vehicleVar.putAtt("long_name", "vehicle");
    vehicleVar.putAtt("vmax_mps", netCDF::ncDouble, s.vehicle.vmax);
    vehicleVar.putAtt("dt_s", netCDF::ncDouble, s.vehicle.dt);
    vehicleVar.putAtt("turn_deg", netCDF::ncDouble, s.vehicle.turnDegrees);
    vehicleVar.putAtt("heading_mode", toString(s.vehicle.headingMode));
    vehicleVar.putAtt("max_steps", netCDF::ncInt, s.environment.maxSteps);

    lonVar.putVar(lon.data());
    latVar.putVar(lat.data());
    actionVar.putVar(actionIndex.data());
    weightVar.putVar(weights.data());
    // The policy at the field's nodes, which the lon/lat coordinates above describe.
    std::vector<double> xs(field.nx()), ys(field.ny());
    for (int i = 0; i < field.nx(); ++i) xs[i] = field.x0() + i * field.dx();
    for (int j = 0; j < field.ny(); ++j) ys[j] = field.y0() + j * field.dy();
    const PolicyRaster raster = trainer.policy().raster(trainer.environment(), xs, ys);
    std::vector<signed char> greedy(raster.action.size(), kActionFill);
    std::vector<float> value(greedy.size(), kValueFill);
    std::vector<float> heading(greedy.size(), kValueFill);
    for (size_t k = 0; k < greedy.size(); ++k) {
      if (raster.action[k] < 0) continue;
      greedy[k] = raster.action[k];
      value[k] = static_cast<float>(raster.value[k]);
      if (raster.speed[k] > 0)
        heading[k] = static_cast<float>(compassBearingDeg(raster.heading[k]));
    }
    greedyVar.putVar(greedy.data());
    valueVar.putVar(value.data());
    headingVar.putVar(heading.data());
    timeVar.putVar(&trainedTime);
    for (const NcVar& v : {crsVar, coderVar, learnerVar, missionVar, vehicleVar}) {
      const int zero = 0;
      v.putVar(&zero);
    }
    image = inMemory.close();
  } catch (const netCDF::exceptions::NcException& e) {
    throw SettingsError("cannot write policy file " + displayPath(file) + ": " + e.what());
  }
  writeBytesAtomically(file, image);
}

}  // namespace oceanrl
