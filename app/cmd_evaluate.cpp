// SPDX-License-Identifier: GPL-3.0-or-later
// `oceanrl evaluate`: replay a saved policy greedily on its field or another hour, depth
// or file, writing the path files and a summary as `train` does.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "Commands.h"
#include "CommonOptions.h"
#include "io/ConfigJson.h"
#include "io/MissionExport.h"
#include "io/PolicyFile.h"
#include "io/RunFolder.h"
#include "io/Sha256.h"
#include "ocean/CfTime.h"
#include "ocean/OceanReader.h"
#include "plan/OptimalPlanner.h"
#include "run/TrainingRun.h"
#include "sim/Environment.h"
#include "sim/ObstacleReport.h"

namespace oceanrl::cli {
namespace fs = std::filesystem;
namespace {

const char* kHelp =
    "usage: oceanrl evaluate --policy POLICY.nc --out DIR [OPTIONS]\n\n"
    "Follows a saved policy (policy.nc from `oceanrl train` or the app) greedily, without\n"
    "exploring or learning, and writes DIR/greedy_path.csv, greedy_path.geojson,\n"
    "greedy_path.kml, greedy_path.gpx, waypoints.csv, mission.plan, config.json and\n"
    "summary.json (steps, success, travel time). By default on the data slice it was\n"
    "trained on; change it with:\n"
    "  --data FILE.nc          another file (positions map through lon/lat to the policy)\n"
    "  --time-index N          another model hour (fixed currents)\n"
    "  --time-varying          currents changing in time from the start hour\n"
    "  --depth M | --surface   another layer\n"
    "  --past-last-time R      hold | loop\n"
    "  --max-steps N           step limit of the rollout (default: the policy's)\n"
    "  --waypoint-spacing M    metres between waypoints in waypoints.csv (default 1000)\n"
    "  --out DIR --overwrite --quiet\n"
    "  --json                  print summary.json on stdout (with --all-hours: the rows of\n"
    "                          hours.csv as a JSON array) instead of the table\n\n"
    "Across hours and files: --all-hours replays the policy from every model hour of the\n"
    "file (each hour fixed, or as the start hour with --time-varying) and writes\n"
    "DIR/hours.csv, a table of success, steps, optimal steps and optimality gap per hour;\n"
    "--data A.nc,B.nc evaluates several files into the same table.\n";

struct Optimum {
  int steps = -1;
  double travelTime = 0.0;
};

// The time-optimal baseline for the mission of `settings` on `field` (steps -1: unreachable).
Optimum optimumFor(const std::shared_ptr<const FlowField>& field, const RunSettings& settings) {
  const Environment env(field, settings);
  const OptimalPath plan = planTimeOptimal(env);
  Optimum o;
  if (plan.reachable) {
    o.steps = optimalSteps(plan.travelTime, settings.vehicle.dt);
    o.travelTime = plan.travelTime;
  }
  return o;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    const std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!part.empty()) parts.push_back(part);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return parts;
}

// The progress of --all-hours on stderr while its table is not on the screen (--json, or
// stdout redirected): on a terminal at most twice a second, else every 10 s once it has
// taken 10 s (a log file of a long job).
class HoursProgress {
 public:
  explicit HoursProgress(bool on) : on_(on), terminal_(::isatty(STDERR_FILENO) == 1) {}
  void operator()(size_t file, size_t files, int hour, int hours, int rows) {
    if (!on_) return;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const auto every = terminal_ ? std::chrono::milliseconds(500) : std::chrono::seconds(10);
    if (!terminal_ && elapsed < 10.0) return;
    if (printed_ && now - last_ < every) return;
    printed_ = true;
    last_ = now;
    std::fprintf(stderr, "hour %d/%d of file %zu/%zu, %d rows in %.0f s\n", hour + 1, hours,
                 file + 1, files, rows, elapsed);
  }

