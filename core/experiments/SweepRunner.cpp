// SPDX-License-Identifier: GPL-3.0-or-later
#include "experiments/SweepRunner.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <exception>
#include <fstream>
#include <thread>

#include "experiments/JobArray.h"
#include "io/ConfigJson.h"
#include "io/RunFolder.h"
#include "ocean/OceanReader.h"
#include "run/TrainingRun.h"
#include "sim/Environment.h"

#ifndef OCEANRL_VERSION
#define OCEANRL_VERSION "0.1.0"
#endif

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
  // The run folder is claimed before training, so a second process running the same run
  // is refused at once instead of replacing this one's results at the end.
  std::unique_ptr<OutputFolder> out;
  if (!options_.outDir.empty())
    out = std::make_unique<OutputFolder>(options_.outDir / "runs" / spec.name,
                                         options_.overwriteRuns);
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
  if (out) {
    run.writeRunFolder(*out);
    writeJson(out->file("sweep_run.json"), {{"study", plan_.name()},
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
    out->commit();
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
  if (!options_.outDir.empty()) {
    // Refuse before training rather than after: a finished run is never silently replaced,
    // and --overwrite replaces only run folders oceanrl wrote.
    for (const int i : todo) {
      const fs::path dir = options_.outDir / "runs" / plan_.runs()[i].name;
      std::error_code ec;
      if (!fs::exists(dir, ec) || fs::is_empty(dir, ec)) continue;
      if (!options_.overwriteRuns)
        throw SettingsError("run folder " + dir.string() +
                            " already holds results; pass --overwrite to run it again");
      requireReplaceable(dir);
    }
  }

  std::vector<SweepRunResult> results(todo.size());
  int threads = options_.threads > 0 ? options_.threads : availableCpus();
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

void prepareSweepFolder(const fs::path& dirGiven, const SweepPlan& plan) {
  const fs::path dir = normaliseFolderPath(dirGiven);
  std::error_code ec;
  const fs::path file = dir / "sweep.json";
  const std::string text = plan.config().dump(2) + "\n";
  auto readText = [](const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  auto requireSameStudy = [&] {
    if (readText(file) != text)
      throw SettingsError(dir.string() +
                          " holds another study (its sweep.json differs); "
                          "choose another --out");
  };
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      throw SettingsError("output " + dir.string() + " exists and is not a folder");
    // A study goes only into a new or empty folder or one of its own studies: never among
    // a user's files.
    if (!fs::is_empty(dir, ec) && !fs::exists(file, ec) && !fs::exists(dir / kFolderMarker, ec))
      throw SettingsError(dir.string() +
                          " already holds files and is not an oceanrl study folder; choose "
                          "another --out");
  }
  if (fs::exists(file, ec)) requireSameStudy();
  // The marker first: a folder this creates is recognised as a study even if the disk fills
  // up before sweep.json is written; if the marker itself fails, the new folder goes again.
  const bool created = fs::create_directories(dir, ec);
  if (ec) throw SettingsError("cannot create sweep folder " + dir.string() + ": " + ec.message());
  if (!fs::exists(dir / kFolderMarker, ec)) {
    try {
      writeJson(dir / kFolderMarker, {{"kind", "study"}, {"oceanrl_version", OCEANRL_VERSION}});
    } catch (...) {
      if (created) fs::remove(dir, ec);  // only if still empty
      throw;
    }
  }
  fs::create_directories(dir / "runs", ec);
  if (ec) throw SettingsError("cannot create sweep folder " + dir.string() + ": " + ec.message());
  if (fs::exists(file, ec)) return;
  // Written whole under a private name, then linked into place only if no sweep.json is
  // there yet: of processes starting together, one creates the file and the others compare
  // with it, so two different studies can never share the folder.
  static std::atomic<unsigned> counter{0};
  removeStaleTemporaries(dir, "sweep.json");
  const fs::path tmp =
      dir / (".sweep.json.tmp-" + std::to_string(::getpid()) + "-link" + std::to_string(++counter));
  writeTextFile(tmp, text);
  const int linked = ::link(tmp.c_str(), file.c_str());
  const int linkError = errno;
  fs::remove(tmp, ec);
  if (linked == 0) return;
  if (linkError == EEXIST) return requireSameStudy();
  throw SettingsError("cannot write " + file.string() + ": " + std::strerror(linkError));
}

}  // namespace oceanrl
