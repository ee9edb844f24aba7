#include "experiments/SweepRunner.h"

#include <unistd.h>

#include <algorithm>
#include <exception>
#include <fstream>
#include <thread>

#include "io/ConfigJson.h"
#include "io/RunFolder.h"
#include "io/TrainingRun.h"
#include "ocean/OceanReader.h"
#include "sim/Environment.h"

namespace oceanrl {
namespace fs = std::filesystem;

namespace {

std::string sliceKey(const std::string& path, const RunSettings& s) {
  return path + (s.data.surface ? "|surface" : "|" + std::to_string(s.data.depthMetres));
}

}  // namespace

SweepRunner::SweepRunner(SweepPlan plan, Options options)
    : plan_(std::move(plan)), options_(std::move(options)) {
  if (!options_.resolvePath) options_.resolvePath = [](const std::string& p) { return p; };
}

std::shared_ptr<const FlowField> SweepRunner::fieldFor(const RunSettings& s) const {
  return fields_.at(sliceKey(options_.resolvePath(s.data.path), s));
}

void SweepRunner::prepare() {
  if (prepared_) return;
  for (const SweepPoint& p : plan_.points()) {
    const std::string path = options_.resolvePath(p.settings.data.path);
    const std::string key = sliceKey(path, p.settings);
    if (!fields_.count(key)) {
      SliceRequest request;
      request.surface = p.settings.data.surface;
      request.depthMetres = p.settings.data.depthMetres;
      fields_[key] = std::make_shared<const FlowField>(loadFlowField(path, request));
    }
    try {
      Environment check(fields_[key], p.settings);  // start/goal in water, time index in range
    } catch (const SettingsError& e) {
      throw SettingsError("sweep point " + p.name + ": " + e.what());
    }
  }
  prepared_ = true;
}

SweepRunResult SweepRunner::runOne(const SweepRunSpec& spec) {
  SweepRunResult result;
  result.spec = spec;
  const SweepPoint& point = plan_.points()[spec.point];
  TrainingRun run(fieldFor(spec.settings), spec.settings);
  const int total = spec.settings.learner.episodes;
  const int every = std::max(1, total / std::max(1, options_.progressUpdates));
  auto report = [&](const TrainingRun& r, bool finished) {
    if (!progress_) return;
    SweepProgress p;
    p.run = spec.index;
    p.episodesDone = static_cast<int>(r.episodes().size());
    p.episodesTotal = total;
    if (!r.episodes().empty()) {
      p.lastSteps = r.episodes().back().steps;
      p.lastReturn = r.episodes().back().ret;
    }
    p.meanStepsLast100 = r.meanStepsLast(100);
    p.successRateLast100 = r.successRateLast(100);
    p.finished = finished;
    p.cancelled = cancel_.load();
    progress_(p);
  };
  run.train(
      [&](const TrainingRun& r) {
        const int done = static_cast<int>(r.episodes().size());
        if (done % every == 0 && done < total) report(r, false);
      },
      &cancel_);
  if (cancel_.load()) {
    report(run, false);
    return result;
  }
  if (!options_.outDir.empty()) {
    OutputFolder out(options_.outDir / "runs" / spec.name, options_.overwriteRuns);
    run.writeRunFolder(out);
    writeJson(out.file("sweep_run.json"), {{"study", plan_.name()},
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
    out.commit();
  }
  result.episodes = run.episodes();
  result.greedy = run.greedy();
  result.summary = run.summary();
  result.completed = true;
  report(run, true);
  return result;
}

std::vector<SweepRunResult> SweepRunner::run(const std::vector<int>& runIndices) {
  prepare();
  std::vector<int> todo = runIndices;
  if (todo.empty())
    for (const SweepRunSpec& r : plan_.runs()) todo.push_back(r.index);
  for (const int i : todo)
    if (i < 0 || i >= static_cast<int>(plan_.runs().size()))
      throw SettingsError("sweep: no run " + std::to_string(i));
  if (!options_.outDir.empty() && !options_.overwriteRuns) {
    // Refuse before training rather than after: a finished run is never silently replaced.
    for (const int i : todo) {
      const fs::path dir = options_.outDir / "runs" / plan_.runs()[i].name;
      std::error_code ec;
      if (fs::exists(dir, ec) && !fs::is_empty(dir, ec))
        throw SettingsError("run folder " + dir.string() +
                            " already holds results; pass --overwrite to run it again");
    }
  }

  std::vector<SweepRunResult> results(todo.size());
  int threads = options_.threads > 0
                    ? options_.threads
                    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min<int>(threads, static_cast<int>(todo.size()));
  std::atomic<size_t> next{0};
  std::mutex errorMutex;
  std::exception_ptr firstError;
  auto worker = [&] {
    while (true) {
      const size_t k = next.fetch_add(1);
      if (k >= todo.size() || cancel_.load()) return;
      try {
        results[k] = runOne(plan_.runs()[todo[k]]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(errorMutex);
        if (!firstError) firstError = std::current_exception();
        cancel_.store(true);  // stop the others: the study is incomplete anyway
        return;
      }
    }
  };
  if (threads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
  }
  if (firstError) std::rethrow_exception(firstError);
  for (size_t k = 0; k < todo.size(); ++k)
    if (!results[k].completed) results[k].spec = plan_.runs()[todo[k]];
  return results;
}

void prepareSweepFolder(const fs::path& dir, const SweepPlan& plan) {
  std::error_code ec;
  fs::create_directories(dir / "runs", ec);
  if (ec) throw SettingsError("cannot create sweep folder " + dir.string() + ": " + ec.message());
  const fs::path file = dir / "sweep.json";
  const std::string text = plan.config().dump(2) + "\n";
  if (fs::exists(file, ec)) {
    std::ifstream in(file);
    std::string existing((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (existing == text) return;
    throw SettingsError(dir.string() +
                        " holds another study (its sweep.json differs); "
                        "choose another --out");
  }
  // Written under a private name, then renamed: processes starting together never see half
  // a file, and the last rename of identical content wins harmlessly.
  const fs::path tmp = dir / (".sweep.json." + std::to_string(::getpid()));
  writeTextFile(tmp, text);
  fs::rename(tmp, file, ec);
  if (ec) throw SettingsError("cannot write " + file.string() + ": " + ec.message());
}

}  // namespace oceanrl