 private:
  bool on_, terminal_, printed_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_;
};

// --all-hours: one row per file and model hour.
int evaluateAllHours(const PolicyData& policy, const RunSettings& base,
                     const std::vector<std::string>& files, OutputFolder& out, bool quiet,
                     nlohmann::json* rowsJson = nullptr, bool progressLines = false) {
  HoursProgress progress(progressLines || (!quiet && ::isatty(STDOUT_FILENO) != 1));
  std::string csv =
      "file,time_index,time,reached_goal,steps,optimal_steps,optimality_gap,travel_time_s,"
      "optimal_travel_time_s,note\n";
  if (!quiet)
    std::printf("%-44s %5s %-20s %7s %6s %8s %6s\n", "file", "hour", "time", "reached", "steps",
                "optimal", "gap");
  int rows = 0, reached = 0;
  for (size_t f = 0; f < files.size(); ++f) {
    const std::string& file = files[f];
    RunSettings s = base;
    s.data.path = resolveDataPath(file);
    const auto field = loadField(s, /*everyTime=*/true);
    const std::string name = fs::path(file).filename().string();
    for (int t = 0; t < field->nt(); ++t) {
      progress(f, files.size(), t, field->nt(), rows);
      s.data.timeIndex = t;
      char line[512];
      try {
        const RolloutResult r = greedyRolloutOfPolicy(policy, field, s);
        const Optimum o = optimumFor(field, s);
        const double gap = optimalityGap(r.steps, r.reachedGoal, o.steps);
        std::snprintf(line, sizeof line, "%s,%d,%s,%d,%d,%d,%s,%.1f,%.1f,\n", name.c_str(), t,
                      isoUtc(field->times()[t]).c_str(), r.reachedGoal ? 1 : 0, r.steps, o.steps,
                      gap > 0 ? std::to_string(gap).c_str() : "", r.travelTime, o.travelTime);
        if (!quiet)
          std::printf("%-44s %5d %-20s %7s %6d %8d %6s\n", name.c_str(), t,
                      isoUtc(field->times()[t]).c_str(), r.reachedGoal ? "yes" : "no", r.steps,
                      o.steps, gap > 0 ? std::to_string(gap).substr(0, 5).c_str() : "n/a");
        reached += r.reachedGoal;
        if (rowsJson)
          rowsJson->push_back({{"file", name},
                               {"time_index", t},
                               {"time", isoUtc(field->times()[t])},
                               {"reached_goal", r.reachedGoal},
                               {"steps", r.steps},
                               {"optimal_steps", o.steps > 0 ? nlohmann::json(o.steps) : nullptr},
                               {"optimality_gap", gap > 0 ? nlohmann::json(gap) : nullptr},
                               {"travel_time_s", r.travelTime}});
      } catch (const SettingsError& e) {
        // The mission does not fit this file (outside its region, on its land): say so.
        std::string note = e.what();
        for (char& c : note)
          if (c == ',' || c == '"') c = ';';
        std::snprintf(line, sizeof line, "%s,%d,%s,0,,,,,,%s\n", name.c_str(), t,
                      isoUtc(field->times()[t]).c_str(), note.c_str());
        if (!quiet) std::printf("%-44s %5d  %s\n", name.c_str(), t, e.what());
        if (rowsJson)
          rowsJson->push_back({{"file", name},
                               {"time_index", t},
                               {"time", isoUtc(field->times()[t])},
                               {"reached_goal", false},
                               {"note", e.what()}});
      }
      csv += line;
      ++rows;
    }
  }
  writeTextFile(out.file("hours.csv"), csv);
  out.commit();
  if (!quiet)
    std::fprintf(stderr, "reached the goal from %d of %d hours\nwrote %s\n", reached, rows,
                 (out.target() / "hours.csv").string().c_str());
  return 0;
}

}  // namespace

