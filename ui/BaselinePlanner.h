// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMetaType>
#include <QObject>
#include <QString>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "ocean/FlowField.h"
#include "plan/OptimalPlanner.h"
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
};

// Plans time-optimal paths off the GUI thread, one at a time, always for the most recent
// request: while a plan runs, newer requests replace each other and only the last one is
// planned next, so a burst of mission edits costs at most two plans.
//
// Threading contract: construct, call request() and destroy on the GUI thread. Planning
// runs on one std::thread owned by this object; results come back as the planned() signal
// on the GUI thread (posted with a queued invocation). The FlowField is shared read-only.
// The destructor waits for a plan in progress (~0.2 s at most on the bundled field).
class BaselinePlanner : public QObject {
  Q_OBJECT

 public:
  explicit BaselinePlanner(QObject* parent = nullptr);
  ~BaselinePlanner() override;

  // Plans `settings` (mission, vehicle, data.timeIndex / timeVarying) on `field`; returns
  // the request number the planned() result will carry.
  int request(std::shared_ptr<const FlowField> field, const RunSettings& settings);
  int lastRequest() const { return lastRequest_; }
  // Result of the newest request, once it has arrived.
  const std::optional<OptimalBaseline>& latest() const { return latest_; }
  bool busy() const;

 signals:
  void planned(const oceanrl::ui::OptimalBaseline& result);

 private:
  struct Job {
    int request = 0;
    std::shared_ptr<const FlowField> field;
    RunSettings settings;
  };
  void loop();
  static OptimalBaseline plan(const Job& job);

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Job> pending_;
  bool working_ = false;
  bool quit_ = false;
  int lastRequest_ = 0;
  std::optional<OptimalBaseline> latest_;
  std::thread thread_;
};

}  // namespace oceanrl::ui

Q_DECLARE_METATYPE(oceanrl::ui::OptimalBaseline)
