// SPDX-License-Identifier: GPL-3.0-or-later
#include "TrainingController.h"

#include <QCoreApplication>
#include <QThread>
#include <algorithm>
#include <exception>

#include "HandOver.h"
#include "WorkerThread.h"
#include "io/PolicyFile.h"

namespace oceanrl::ui {

TrainingController::TrainingController(QObject* parent) : QObject(parent) {}

TrainingController::~TrainingController() {
  blockSignals(true);  // the receivers may be half destroyed already
  shutdown();
  settleHandOvers();
}

void TrainingController::setState(State s) {
  if (state_ == s) return;
  state_ = s;
  emit stateChanged(s);
}

bool TrainingController::start(TrainingRequest request) {
  if (isRunning() || !request.field) return false;
  request_ = std::move(request);
  clearResults();
  auto* worker = new TrainingWorker(request_.field, request_.settings, request_.initialWeights);
  worker->setEpisodeOffset(request_.episodeOffset);
  worker->setOverlaysWanted(overlaysWanted_);
  worker->setWatchRate(watchRate_);
  control_ = worker->control();
  QThread* thread = moveToWorkerThread(worker, this, "TrainingWorker");
  connect(worker, &TrainingWorker::snapshot, this, [this](const TrainingSnapshot& s) {
    ++snapshots_;
    history_.insert(history_.end(), s.newEpisodes.begin(), s.newEpisodes.end());
    if (control_) control_->inFlight.fetch_sub(1);
    emit snapshot(s);
  });
  connect(worker, &TrainingWorker::overlay, this, &TrainingController::overlay);
  connect(worker, &TrainingWorker::greedyPath, this, [this](const RolloutResult& r) {
    setGreedy(r, request_.settings.data);
    emit greedyReady();
  });
  connect(worker, &TrainingWorker::failed, this, &TrainingController::failed);
  connect(worker, &TrainingWorker::paused, this, &TrainingController::paused);
  connect(worker, &TrainingWorker::policySaved, this, &TrainingController::policySaved);
  connect(worker, &TrainingWorker::trainerReleased, this,
          [this](std::shared_ptr<const Trainer> t) { trainer_ = std::move(t); });
  connect(worker, &TrainingWorker::finished, this, &TrainingController::onFinished);
  thread_ = thread;
  setState(State::Running);
  thread->start();
  return true;
}

void TrainingController::onFinished(bool completed) {
  if (thread_) thread_->wait();  // quit already: the worker's run() has returned
  thread_.clear();
  control_.reset();
  setState(State::Idle);
  emit finished(completed);
}

void TrainingController::pause() {
  if (state_ != State::Running) return;
  control_->paused.store(true);
  setState(State::Paused);
}

void TrainingController::resume() {
  if (state_ != State::Paused) return;
  control_->paused.store(false);
  setState(State::Running);
}

void TrainingController::stop() {
  if (!control_ || state_ == State::Stopping) return;
  control_->stop.store(true);
  control_->paused.store(false);
  setState(State::Stopping);
}

void TrainingController::shutdown() {
  if (!thread_) return;
  if (control_) control_->abandon.store(true);  // no greedy rollout for a run left behind
  stop();
  thread_->quit();
  thread_->wait();
  // The run's last signals are still queued: take them now, in order, so the history,
  // the greedy rollout and the Trainer are complete and finished() is sent.
  QCoreApplication::sendPostedEvents(this);
  if (state_ != State::Idle) onFinished(false);
}

void TrainingController::setOverlaysWanted(bool on) {
  overlaysWanted_ = on;
  if (control_) control_->overlaysWanted.store(on);
}

void TrainingController::setWatchRate(int episodesPerSecond) {
  watchRate_ = std::clamp(episodesPerSecond, 0, TrainingWorker::kMaxWatchRate);
  if (control_) control_->watchRate.store(watchRate_);
}

void TrainingController::clearResults() {
  if (isRunning()) return;
  history_.clear();
  greedy_.reset();
}

TrainingRequest TrainingController::trainMoreRequest() const {
  TrainingRequest r;
  if (!trainer_) return r;
  r.field = request_.field;
  r.settings = trainer_->settings();
  r.initialWeights = trainer_->learner().weights();
  r.episodeOffset = request_.episodeOffset + trainer_->episodesDone();
  return r;
}

bool TrainingController::savePolicy(const QString& path, QString* error) {
  if (control_) {
    control_->requestPolicySave(path);  // written on the worker thread, between episodes
    return true;
  }
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (!trainer_) return fail(tr("There is no learned policy to save yet: train first"));
  try {
    const int episodes = request_.episodeOffset + trainer_->episodesDone();
    writePolicyFile(path.toStdString(), *trainer_,
                    "oceanrl app: " + std::to_string(episodes) + " episodes trained on " +
                        trainer_->environment().field().origin().path);
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  return true;
}

}  // namespace oceanrl::ui
