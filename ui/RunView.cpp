// SPDX-License-Identifier: GPL-3.0-or-later
#include "RunView.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QPushButton>
#include <tuple>

#include "MapView.h"
#include "PlotExport.h"
#include "TrainingPanel.h"
#include "TrainingPlots.h"

namespace oceanrl::ui {

RunView::RunView(TrainingController* training, TrainingPanel* panel, TrainingPlots* plots,
                 MapView* map, QObject* parent)
    : QObject(parent), training_(training), panel_(panel), plots_(plots), map_(map) {
  using State = TrainingController::State;
  connect(training_, &TrainingController::stateChanged, this, [this](State s) {
    panel_->setRunState(s == State::Idle     ? TrainingPanel::RunState::Idle
                        : s == State::Paused ? TrainingPanel::RunState::Paused
                                             : TrainingPanel::RunState::Running);
    if (s == State::Stopping)
      for (QPushButton* b : {panel_->stopButton(), panel_->pauseButton(), panel_->resumeButton()})
        b->setEnabled(false);
    map_->setMarkersEditable(s == State::Idle);
  });
  connect(training_, &TrainingController::snapshot, this, [this](const TrainingSnapshot& s) {
    plots_->append(s.newEpisodes);
    map_->addEndPoints(s.newEpisodes);
    if (!s.latestPath.empty()) map_->setCurrentPath(s.latestPath);
    const State state = training_->state();  // "time left" only while the run is running
    if (state != State::Stopping)
      panel_->setProgress(s.episodesDone, s.episodesTotal, s.episodesPerSecond, s.stepsPerSecond);
    if (state == State::Paused) panel_->setRunState(TrainingPanel::RunState::Paused);
    emit changed();
  });
  connect(training_, &TrainingController::overlay, this, [this](const PolicyOverlay& o) {
    map_->setPolicyOverlay(o);
    emit changed();
  });
  connect(training_, &TrainingController::greedyReady, this, [this] {
    map_->setGreedyPath(training_->greedy()->path);
    emit greedyShown();
    emit changed();
  });
  connect(training_, &TrainingController::failed, this,
          [this](const QString& m) { emit message(tr("Training failed: %1").arg(m), true); });
  connect(training_, &TrainingController::paused, this,
          [this](int done) { emit message(tr("Paused after %1 episodes").arg(done), false); });
  connect(training_, &TrainingController::policySaved, this,
          [this](const QString& path, const QString& error) {
            emit message(error.isEmpty() ? tr("Saved the policy to %1").arg(path) : error,
                         !error.isEmpty());
          });
}

void RunView::prepare(const TrainingRequest& request) {
  const int episodes = request.settings.learner.episodes;
  plots_->setExpectedEpisodes(request.episodeOffset + episodes);
  panel_->setProgress(0, episodes, 0, 0);
  map_->setMarkersEditable(false);
}

void RunView::clear() {
  plots_->clear();
  map_->clearTrainingResults();
  panel_->setProgress(0, panel_->settings().learner.episodes, 0, 0);
  map_->replot();
}

void RunView::addExportActions(QMenu* menu, QWidget* parent, std::function<int()> bestSteps) {
  using Export = bool (RunView::*)(const QString&, QString*) const;
  for (const auto& [text, fn, name] :
       {std::tuple{tr("Export &map…"), Export(&RunView::exportMap), "map"},
        std::tuple{tr("Export &steps plot…"), Export(&RunView::exportStepsPlot), "steps"},
        std::tuple{tr("Export &return plot…"), Export(&RunView::exportReturnPlot), "return"}}) {
    menu->addAction(text, this, [this, parent, title = text, f = fn, base = QString(name)] {
      QString selected;
      const QString p = QFileDialog::getSaveFileName(
          parent, title, base + ".png",
          tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)"), &selected);
      if (p.isEmpty()) return;
      QString target = p, error;
      if (QFileInfo(target).suffix().isEmpty())
        target += selected.contains("svg") ? ".svg" : selected.contains("pdf") ? ".pdf" : ".png";
      const bool ok = (this->*f)(target, &error);
      emit message(ok ? tr("Saved %1").arg(target) : tr("Export failed: %1").arg(error), !ok);
    });
  }
  menu->addAction(tr("Export learning curve (&CSV)…"), this, [this, parent, bestSteps] {
    const QString p = QFileDialog::getSaveFileName(parent, tr("Export learning curve"),
                                                   "episodes.csv", tr("CSV (*.csv)"));
    QString error;
    if (!p.isEmpty() && !exportLearningCurve(p, &error, bestSteps()))
      emit message(tr("Export failed: %1").arg(error), true);
  });
}

bool RunView::exportMap(const QString& path, QString* error) const {
  return savePlot(map_, path, error, 0, 0, 2.0);
}

bool RunView::exportStepsPlot(const QString& path, QString* error) const {
  return savePlot(plots_->stepsPlot(), path, error, 0, 0, 2.0);
}

bool RunView::exportReturnPlot(const QString& path, QString* error) const {
  return savePlot(plots_->returnPlot(), path, error, 0, 0, 2.0);
}

bool RunView::exportLearningCurve(const QString& path, QString* error, int bestSteps) const {
  return writeLearningCurveCsv(training_->history(), path, error, bestSteps);
}

}  // namespace oceanrl::ui
