// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMetaType>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QThread>
#include <memory>
#include <optional>
#include <vector>

#include "map/ObstacleOutlines.h"
#include "ocean/FlowField.h"
#include "plan/OptimalPlanner.h"
#include "rl/Trainer.h"
#include "sim/Settings.h"

namespace oceanrl::ui {

// The time-optimal baseline of one mission (core/plan/OptimalPlanner.h): the fastest path
// at vmax for the start, goal, vehicle and current rule of `settings`, and the decision
// steps it takes. Plain values, safe to hand across threads.
struct OptimalBaseline {
  int request = 0;       // BaselinePlanner::request() number it answers
  RunSettings settings;  // what it was planned for (mission, vehicle, data)
  bool reachable = false;
  double travelTime = 0.0;  // seconds, when reachable
  int steps = -1;           // optimalSteps(travelTime, dt); -1 when not reachable
  std::vector<PlanPoint> path;
  QString error;  // the mission could not be planned (bad mission, ...)
  // The obstacle set it was planned in, for the map (nullptr when it cannot be built).
  std::shared_ptr<const ObstacleOutlines> obstacles;
};

// Whether a plan for `a` also answers `b` (same mission, vehicle, hour, current rule and
// obstacle settings).
bool samePlan(const RunSettings& a, const RunSettings& b);

// Greedy steps / optimal steps when the greedy path (rolled out in model hour `greedyHour`)
// reaches the goal and the plan is of the same hour; nullopt otherwise ("n/a").
std::optional<double> optimalityGapOf(const std::optional<RolloutResult>& greedy, int greedyHour,
                                      const std::optional<OptimalBaseline>& plan);
// The result lines of the panel: greedy path, time-optimal path (or why there is none;
// `connected` = start and goal connected through water) and the gap, never of two hours.
QString resultSummary(const std::optional<RolloutResult>& greedy, int greedyHour,
                      const std::optional<OptimalBaseline>& plan, bool planPending, bool connected);

// One plan on its own thread: run() plans and sends planned(), then finished().
class PlannerWorker : public QObject {
  Q_OBJECT

 public:
  PlannerWorker(int request, std::shared_ptr<const FlowField> field, const RunSettings& settings);

 public slots:
  void run();

 signals:
  void planned(const oceanrl::ui::OptimalBaseline& result);
  void finished();

 private:
  int request_;
  std::shared_ptr<const FlowField> field_;
  RunSettings settings_;
};

// Plans time-optimal paths off the GUI thread, one at a time, always for the most recent
// request: while a plan runs, newer requests replace each other and only the last one is
// planned next, so a burst of mission edits costs at most two plans.
//
// Threading: the app's one pattern. Each plan is a parentless PlannerWorker moved to a
// QThread owned by this object (started -> run, the worker's finished -> quit, the thread's
// finished -> deleteLater of both); the result comes back by queued signal as a value.
// The FlowField is shared read-only. The destructor waits for a plan in progress (~0.2 s at
// most on the bundled field).
class BaselinePlanner : public QObject {
  Q_OBJECT

 public:
  explicit BaselinePlanner(QObject* parent = nullptr);
  ~BaselinePlanner() override;

  // Plans `settings` (mission, vehicle, data.timeIndex / timeVarying) on `field`; returns
  // the request number the planned() result will carry.
  int request(std::shared_ptr<const FlowField> field, const RunSettings& settings);
  // As request(), unless the plan shown (or on its way) already answers `settings`.
  void requestIfChanged(std::shared_ptr<const FlowField> field, const RunSettings& settings);
  int lastRequest() const { return lastRequest_; }
  // Result of the newest request, once it has arrived (empty while it is planned).
  const std::optional<OptimalBaseline>& latest() const { return latest_; }
  bool pending() const { return lastRequest_ > 0 && !latest_; }
  // Forgets the plan shown (another field).
  void clear() {
    latest_.reset();
    ++lastRequest_;  // a plan still on its way is for the old field
    forceNext_ = true;
  }
  bool busy() const { return thread_ != nullptr || pending_.has_value(); }

 signals:
  void planned(const oceanrl::ui::OptimalBaseline& result);

 private:
  struct Job {
    int request = 0;
    std::shared_ptr<const FlowField> field;
    RunSettings settings;
  };
  void launch(Job job);
  void onFinished();

  QPointer<QThread> thread_;
  std::optional<Job> pending_;
  int lastRequest_ = 0;
  RunSettings lastSettings_;  // of the newest request
  bool forceNext_ = false;
  std::optional<OptimalBaseline> latest_;
};

}  // namespace oceanrl::ui

Q_DECLARE_METATYPE(oceanrl::ui::OptimalBaseline)
