// `oceanrl evaluate`: replay a saved policy greedily on its field or another hour, depth
// or file, writing the path files and a summary as `train` does.
#include <cstdio>
#include <filesystem>

#include "Commands.h"
#include "CommonOptions.h"
#include "io/ConfigJson.h"
#include "io/MissionExport.h"
#include "io/PolicyFile.h"
#include "io/RunFolder.h"
#include "io/Sha256.h"
#include "io/TrainingRun.h"
#include "ocean/CfTime.h"
#include "ocean/OceanReader.h"
#include "sim/Environment.h"

namespace oceanrl::cli {
namespace fs = std::filesystem;
namespace {

const char* kHelp =
    "usage: oceanrl evaluate --policy POLICY.nc --out DIR [OPTIONS]\n\n"
    "Follows a saved policy (policy.nc from `oceanrl train` or the app) greedily, without\n"
    "exploring or learning, and writes DIR/greedy_path.csv, greedy_path.geojson,\n"
    "greedy_path.kml, waypoints.csv, config.json and summary.json (steps, success, travel\n"
    "time). By default on the data slice it was trained on; change it with:\n"
    "  --data FILE.nc          another file (positions map through lon/lat to the policy)\n"
    "  --time-index N          another model hour (fixed currents)\n"
    "  --time-varying          currents changing in time from the start hour\n"
    "  --depth M | --surface   another layer\n"
    "  --past-last-time R      hold | loop\n"
    "  --max-steps N           step limit of the rollout (default: the policy's)\n"
    "  --waypoint-spacing M    metres between waypoints in waypoints.csv (default 1000)\n"
    "  --out DIR --overwrite --quiet\n";

}  // namespace

int runEvaluate(int argc, char** argv) {
  try {
    const Args args(argc, argv, 2,
                    {"policy", "out", "data", "time-index", "depth", "past-last-time", "max-steps",
                     "waypoint-spacing"},
                    {"time-varying", "surface", "overwrite", "quiet", "help"});
    if (args.has("help")) {
      std::printf("%s", kHelp);
      return 0;
    }
    if (!args.positional().empty())
      throw UsageError("unexpected argument '" + args.positional().front() + "'");
    const std::string policyPath = args.require("policy");
    const std::string outDir = args.require("out");
    RunExportOptions exportOptions;
    exportOptions.writePolicy = false;
    exportOptions.waypointSpacingMetres = args.number("waypoint-spacing", 1000.0);
    if (!(exportOptions.waypointSpacingMetres > 0))
      throw UsageError("--waypoint-spacing must be > 0 metres");

    const PolicyData policy = readPolicyFile(policyPath);
    RunSettings settings = policy.settings;
    const bool dataGiven = args.has("data");
    applyDataOptions(args, &settings);
    if (args.has("time-index")) settings.data.timeVarying = false;
    settings.environment.maxSteps = args.integer("max-steps", settings.environment.maxSteps);
    const auto problems = settings.validate();
    if (!problems.empty()) throw SettingsError(problems.front());

    // The policy's own data file is looked up by name when its stored path does not exist
    // here (a policy copied from another machine), as the bundled files are.
    settings.data.path = resolveDataPath(settings.data.path);
    std::error_code ec;
    if (!dataGiven && !fs::exists(settings.data.path, ec)) {
      const fs::path besidePolicy = fs::path(policyPath).parent_path() / policy.sourceFile;
      settings.data.path =
          fs::exists(besidePolicy, ec) ? besidePolicy.string() : resolveDataPath(policy.sourceFile);
    }
    OutputFolder out(outDir, args.has("overwrite"));
    const auto field = loadField(settings);
    std::string dataSha;
    try {
      dataSha = sha256OfFile(settings.data.path);
    } catch (const DataError&) {
    }
    const RolloutResult rollout = greedyRolloutOfPolicy(policy, field, settings);

    writePathExports(out.file(""), rollout, *field, settings, exportOptions);
    nlohmann::json config = settingsToJson(settings);
    config["version"] = 1;
    writeJson(out.file("config.json"), config);
    const MissionXY mission = resolveMission(*field, settings.mission);
    nlohmann::json summary;
    summary["program"] = "oceanrl " OCEANRL_VERSION;
    summary["policy"] = {{"file", policyPath},
                         {"episodes_trained", policy.episodesTrained},
                         {"trained_on", policy.sourceFile},
                         {"trained_on_sha256", policy.sourceSha256},
                         {"history", policy.history}};
    summary["same_data_file"] = !policy.sourceSha256.empty() && dataSha == policy.sourceSha256;
    summary["greedy"] = {{"reached_goal", rollout.reachedGoal},
                         {"steps", rollout.steps},
                         {"return", rollout.ret},
                         {"travel_time_s", rollout.travelTime}};
    summary["mission"] = {{"start", {settings.mission.start.lon, settings.mission.start.lat}},
                          {"goal", {settings.mission.goal.lon, settings.mission.goal.lat}},
                          {"distance_m", mission.distance},
                          {"goal_radius_m", mission.goalRadius}};
    summary["field"] = fieldToJson(*field);
    summary["start_time"] = isoUtc(missionStartTime(*field, settings));
    writeJson(out.file("summary.json"), summary);
    out.commit();
    if (!args.has("quiet"))
      std::fprintf(
          stderr, "greedy policy: %s in %d steps (%.1f h)%s\nwrote %s\n",
          rollout.reachedGoal ? "reaches the goal" : "does not reach the goal", rollout.steps,
          rollout.travelTime / 3600.0,
          summary["same_data_file"].get<bool>() ? "" : " on another data file than trained on",
          out.target().string().c_str());
    return 0;
  } catch (...) {
    return reportFailure("evaluate");
  }
}

}  // namespace oceanrl::cli
