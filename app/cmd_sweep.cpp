// SPDX-License-Identifier: GPL-3.0-or-later
// `oceanrl sweep`: a parameter study (paper Fig. 7) on all cores, or one point of it.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <mutex>
#include <thread>

#include "Commands.h"
#include "CommonOptions.h"
#include "Interrupts.h"
#include "Pictures.h"
#include "experiments/JobArray.h"
#include "experiments/Study.h"
#include "io/ConfigJson.h"
#include "ocean/DataFiles.h"

namespace oceanrl::cli {
namespace fs = std::filesystem;
namespace {

// The study's cancel flag: set by Ctrl-C and SIGTERM (app/Interrupts.h).
std::atomic<bool>& gInterrupted = interruptFlag();

const char* kHelp =
    "usage: oceanrl sweep (--config SWEEP.json | --preset NAME) --out DIR [OPTIONS]\n"
    "       oceanrl sweep (--config SWEEP.json | --preset NAME) --list\n\n"
    "Runs a parameter study: each listed value of each swept setting (others at the base\n"
    "values), under each condition, over several seeds, in parallel on all cores. Writes\n"
    "  DIR/sweep.json                  the study (with the overrides below)\n"
    "  DIR/runs/<point>_seed<k>/       a full run folder per run (episodes.csv, policy.nc, ...)\n"
    "  DIR/summary.csv, DIR/curves.csv, DIR/plots/sweep.png|svg|pdf   (as `oceanrl merge`)\n"
    "Interrupted studies keep their finished runs; run again with the same options and\n"
    "--resume to add the rest and merge.\n\n"
    "  --config FILE       study file (format: docs/EXPERIMENTS.md)\n"
    "  --preset NAME       bundled study: fig7 (the paper's Fig. 7, surface and 5 m)\n"
    "  --out DIR           study folder\n"
    "  --list              print the points (K, name, runs) and exit\n"
    "  --only K|A-B|LIST   run these points only (all their seeds), no merge: one job of a\n"
    "                      job array (--only 3, --only 0-9, --only 1,4,7-9)\n"
    "  --resume            skip runs whose folders already hold results\n"
    "  --overwrite         run again runs whose folders already hold results\n"
    "  --threads N         worker threads (default: the CPUs this process may use, from\n"
    "                      sched_getaffinity, capped by SLURM_CPUS_PER_TASK)\n"
    "  --episodes N        episodes per run for every point (overrides the study)\n"
    "  --seeds N           seeds 1..N for every point (overrides the study)\n"
    "  --no-plots          tables only\n"
    "  --quiet             no progress lines\n"
    "  --timings           print where the wall time went (start-up, loading and planning,\n"
    "                      training, writing, tables, figure)\n";

// Wall seconds since the process started (from /proc/self/stat, in clock ticks); -1 unknown.
double secondsSinceProcessStart() {
  std::FILE* f = std::fopen("/proc/self/stat", "r");
  if (!f) return -1;
  char buf[1024] = {};
  const size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  const char* p = std::strrchr(buf, ')');  // the command name may hold spaces
  if (n == 0 || !p) return -1;
  unsigned long long start = 0;
  int field = 2;
  for (const char* s = p + 1; *s && field < 22; ++s)
    if (*s == ' ' && ++field == 22) start = std::strtoull(s + 1, nullptr, 10);
  timespec now{};
  if (start == 0 || ::clock_gettime(CLOCK_BOOTTIME, &now) != 0) return -1;
  return now.tv_sec + now.tv_nsec * 1e-9 - static_cast<double>(start) / ::sysconf(_SC_CLK_TCK);
}

void printStudyTimings(const StudyTimings& t, double total) {
  const double inside = t.prepare + t.run + t.finish;
  std::fprintf(
      stderr,
      "timings (wall s): process %.3f = start-up %.3f + prepare (load, check, folder) "
      "%.3f + run %.3f + finish %.3f (records %.3f; figure %.3f, beside it tables "
      "%.3f); %d figure panel(s) drawn while the runs trained, in %.3f\n"
      "  run on %d thread(s), sums over them: train %.3f (CPU %.3f with the rollouts), set "
      "up %.3f, plan %.3f, greedy rollout %.3f, wait for the writers (claims, "
      "queue) %.3f, idle at the end %.3f\n"
      "  run folders: %.3f claiming and writing them (writer threads CPU %.3f), %.3f "
      "after the training\n",
      total, std::max(0.0, total - inside), t.prepare, t.run, t.finish, t.records, t.figure,
      t.tables, t.panelsRunning, t.figureRunning, t.threads, t.train, t.trainCpu, t.setUp, t.plan,
      t.rollout, t.queueWait, t.idle, t.write, t.writeCpu, t.writeTail);
}

std::string findPreset(const std::string& name) {
  if (std::string found = oceanrl::findPreset(name); !found.empty()) return found;
  throw UsageError("no bundled study '" + name + "' (try --preset fig7)");
}

}  // namespace

int runSweep(int argc, char** argv) {
  try {
    const Args args(argc, argv, 2,
                    {"config", "preset", "out", "only", "threads", "episodes", "seeds"},
                    {"list", "resume", "overwrite", "no-plots", "quiet", "help", "timings"});
    if (args.has("help")) {
      std::printf("%s", kHelp);
      return 0;
    }
    if (!args.positional().empty())
      throw UsageError("unexpected argument '" + args.positional().front() + "'");
    if (args.has("config") == args.has("preset"))
      throw UsageError("give --config FILE or --preset NAME");
    if (args.has("resume") && args.has("overwrite"))
      throw UsageError("give either --resume or --overwrite, not both");
    if (!args.has("no-plots") && !args.has("only") && !args.has("list") && !havePictures())
      throw SettingsError(withoutPicturesMessage(kNoPicturesHint));
    const std::string configPath =
        args.has("config") ? args.require("config") : findPreset(args.require("preset"));
    SweepPlan plan = SweepPlan::fromJson(readJsonFile(configPath));
    if (args.has("episodes")) plan.overrideEpisodes(args.integer("episodes", 0));
    if (args.has("seeds")) plan.overrideSeeds(args.integer("seeds", 0));

    if (args.has("list")) {
      for (const SweepPoint& p : plan.points()) {
        std::printf("%3d  %-40s  %zu run(s)\n", p.index, p.name.c_str(),
                    plan.runsOfPoint(p.index).size());
      }
      return 0;
    }
    const std::string outDir = args.require("out");
    std::vector<int> todo;
    if (args.has("only")) {
      std::vector<int> points;
      try {
        points = parseIndexList(args.require("only"), static_cast<int>(plan.points().size()));
      } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
      }
      for (const int k : points)
        for (const int r : plan.runsOfPoint(k)) todo.push_back(r);
    } else {
      for (const SweepRunSpec& r : plan.runs()) todo.push_back(r.index);
    }
    StudyOptions options = studyOptions(!args.has("no-plots"));
    // A whole study draws its figure's panels as their runs finish (a job of a job array
    // draws none: `merge` does).
    options.drawWhileRunning = !args.has("only");
    options.threads = args.integer("threads", 0);
    if (options.threads < 0) throw UsageError("--threads must be >= 1 (0 = all cores)");
    if (options.threads == 0) options.threads = availableCpus();
    // Data paths of the study: as written, beside the study file, or (a bare name) bundled.
    const std::string studyDir = fs::absolute(configPath).parent_path().string();
    options.resolvePath = [studyDir](const std::string& p) { return resolveDataPath(p, studyDir); };
    options.folder = outDir;
    options.finishedRuns = args.has("resume")      ? StudyOptions::FinishedRuns::Keep
                           : args.has("overwrite") ? StudyOptions::FinishedRuns::Replace
                                                   : StudyOptions::FinishedRuns::Refuse;
    options.cancelFlag = &gInterrupted;
    // Ended on a signal anywhere (loading, planning, writing), the runs finished so far stay.
    const std::string resumeHint = "finished runs are kept in " + outDir +
                                   "/runs: run the same command with --resume to add the rest";
    setInterruptKeptLine(resumeHint);
    Study study(plan, std::move(options));
    // Every data file and mission checked before a folder is made.
    study.prepare();
    size_t toTrain = todo.size();
    if (args.has("resume"))
      for (const int k : study.finishedRuns()) toTrain -= std::count(todo.begin(), todo.end(), k);

    const bool quiet = args.has("quiet");
    std::mutex printMutex;
    int finished = 0;
    const auto t0 = std::chrono::steady_clock::now();
    study.setProgressCallback([&](const SweepProgress& p) {
      if (quiet || p.state != RunState::Done) return;
      std::lock_guard<std::mutex> lock(printMutex);
      ++finished;
      std::fprintf(stderr, "run %3d/%zu  %-44s mean steps (last 100) %7.1f  goal %3.0f%%\n",
                   finished, toTrain, study.plan().runs()[p.run].name.c_str(), p.meanStepsLast100,
                   100.0 * p.successRateLast100);
    });
    if (!todo.empty()) {
      const PollingInterrupts polling;  // the study stops its runs on a signal
      study.run(todo);
    }
    if (gInterrupted.load()) {
      std::fprintf(stderr, "oceanrl sweep: interrupted; %s\n", resumeHint.c_str());
      return interruptExitCode();
    }
    if (!quiet) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "%d runs in %.1f s on %d thread(s)\n", finished, s,
                   std::min<int>(study.options().threads, static_cast<int>(todo.size())));
    }
    const int rc = args.has("only") ? 0 : finishStudy(study, false, !args.has("no-plots"), quiet);
    if (args.has("timings")) printStudyTimings(study.timings(), secondsSinceProcessStart());
    return rc;
  } catch (...) {
    return reportFailure("sweep");
  }
}

}  // namespace oceanrl::cli
