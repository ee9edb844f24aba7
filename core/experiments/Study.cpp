// SPDX-License-Identifier: GPL-3.0-or-later
#include "experiments/Study.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <ctime>
#include <deque>
#include <exception>
#include <fstream>
#include <thread>

#include "experiments/JobArray.h"
#include "io/ConfigJson.h"
#include "io/DataChecksums.h"
#include "io/InputFile.h"
#include "io/RunFolder.h"
#include "io/Sha256.h"
#include "ocean/FileSeries.h"
#include "ocean/OceanReader.h"
#include "run/Threads.h"
#include "run/TrainingRun.h"
#include "sim/Environment.h"

#ifndef OCEANRL_VERSION
#define OCEANRL_VERSION "0.1.0"
#endif

namespace oceanrl {
namespace fs = std::filesystem;

namespace {

std::string sliceKey(const std::string& path, const RunSettings& s) {
  std::string key = path + '|';
  key += s.data.surface ? std::string("surface") : std::to_string(s.data.depthMetres);
  return key;
}

// Everything the time-optimal plan depends on: the field (file and slice) and every
// setting but the learner's.
std::string missionKey(const std::string& path, const RunSettings& s) {
  nlohmann::json j = settingsToJson(s);
  j.erase("learner");
  return sliceKey(path, s) + "|" + j.dump();
}

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU seconds of the calling thread.
double threadCpuSeconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

bool firstErrorSet(std::mutex& m, const std::exception_ptr& e) {
  std::lock_guard<std::mutex> lock(m);
  return static_cast<bool>(e);
}

bool holdsResults(const fs::path& runDir) {
  std::error_code ec;
  return fs::exists(runDir / "sweep_run.json", ec) && fs::exists(runDir / "summary.json", ec);
}

// The text of a study's sweep.json, "" if there is none; a FIFO or device is refused.
std::string readText(const fs::path& f) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(f, ec))) return "";
  return readSettingsFile(f.string(), "study file", kMaxJsonFileBytes);
}

template <typename T>
void addUnique(std::vector<T>* v, const T& x) {
  if (std::find(v->begin(), v->end(), x) == v->end()) v->push_back(x);
}

int indexOf(const std::vector<std::string>& v, const std::string& x) {
  const auto it = std::find(v.begin(), v.end(), x);
  return it == v.end() ? -1 : static_cast<int>(it - v.begin());
}

}  // namespace

StudyFigureLayout figureLayoutOf(const std::vector<SweepCurve>& curves) {
  StudyFigureLayout layout;
  for (const SweepCurve& c : curves) {
    addUnique(&layout.conditions, c.condition);
    addUnique(&layout.parameters, c.parameter);
  }
  return layout;
}

std::vector<SweepCurve> curvesOfPanel(const std::vector<SweepCurve>& curves,
                                      const StudyFigureLayout& layout, int condition,
                                      int parameter) {
  std::vector<SweepCurve> out;
  for (const SweepCurve& c : curves)
    if (c.condition == layout.conditions.at(condition) &&
        c.parameter == layout.parameters.at(parameter))
      out.push_back(c);
  return out;
}

StudyFigureLayout Study::planFigureLayout() const {
  StudyFigureLayout layout;
  for (const SweepPoint& p : plan_.points()) {
    addUnique(&layout.conditions, p.condition);
    addUnique(&layout.parameters, p.parameter);
  }
  return layout;
}

void Study::startFigure(const StudyFigureLayout& layout) {
  figure_.reset();
  figure_ =
      options_.makeFigure(layout, (options_.folder / "plots" / "sweep").string(), figureTitle());
  figureLayout_ = layout;
  panelDrawn_.assign(layout.conditions.size() * layout.parameters.size(), 0);
}

