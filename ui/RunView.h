// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>
#include <functional>

#include "BaselinePlanner.h"
#include "TrainingController.h"
#include "map/FlowItems.h"

class QAction;
class QMenu;
class QWidget;

namespace oceanrl::ui {

class AgentMarker;
class DataToolBar;
class FieldSession;
class MapView;
class TrainingPanel;
class TrainingPlots;

// Shows the TrainingController's run on the views: the panel's run controls and progress
// (no "time left" unless running), the learning curves, and the map's episode ends, latest
// path, overlays and greedy path; the BaselinePlanner's time-optimal path on the map and the
// steps plot; the result lines of the panel; the map's layer toggles (View menu) and the
// exports of the views (File > Export …). In the Watch pace the vehicle (AgentMarker) drives
// each episode's path as it arrives, the path drawn behind it; Replay drives the greedy path
// again, and in a time-varying run the map and the toolbar show the hour of the vehicle's
// clock meanwhile (the session's hour, and with it every result's hour, stays).
// Threading: GUI thread only.
class RunView : public QObject {
  Q_OBJECT

 public:
  RunView(TrainingController* training, BaselinePlanner* planner, TrainingPanel* panel,
          TrainingPlots* plots, MapView* map, QObject* parent = nullptr);

  struct Layers {
    QAction* currents = nullptr;
    QAction* arrows = nullptr;  // View > Flow: how the current is drawn (one of three)
    QAction* streamlines = nullptr;
    QAction* particles = nullptr;
    QAction* policy = nullptr;  // greedy-action arrows (the run samples overlays for them)
    QAction* value = nullptr;
    QAction* optimal = nullptr;
    QAction* shoreline = nullptr;  // GSHHG's, where installed
    QAction* obstacles = nullptr;  // the obstacle set beyond the model's land
  };
  // The map's layer toggles, added to `menu`.
  const Layers& addLayerActions(QMenu* menu);
  // View > Flow's choice, as the user's click makes it (a restored setting).
  void chooseFlow(FlowStyle style);
  const Layers& layers() const { return layers_; }

  // After a plan was asked for: no optimal path shown while it is planned.
  void showPlanRequested();
  // The panel's result lines (resultSummary) for a mission with start and goal `connected`.
  QString showResults(bool connected);
  // "Training finished: N episodes; optimality gap G" for the status bar.
  QString finishedText(bool completed) const;

  // Before a run: the episodes expected, progress at 0, mission markers locked.
  void prepare(const TrainingRequest& request);
  // Forgets the run's results in the views.
  void clear();

  // The toolbar's pace, play and Replay controls, and the session whose hours they show.
  void attachDataBar(DataToolBar* bar, const FieldSession* session);
  // Drives the greedy path shown again, `msPerStep` per decision step (the hour follows the
  // vehicle's clock in a time-varying run); false when there is none.
  bool replayGreedy(int msPerStep = 60);
  bool replaying() const { return replaying_; }
  AgentMarker* agent() const { return agent_; }

  // The File menu's exports (map, steps plot, return plot as PNG/SVG/PDF; the curve as CSV).
  // `bestSteps` gives the optimal step count for the CSV's gap column (-1: unknown).
  void addExportActions(QMenu* menu, QWidget* dialogParent, std::function<int()> bestSteps);
  bool exportMap(const QString& path, QString* error) const;
  bool exportStepsPlot(const QString& path, QString* error) const;
  bool exportReturnPlot(const QString& path, QString* error) const;
  bool exportLearningCurve(const QString& path, QString* error, int bestSteps) const;

 signals:
  void changed();      // something to redraw
  void greedyShown();  // the run's greedy path is on the map
  void planShown();    // a time-optimal plan is on the map
  void message(const QString& text, bool error);

 private:
  TrainingController* training_;
  BaselinePlanner* planner_;
  TrainingPanel* panel_;
  TrainingPlots* plots_;
  MapView* map_;
  Layers layers_;
  void showWatchedPath(const TrainingSnapshot& s);
  void endReplay();
  AgentMarker* agent_;
  DataToolBar* bar_ = nullptr;
  const FieldSession* session_ = nullptr;
  bool replaying_ = false;
};

}  // namespace oceanrl::ui
