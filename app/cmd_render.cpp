// SPDX-License-Identifier: GPL-3.0-or-later
// `oceanrl render`: the app's map of a current field as an image, with a run folder's paths.
#include <sys/resource.h>
#include <unistd.h>

#include <QApplication>
#include <QFileInfo>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "Commands.h"
#include "CommonOptions.h"
#include "HeadlessQt.h"
#include "MapView.h"
#include "PlotExport.h"
#include "RunFiles.h"
#include "io/RunFolder.h"
#include "ocean/OceanReader.h"
#include "sim/Environment.h"

namespace oceanrl::cli {
namespace {

const char* kHelp =
    "usage: oceanrl render --out MAP.png [--data FILE.nc] [--run DIR] [--depth M | --surface]\n"
    "                      [--time-index N] [--width PX] [--height PX] [--overwrite]\n\n"
    "Draws the app's map without a display: current speed with a colour bar, direction\n"
    "arrows, land, the real shoreline (GSHHG, where installed, unless the run's coast is\n"
    "none), and, with --run, the obstacles the run kept out of (land by the shoreline, the\n"
    "clearance band, shallow water, no-go areas), its episode end points (episodes.csv:\n"
    "white reached the goal, red did not), its greedy path (greedy_path.csv) and mission\n"
    "(config.json).\n"
    "The format follows the suffix of --out: .png, .svg or .pdf.\n"
    "--data defaults to the run's data file, else the bundled Southern California Bight file.\n"
    "--width/--height default to 1400 x 1000 pixels.\n"
    "An existing --out file is replaced only with --overwrite.\n";

// The address space this process has mapped now (VmSize), in bytes; 0 if unknown.
double mappedBytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long long pages = 0;
  const int n = std::fscanf(f, "%llu", &pages);
  std::fclose(f);
  return n == 1 ? double(pages) * double(::sysconf(_SC_PAGESIZE)) : 0;
}

// Refuses a picture whose drawing would take more memory than this process may use: half
// the machine's memory, and what `ulimit -v` leaves beside what is mapped now and what Qt
// itself takes to start (fonts, the platform plugin). Measured on the bundled field: a PNG
// is drawn into an image of the page (4 bytes a pixel), copied as it is encoded and
// compressed in memory, about 6 bytes a pixel; a PDF or SVG is drawn as vectors with the
// grid's own cell image (ui/map/VectorColorMap), about 1 byte a pixel for the arrows'
// paths (156 MB for 10000 x 10000, where a bitmap of the page took 7.9 GB), and more while
// the PDF writer compresses its page: both are counted with a margin.
void requireMemoryFor(int width, int height, const std::string& out) {
  const std::string suffix = std::filesystem::path(out).extension().string();
  const bool raster = suffix == ".png" || suffix == ".PNG";
  const double pixels = double(width) * double(height);
  const double bytes = pixels * (raster ? 8.0 : 4.0) + 40e6;  // and the writers' own buffers
  constexpr double kQtStart = 150e6;
  double budget = double(::sysconf(_SC_PHYS_PAGES)) * double(::sysconf(_SC_PAGESIZE)) / 2;
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
    budget = std::min(budget, double(limit.rlim_cur) - mappedBytes() - kQtStart);
  if (bytes > budget)
    throw SettingsError("a " + std::to_string(width) + "x" + std::to_string(height) + " " +
                        (raster ? "PNG" : "picture") + " needs about " + formatBytes(bytes) +
                        " of memory to draw, more than the " + formatBytes(std::max(0.0, budget)) +
                        " this process may use; choose a smaller --width/--height" +
                        (raster ? ", or .pdf or .svg (drawn as vectors)" : ""));
}

}  // namespace