std::vector<std::vector<int>> Study::panelRuns(const StudyFigureLayout& layout) const {
  std::vector<std::vector<int>> panels(layout.conditions.size() * layout.parameters.size());
  for (const SweepPoint& p : plan_.points()) {
    const int c = indexOf(layout.conditions, p.condition);
    const int k = indexOf(layout.parameters, p.parameter);
    if (c < 0 || k < 0) continue;
    std::vector<int>& runs = panels[c * layout.parameters.size() + k];
    for (const int r : plan_.runsOfPoint(p.index)) runs.push_back(r);
  }
  return panels;
}

Study::Study(SweepPlan plan, StudyOptions options)
    : plan_(std::move(plan)),
      options_(std::move(options)),
      cancel_(options_.cancelFlag ? options_.cancelFlag : &ownCancel_) {
  if (!options_.resolvePath) options_.resolvePath = [](const std::string& p) { return p; };
  if (!options_.folder.empty()) options_.folder = normaliseFolderPath(options_.folder);
}

Study::~Study() {
  stopPlanner();
  if (planner_.joinable()) planner_.join();
}

void Study::planInBackground(Mission* m) {
  {
    std::lock_guard<std::mutex> lock(plannerMutex_);
    toPlan_.push_back(m);
  }
  plannerReady_.notify_one();
  if (planner_.joinable()) return;
  try {
    planner_ = std::thread([this] {
      while (true) {
        std::unique_lock<std::mutex> lock(plannerMutex_);
        plannerReady_.wait(lock, [this] { return !toPlan_.empty() || plannerDone_; });
        if (toPlan_.empty()) return;
        Mission* next = toPlan_.front();
        toPlan_.pop_front();
        lock.unlock();
        try {
          const auto t0 = Clock::now();
          planOf(*next);
          StudyTimings t;
          t.plan = secondsSince(t0);
          addTimes(t);
        } catch (...) {
          // Left unplanned: run() plans it again and reports the failure with the run.
        }
      }
    });
  } catch (const std::system_error&) {
    // No thread to spare (a memory or thread limit): run() plans what is left.
  }
}

void Study::stopPlanner() {
  {
    std::lock_guard<std::mutex> lock(plannerMutex_);
    plannerDone_ = true;
  }
  plannerReady_.notify_one();
}

Study Study::open(const fs::path& folder, StudyOptions options) {
  const fs::path file = folder / "sweep.json";
  std::error_code ec;
  if (!fs::exists(file, ec))
    throw SettingsError(folder.string() +
                        " is not a study folder (no sweep.json); run `oceanrl sweep` first");
  options.folder = folder;
  return Study(SweepPlan::fromJson(readJsonFile(file.string())), std::move(options));
}

bool Study::folderHoldsPlan(const fs::path& folder, const SweepPlan& plan) {
  std::error_code ec;
  return fs::exists(folder / "sweep.json", ec) &&
         readText(folder / "sweep.json") == plan.config().dump(2) + "\n";
}

std::vector<int> Study::finishedRuns() const {
  std::vector<int> out;
  if (options_.folder.empty()) return out;
  for (const SweepRunSpec& r : plan_.runs())
    if (holdsResults(options_.folder / "runs" / r.name)) out.push_back(r.index);
  return out;
}

StudyTimings Study::timings() const {
  std::lock_guard<std::mutex> lock(timingsMutex_);
  return timings_;
}

void Study::addTimes(const StudyTimings& t) {
  std::lock_guard<std::mutex> lock(timingsMutex_);
  timings_.prepare += t.prepare;
  timings_.run += t.run;
  timings_.plan += t.plan;
  timings_.setUp += t.setUp;
  timings_.train += t.train;
  timings_.trainCpu += t.trainCpu;
  timings_.rollout += t.rollout;
  timings_.queueWait += t.queueWait;
  timings_.idle += t.idle;
  timings_.write += t.write;
  timings_.writeTail += t.writeTail;
  timings_.writeCpu += t.writeCpu;
  timings_.finish += t.finish;
  timings_.records += t.records;
  timings_.tables += t.tables;
  timings_.figure += t.figure;
  timings_.figureRunning += t.figureRunning;
  timings_.panelsRunning += t.panelsRunning;
  timings_.threads = std::max(timings_.threads, t.threads);
}

