// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "experiments/Sweep.h"
#include "experiments/SweepResults.h"
#include "experiments/SweepRun.h"
#include "io/RunFolder.h"
#include "ocean/FlowField.h"
#include "plan/OptimalPlanner.h"
#include "rl/Trainer.h"
#include "run/TrainingRun.h"

namespace oceanrl {

// What Study::finish wrote.
struct StudyTables {
  std::vector<SweepRecord> records;  // every finished run, in plan order
  std::vector<SweepCurve> curves;    // one per point with runs
  std::vector<std::string> missing;  // runs without results
  bool written = false;              // summary.csv and curves.csv
  bool figure = false;               // plots/sweep.png|svg|pdf drawn
};

// Where a study's wall time went, in seconds (`oceanrl sweep --timings`). Sums over the
// threads are marked so; the rest are wall time of the calling thread.
struct StudyTimings {
  double prepare = 0.0;        // prepare(): loading the fields, checking the missions, folder
  double run = 0.0;            // run(): wall, from its start to the last folder written
  double plan = 0.0;           // sum: time-optimal plans (and waits for one)
  double setUp = 0.0;          // sum: a run's trainer built (before its training)
  double train = 0.0;          // sum: the runs' training (summary.json training_time_s)
  double trainCpu = 0.0;       // sum: CPU time of their threads meanwhile (training, rollout)
  double rollout = 0.0;        // sum: greedy rollouts after training
  double queueWait = 0.0;      // sum: training threads waiting for the writer thread (a claim,
                               // room in the write queue)
  double idle = 0.0;           // sum: training threads out of runs while others still train
  double write = 0.0;          // sum: run folders claimed and written (writer, idle trainers)
  double writeTail = 0.0;      // writer threads still writing after the training ended
  double writeCpu = 0.0;       // the writer threads' CPU time
  double finish = 0.0;         // finish(): wall
  double records = 0.0;        // finish(): the records gathered
  double tables = 0.0;         // finish(): summary.csv, curves.csv (beside the figure)
  double figure = 0.0;         // finish(): plots/sweep.* (the panels left, the files)
  double figureRunning = 0.0;  // run(): panels drawn while the runs trained (calling thread)
  int panelsRunning = 0;       // run(): how many
  int threads = 0;
};

// The grid of a study's figure: a row pair (steps, return) per condition and a column per
// swept parameter, in order of first appearance.
struct StudyFigureLayout {
  std::vector<std::string> conditions, parameters;
  bool operator==(const StudyFigureLayout&) const = default;
};
StudyFigureLayout figureLayoutOf(const std::vector<SweepCurve>& curves);
// The curves of one panel: of layout.conditions[condition] and layout.parameters[parameter].
std::vector<SweepCurve> curvesOfPanel(const std::vector<SweepCurve>& curves,
                                      const StudyFigureLayout& layout, int condition,
                                      int parameter);

// A study's figure, drawn a panel at a time (one condition and one parameter: its steps and
// its return cell) and then written; pictures live outside core (ui/SweepPlots.h). Used on
// one thread, the one that calls Study::run and finish. Throws a std::exception with the
// reason on failure.
class StudyFigure {
 public:
  virtual ~StudyFigure() = default;
  // Draws the panel of layout.conditions[condition] and layout.parameters[parameter]: one
  // curve per point (plan order); none draws its empty axes. Once per panel, in any order.
  virtual void addPanel(int condition, int parameter, const std::vector<SweepCurve>& curves) = 0;
  // Writes <basePath>.png|svg|pdf, each whole and renamed into place; every panel was added.
  virtual void write() = 0;
};

struct StudyOptions {
  // The study folder: sweep.json, runs/<run>/ (a full run folder each), summary.csv,
  // curves.csv, plots/. Empty: results stay in memory (finish() then writes nothing).
  std::filesystem::path folder;
  int threads = 0;  // 0 = availableCpus() (affinity, SLURM_CPUS_PER_TASK)
  // Maps a config's data path to a readable file (bundled data, beside the study file).
  std::function<std::string(const std::string&)> resolvePath;
  // Runs whose folders already hold results: kept and not run again (a study resumes),
  // trained again (only folders oceanrl wrote), or refused before anything runs.
  enum class FinishedRuns { Keep, Replace, Refuse };
  FinishedRuns finishedRuns = FinishedRuns::Keep;
  int progressUpdates = 50;  // progress calls per run while it trains (plus the last)
  // An outside cancel flag (e.g. set by a signal handler); null = the study's own.
  std::atomic<bool>* cancelFlag = nullptr;
  // Makes the study figure <basePath>.png|svg|pdf (pictures live outside core). Unset:
  // finish() writes tables only.
  std::function<std::unique_ptr<StudyFigure>(const StudyFigureLayout&, const std::string& basePath,
                                             const std::string& title)>
      makeFigure;
  // With makeFigure: run() draws each panel of the figure as its last run is written, on the
  // thread that called it, while `threads` other threads train; finish() is left the panels
  // of the last runs and the files. For a study that ends with finish(figure = true).
  bool drawWhileRunning = false;
};

// The title of a study's figure: its title (or name) and, on a second line, its caption.
std::string studyFigureTitle(const SweepPlan& plan);

// A parameter study from plan to tables, shared by `oceanrl sweep`, `oceanrl merge` and the
// app's Experiments panel.
//   prepare()  loads each current field (and hashes its file) once and plans each mission
//              (time-optimal) once, on a planner thread as its field is ready, shared
//              read-only by every run; checks every mission; makes the folder.
//   run()      trains the runs on a pool of std::threads, one Trainer per run and thread;
//              runs whose folders already hold results are kept (resume). Writer threads
//              claim each run's folder as it starts and write it when it is trained. Each
//              run's record is aggregated as it finishes.
//   finish()   summary.csv, curves.csv (on a second thread) and the figure (on the calling
//              thread), each written whole and renamed into place, from the records in
//              memory and, for runs of earlier starts or other processes, from their folders.
//              With drawWhileRunning, run() has drawn the figure's panels as they completed.
// Each run's result depends only on its settings and seed: any thread count gives the same
// numbers, and a resumed study the same tables as one run at once.
//
// Threading: construct, prepare, run and finish on one thread; run() blocks. cancel() and
// the cancel flag may be used from any thread (and a signal handler: a lock-free atomic
// store); cancel is read once per episode. The progress callback runs on the worker
// threads, concurrently, and must be thread-safe.
class Study {
 public:
  using ProgressCallback = std::function<void(const SweepProgress&)>;

