// SPDX-License-Identifier: GPL-3.0-or-later
// `oceanrl check PATH`: a path from any tool against a field's obstacles and currents.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "Commands.h"
#include "CommonOptions.h"
#include "io/PathFile.h"
#include "ocean/OceanReader.h"
#include "plan/PathCheck.h"
#include "sim/ObstacleMap.h"
#include "sim/ObstacleReport.h"

namespace oceanrl::cli {
namespace {

void printHelp() {
  const RunSettings d;
  std::printf(
      "usage: oceanrl check [OPTIONS] PATH\n\n"
      "Checks a path, whichever tool wrote it, against a field's obstacles (the model's land,\n"
      "the real coast, no-go areas and the clearance, as train and optimal use them) and times\n"
      "it in the field's currents. PATH is a GPX track, route or waypoints, a GeoJSON or KML\n"
      "line, a waypoint CSV (a header naming lon and lat columns), a QGroundControl .plan or any\n"
      "other line GDAL/OGR reads. Prints the least clearance and where, every crossing of an\n"
      "obstacle from where it enters to where it leaves, and the travel time in the currents.\n"
      "Exit status 0 when the path keeps out of every obstacle, 1 when it crosses one (or on\n"
      "an error).\n\n"
      "  --data FILE.nc          current field (default: the bundled SCB field)\n"
      "  --surface | --depth M   layer (default surface; M metres, positive down)\n"
      "  --time-index N          model time the vehicle sets out at (default 0)\n"
      "  --time-varying          currents change with time, linear between model steps\n"
      "  --past-last-time R      hold | loop after the last model time (default hold)\n"
      "  --vmax V                speed through water, m/s (default %g)\n"
      "  --coast C               the real shoreline as an obstacle: gshhg (the default, where\n"
      "                          installed), gshhg:f|h|i|l|c or none\n"
      "  --no-go FILES           polygons the vehicle must not enter (GeoJSON, KML, GeoPackage,\n"
      "                          Shapefile; A,B for several files), read by GDAL/OGR\n"
      "  --bathymetry FILE.nc    a bathymetry grid on lon/lat (GEBCO): water shallower than the\n"
      "                          vehicle's depth plus --bottom-clearance M (default 5) is an "
      "obstacle\n"
      "  --clearance M           distance kept from every obstacle, metres (default %g)\n"
      "  --json                  print the check as JSON on stdout\n",
      d.vehicle.vmax, d.environment.clearanceMetres);
}

}  // namespace

int runCheck(int argc, char** argv) {
  try {
    const Args args(argc, argv, 2,
                    {"data", "depth", "time-index", "past-last-time", "vmax", "coast", "no-go",
                     "bathymetry", "bottom-clearance", "clearance"},
                    {"surface", "time-varying", "help", "json"});
    if (args.has("help")) {
      printHelp();
      return 0;
    }
    if (args.positional().size() != 1)
      throw UsageError(args.positional().empty()
                           ? std::string("give the path file to check")
                           : "unexpected argument '" + args.positional()[1] + "'");
    RunSettings settings;
    applyDataOptions(args, &settings);
    applyRunOptions(args, &settings);
    const auto problems = settings.validate();
    if (!problems.empty()) throw SettingsError(problems.front());
    const std::string file = args.positional().front();
    const PathFile path = readPathFile(file);
    settings.data.path = resolveDataPath(settings.data.path);
    const auto field = loadField(settings);
    const PathCheck check = checkPath(field, settings, path.points);
    const auto obstacles = ObstacleMap::forMission(field, settings.environment);
    if (args.has("json")) {
      nlohmann::json j = pathCheckJson(check);
      j["file"] = file;
      j["format"] = path.format;
      j["data"] = settings.data.path;
      j["time_index"] = settings.data.timeIndex;
      j["time_varying"] = settings.data.timeVarying;
      j["vmax_mps"] = settings.vehicle.vmax;
      j["obstacles"] = obstaclesToJson(*obstacles, settings.environment);
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      std::printf("%s (%s)\nobstacles: %s\n%s", file.c_str(), path.format.c_str(),
                  obstacles->describe().c_str(), pathCheckText(check).c_str());
    }
    return check.clear() ? 0 : 1;
  } catch (...) {
    return reportFailure("check");
  }
}

}  // namespace oceanrl::cli
