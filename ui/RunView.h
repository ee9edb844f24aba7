// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>

#include "TrainingController.h"

class QMenu;
class QWidget;

namespace oceanrl::ui {

class MapView;
class TrainingPanel;
class TrainingPlots;

// Shows the TrainingController's run on the views: the panel's run controls and progress
// (no "time left" unless running), the learning curves, and the map's episode ends, latest
// path, overlays and greedy path; and exports those views (File > Export …).
// Threading: GUI thread only.
class RunView : public QObject {
  Q_OBJECT

 public:
  RunView(TrainingController* training, TrainingPanel* panel, TrainingPlots* plots, MapView* map,
          QObject* parent = nullptr);

  // Before a run: the episodes expected, progress at 0, mission markers locked.
  void prepare(const TrainingRequest& request);
  // Forgets the run's results in the views.
  void clear();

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
  void message(const QString& text, bool error);

 private:
  TrainingController* training_;
  TrainingPanel* panel_;
  TrainingPlots* plots_;
  MapView* map_;
};

}  // namespace oceanrl::ui
