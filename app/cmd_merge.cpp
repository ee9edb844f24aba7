// SPDX-License-Identifier: GPL-3.0-or-later
// `oceanrl merge DIR`: combine the run folders of a study (run in one process or many) into
// summary.csv, curves.csv and the Fig. 7-style plots.
#include <cstdio>
#include <filesystem>

#include "Commands.h"
#include "CommonOptions.h"
#include "Pictures.h"
#include "experiments/Study.h"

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

StudyOptions studyOptions(bool plots, int smoothing) {
  StudyOptions options;
  if (plots)
    options.makeFigure = [smoothing](const StudyFigureLayout& layout, const std::string& base,
                                     const std::string& title) {
      return makeSweepPictures(layout, base, title, smoothing);
    };
  return options;
}

int mergeSweepFolder(const std::string& dirText, bool partial, bool plots, int smoothing,
                     bool quiet) {
  Study study = Study::open(dirText, studyOptions(plots, smoothing));
  return finishStudy(study, partial, plots, quiet);
}

int finishStudy(Study& study, bool partial, bool plots, bool quiet) {
  const std::string dirText = study.options().folder.string();
  const StudyTables t = study.finish(partial, plots);
  if (!t.missing.empty()) {
    std::fprintf(stderr, "oceanrl merge: %zu of %zu runs have no results yet:", t.missing.size(),
                 study.plan().runs().size());
    for (size_t k = 0; k < t.missing.size() && k < 8; ++k)
      std::fprintf(stderr, " %s", t.missing[k].c_str());
    std::fprintf(stderr, "%s\n", t.missing.size() > 8 ? " ..." : "");
    if (!partial) {
      std::fprintf(stderr, "oceanrl merge: run them (sweep --only K) or pass --partial\n");
      return 1;
    }
  }
  if (!quiet)
    std::fprintf(stderr, "merged %zu runs of %zu points: %s/summary.csv, curves.csv%s\n",
                 t.records.size(), t.curves.size(), dirText.c_str(),
                 t.figure ? ", plots/sweep.png|svg|pdf" : "");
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
