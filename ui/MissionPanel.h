// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>
#include <vector>

#include "io/MissionExport.h"

class QBoxLayout;
class QLabel;
class QTableWidget;

namespace oceanrl::ui {

// The mission dock: start and goal, their distance and initial compass bearing in the
// field's local plane (missionLeg), the time-optimal travel time and steps once planned, and
// for the greedy path an ETA table, one row per waypoint of waypoints.csv (#, lon, lat,
// distance along the path, elapsed h:mm, ETA as a UTC clock time from the model time of
// the start). Pure view: MissionActions decides what it shows.
//
// Threading: GUI thread only.
class MissionPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MissionPanel(QWidget* parent = nullptr);

  // Start, goal, distance and bearing; without a field only the points.
  void showMission(const MissionSettings& mission, const MissionLeg* leg);
  // The time-optimal line: its text ("13:42 h = 165 steps of 300 s", "planning…", ...).
  void showOptimal(const QString& text);
  // The greedy path's summary line and its waypoints; startUnixSeconds is the model time
  // of the start.
  void showGreedy(const QString& summary, const std::vector<Waypoint>& waypoints,
                  double startUnixSeconds);
  // No greedy path for this mission: the table is emptied and `why` shown instead.
  void clearGreedy(const QString& why);

  QLabel* readout() const { return readout_; }
  QLabel* greedyLabel() const { return greedy_; }
  QTableWidget* etaTable() const { return table_; }

  // Elapsed seconds as h:mm (rounded to the minute), e.g. "13:45".
  static QString hoursMinutes(double seconds);
  // A Unix time as a UTC clock time, "2022-01-01 05:25".
  static QString utcClock(double unixSeconds);

 protected:
  void resizeEvent(QResizeEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  void sizeColumns();

  QBoxLayout* layout_;
  QLabel* readout_;
  QLabel* optimal_;
  QLabel* greedy_;
  QTableWidget* table_;
};

}  // namespace oceanrl::ui
