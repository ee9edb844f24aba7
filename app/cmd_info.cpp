// SPDX-License-Identifier: GPL-3.0-or-later
// `oceanrl info`: what a NetCDF file holds as the reader understood it.
#include <algorithm>
#include <cstdio>

#include "Commands.h"
#include "CommonOptions.h"
#include "ocean/DatasetReport.h"
#include "ocean/OceanReader.h"
#include "sim/Environment.h"
#include "sim/RunData.h"

namespace oceanrl::cli {

int runInfo(int argc, char** argv) {
  try {
    const Args args(argc, argv, 2, {"at", "depth", "time-index"}, {"surface", "help", "json"});
    if (args.has("help") || args.positional().empty()) {
      std::printf(
          "usage: oceanrl info FILE.nc... [--at LON,LAT [--depth M | --surface] [--time-index N]]\n"
          "                            [--json]\n\n"
          "Describes the file: data family, velocity variables, grid, region, depths, times,\n"
          "land fraction and current speeds. With --at, prints the interpolated east and north\n"
          "current at that point in m/s (or says it is land). --json prints the same as one\n"
          "JSON object on stdout. Several files (A.nc B.nc, A.nc,B.nc or 'his_*.nc') are\n"
          "described as one time series split over those files.\n");
      return args.has("help") ? 0 : 2;
    }
    if (args.has("surface") && args.has("depth"))
      throw UsageError("give either --surface or --depth, not both");
    // Several files (a list, or a glob the shell expanded) describe one series of files.
    std::string path;
    for (const std::string& p : args.positional()) path += (path.empty() ? "" : ",") + p;
    const auto reader = openOceanFile(path);
    const DatasetInfo info = reader->info();
    SliceRequest request;
    request.surface = !args.has("depth") || args.number("depth", 0.0) == 0.0;
    request.depthMetres = args.number("depth", 0.0);
    if (!(request.depthMetres >= 0))
      throw SettingsError("--depth must be >= 0 metres (positive down), got " +
                          *args.value("depth"));
    const int timeIndex = args.integer("time-index", 0);
    if (timeIndex < 0 || timeIndex >= static_cast<int>(std::max<size_t>(info.times.size(), 1)))
      throw SettingsError(
          "--time-index " + std::to_string(timeIndex) + " is out of range: " + path + " has " +
          std::to_string(info.times.size()) + " time(s), 0 to " +
          std::to_string(std::max<int>(static_cast<int>(info.times.size()), 1) - 1));
    request.timeIndex = timeIndex;
    if (auto at = args.lonLat("at")) {
      const FlowField field = reader->read(request);
      if (args.has("json"))
        std::printf("%s\n", pointReportJson(field, *at).dump(2).c_str());
      else
        std::printf("%s\n", describePoint(field, *at).c_str());
      return 0;
    }
    if (args.has("depth") || args.has("time-index"))
      throw UsageError("--depth, --surface and --time-index go with --at");
    request.surface = true;
    request.timeIndex = std::nullopt;
    const int times = std::max<int>(1, static_cast<int>(info.times.size()));
    const double oneHour = estimatedLoadBytes(info, 1), allHours = estimatedLoadBytes(info, times);
    // Land fraction and speeds over every time, unless that would take more memory than a
    // run on one hour by far: then from the first time.
    const bool firstOnly = allHours > 512e6;
    if (firstOnly) request.timeIndex = 0;
    const FlowField field = reader->read(request);
    if (args.has("json")) {
      nlohmann::json report = datasetReportJson(info, field);
      report["memory_bytes_one_hour"] = oneHour;
      report["memory_bytes_all_hours"] = allHours;
      report["statistics_from_first_time_only"] = firstOnly;
      std::printf("%s\n", report.dump(2).c_str());
      return 0;
    }
    std::printf("%s", describeDataset(info, field).c_str());
    std::printf("memory to load: about %.0f MB for one hour, %.0f MB for all %d hour(s)\n",
                oneHour / 1e6, allHours / 1e6, times);
    if (firstOnly) std::printf("(land fraction and speeds above are from the first time only)\n");
    return 0;
  } catch (...) {
    return reportFailure("info");
  }
}

}  // namespace oceanrl::cli
