// SPDX-License-Identifier: GPL-3.0-or-later
// `oceanrl optimal`: the time-optimal baseline for a mission, written as a run folder.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "Commands.h"
#include "CommonOptions.h"
#include "io/MissionExport.h"
#include "io/RunFolder.h"
#include "ocean/OceanReader.h"
#include "plan/OptimalPlanner.h"
#include "sim/Environment.h"
#include "sim/ObstacleReport.h"

namespace oceanrl::cli {
namespace {

std::vector<Vec2> planLine(const OptimalPath& plan) {
  std::vector<Vec2> line;
  for (const PlanPoint& p : plan.path) line.push_back({p.x, p.y});
  return line;
}

void printHelp() {
  const RunSettings d;
  const PlannerOptions p;
  std::printf(
      "usage: oceanrl optimal [OPTIONS] --out DIR\n\n"
      "The least travel time from the start to the goal circle at speed vmax with a free\n"
      "heading, and the path that achieves it (grid search with exact travel times in the\n"
      "current, then continuous path refinement; the model's land, the real coast, the\n"
      "clearance and the region's edge are obstacles).\n"
      "Writes DIR/optimal_path.csv, optimal_path.geojson and summary.json.\n\n"
      "  --out DIR               output folder (must not hold files, unless --overwrite)\n"
      "  --overwrite             replace the files of an existing output folder\n"
      "  --quiet                 no result line\n"
      "  --data FILE.nc          current field (default: bundled Southern California Bight)\n"
      "  --surface | --depth M   layer (default surface; M metres, positive down)\n"
      "  --time-index N          model time to use (default 0)\n"
      "  --time-varying          currents change with time, linear between model steps\n"
      "  --past-last-time R      hold | loop after the last model time (default hold)\n"
      "  --start LON,LAT         (default %.2f,%.2f)\n"
      "  --goal LON,LAT          (default %.2f,%.2f)\n"
      "  --goal-radius M         goal circle radius in metres (default: 10%% of the distance)\n"
      "  --vmax V                speed through water, m/s (default %g)\n"
      "  --dt S                  seconds per decision step, for optimal_steps (default %g)\n"
      "  --coast C               the real shoreline as an obstacle: gshhg (the default, where\n"
      "                          installed), gshhg:f|h|i|l|c or none\n"
      "  --no-go FILES           polygons the vehicle must not enter (GeoJSON, KML, GeoPackage,\n"
      "                          Shapefile; A,B for several files), read by GDAL/OGR\n"
      "  --bathymetry FILE.nc    a bathymetry grid on lon/lat (GEBCO): water shallower than the\n"
      "                          vehicle's depth plus --bottom-clearance M (default 5) is an "
      "obstacle\n"
      "  --clearance M           distance kept from every obstacle, metres (default 200)\n"
      "  --resolution N          planner cells along the region's longer side (default %d)\n"
      "  --json                  print summary.json on stdout (messages go to stderr)\n",
      d.mission.start.lon, d.mission.start.lat, d.mission.goal.lon, d.mission.goal.lat,
      d.vehicle.vmax, d.vehicle.dt, p.resolution);
}

}  // namespace

int runOptimal(int argc, char** argv) {
  try {
    const Args args(argc, argv, 2,
                    {"data", "depth", "time-index", "past-last-time", "start", "goal",
                     "goal-radius", "goal-radius-fraction", "vmax", "dt", "coast", "no-go",
                     "bathymetry", "bottom-clearance", "clearance", "resolution", "out"},
                    {"surface", "time-varying", "overwrite", "quiet", "help", "json"});
    if (args.has("help")) {
      printHelp();
      return 0;
    }
    if (!args.positional().empty())
      throw UsageError("unexpected argument '" + args.positional().front() + "'");

    RunSettings settings;
    applyDataOptions(args, &settings);
    applyRunOptions(args, &settings);
    PlannerOptions options;
    options.resolution = args.integer("resolution", options.resolution);
    if (options.resolution < 10 || options.resolution > 4000)
      throw SettingsError("--resolution must be between 10 and 4000 cells, got " +
                          std::to_string(options.resolution));
    const auto problems = settings.validate();
    if (!problems.empty()) throw SettingsError(problems.front());

    OutputFolder out(args.require("out"), args.has("overwrite"));
    settings.data.path = resolveDataPath(settings.data.path);
    const auto field = loadField(settings);
    const Environment env(field, settings);
    requireConnectedThroughWater(*field, settings.mission);
    requireConnected(env);

    const auto began = std::chrono::steady_clock::now();
    const OptimalPath plan = planTimeOptimal(env, options);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    if (!plan.reachable) throw SettingsError(unreachableGoalMessage(settings.vehicle.vmax));

    const int steps = requireOptimalSteps(plan.travelTime, settings.vehicle.dt);
    writePlanCsv(out.file("optimal_path.csv"), plan.path);
    const std::vector<PathPoint> line = pathOfPlan(plan.path, settings.vehicle.vmax);
    nlohmann::json properties = optimalPathProperties(plan.travelTime, settings);
    properties["obstacles"] = obstacleDescription(env.obstacles(), planLine(plan));
    properties["min_clearance_m"] =
        pathClearanceJson(env.obstacles(), planLine(plan))["min_clearance_m"];
    writePathGeoJson(out.file("optimal_path.geojson"), line, settings.mission, properties, "");

    const MissionXY& m = env.mission();
    const nlohmann::json summary = {
        {"optimal_travel_time_s", plan.travelTime},
        {"optimal_travel_time_h", plan.travelTime / 3600.0},
        {"optimal_steps", steps},
        {"dt_s", settings.vehicle.dt},
        {"vmax_mps", settings.vehicle.vmax},
        {"path_length_m", plan.length},
        {"straight_line_distance_m", m.distance},
        // The shortest way through the obstacles to the goal's centre, without currents.
        {"water_route_m", env.waterRoute().distance(m.start.x, m.start.y)},
        {"goal_radius_m", m.goalRadius},
        {"still_water_time_s", (m.distance - m.goalRadius) / settings.vehicle.vmax},
        {"start", {settings.mission.start.lon, settings.mission.start.lat}},
        {"goal", {settings.mission.goal.lon, settings.mission.goal.lat}},
        {"data", settings.data.path},
        {"time_varying", settings.data.timeVarying},
        {"time_index", settings.data.timeIndex},
        {"heading_convention", "heading_deg: compass degrees clockwise from north"},
        {"obstacles", obstaclesToJson(env.obstacles(), settings.environment)},
        {"optimal_clearance", pathClearanceJson(env.obstacles(), planLine(plan))},
        {"planner",
         {{"method", "Dijkstra on a square grid, exact edge travel times, path refinement"},
          {"grid_nx", plan.gridNx},
          {"grid_ny", plan.gridNy},
          {"cell_m", plan.cellSize},
          {"directions", plan.directions},
          {"grid_travel_time_s", plan.gridTravelTime},
          {"settled_nodes", plan.settledNodes},
          {"solve_seconds", seconds}}}};
    writeJson(out.file("summary.json"), summary);
    out.commit();
    if (args.has("json")) std::printf("%s\n", summary.dump(2).c_str());
    if (!args.has("quiet"))
      std::fprintf(stderr,
                   "optimal: %.1f s (%.2f h) = %d steps of %g s; solved in %.2f s\nwrote %s\n",
                   plan.travelTime, plan.travelTime / 3600.0, steps, settings.vehicle.dt, seconds,
                   out.target().string().c_str());
    return 0;
  } catch (...) {
    return reportFailure("optimal");
  }
}

}  // namespace oceanrl::cli
