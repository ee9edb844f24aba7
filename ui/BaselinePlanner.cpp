// SPDX-License-Identifier: GPL-3.0-or-later
#include "BaselinePlanner.h"

#include <exception>

#include "sim/Environment.h"

namespace oceanrl::ui {

BaselinePlanner::BaselinePlanner(QObject* parent) : QObject(parent) {
  static const int registered = qRegisterMetaType<OptimalBaseline>();
  (void)registered;
  thread_ = std::thread([this] { loop(); });
}

BaselinePlanner::~BaselinePlanner() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
    pending_.reset();
  }
  wake_.notify_all();
  thread_.join();
}

int BaselinePlanner::request(std::shared_ptr<const FlowField> field, const RunSettings& settings) {
  const int number = ++lastRequest_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = Job{number, std::move(field), settings};
  }
  wake_.notify_one();
  return number;
}

bool BaselinePlanner::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return working_ || pending_.has_value();
}

OptimalBaseline BaselinePlanner::plan(const Job& job) {
  OptimalBaseline out;
  out.request = job.request;
  out.settings = job.settings;
  try {
    const Environment environment(job.field, job.settings);
    const OptimalPath best = planTimeOptimal(environment, PlannerOptions{});
    out.reachable = best.reachable;
    if (best.reachable) {
      out.travelTime = best.travelTime;
      out.steps = optimalSteps(best.travelTime, job.settings.vehicle.dt);
      out.path = best.path;
    }
  } catch (const std::exception& e) {
    out.error = QString::fromStdString(e.what());
  }
  return out;
}

void BaselinePlanner::loop() {
  while (true) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return quit_ || pending_.has_value(); });
      if (quit_) return;
      job = std::move(*pending_);
      pending_.reset();
      working_ = true;
    }
    OptimalBaseline result = plan(job);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      working_ = false;
      if (quit_) return;
    }
    // Runs on the GUI thread; dropped by Qt if this object is gone by then.
    QMetaObject::invokeMethod(
        this,
        [this, result = std::move(result)] {
          if (result.request != lastRequest_) return;  // a newer request is on its way
          latest_ = result;
          emit planned(result);
        },
        Qt::QueuedConnection);
  }
}

}  // namespace oceanrl::ui