  Study(SweepPlan plan, StudyOptions options);
  ~Study();  // waits for the plans prepare() started
  Study(const Study&) = delete;
  Study& operator=(const Study&) = delete;
  // The study of an existing folder (its sweep.json). Throws SettingsError if there is none.
  static Study open(const std::filesystem::path& folder, StudyOptions options);
  // The study in `folder` if it is this plan's (same sweep.json), for showing its results.
  static bool folderHoldsPlan(const std::filesystem::path& folder, const SweepPlan& plan);

  const SweepPlan& plan() const { return plan_; }
  const StudyOptions& options() const { return options_; }
  void setProgressCallback(ProgressCallback callback) { progress_ = std::move(callback); }
  void cancel() { cancel_->store(true); }
  bool cancelled() const { return cancel_->load(); }
  std::atomic<bool>& cancelFlag() { return *cancel_; }

  // Runs (indices into plan().runs()) whose folders hold results.
  std::vector<int> finishedRuns() const;

  // Loads the fields, plans the missions and checks every point's mission, so a bad study
  // fails with one message (DataError / SettingsError naming the point) before anything is
  // written; then makes the folder (sweep.json, runs/). run() calls it if needed.
  void prepare();

  // Trains the given runs (empty = all) and returns their results in the order given.
  // Runs that hold results are kept (come back with completed == false and state Done in
  // their progress-free result), trained again or refused, as options().finishedRuns says.
  // Cancelled runs come back with completed == false and write nothing. Throws the first run's
  // failure (after the other threads stop).
  std::vector<SweepRunResult> run(const std::vector<int>& runIndices = {});