void Study::prepare() {
  if (prepared_) return;
  const auto t0 = Clock::now();
  // However prepare() ends, the planner gets no more missions.
  struct StopPlanner {
    Study* study;
    ~StopPlanner() { study->stopPlanner(); }
  } stopPlannerOnExit{this};
  missionOfPoint_.assign(plan_.points().size(), nullptr);
  for (const SweepPoint& p : plan_.points()) {
    const std::string path = options_.resolvePath(p.settings.data.path);
    const std::string key = sliceKey(path, p.settings);
    if (!fields_.count(key)) {
      SliceRequest request;
      request.surface = p.settings.data.surface;
      request.depthMetres = p.settings.data.depthMetres;
      fields_[key] = std::make_shared<const FlowField>(loadFlowField(path, request));
      const std::string& file = fields_[key]->origin().path;
      if (!sourceSha256_.count(file)) {
        try {
          sourceSha256_[file] = sha256OfFile(file);
        } catch (const DataError&) {
          sourceSha256_[file] = "";  // policy.nc tries again, and else leaves it unknown
        }
      }
    }
    try {
      Environment check(fields_[key], p.settings);  // start/goal in water, time index in range
      requireConnectedThroughWater(*fields_[key], p.settings.mission);
    } catch (const SettingsError& e) {
      throw SettingsError("sweep point " + p.name + ": " + e.what());
    }
    Mission& m = missions_[missionKey(path, p.settings)];
    if (!m.field) {
      m.field = fields_[key];
      m.settings = p.settings;
      planInBackground(&m);
    }
    missionOfPoint_[p.index] = &m;
  }
  stopPlanner();  // it plans what it has and ends
  if (!options_.folder.empty()) prepareSweepFolder(options_.folder, plan_);
  prepared_ = true;
  StudyTimings t;
  t.prepare = secondsSince(t0);
  addTimes(t);
}

const OptimalPath& Study::planOf(Mission& m) {
  std::call_once(m.once,
                 [&m] { m.plan = planTimeOptimal(planningEnvironment(m.field, m.settings)); });
  return m.plan;
}

void Study::report(const SweepRunSpec& spec, const TrainingRun& r, RunState state) const {
  if (!progress_) return;
  SweepProgress p;
  p.run = spec.index;
  p.state = state;
  p.episodesDone = static_cast<int>(r.episodes().size());
  p.episodesTotal = spec.settings.learner.episodes;
  if (!r.episodes().empty()) {
    p.lastSteps = r.episodes().back().steps;
    p.lastReturn = r.episodes().back().ret;
  }
  p.meanStepsLast100 = r.meanStepsLast(100);
  p.successRateLast100 = r.successRateLast(100);
  if (state == RunState::Done) {
    p.greedyReached = r.greedy().reachedGoal;
    p.greedySteps = r.greedy().steps;
    p.optimalityGap = r.optimalityGap();
  }
  progress_(p);
}

std::unique_ptr<Study::Trained> Study::train(const SweepRunSpec& spec) {
  auto t = std::make_unique<Trained>();
  t->spec = spec;
  Mission& mission = *missionOfPoint_[spec.point];
  StudyTimings times;
  auto t0 = Clock::now();
  t->run = std::make_unique<TrainingRun>(mission.field, spec.settings);
  times.setUp = secondsSince(t0);
  TrainingRun& run = *t->run;
  const int total = spec.settings.learner.episodes;
  const int every = std::max(1, total / std::max(1, options_.progressUpdates));
  report(spec, run, RunState::Training);
  t0 = Clock::now();
  run.setOptimal(planOf(mission));  // one plan per mission, shared by its runs
  times.plan = secondsSince(t0);
  const double cpu0 = threadCpuSeconds();
  run.train(
      [&](const TrainingRun& r) {
        const int done = static_cast<int>(r.episodes().size());
        if (done % every == 0 && done < total) report(spec, r, RunState::Training);
      },
      cancel_);
  times.trainCpu = threadCpuSeconds() - cpu0;
  times.train = run.trainingSeconds();
  times.rollout = run.rolloutSeconds();
  addTimes(times);
  if (cancel_->load()) {
    report(spec, run, RunState::Cancelled);
    return nullptr;
  }
  return t;
}

