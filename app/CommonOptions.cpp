// SPDX-License-Identifier: GPL-3.0-or-later
#include "CommonOptions.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <ios>
#include <mutex>
#include <netcdf>
#include <new>
#include <nlohmann/json.hpp>
#include <set>

#include "ocean/DataFiles.h"
#include "ocean/FileSeries.h"
#include "ocean/OceanReader.h"
#include "sim/Environment.h"
#include "sim/Presets.h"
#include "sim/RunData.h"

namespace oceanrl::cli {
namespace fs = std::filesystem;

const std::set<std::string>& runValueOptions() {
  static const std::set<std::string> k{"data",          "depth",
                                       "time-index",    "past-last-time",
                                       "start",         "goal",
                                       "goal-radius",   "goal-radius-fraction",
                                       "vmax",          "dt",
                                       "turn",          "substeps",
                                       "heading-mode",  "max-steps",
                                       "obstacle",      "episodes",
                                       "epsilon",       "alpha",
                                       "lambda",        "gamma",
                                       "seed",          "initial-value",
                                       "epsilon-final", "alpha-final",
                                       "preset",        "tilings",
                                       "tiles",         "time-tiles",
                                       "config",        "time-range",
                                       "grid",          "tile-region",
                                       "tile-margin"};
  return k;
}

const std::set<std::string>& runSwitches() {
  static const std::set<std::string> k{"surface", "time-varying", "tile-heading", "tile-time"};
  return k;
}

void applyDataOptions(const Args& a, RunSettings* s) {
  if (auto v = a.value("data")) {
    try {
      (void)nlohmann::json(*v).dump();  // config.json records the path, as UTF-8 text
    } catch (const nlohmann::json::type_error&) {
      throw UsageError(
          "--data: the file name is not valid UTF-8 text, so the run could not "
          "record it in config.json; rename the file");
    }
    s->data.path = *v;
  }
  if (a.has("surface") && a.has("depth"))
    throw UsageError("give either --surface or --depth, not both");
  if (a.has("surface")) s->data.surface = true;
  if (a.has("depth")) {
    s->data.surface = false;
    s->data.depthMetres = a.number("depth", 0.0);
    if (s->data.depthMetres == 0.0) s->data.surface = true;
  }
  if (a.has("time-index") && a.has("time-varying"))
    throw UsageError(
        "give either --time-index or --time-varying; with --time-varying, "
        "--time-index is the start hour only through --config");
  s->data.timeIndex = a.integer("time-index", s->data.timeIndex);
  if (a.has("time-varying")) s->data.timeVarying = true;
  if (auto v = a.value("time-range")) {
    int first = -1, last = -1;
    char tail = 0;
    if (std::sscanf(v->c_str(), "%d,%d%c", &first, &last, &tail) != 2 || first < 0 || last < first)
      throw UsageError(
          "--time-range expects FIRST,LAST model time indices (0 <= FIRST <= LAST), "
          "got '" +
          *v + "'");
    s->data.timeRangeFirst = first;
    s->data.timeRangeLast = last;
    if (!a.has("time-index") && (s->data.timeIndex < first || s->data.timeIndex > last))
      s->data.timeIndex = first;
  }
  if (auto v = a.value("grid")) s->data.grid = *v;
  if (auto v = a.value("past-last-time"))
    if (!parsePastLastTime(*v, &s->data.pastLastTime))
      throw UsageError("--past-last-time must be hold or loop, got '" + *v + "'");
}

void applyRunOptions(const Args& a, RunSettings* s) {
  if (auto name = a.value("preset")) {
    if (a.has("config"))
      throw UsageError("give either --preset or --config (a config file holds every setting)");
    if (!applyPreset(*name, s)) {
      std::string known;
      for (const Preset& p : presets()) known += (known.empty() ? "" : ", ") + p.name;
      throw UsageError("unknown preset '" + *name + "' (known: " + known + ")");
    }
  }
  if (auto p = a.lonLat("start")) s->mission.start = *p;
  if (auto p = a.lonLat("goal")) s->mission.goal = *p;
  s->mission.goalRadiusMetres = a.number("goal-radius", s->mission.goalRadiusMetres);
  s->mission.goalRadiusFraction = a.number("goal-radius-fraction", s->mission.goalRadiusFraction);
  s->vehicle.vmax = a.number("vmax", s->vehicle.vmax);
  s->vehicle.dt = a.number("dt", s->vehicle.dt);
  s->vehicle.turnDegrees = a.number("turn", s->vehicle.turnDegrees);
  s->vehicle.rk4Substeps = a.integer("substeps", s->vehicle.rk4Substeps);
  if (auto v = a.value("heading-mode"))
    if (!parseHeadingMode(*v, &s->vehicle.headingMode))
      throw UsageError("--heading-mode must be goal-relative or incremental, got '" + *v + "'");
  s->environment.maxSteps = a.integer("max-steps", s->environment.maxSteps);
  if (auto v = a.value("obstacle"))
    if (!parseObstacleRule(*v, &s->environment.obstacleRule))
      throw UsageError("--obstacle must be stay or end, got '" + *v + "'");
  s->learner.episodes = a.integer("episodes", s->learner.episodes);
  s->learner.epsilon = a.number("epsilon", s->learner.epsilon);
  s->learner.alpha = a.number("alpha", s->learner.alpha);
  s->learner.lambda = a.number("lambda", s->learner.lambda);
  s->learner.gamma = a.number("gamma", s->learner.gamma);
  if (const auto seed = a.unsignedInteger("seed")) s->learner.seed = *seed;
  s->learner.tilings = a.integer("tilings", s->learner.tilings);
  s->learner.tiles = a.integer("tiles", s->learner.tiles);
  s->learner.timeTiles = a.integer("time-tiles", s->learner.timeTiles);
  s->learner.initialValue = a.number("initial-value", s->learner.initialValue);
  // Given = anneal to this value; validate() refuses values outside the range.
  if (a.has("epsilon-final")) s->learner.epsilonFinal = a.number("epsilon-final", 0.0);
  if (a.has("alpha-final")) s->learner.alphaFinal = a.number("alpha-final", 0.0);
  if (a.has("tile-heading")) s->learner.tileHeading = true;
  if (a.has("tile-time")) s->learner.tileTime = true;
  if (auto v = a.value("tile-region"))
    if (!parseTileRegion(*v, &s->learner.tileRegion))
      throw UsageError("--tile-region must be field or mission, got '" + *v + "'");
  s->learner.tileMargin = a.number("tile-margin", s->learner.tileMargin);
}

std::string runOptionsHelp() {
  const RunSettings d;
  char buf[4096];
  std::snprintf(
      buf, sizeof buf,
      "data:\n"
      "  --data FILE.nc          current field (default: bundled Southern California Bight);\n"
      "                          A.nc,B.nc or 'his_*.nc' (quoted): a time series split over\n"
      "                          files of one grid, joined by time (no gaps or overlaps)\n"
      "  --surface | --depth M   layer (default surface; M metres, positive down)\n"
      "  --time-index N          model time to use (default 0)\n"
      "  --time-varying          currents change with time, linear between model steps\n"
      "  --past-last-time R      hold | loop after the last model time (default hold)\n"
      "  --time-range A,B        read only model times A..B (indices, both included; default:\n"
      "                          the hours the run can reach)\n"
      "  --grid FILE.nc          ROMS grid file for a history file without coordinates\n"
      "mission:\n"
      "  --start LON,LAT         (default %.2f,%.2f)\n"
      "  --goal LON,LAT          (default %.2f,%.2f)\n"
      "  --goal-radius M         goal circle radius in metres (default: 10%% of the distance)\n"
      "vehicle:\n"
      "  --vmax V                speed through water, m/s (default %g)\n"
      "  --dt S                  seconds per step (default %g)\n"
      "  --turn DEG              heading change of a turning action (default %g)\n"
      "  --substeps K            RK4 sub-steps per step (default %d)\n"
      "  --heading-mode M        goal-relative | incremental (default goal-relative)\n"
      "  --max-steps N           episode step limit (default %d)\n"
      "  --obstacle R            stay | end: a step into land or out of the region (default stay)\n"
      "learner:\n"
      "  --episodes N            (default %d)\n"
      "  --epsilon E             exploration rate in [0,1] (default %g)\n"
      "  --alpha A               step size > 0, shared across tilings (default %g)\n"
      "  --lambda L              trace decay in [0,1] (default %g)\n"
      "  --gamma G               discount in [0,1] (default %g)\n"
      "  --seed S                (default %llu)\n"
      "  --tilings N --tiles M   tile coding: N tilings of MxM (default %d of %dx%d)\n"
      "  --initial-value Q       initial action value (default 0; 100 is optimistic)\n"
      "  --epsilon-final E --alpha-final A   anneal linearly to these by the last episode\n"
      "  --tile-heading          add heading as a tile-coding dimension\n"
      "  --tile-time --time-tiles K   add elapsed time as a dimension (K tiles)\n"
      "  --tile-region R         field | mission: tiles over the whole field (default) or over\n"
      "                          start, goal and the optimal path, widened by --tile-margin F\n"
      "                          times the start-goal distance (default %g)\n"
      "  --preset NAME           paper (the defaults) | best (near time-optimal, slower)\n"
      "  --config FILE.json      settings from a run's config.json (flags override it)\n",
      d.mission.start.lon, d.mission.start.lat, d.mission.goal.lon, d.mission.goal.lat,
      d.vehicle.vmax, d.vehicle.dt, d.vehicle.turnDegrees, d.vehicle.rk4Substeps,
      d.environment.maxSteps, d.learner.episodes, d.learner.epsilon, d.learner.alpha,
      d.learner.lambda, d.learner.gamma, static_cast<unsigned long long>(d.learner.seed),
      d.learner.tilings, d.learner.tiles, d.learner.tiles, d.learner.tileMargin);
  return buf;
}

std::string resolveDataPath(const std::string& path, const std::string& baseDir) {
  if (isFileSeries(path)) {  // each listed file by the same rule; globs as given
    std::string joined;
    for (const std::string& part : seriesFiles(path))
      joined += (joined.empty() ? "" : ",") + resolveDataPath(part, baseDir);
    return joined;
  }
  const DataFileChoice choice = resolveDataFile(path, baseDir);
  if (choice.bundled) {  // said once per name, however often a command resolves it
    static std::mutex mutex;
    static std::set<std::string> said;
    const std::lock_guard<std::mutex> lock(mutex);
    if (said.insert(path).second)
      std::fprintf(stderr, "oceanrl: %s\n", bundledFileNote(path, choice.path).c_str());
  }
  return choice.path;
}

std::shared_ptr<const FlowField> loadField(const RunSettings& s, bool everyTime) {
  return loadRunField(s, resolveDataPath(s.data.path), everyTime);
}

int reportFailure(const char* command) {
  try {
    throw;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "oceanrl %s: %s\n(see `oceanrl %s --help`)\n", command, e.what(), command);
    return 2;
  } catch (const DataError& e) {
    std::fprintf(stderr, "oceanrl %s: %s\n", command, e.what());
    return 1;
  } catch (const SettingsError& e) {
    std::fprintf(stderr, "oceanrl %s: %s\n", command, e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "oceanrl %s: out of memory: the settings or files ask for more memory than "
                 "this machine has\n",
                 command);
    return 1;
  } catch (const fs::filesystem_error& e) {
    // The path and the system's reason ("Permission denied"), not the library's wording.
    std::fprintf(stderr, "oceanrl %s: cannot access %s: %s\n", command, e.path1().string().c_str(),
                 e.code().message().c_str());
    return 1;
  } catch (const netCDF::exceptions::NcException&) {
    std::fprintf(stderr,
                 "oceanrl %s: a NetCDF file could not be read or written; it may be truncated, "
                 "damaged or on a full disk\n",
                 command);
    return 1;
  } catch (const nlohmann::json::exception&) {
    std::fprintf(stderr, "oceanrl %s: a JSON file holds a value of an unexpected type\n", command);
    return 1;
  } catch (const std::ios_base::failure&) {
    std::fprintf(stderr, "oceanrl %s: a file could not be read or written\n", command);
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "oceanrl %s: %s\n", command, e.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "oceanrl %s: unexpected failure\n", command);
    return 1;
  }
}

}  // namespace oceanrl::cli