  // Every finished run's record, in plan order: from memory for runs of this object, else
  // from the run folder. Runs without results go to *missing.
  std::vector<SweepRecord> records(std::vector<std::string>* missing) const;

  // Writes summary.csv, curves.csv and (with makeFigure and `figure`) plots/sweep.*.
  // Without `partial`, writes nothing while runs lack results (see StudyTables::missing);
  // with it, the tables of the finished runs. Throws SettingsError if no run has finished.
  StudyTables finish(bool partial, bool figure = true);

  std::string figureTitle() const { return studyFigureTitle(plan_); }
  // Where the time of prepare(), run() and finish() went so far.
  StudyTimings timings() const;

 private:
  // A field and mission shared by runs: its time-optimal plan is computed once, by the
  // first thread that needs it.
  struct Mission {
    std::shared_ptr<const FlowField> field;
    RunSettings settings;
    std::once_flag once;
    OptimalPath plan;
  };
  // A trained run on its way to its folder.
  struct Trained {
    SweepRunSpec spec;
    std::unique_ptr<OutputFolder> out;  // claimed before training
    std::unique_ptr<TrainingRun> run;
  };
  static const OptimalPath& planOf(Mission& m);
  void report(const SweepRunSpec& spec, const TrainingRun& run, RunState state) const;
  // Trains one run; null when cancelled (nothing written).
  std::unique_ptr<Trained> train(const SweepRunSpec& spec);
  // Writes its folder, keeps its record and reports it Done.
  SweepRunResult complete(Trained& trained);
  // The records of these runs (from memory, else their folders); runs without go to *missing.
  std::vector<SweepRecord> recordsOf(const std::vector<int>& runs,
                                     std::vector<std::string>* missing) const;
  // The figure's panels: by condition * parameters + parameter, the runs of its points.
  std::vector<std::vector<int>> panelRuns(const StudyFigureLayout& layout) const;
  StudyFigureLayout planFigureLayout() const;
  // Makes figure_ for this grid, with no panel drawn (options_.makeFigure may throw).
  void startFigure(const StudyFigureLayout& layout);
  std::unique_ptr<StudyFigure> figure_;  // being drawn (run() with drawWhileRunning)
  StudyFigureLayout figureLayout_;       // figure_'s
  std::vector<char> panelDrawn_;         // figure_'s, by panel

  SweepPlan plan_;
  StudyOptions options_;
  ProgressCallback progress_;
  std::atomic<bool> ownCancel_{false};
  std::atomic<bool>* cancel_;
  bool prepared_ = false;
  std::map<std::string, std::shared_ptr<const FlowField>> fields_;  // by file and slice
  std::vector<Mission*> missionOfPoint_;                            // by point
  // SHA-256 of each data file, taken once as it is loaded, for the runs' policy.nc.
  std::map<std::string, std::string> sourceSha256_;  // by FieldOrigin::path
  std::map<std::string, Mission> missions_;          // by field, mission, vehicle
  // prepare() plans each mission on this thread as soon as its field is loaded and checked,
  // while it loads the next fields and makes the folder (run() plans what is left).
  std::thread planner_;
  std::mutex plannerMutex_;
  std::condition_variable plannerReady_;
  std::deque<Mission*> toPlan_;  // guarded
  bool plannerDone_ = false;     // guarded: no more missions come
  void planInBackground(Mission* m);
  void stopPlanner();
  mutable std::mutex recordsMutex_;
  std::map<int, SweepRecord> records_;  // finished in this object, by run; guarded
  mutable std::mutex timingsMutex_;
  StudyTimings timings_;  // guarded
  void addTimes(const StudyTimings& t);
};

// Writes <dir>/sweep.json (the study config, overrides applied) unless an identical one is
// there; creates <dir>/runs. Safe when several processes of one study start at once.
// Throws SettingsError if <dir>/sweep.json describes another study.
void prepareSweepFolder(const std::filesystem::path& dir, const SweepPlan& plan);

}  // namespace oceanrl