SweepRunResult Study::complete(Trained& t) {
  const SweepRunSpec& spec = t.spec;
  const SweepPoint& point = plan_.points()[spec.point];
  const TrainingRun& run = *t.run;
  if (t.out) {
    RunExportOptions exports;
    const auto sha = sourceSha256_.find(run.field().origin().path);
    if (sha != sourceSha256_.end()) {
      exports.sourceSha256 = sha->second;
      if (!isFileSeries(sha->first)) exports.dataSha256 = dataFileChecksum(sha->first, sha->second);
    }
    run.writeRunFolder(*t.out, exports);
    writeJson(t.out->file("sweep_run.json"), {{"study", plan_.name()},
                                              {"run", spec.index},
                                              {"run_name", spec.name},
                                              {"point", point.index},
                                              {"point_name", point.name},
                                              {"condition", point.condition},
                                              {"section", point.section},
                                              {"parameter", point.parameter},
                                              {"value", point.value},
                                              {"seed", spec.seed},
                                              {"depth_m", depthOf(spec.settings)}});
    t.out->commit();
  }
  SweepRunResult result;
  result.spec = spec;
  result.episodes = run.episodes();
  result.greedy = run.greedy();
  result.summary = run.summary();
  result.completed = true;
  {
    // Aggregated as it finishes: the tables at the end need no pass over the folders.
    SweepRecord r = recordOf(result, plan_);
    std::lock_guard<std::mutex> lock(recordsMutex_);
    records_[spec.index] = std::move(r);
  }
  report(spec, run, RunState::Done);
  return result;
}

