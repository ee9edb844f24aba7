// SPDX-License-Identifier: GPL-3.0-or-later
#include "TrainingWorker.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <thread>

#include "HandOver.h"
#include "io/PolicyFile.h"

namespace oceanrl::ui {
namespace {

using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

struct TypeRegistration {
  TypeRegistration() {
    qRegisterMetaType<TrainingSnapshot>();
    qRegisterMetaType<PolicyOverlay>();
    qRegisterMetaType<RolloutResult>();
    qRegisterMetaType<std::shared_ptr<const Trainer>>();
  }
};

}  // namespace

TrainingWorker::TrainingWorker(std::shared_ptr<const FlowField> field, const RunSettings& settings,
                               std::vector<double> initialWeights, QObject* parent)
    : QObject(parent),
      field_(std::move(field)),
      settings_(settings),
      initialWeights_(std::move(initialWeights)) {
  static const TypeRegistration registration;
  orderHandOvers();
}

TrainingWorker::~TrainingWorker() = default;

void TrainingWorker::emitOverlay(const Trainer& trainer) {
  const PolicyOverlay o = sampleOverlay(trainer);  // sampled before the hand-over lock
  handOver([&] { emit overlay(o); });
}

void TrainingWorker::savePolicyIfAsked() {
  if (!control_->saveWanted.exchange(false)) return;
  QString path;
  {
    std::lock_guard<std::mutex> lock(control_->saveMutex);
    path = control_->savePath;
  }
  QString error;
  try {
    writePolicyFile(path.toStdString(), *trainer_,
                    "oceanrl app: " + std::to_string(trainer_->episodesDone()) +
                        " episodes trained on " + field_->origin().path);
  } catch (const std::exception& e) {
    error = QString::fromStdString(e.what());
  }
  handOver([&] { emit policySaved(path, error); });
}

void TrainingWorker::waitForPace(Clock::time_point from) {
  TrainingControl& control = *control_;
  for (;;) {
    const int rate = std::min(control.watchRate.load(), kMaxWatchRate);
    if (rate <= 0 || control.stop.load() || control.paused.load()) return;
    const Clock::time_point until = from + std::chrono::microseconds(1000000 / rate);
    const Clock::time_point now = Clock::now();
    if (now >= until) return;
    std::this_thread::sleep_for(
        std::min<Clock::duration>(until - now, std::chrono::milliseconds(5)));
    savePolicyIfAsked();
  }
}

PolicyOverlay TrainingWorker::sampleOverlay(const Trainer& trainer, int maxCells,
                                            int arrowsAcross) {
  return sampleOverlay(trainer.policy(), trainer.environment(), trainer.episodesDone(), maxCells,
                       arrowsAcross);
}

PolicyOverlay TrainingWorker::sampleOverlay(const GreedyPolicy& policy, const Environment& env,
                                            int episodes, int maxCells, int arrowsAcross) {
  const FlowField& f = env.field();
  const LocalProjection& proj = f.projection();
  const double width = f.xMax() - f.xMin(), height = f.yMax() - f.yMin();
  PolicyOverlay o;
  o.episode = episodes;
  const double longest = std::max(width, height);
  o.nx = std::max(2, static_cast<int>(std::lround(maxCells * width / longest)));
  o.ny = std::max(2, static_cast<int>(std::lround(maxCells * height / longest)));
  const LonLat lo = proj.toLonLat({f.xMin(), f.yMin()});
  const LonLat hi = proj.toLonLat({f.xMax(), f.yMax()});
  o.lonMin = lo.lon;
  o.latMin = lo.lat;
  o.lonMax = hi.lon;
  o.latMax = hi.lat;
  std::vector<double> xs(o.nx), ys(o.ny);
  for (int i = 0; i < o.nx; ++i) xs[i] = f.xMin() + width * i / (o.nx - 1);
  for (int j = 0; j < o.ny; ++j) ys[j] = f.yMin() + height * j / (o.ny - 1);
  o.value = policy.raster(env, xs, ys).value;
  const double spacing = longest / std::max(2, arrowsAcross);
  xs.clear();
  ys.clear();
  for (double y = f.yMin() + 0.5 * spacing; y < f.yMax(); y += spacing) ys.push_back(y);
  for (double x = f.xMin() + 0.5 * spacing; x < f.xMax(); x += spacing) xs.push_back(x);
  const PolicyRaster arrows = policy.raster(env, xs, ys);
  const double vmax = env.vehicle().vmax;
  for (size_t k = 0; k < arrows.action.size(); ++k) {
    if (arrows.action[k] < 0) continue;
    const double scale = vmax > 0.0 ? arrows.speed[k] / vmax : 0.0;
    PolicyArrow arrow;
    arrow.at = proj.toLonLat({xs[k % xs.size()], ys[k / xs.size()]});
    arrow.east = std::cos(arrows.heading[k]) * scale;
    arrow.north = std::sin(arrows.heading[k]) * scale;
    o.arrows.push_back(arrow);
  }
  return o;
}

void TrainingWorker::run() {
  std::unique_ptr<Trainer>& trainer = trainer_;  // savePolicyIfAsked() reads it too
  trainer.reset();
  try {
    trainer = std::make_unique<Trainer>(field_, settings_);
    if (!initialWeights_.empty()) {
      if (initialWeights_.size() != trainer->learner().numWeights())
        throw SettingsError("the policy has " + std::to_string(initialWeights_.size()) +
                            " weights, this run's tile coder needs " +
                            std::to_string(trainer->learner().numWeights()));
      trainer->learner().setWeights(initialWeights_);
      trainer->setEpisodesBefore(episodeOffset_);
    }
  } catch (const std::exception& e) {
    trainer.reset();
    const QString message = QString::fromStdString(e.what());
    handOver([&] {
      emit failed(message);
      emit finished(false);
    });
    return;
  }
  const int total = settings_.learner.episodes;
  std::vector<EpisodeStats> buffer;
  buffer.reserve(1024);
  std::vector<PathPoint> path;
  int pathEpisode = 0;
  bool pathFresh = false;  // path recorded since the last snapshot
  bool recordNext = true;  // record the next episode's path
  double trainedSeconds = 0.0;
  Clock::time_point segmentStart = Clock::now();
  Clock::time_point lastEmit = segmentStart;
  Clock::time_point lastOverlay = segmentStart;

  auto elapsedTraining = [&](Clock::time_point now) {
    return trainedSeconds + secondsBetween(segmentStart, now);
  };
  auto emitSnapshot = [&](Clock::time_point now, bool force) {
    if (!force && control_->inFlight.load() >= 2) return false;
    TrainingSnapshot s;
    s.newEpisodes = std::move(buffer);
    for (EpisodeStats& e : s.newEpisodes) e.episode += episodeOffset_;
    buffer = {};
    buffer.reserve(1024);
    if (pathFresh) {
      s.latestPath = path;
      s.latestPathEpisode = pathEpisode;
    }
    s.episodesDone = trainer->episodesDone();
    s.episodesTotal = total;
    s.totalSteps = trainer->totalSteps();
    s.trainingSeconds = elapsedTraining(now);
    if (s.trainingSeconds > 0.0) {
      s.stepsPerSecond = s.totalSteps / s.trainingSeconds;
      s.episodesPerSecond = s.episodesDone / s.trainingSeconds;
    }
    control_->inFlight.fetch_add(1);
    handOver([&] { emit snapshot(s); });
    lastEmit = now;
    pathFresh = false;
    return true;
  };

  TrainingControl& control = *control_;
  while (trainer->episodesDone() < total) {
    if (control.stop.load(std::memory_order_relaxed)) break;
    if (control.paused.load(std::memory_order_relaxed)) {
      const Clock::time_point now = Clock::now();
      emitSnapshot(now, true);
      trainedSeconds = elapsedTraining(now);
      const int episodesDone = trainer->episodesDone();
      handOver([&] { emit paused(episodesDone); });
      emitOverlay(*trainer);  // what the policy is now, while it waits
      while (control.paused.load() && !control.stop.load()) {
        savePolicyIfAsked();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      segmentStart = Clock::now();
      continue;
    }
    if (control.saveWanted.load(std::memory_order_relaxed)) savePolicyIfAsked();
    const bool watch = control.watchRate.load(std::memory_order_relaxed) > 0;
    const bool record = watch || (recordNext && pathsWanted_.load(std::memory_order_relaxed));
    const Clock::time_point episodeStart = watch ? Clock::now() : Clock::time_point();
    const EpisodeStats stats = trainer->runEpisode(record ? &path : nullptr);
    if (record) {
      pathEpisode = stats.episode;
      pathFresh = true;
      recordNext = false;
    }
    buffer.push_back(stats);
    const Clock::time_point now = Clock::now();
    if (watch) {  // every episode alone with its path, then the rest of its 1/rate
      emitSnapshot(now, true);
      waitForPace(episodeStart);
    } else if (secondsBetween(lastEmit, now) * 1000.0 >=
               intervalMs_.load(std::memory_order_relaxed)) {
      if (!pathFresh && pathsWanted_.load(std::memory_order_relaxed)) {
        recordNext = true;  // send the freshest path: record one more episode, then emit
      } else {
        emitSnapshot(now, false);
      }
    }
    if (control.overlaysWanted.load(std::memory_order_relaxed) &&
        secondsBetween(lastOverlay, now) * 1000.0 >= overlayIntervalMs_.load()) {
      emitOverlay(*trainer);
      lastOverlay = Clock::now();
    }
  }
  const bool completed = trainer->episodesDone() >= total;
  emitSnapshot(Clock::now(), true);
  if (!control.abandon.load()) {
    emitOverlay(*trainer);
    const RolloutResult greedy = trainer->greedyRollout();
    handOver([&] { emit greedyPath(greedy); });
  }
  savePolicyIfAsked();
  std::shared_ptr<const Trainer> released(std::move(trainer_));
  handOver([&] {
    emit trainerReleased(released);
    emit finished(completed);
  });
}

}  // namespace oceanrl::ui