int runEvaluate(int argc, char** argv) {
  try {
    const Args args(argc, argv, 2,
                    {"policy", "out", "data", "time-index", "depth", "past-last-time", "max-steps",
                     "waypoint-spacing"},
                    {"time-varying", "surface", "overwrite", "quiet", "help", "all-hours", "json"});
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
      throw SettingsError("--waypoint-spacing must be > 0 metres, got " +
                          *args.value("waypoint-spacing"));

    const PolicyData policy = readPolicyFile(policyPath);
    RunSettings settings = policy.settings;
    const bool dataGiven = args.has("data");
    std::vector<std::string> files;
    if (dataGiven) files = splitList(*args.value("data"));
    if (files.size() > 1 && !args.has("all-hours"))
      throw UsageError("several --data files go with --all-hours");
    if (args.has("all-hours") && args.has("time-index"))
      throw UsageError("--all-hours runs every hour; leave out --time-index");
    applyDataOptions(args, &settings);
    if (!files.empty()) settings.data.path = files.front();
    if (args.has("time-index")) settings.data.timeVarying = false;
    settings.environment.maxSteps = args.integer("max-steps", settings.environment.maxSteps);
    const auto problems = settings.validate();
    if (!problems.empty()) throw SettingsError(problems.front());

    // The policy's own data file is looked up by name when its stored path does not exist
    // here (a policy copied from another machine), as the bundled files are.
    settings.data.path = resolveDataPath(settings.data.path);
    std::error_code ec;
    if (!dataGiven && !fs::exists(settings.data.path, ec)) {
      settings.data.path =
          resolveDataPath(policy.sourceFile, fs::path(policyPath).parent_path().string());
    }
    OutputFolder out(outDir, args.has("overwrite"));
    if (args.has("all-hours")) {
      if (files.empty()) files.push_back(settings.data.path);
      if (!args.has("json"))
        return evaluateAllHours(policy, settings, files, out, args.has("quiet"));
      nlohmann::json rows = nlohmann::json::array();
      const int code =
          evaluateAllHours(policy, settings, files, out, true, &rows, !args.has("quiet"));
      std::printf("%s\n", rows.dump(2).c_str());
      return code;
    }
    const auto field = loadField(settings);
    std::string dataSha;
    try {
      dataSha = sha256OfFile(settings.data.path);
    } catch (const DataError&) {
    }
    const RolloutResult rollout = greedyRolloutOfPolicy(policy, field, settings);
    const Optimum optimum = optimumFor(field, settings);
    const double gap = optimalityGap(rollout.steps, rollout.reachedGoal, optimum.steps);

    const auto runObstacles = ObstacleMap::forMission(field, settings.environment);
    exportOptions.obstacles = runObstacles.get();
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
    summary["greedy"] = greedyJson(rollout, settings.environment.maxSteps);
    {
      // The same obstacle set as the run that trained the policy (train's summary.json).
      const auto obstacles = ObstacleMap::forMission(field, settings.environment);
      std::vector<Vec2> line;
      for (const PathPoint& p : rollout.path) line.push_back({p.x, p.y});
      summary["greedy"]["clearance"] = pathClearanceJson(*obstacles, line);
      summary["obstacles"] = obstaclesToJson(*obstacles, settings.environment);
    }
    summary["optimal_reachable"] = optimum.steps > 0;
    summary["optimal_steps"] = optimum.steps > 0 ? nlohmann::json(optimum.steps) : nullptr;
    summary["optimal_travel_time_s"] =
        optimum.steps > 0 ? nlohmann::json(optimum.travelTime) : nullptr;
    summary["optimality_gap"] = gap > 0 ? nlohmann::json(gap) : nullptr;
    summary["mission"] = {{"start", {settings.mission.start.lon, settings.mission.start.lat}},
                          {"goal", {settings.mission.goal.lon, settings.mission.goal.lat}},
                          {"distance_m", mission.distance},
                          {"goal_radius_m", mission.goalRadius}};
    summary["field"] = fieldToJson(*field);
    summary["start_time"] = isoUtc(missionStartTime(*field, settings));
    writeJson(out.file("summary.json"), summary);
    out.commit();
    if (args.has("json")) std::printf("%s\n", summary.dump(2).c_str());
    if (!args.has("quiet"))
      std::fprintf(
          stderr, "greedy policy: %s%s\noptimal: %d steps, gap %s\nwrote %s\n",
          greedyOutcome(rollout, settings.environment.maxSteps).c_str(),
          summary["same_data_file"].get<bool>() ? "" : " on another data file than trained on",
          optimum.steps, gap > 0 ? std::to_string(gap).c_str() : "n/a",
          out.target().string().c_str());
    return 0;
  } catch (...) {
    return reportFailure("evaluate");
  }
}

}  // namespace oceanrl::cli