std::vector<SweepRunResult> Study::run(const std::vector<int>& runIndices) {
  prepare();
  std::vector<int> given = runIndices;
  if (given.empty())
    for (const SweepRunSpec& r : plan_.runs()) given.push_back(r.index);
  for (const int i : given)
    if (i < 0 || i >= static_cast<int>(plan_.runs().size()))
      throw SettingsError("sweep: no run " + std::to_string(i));
  std::vector<size_t> todo;  // positions in `given`
  for (size_t k = 0; k < given.size(); ++k) {
    const SweepRunSpec& spec = plan_.runs()[given[k]];
    const fs::path dir = options_.folder / "runs" / spec.name;
    std::error_code ec;
    if (options_.folder.empty() || !fs::exists(dir, ec) || fs::is_empty(dir, ec)) {
      todo.push_back(k);
      continue;
    }
    // Decided before training rather than after: a finished run is never silently
    // replaced, and only run folders oceanrl wrote are replaced.
    switch (options_.finishedRuns) {
      case StudyOptions::FinishedRuns::Keep:
        if (!holdsResults(dir)) todo.push_back(k);  // OutputFolder refuses a foreign folder
        break;
      case StudyOptions::FinishedRuns::Replace:
        requireReplaceable(dir);
        todo.push_back(k);
        break;
      case StudyOptions::FinishedRuns::Refuse:
        throw SettingsError("run folder " + dir.string() +
                            " already holds results; pass --overwrite to run it again");
    }
  }

  std::vector<SweepRunResult> results(given.size());
  for (size_t k = 0; k < given.size(); ++k) results[k].spec = plan_.runs()[given[k]];

  // The figure, drawn on this thread panel by panel as the last run of each is written.
  bool drawing =
      options_.makeFigure && options_.drawWhileRunning && !options_.folder.empty() && !todo.empty();
  std::vector<std::vector<int>> panels;
  std::vector<int> pendingOfPanel;  // runs of the panel to be written; -1: not in this run()
  std::vector<int> panelOfRun(plan_.runs().size(), -1);
  std::mutex panelMutex;
  std::condition_variable panelReady;
  std::deque<int> readyPanels;  // guarded by panelMutex, as workersDone
  int workersDone = 0;
  if (drawing) {
    try {
      if (!figure_) startFigure(planFigureLayout());
    } catch (...) {
      figure_.reset();  // finish() tries again and reports why
      drawing = false;
    }
  }
  if (drawing) {
    panels = panelRuns(figureLayout_);
    std::vector<char> trains(plan_.runs().size(), 0);
    for (const size_t k : todo) trains[given[k]] = 1;
    pendingOfPanel.assign(panels.size(), 0);
    for (size_t p = 0; p < panels.size(); ++p) {
      for (const int r : panels[p]) {
        panelOfRun[r] = static_cast<int>(p);
        if (trains[r])
          ++pendingOfPanel[p];
        else if (!holdsResults(options_.folder / "runs" / plan_.runs()[r].name))
          pendingOfPanel[p] = -1;  // a run this call does not train: finish() draws the panel
        if (pendingOfPanel[p] < 0) break;
      }
      if (pendingOfPanel[p] == 0 && !panelDrawn_[p]) readyPanels.push_back(static_cast<int>(p));
    }
  }
  auto panelWritten = [&](int run) {
    if (!drawing || panelOfRun[run] < 0) return;
    {
      std::lock_guard<std::mutex> lock(panelMutex);
      int& pending = pendingOfPanel[panelOfRun[run]];
      if (pending <= 0 || --pending > 0) return;
      readyPanels.push_back(panelOfRun[run]);
    }
    panelReady.notify_one();
  };
  // The pool's first tasks plan the missions (each needed only when its runs end), so no
  // core waits for a plan at the start or the end.
  std::vector<Mission*> planTasks;
  for (const size_t k : todo) {
    Mission* m = missionOfPoint_[results[k].spec.point];
    if (std::find(planTasks.begin(), planTasks.end(), m) == planTasks.end()) planTasks.push_back(m);
  }
  const size_t tasks = todo.empty() ? 0 : planTasks.size() + todo.size();
  int threads = options_.threads > 0 ? options_.threads : availableCpus();
  threads = std::max(1, std::min<int>(threads, static_cast<int>(todo.size())));
  std::atomic<size_t> next{0};
  std::mutex errorMutex;
  std::exception_ptr firstError;
  auto fail = [&] {
    std::lock_guard<std::mutex> lock(errorMutex);
    if (!firstError) firstError = std::current_exception();
    cancel_->store(true);  // stop the others: the study is incomplete anyway
  };
  // Writing a run folder waits mostly on the disk (fsync): writer threads do it while the
  // training threads go on with the next runs. A run trained before a cancel is still
  // written, so a resume keeps it.
  // The writer threads also claim each run's folder (OutputFolder: lock, staging folder,
  // marker, each synced) as the run starts training, ahead of any write: a second process
  // running the same run is refused at once (and this study stops), and no training thread
  // waits on the disk. The claim is taken before the run's results are queued.
  std::mutex queueMutex;
  std::condition_variable queueReady, queueRoom, claimReady;
  const size_t maxQueued = 2 * static_cast<size_t>(threads);  // bounds the memory held
  std::deque<std::pair<size_t, std::unique_ptr<Trained>>> queue;
  std::deque<size_t> claimRequests;  // positions in `given`
  std::vector<std::unique_ptr<OutputFolder>> claimed(given.size());
  std::vector<char> claimDone(given.size(), 0);
  const bool claimFolders = !options_.folder.empty();
  bool trainingOver = false;
  const auto runStart = Clock::now();
  Clock::time_point trainingEnd;
  double writeSeconds = 0.0, writeCpu = 0.0;
  std::mutex writeTimeMutex;
  auto claim = [&](size_t k) {
    const auto t0 = Clock::now();
    std::unique_ptr<OutputFolder> out;
    try {
      if (!cancel_->load())
        out = std::make_unique<OutputFolder>(
            options_.folder / "runs" / results[k].spec.name,
            options_.finishedRuns == StudyOptions::FinishedRuns::Replace);
    } catch (...) {
      fail();
    }
    {
      std::lock_guard<std::mutex> lock(queueMutex);
      claimed[k] = std::move(out);
      claimDone[k] = 1;
    }
    claimReady.notify_all();
    std::lock_guard<std::mutex> timeLock(writeTimeMutex);
    writeSeconds += secondsSince(t0);
  };
  // Writes the oldest queued run's folder; `lock` holds queueMutex and the queue is not empty.
  auto writeNext = [&](std::unique_lock<std::mutex>& lock) {
    auto [k, trained] = std::move(queue.front());
    queue.pop_front();
    lock.unlock();
    queueRoom.notify_all();
    const auto t0 = Clock::now();
    try {
      if (!firstErrorSet(errorMutex, firstError)) {
        results[k] = complete(*trained);
        panelWritten(results[k].spec.index);
      }
    } catch (...) {
      fail();
    }
    trained.reset();
    std::lock_guard<std::mutex> timeLock(writeTimeMutex);
    writeSeconds += secondsSince(t0);
  };
  auto writer = [&] {
    struct CpuOnExit {
      double cpu0;
      std::mutex* mutex;
      double* out;
      ~CpuOnExit() {
        const double used = threadCpuSeconds() - cpu0;
        std::lock_guard<std::mutex> lock(*mutex);
        *out += used;
      }
    } cpuOnExit{threadCpuSeconds(), &writeTimeMutex, &writeCpu};
    while (true) {
      std::unique_lock<std::mutex> lock(queueMutex);
      queueReady.wait(lock,
                      [&] { return !claimRequests.empty() || !queue.empty() || trainingOver; });
      if (!claimRequests.empty()) {
        const size_t k = claimRequests.front();
        claimRequests.pop_front();
        lock.unlock();
        claim(k);
        continue;
      }
      if (queue.empty()) return;
      writeNext(lock);
    }
  };
  // Two writer threads, so one's claims and writes need not wait for the other's fsyncs
  // (on a busy disk one thread fell behind the training threads, which then waited).
  // A thread that cannot start (a memory or thread limit) ends the study with one message,
  // after the threads that did start are stopped and joined (run/Threads.h).
  JoinedThreads writers;
  auto stopWriters = [&] {
    {
      std::lock_guard<std::mutex> lock(queueMutex);
      trainingOver = true;
    }
    queueReady.notify_all();
    writers.join();
  };
  try {
    for (int w = 0; w < (claimFolders ? 2 : 1); ++w) writers.start(writer);
  } catch (...) {
    stopWriters();
    throw;
  }
  std::vector<Clock::time_point> workerEnd(threads);
  std::vector<double> planSeconds(threads, 0.0), waitSeconds(threads, 0.0);
  auto worker = [&](int w) {
    while (true) {
      const size_t t = next.fetch_add(1);
      if (t >= tasks || cancel_->load()) break;
      try {
        if (t < planTasks.size()) {
          const auto t0 = Clock::now();
          planOf(*planTasks[t]);
          planSeconds[w] += secondsSince(t0);
          continue;
        }
        const size_t k = todo[t - planTasks.size()];
        if (claimFolders) {
          {
            std::lock_guard<std::mutex> lock(queueMutex);
            claimRequests.push_back(k);
          }
          queueReady.notify_one();
        }
        std::unique_ptr<Trained> trained = train(results[k].spec);
        if (trained && claimFolders) {
          const auto t0 = Clock::now();
          std::unique_lock<std::mutex> lock(queueMutex);
          claimReady.wait(lock, [&] { return claimDone[k] != 0; });
          trained->out = std::move(claimed[k]);
          lock.unlock();
          waitSeconds[w] += secondsSince(t0);
          if (!trained->out) trained.reset();  // not claimed: the study stops with the reason
        }
        if (trained) {
          const auto t0 = Clock::now();
          std::unique_lock<std::mutex> lock(queueMutex);
          queueRoom.wait(lock, [&] { return queue.size() < maxQueued; });
          queue.emplace_back(k, std::move(trained));
          queueReady.notify_one();
          lock.unlock();
          waitSeconds[w] += secondsSince(t0);
        }
      } catch (...) {
        fail();
        break;
      }
    }
    // Out of runs: help the writer thread with the folders still queued, so the last ones
    // are not written one after the other while the cores idle.
    while (true) {
      std::unique_lock<std::mutex> lock(queueMutex);
      if (queue.empty()) break;
      writeNext(lock);
    }
    workerEnd[w] = Clock::now();
    {
      std::lock_guard<std::mutex> lock(panelMutex);
      ++workersDone;
    }
    panelReady.notify_all();
  };
  double figureSeconds = 0.0;
  int panelsDrawn = 0;
  // Draws the figure's panels as they are ready until the training threads are done (the
  // panels of the runs written after that are left to finish()).
  auto drawPanels = [&] {
    while (true) {
      std::unique_lock<std::mutex> lock(panelMutex);
      panelReady.wait(lock, [&] { return !readyPanels.empty() || workersDone == threads; });
      if (readyPanels.empty()) return;
      const int p = readyPanels.front();
      readyPanels.pop_front();
      lock.unlock();
      if (!figure_ || cancel_->load()) continue;
      const auto t0 = Clock::now();
      try {
        const int columns = static_cast<int>(figureLayout_.parameters.size());
        figure_->addPanel(p / columns, p % columns, aggregateCurves(recordsOf(panels[p], nullptr)));
        panelDrawn_[p] = 1;
        ++panelsDrawn;
      } catch (...) {
        figure_.reset();  // finish() draws it again and reports why
      }
      figureSeconds += secondsSince(t0);
    }
  };
  {
    // Drawing, this thread draws and `threads` others train; else it trains as one of them.
    JoinedThreads pool;
    const int first = drawing ? 0 : 1;
    try {
      for (int t = first; t < threads; ++t) pool.start(worker, t);
    } catch (...) {
      fail();  // the workers that started stop after their run
      const int notStarted = threads - first - static_cast<int>(pool.size());
      for (int w = threads - notStarted; w < threads; ++w) workerEnd[w] = Clock::now();
      std::lock_guard<std::mutex> lock(panelMutex);
      workersDone += notStarted;
    }
    if (drawing)
      drawPanels();
    else
      worker(0);
    pool.join();
  }
  trainingEnd = Clock::now();
  {
    std::lock_guard<std::mutex> lock(queueMutex);
    trainingOver = true;
  }
  queueReady.notify_all();
  writers.join();
  StudyTimings times;
  times.threads = threads;
  times.run = secondsSince(runStart);
  times.write = writeSeconds;
  times.writeCpu = writeCpu;
  times.writeTail = secondsSince(trainingEnd);
  times.figureRunning = figureSeconds;
  times.panelsRunning = panelsDrawn;
  const Clock::time_point lastEnd = *std::max_element(workerEnd.begin(), workerEnd.end());
  for (int w = 0; w < threads; ++w) {
    times.plan += planSeconds[w];
    times.queueWait += waitSeconds[w];
    times.idle += std::chrono::duration<double>(lastEnd - workerEnd[w]).count();
  }
  addTimes(times);
  if (firstError) std::rethrow_exception(firstError);
  return results;
}

