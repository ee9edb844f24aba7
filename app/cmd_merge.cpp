// SPDX-License-Identifier: GPL-3.0-or-later
// `oceanrl merge DIR`: combine the run folders of a study (run in one process or many) into
// summary.csv, curves.csv and the Fig. 7-style plots.
#include <cstdio>
#include <filesystem>

#include "Commands.h"
#include "CommonOptions.h"
#include "Pictures.h"
#include "experiments/SweepResults.h"
#include "io/ConfigJson.h"
#include "io/RunFolder.h"

namespace oceanrl::cli {
namespace fs = std::filesystem;
namespace {

const char* kHelp =
    "usage: oceanrl merge DIR [--partial] [--no-plots] [--smoothing N] [--quiet]\n\n"
    "Combines the runs of a study folder written by `oceanrl sweep` (whole, or point by point\n"
    "with --only K, on one machine or a cluster) into\n"
    "  DIR/summary.csv   one row per run: condition, depth, parameter, value, seed, final mean\n"
    "                    steps and success rate (last 100 episodes), greedy steps and time\n"
    "  DIR/curves.csv    per point and episode: mean and sd of steps and return over seeds\n"
    "  DIR/plots/sweep.png, .svg, .pdf   steps and return per episode per value (Fig. 7)\n"
    "  --partial         merge even if some runs are missing (they are listed)\n"
    "  --no-plots        tables only\n"
    "  --smoothing N     moving-average window of the plotted curves (default 50 episodes)\n";

}  // namespace

int mergeSweepFolder(const std::string& dirText, bool partial, bool plots, int smoothing,
                     bool quiet) {
  const fs::path dir(dirText);
  const fs::path configFile = dir / "sweep.json";
  std::error_code ec;
  if (!fs::exists(configFile, ec))
    throw SettingsError(dirText +
                        " is not a study folder (no sweep.json); run `oceanrl sweep` first");
  const SweepPlan plan = SweepPlan::fromJson(readJsonFile(configFile.string()));
  std::vector<std::string> missing;
  const std::vector<SweepRecord> records = readSweepRecords(dir, plan, &missing);
  if (!missing.empty()) {
    std::fprintf(stderr, "oceanrl merge: %zu of %zu runs have no results yet:", missing.size(),
                 plan.runs().size());
    for (size_t k = 0; k < missing.size() && k < 8; ++k)
      std::fprintf(stderr, " %s", missing[k].c_str());
    std::fprintf(stderr, "%s\n", missing.size() > 8 ? " ..." : "");
    if (!partial) {
      std::fprintf(stderr, "oceanrl merge: run them (sweep --only K) or pass --partial\n");
      return 1;
    }
  }
  if (records.empty()) throw SettingsError(dirText + ": no finished runs to merge");
  const std::vector<SweepCurve> curves = aggregateCurves(records);
  // Each table is written whole beside, then renamed (io/AtomicFile.h): a reader never sees
  // half a table, and a failed merge keeps the previous one.
  writeSummaryCsv(dir / "summary.csv", records);
  writeCurvesCsv(dir / "curves.csv", curves);
  if (plots) {
    const std::string caption = plan.config().value("caption", std::string());
    const std::string title =
        plan.config().value("title", plan.name()) + (caption.empty() ? "" : "\n" + caption);
    std::string error;
    const std::string base = (dir / "plots" / "sweep").string();
    if (!writeSweepPictures(curves, base, title, &error, smoothing)) {
      std::fprintf(stderr, "oceanrl merge: plots: %s\n", error.c_str());
      return 1;
    }
  }
  if (!quiet)
    std::fprintf(stderr, "merged %zu runs of %zu points: %s/summary.csv, curves.csv%s\n",
                 records.size(), curves.size(), dirText.c_str(),
                 plots ? ", plots/sweep.png|svg|pdf" : "");
  return 0;
}

int runMerge(int argc, char** argv) {
  try {
    const Args args(argc, argv, 2, {"smoothing"}, {"partial", "no-plots", "quiet", "help"});
    if (args.has("help")) {
      std::printf("%s", kHelp);
      return 0;
    }
    if (args.positional().size() != 1) throw UsageError("give one study folder");
    if (!args.has("no-plots") && !havePictures())
      throw SettingsError(withoutPicturesMessage(kNoPicturesHint));
    const int smoothing = args.integer("smoothing", 50);
    if (smoothing < 1) throw UsageError("--smoothing must be >= 1 episode");
    return mergeSweepFolder(args.positional().front(), args.has("partial"), !args.has("no-plots"),
                            smoothing, args.has("quiet"));
  } catch (...) {
    return reportFailure("merge");
  }
}

}  // namespace oceanrl::cli