int runRender(int argc, char** argv) {
  try {
    const Args args(argc, argv, 2, {"data", "out", "run", "depth", "time-index", "width", "height"},
                    {"surface", "overwrite", "help"});
    if (args.has("help")) {
      std::printf("%s", kHelp);
      return 0;
    }
    if (!args.positional().empty())
      throw UsageError("unexpected argument '" + args.positional().front() + "'");
    if (args.has("surface") && args.has("depth"))
      throw UsageError("give either --surface or --depth, not both");
    const std::string out = args.require("out");
    {
      std::error_code ec;
      const auto status = std::filesystem::status(out, ec);
      if (std::filesystem::is_directory(status))
        throw SettingsError("--out " + out + " is a folder; give an image file name");
      if (std::filesystem::exists(status) && !args.has("overwrite"))
        throw SettingsError(out + " already exists; choose another --out or pass --overwrite");
    }
    const int width = args.integer("width", 1400), height = args.integer("height", 1000);
    if (width < 200 || height < 150 || width > 10000 || height > 10000)
      throw SettingsError(
          "--width and --height must be between 200x150 and 10000x10000 pixels, "
          "got " +
          std::to_string(width) + "x" + std::to_string(height));

    requireMemoryFor(width, height, out);
    ui::prepareHeadlessQt();  // offscreen without a display; a private XDG_RUNTIME_DIR
    int qtArgc = 1;
    QApplication app(qtArgc, argv);

    ui::RunOverlay run;
    if (const auto dir = args.value("run")) {
      QString error;
      if (!ui::readRunFolder(QString::fromStdString(*dir), &run, &error)) {
        std::fprintf(stderr, "oceanrl render: %s\n", error.toStdString().c_str());
        return 1;
      }
    }
    RunSettings s = run.settings.value_or(RunSettings{});
    if (const auto data = args.value("data")) s.data.path = *data;
    s.data.path = resolveDataPath(s.data.path);
    if (args.has("surface")) s.data.surface = true;
    if (args.has("depth")) {
      const double d = args.number("depth", 0.0);
      if (d < 0) throw SettingsError("--depth must be >= 0 metres (positive down)");
      s.data.surface = d == 0.0;
      s.data.depthMetres = d;
    }
    int timeIndex = args.integer("time-index", run.settings ? s.data.timeIndex : 0);
    const int fileTimes = std::max<int>(
        1, static_cast<int>(openOceanFile(s.data.path, s.data.grid)->info().times.size()));
    if (timeIndex < 0 || timeIndex >= fileTimes)
      throw SettingsError("--time-index " + std::to_string(timeIndex) +
                          " is out of range: the file has " + std::to_string(fileTimes) +
                          " time(s), 0 to " + std::to_string(fileTimes - 1));
    // Only the hour drawn is read.
    s.data.timeIndex = timeIndex;
    s.data.timeVarying = false;
    s.data.timeRangeFirst = s.data.timeRangeLast = -1;
    const std::shared_ptr<const FlowField> field = loadField(s);

    ui::MapView map;
    map.resize(width, height);
    map.setField(field, 0);
    if (run.settings) {
      double radius = 0.0;
      try {
        radius = resolveMission(*field, s.mission).goalRadius;
      } catch (const SettingsError&) {
        radius = s.mission.goalRadiusMetres;
      }
      map.setMission(s.mission.start, s.mission.goal, radius);
      map.setMissionVisible(true);
    }
    // The obstacles the run kept out of: the real shoreline, and its obstacle set (the land
    // by the shoreline, the clearance band, shallow water, no-go areas).
    map.setShorelineVisible(s.environment.coast != "none");
    if (run.settings) {
      try {
        map.setObstacles(ui::obstacleOutlinesOf(ObstacleMap::forMission(field, s.environment)));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "oceanrl render: the run's obstacles are not drawn: %s\n", e.what());
      }
    }
    map.addEndPoints(run.episodes);
    map.setGreedyPath(run.greedyPath);
    map.replot();
    QString error;
    if (!ui::savePlot(&map, QString::fromStdString(out), &error, width, height)) {
      std::fprintf(stderr, "oceanrl render: %s\n", error.toStdString().c_str());
      return 1;
    }
    recordFileInRunFolder(out);  // a map drawn into a run folder belongs to that run
    std::printf("wrote %s (%dx%d)\n", out.c_str(), width, height);
    return 0;
  } catch (...) {
    return reportFailure("render");
  }
}

}  // namespace oceanrl::cli
