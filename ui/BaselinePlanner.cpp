// SPDX-License-Identifier: GPL-3.0-or-later
#include "BaselinePlanner.h"

#include <QThread>
#include <exception>

#include "HandOver.h"
#include "WorkerThread.h"
#include "sim/Environment.h"

namespace oceanrl::ui {

bool samePlan(const RunSettings& a, const RunSettings& b) {
  return a.mission.start.lon == b.mission.start.lon && a.mission.start.lat == b.mission.start.lat &&
         a.mission.goal.lon == b.mission.goal.lon && a.mission.goal.lat == b.mission.goal.lat &&
         a.mission.goalRadiusMetres == b.mission.goalRadiusMetres &&
         a.mission.goalRadiusFraction == b.mission.goalRadiusFraction &&
         a.vehicle.vmax == b.vehicle.vmax && a.vehicle.dt == b.vehicle.dt &&
         a.data.timeIndex == b.data.timeIndex && a.data.timeVarying == b.data.timeVarying &&
         a.data.pastLastTime == b.data.pastLastTime && a.data.surface == b.data.surface &&
         a.data.depthMetres == b.data.depthMetres && a.data.path == b.data.path &&
         a.environment.coast == b.environment.coast &&
         a.environment.clearanceMetres == b.environment.clearanceMetres &&
         a.environment.noGo == b.environment.noGo &&
         a.environment.bathymetry == b.environment.bathymetry &&
         a.environment.bottomClearanceMetres == b.environment.bottomClearanceMetres;
}

std::optional<double> optimalityGapOf(const std::optional<RolloutResult>& greedy, int greedyHour,
                                      const std::optional<OptimalBaseline>& plan) {
  if (!greedy || !greedy->reachedGoal || !plan || plan->steps <= 0 ||
      plan->settings.data.timeIndex != greedyHour)
    return std::nullopt;
  return static_cast<double>(greedy->steps) / plan->steps;
}

QString resultSummary(const std::optional<RolloutResult>& greedy, int greedyHour,
                      const std::optional<OptimalBaseline>& plan, bool planPending,
                      bool connected) {
  QStringList lines;
  const int planHour = plan ? plan->settings.data.timeIndex : greedyHour;
  const QString hour =
      planHour != greedyHour ? QObject::tr(" (hour %1)").arg(greedyHour) : QString();
  if (greedy) {
    lines << (greedy->reachedGoal
                  ? QObject::tr("Greedy policy%1 reaches the goal in %2 steps (%3 h of travel).")
                        .arg(hour)
                        .arg(greedy->steps)
                        .arg(greedy->travelTime / 3600.0, 0, 'f', 1)
              : greedy->stuck != StuckReason::None && !greedy->path.empty()
                  ? QObject::tr("Greedy policy%1 is stuck after %2 steps at %3, %4: %5.")
                        .arg(hour)
                        .arg(greedy->steps)
                        .arg(greedy->path.back().position.lon, 0, 'f', 4)
                        .arg(greedy->path.back().position.lat, 0, 'f', 4)
                        .arg(QString::fromStdString(
                            describe(greedy->stuck, plan ? plan->settings.environment.maxSteps
                                                         : EnvironmentSettings{}.maxSteps)))
                  : QObject::tr("Greedy policy%1 does not reach the goal within %2 steps.")
                        .arg(hour)
                        .arg(greedy->steps));
  }
  if (!connected)
    lines << QObject::tr("No time-optimal path: start and goal are not connected through water.");
  else if (plan && !plan->error.isEmpty())
    lines << QObject::tr("No time-optimal path: %1").arg(plan->error);
  else if (plan && !plan->reachable)
    lines << QObject::tr("No time-optimal path: the goal cannot be reached at full speed.");
  else if (plan)
    lines << QObject::tr("Time-optimal path%1: %2 steps (%3 h).")
                 .arg(hour.isEmpty() ? hour : QObject::tr(" (hour %1)").arg(planHour))
                 .arg(plan->steps)
                 .arg(plan->travelTime / 3600.0, 0, 'f', 1);
  else if (planPending)
    lines << QObject::tr("Planning the time-optimal path…");
  if (greedy && plan && plan->steps > 0) {
    if (const auto gap = optimalityGapOf(greedy, greedyHour, plan))
      lines << QObject::tr("Optimality gap: %1 (greedy %2 / optimal %3 steps).")
                   .arg(*gap, 0, 'f', 3)
                   .arg(greedy->steps)
                   .arg(plan->steps);
    else if (planHour != greedyHour)
      lines << QObject::tr(
                   "Optimality gap: n/a (the greedy path is of hour %1, the time-optimal "
                   "path of hour %2: train in this hour to compare).")
                   .arg(greedyHour)
                   .arg(planHour);
    else
      lines << QObject::tr("Optimality gap: n/a (the greedy path does not reach the goal).");
  }
  return lines.join('\n');
}

PlannerWorker::PlannerWorker(int request, std::shared_ptr<const FlowField> field,
                             const RunSettings& settings)
    : request_(request), field_(std::move(field)), settings_(settings) {
  orderHandOvers();
}

void PlannerWorker::run() {
  OptimalBaseline out;
  out.request = request_;
  out.settings = settings_;
  try {
    // Drawn even when the mission cannot be planned (a start on land, say); an obstacle
    // setting that cannot be read leaves nothing to draw and is the error below.
    out.obstacles = obstacleOutlinesOf(ObstacleMap::forMission(field_, settings_.environment));
  } catch (const std::exception&) {
  }
  try {
    const Environment environment = planningEnvironment(field_, settings_);
    const OptimalPath best = planTimeOptimal(environment, PlannerOptions{});
    out.reachable = best.reachable;
    if (best.reachable) {
      out.travelTime = best.travelTime;
      out.steps = optimalSteps(best.travelTime, settings_.vehicle.dt);
      out.path = best.path;
    }
  } catch (const std::exception& e) {
    out.error = QString::fromStdString(e.what());
  }
  handOver([&] {
    emit planned(out);
    emit finished();
  });
}

BaselinePlanner::BaselinePlanner(QObject* parent) : QObject(parent) {
  static const int registered = qRegisterMetaType<OptimalBaseline>();
  (void)registered;
}

BaselinePlanner::~BaselinePlanner() {
  pending_.reset();
  if (thread_) thread_->wait();  // the worker quits its thread when its plan is done
  settleHandOvers();
}

int BaselinePlanner::request(std::shared_ptr<const FlowField> field, const RunSettings& settings) {
  const int number = ++lastRequest_;
  lastSettings_ = settings;
  forceNext_ = false;
  latest_.reset();
  Job job{number, std::move(field), settings};
  if (thread_)
    pending_ = std::move(job);  // planned when the running plan is done
  else
    launch(std::move(job));
  return number;
}

void BaselinePlanner::requestIfChanged(std::shared_ptr<const FlowField> field,
                                       const RunSettings& settings) {
  // The plan shown, or the one on its way, answers it already.
  if (!forceNext_ && lastRequest_ > 0 && samePlan(lastSettings_, settings)) return;
  request(std::move(field), settings);
}

void BaselinePlanner::launch(Job job) {
  auto* worker = new PlannerWorker(job.request, std::move(job.field), job.settings);
  QThread* thread = moveToWorkerThread(worker, this, "BaselinePlanner");
  connect(worker, &PlannerWorker::planned, this, [this](const OptimalBaseline& result) {
    if (result.request != lastRequest_) return;  // a newer request is on its way
    latest_ = result;
    emit planned(result);
  });
  connect(worker, &PlannerWorker::finished, this, &BaselinePlanner::onFinished);
  thread_ = thread;
  thread->start();
}

void BaselinePlanner::onFinished() {
  if (thread_) thread_->wait();
  thread_.clear();
  if (pending_) {
    Job next = std::move(*pending_);
    pending_.reset();
    launch(std::move(next));
  }
}

}  // namespace oceanrl::ui