std::vector<SweepRecord> Study::records(std::vector<std::string>* missing) const {
  std::vector<int> all;
  for (const SweepRunSpec& spec : plan_.runs()) all.push_back(spec.index);
  return recordsOf(all, missing);
}

std::vector<SweepRecord> Study::recordsOf(const std::vector<int>& runs,
                                          std::vector<std::string>* missing) const {
  std::vector<SweepRecord> out;
  std::map<int, SweepRecord> fromMemory;
  {
    std::lock_guard<std::mutex> lock(recordsMutex_);
    for (const int run : runs)
      if (const auto it = records_.find(run); it != records_.end()) fromMemory.emplace(*it);
  }
  for (const int run : runs) {
    const SweepRunSpec& spec = plan_.runs()[run];
    const auto it = fromMemory.find(spec.index);
    if (it != fromMemory.end()) {
      out.push_back(std::move(it->second));
    } else if (!options_.folder.empty() && holdsResults(options_.folder / "runs" / spec.name)) {
      out.push_back(readSweepRecord(options_.folder, plan_, spec));
    } else if (missing) {
      missing->push_back(spec.name);
    }
  }
  return out;
}

std::string studyFigureTitle(const SweepPlan& plan) {
  const std::string caption = plan.config().value("caption", std::string());
  return plan.config().value("title", plan.name()) + (caption.empty() ? "" : "\n" + caption);
}

StudyTables Study::finish(bool partial, bool figure) {
  StudyTables t;
  StudyTimings times;
  const auto start = Clock::now();
  auto t0 = start;
  t.records = records(&t.missing);
  if (!t.missing.empty() && !partial) return t;
  if (t.records.empty())
    throw SettingsError(options_.folder.string() + ": no finished runs to merge");
  t.curves = aggregateCurves(t.records);
  times.records = secondsSince(t0);
  if (options_.folder.empty()) return t;
  // Each table is written whole beside, then renamed (io/AtomicFile.h): a reader never sees
  // half a table, and a failed finish keeps the previous one.
  // The tables are written on another thread while this one draws the figure (the figure's
  // toolkit wants the calling thread): neither waits for the other's disk or drawing.
  std::exception_ptr tablesError;
  auto writeTables = [&] {
    const auto tablesStart = Clock::now();
    try {
      writeSummaryCsv(options_.folder / "summary.csv", t.records);
      writeCurvesCsv(options_.folder / "curves.csv", t.curves);
    } catch (...) {
      tablesError = std::current_exception();
    }
    times.tables = secondsSince(tablesStart);
  };
  const bool drawing = figure && options_.makeFigure;
  std::thread tables;
  if (drawing) {
    try {
      tables = std::thread(writeTables);
    } catch (const std::system_error&) {
      writeTables();  // no thread to spare: written before the figure
    }
  } else {
    writeTables();
  }
  std::exception_ptr figureError;
  if (drawing) {
    t0 = Clock::now();
    try {
      // The panels run() drew are kept if the figure's grid is still the one of the curves
      // (a partial merge may lack a condition or a parameter).
      const StudyFigureLayout layout = figureLayoutOf(t.curves);
      if (!figure_ || !(layout == figureLayout_)) startFigure(layout);
      const int columns = static_cast<int>(layout.parameters.size());
      for (size_t p = 0; p < panelDrawn_.size(); ++p) {
        if (panelDrawn_[p]) continue;
        const int c = static_cast<int>(p) / columns, k = static_cast<int>(p) % columns;
        figure_->addPanel(c, k, curvesOfPanel(t.curves, layout, c, k));
        panelDrawn_[p] = 1;
      }
      figure_->write();
      t.figure = true;
    } catch (...) {
      figureError = std::current_exception();
    }
    figure_.reset();
    times.figure = secondsSince(t0);
    if (tables.joinable()) tables.join();
  }
  times.finish = secondsSince(start);
  addTimes(times);
  if (tablesError) std::rethrow_exception(tablesError);
  t.written = true;
  if (figureError) std::rethrow_exception(figureError);
  return t;
}

}  // namespace oceanrl
