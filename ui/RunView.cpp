// SPDX-License-Identifier: GPL-3.0-or-later
#include "RunView.h"

#include <QActionGroup>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QPushButton>
#include <tuple>

#include "DataToolBar.h"
#include "FieldSession.h"
#include "MapView.h"
#include "PlotExport.h"
#include "TrainingPanel.h"
#include "TrainingPlots.h"
#include "map/AgentMarker.h"

namespace oceanrl::ui {

RunView::RunView(TrainingController* training, BaselinePlanner* planner, TrainingPanel* panel,
                 TrainingPlots* plots, MapView* map, QObject* parent)
    : QObject(parent),
      training_(training),
      planner_(planner),
      panel_(panel),
      plots_(plots),
      map_(map),
      agent_(new AgentMarker(map)) {
  connect(planner_, &BaselinePlanner::planned, this, [this](const OptimalBaseline& b) {
    map_->setOptimalPath(b.path);
    plots_->setOptimalSteps(b.steps);
    emit planShown();
    emit changed();
  });
  using State = TrainingController::State;
  connect(training_, &TrainingController::stateChanged, this, [this](State s) {
    panel_->setRunState(s == State::Idle     ? TrainingPanel::RunState::Idle
                        : s == State::Paused ? TrainingPanel::RunState::Paused
                                             : TrainingPanel::RunState::Running);
    if (s == State::Stopping)
      for (QPushButton* b : {panel_->stopButton(), panel_->pauseButton(), panel_->resumeButton()})
        b->setEnabled(false);
    map_->setMarkersEditable(s == State::Idle);
    if (bar_) bar_->replayButton()->setEnabled(s == State::Idle && training_->greedy());
    if (replaying_) return;
    if (s == State::Paused) agent_->pause();  // Pause stops the vehicle where it is
    if (s == State::Running) agent_->resume();
    if (s == State::Idle) agent_->stop();
  });
  connect(training_, &TrainingController::snapshot, this, [this](const TrainingSnapshot& s) {
    plots_->append(s.newEpisodes);
    map_->addEndPoints(s.newEpisodes);
    showWatchedPath(s);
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
  connect(training_, &TrainingController::finished, this, [this](bool completed) {
    if (!completed) plots_->endAtLastEpisode();  // not the episodes a stop left unrun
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

void RunView::showWatchedPath(const TrainingSnapshot& s) {
  if (s.latestPath.empty()) return;
  const int rate = training_->watchRate();
  using State = TrainingController::State;
  const State state = training_->state();
  if (rate <= 0 || replaying_ || state == State::Stopping || state == State::Idle) {
    if (!replaying_) agent_->stop();
    map_->setCurrentPath(s.latestPath);
    return;
  }
  // The episode is drawn behind the vehicle as it drives it, in most of the 1/rate the
  // worker waits before the next one; an episode that arrives after a pause waits at its
  // start.
  map_->setCurrentPath({s.latestPath.front()});
  agent_->play(s.latestPath, 850 / rate, s.latestPathEpisode);
  if (state == State::Paused) agent_->pause();
}

void RunView::attachDataBar(DataToolBar* bar, const FieldSession* session) {
  bar_ = bar;
  session_ = session;
  training_->setWatchRate(bar->pace());
  connect(bar, &DataToolBar::paceChosen, this, [this](int rate) {
    training_->setWatchRate(rate);
    if (rate <= 0 && !replaying_ && agent_->visible()) {  // full speed: the whole path at once
      map_->setCurrentPath(agent_->path());
      agent_->stop();
    }
  });
  connect(bar, &DataToolBar::replayRequested, this, [this] { replayGreedy(); });
  connect(bar, &DataToolBar::playingChanged, this, [this](bool on) {
    if (on && replaying_) agent_->stop();
  });
  connect(bar, &DataToolBar::timeChosen, this, [this] {
    if (replaying_) agent_->stop();
  });
  connect(agent_, &AgentMarker::moved, this, [this](int index) {
    if (replaying_) {
      if (training_->greedyTimeVarying() && session_ && index < int(agent_->path().size())) {
        const DataSettings& data = training_->greedyData();
        const int hour = session_->hourAt(data.timeIndex, agent_->path()[index].elapsed,
                                          data.pastLastTime == PastLastTime::Loop);
        if (hour != map_->timeIndex()) {
          map_->setTimeIndex(hour);
          bar_->showHour(*session_, hour);
        }
      }
    } else {
      const std::vector<PathPoint>& p = agent_->path();
      map_->setCurrentPath({p.begin(), p.begin() + std::min<size_t>(index + 1, p.size())});
    }
    emit changed();
  });
  connect(agent_, &AgentMarker::finished, this, [this] {
    if (replaying_) endReplay();
  });
}

bool RunView::replayGreedy(int msPerStep) {
  const auto& greedy = training_->greedy();
  if (!greedy || greedy->path.size() < 2 || training_->isRunning()) return false;
  if (bar_) bar_->setPlaying(false);
  agent_->stop();
  replaying_ = true;
  agent_->play(greedy->path, msPerStep * int(greedy->path.size() - 1));
  return true;
}

void RunView::endReplay() {
  replaying_ = false;
  agent_->stop();  // the marker leaves the map with the replay
  if (!session_ || !bar_) return;
  // Back to the hour the user chose (the one every result is labelled with).
  if (map_->timeIndex() != session_->timeIndex()) map_->setTimeIndex(session_->timeIndex());
  bar_->showHour(*session_, session_->timeIndex());
  emit changed();
}

void RunView::chooseFlow(FlowStyle style) {
  for (QAction* a : {layers_.arrows, layers_.streamlines, layers_.particles})
    if (a && a->data().toInt() == static_cast<int>(style)) a->setChecked(true);
  map_->setFlowStyle(style);
}

const RunView::Layers& RunView::addLayerActions(QMenu* menu) {
  auto toggle = [menu](const QString& text, bool on, const QString& tip) {
    QAction* a = menu->addAction(text);
    a->setCheckable(true);
    a->setChecked(on);
    a->setToolTip(tip);
    return a;
  };
  layers_.currents = toggle(tr("&Currents"), true,
                            tr("The current at the hour shown, drawn as View > Flow chooses: "
                               "arrows, streamlines or particles moving with it"));
  connect(layers_.currents, &QAction::toggled, map_, &MapView::setCurrentArrowsVisible);
  // How the current is drawn: one of three.
  QMenu* flow = menu->addMenu(tr("&Flow"));
  auto* styles = new QActionGroup(flow);
  styles->setExclusive(true);
  auto style = [&](const QString& text, FlowStyle s, const QString& tip) {
    QAction* a = flow->addAction(text);
    a->setCheckable(true);
    a->setChecked(s == FlowStyle::Arrows);
    a->setToolTip(tip);
    a->setData(static_cast<int>(s));
    styles->addAction(a);
    connect(a, &QAction::triggered, map_, [this, a, s] {
      if (!layers_.currents->isChecked()) layers_.currents->setChecked(true);
      map_->setFlowStyle(s);
    });
    return a;
  };
  layers_.arrows = style(tr("&Arrows"), FlowStyle::Arrows,
                         tr("An arrow on a grid: direction, and length by speed"));
  layers_.streamlines =
      style(tr("&Streamlines"), FlowStyle::Streamlines,
            tr("Lines along the current, thicker and brighter where it is faster"));
  layers_.particles = style(tr("&Particles"), FlowStyle::Particles,
                            tr("Particles carried by the current, with fading trails"));
  layers_.shoreline =
      toggle(tr("GSHHG &shoreline"), true,
             tr("The real shoreline (GSHHG, Debian's gmt-gshhg packages) over the model's land "
                "mask. With the real coast on (the default), the vehicle and the planner keep "
                "out of both, and the clearance from them: where the two differ, the model's "
                "grid is coarser than the coast"));
  connect(layers_.shoreline, &QAction::toggled, map_, &MapView::setShorelineVisible);
  map_->setShorelineVisible(true);
  layers_.obstacles =
      toggle(tr("&Obstacles"), true,
             tr("What the vehicle and the planner keep out of besides the model's land: land by "
                "the real shoreline, the clearance band (orange), water too shallow for the "
                "vehicle (blue, with a bathymetry) and the no-go areas (red)"));
  connect(layers_.obstacles, &QAction::toggled, map_, &MapView::setObstaclesVisible);
  layers_.policy =
      toggle(tr("&Greedy actions"), false, tr("Arrows of the learned policy's greedy action"));
  layers_.value = toggle(tr("&Value function"), false,
                         tr("Learned state value max over actions, as a colour map"));
  for (QAction* a : {layers_.policy, layers_.value})
    connect(a, &QAction::toggled, this, [this] {
      map_->setPolicyArrowsVisible(layers_.policy->isChecked());
      map_->setValueMapVisible(layers_.value->isChecked());
      training_->setOverlaysWanted(layers_.policy->isChecked() || layers_.value->isChecked());
    });
  layers_.optimal = toggle(tr("&Time-optimal path"), true,
                           tr("The fastest path at full speed for this mission (the baseline "
                              "of the optimality gap)"));
  connect(layers_.optimal, &QAction::toggled, map_, &MapView::setOptimalPathVisible);
  return layers_;
}

void RunView::showPlanRequested() {
  if (!planner_->pending()) return;
  map_->setOptimalPath({});
  plots_->setOptimalSteps(-1);
}

QString RunView::showResults(bool connected) {
  const QString text = resultSummary(training_->greedy(), training_->greedyTimeIndex(),
                                     planner_->latest(), planner_->pending(), connected);
  panel_->setResultText(text);
  if (bar_) bar_->replayButton()->setEnabled(training_->greedy() && !training_->isRunning());
  return text;
}

QString RunView::finishedText(bool completed) const {
  const int n = static_cast<int>(training_->history().size());
  QString text = completed ? tr("Training finished: %1 episodes").arg(n)
                           : tr("Training stopped after %1 episodes").arg(n);
  const auto& plan = planner_->latest();
  if (training_->greedy() && plan && plan->steps > 0) {
    const auto g = optimalityGapOf(training_->greedy(), training_->greedyTimeIndex(), plan);
    text += g ? tr("; optimality gap %1").arg(*g, 0, 'f', 3) : tr("; optimality gap n/a");
  }
  return text;
}

void RunView::prepare(const TrainingRequest& request) {
  const int episodes = request.settings.learner.episodes;
  plots_->setExpectedEpisodes(request.episodeOffset + episodes);
  panel_->setProgress(0, episodes, 0, 0);
  map_->setMarkersEditable(false);
}

void RunView::clear() {
  agent_->stop();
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
  const auto gap =
      optimalityGapOf(training_->greedy(), training_->greedyTimeIndex(), planner_->latest());
  map_->setCaptionNote(gap ? tr("optimality gap %1").arg(*gap, 0, 'f', 3) : QString());
  // A replay or Watch marker is a moment of the animation, not part of the map.
  const bool marker = agent_->visible();
  agent_->setShown(false);
  const bool saved = savePlot(map_, path, error, 0, 0, 2.0);
  agent_->setShown(marker);
  if (marker) map_->replot(QCustomPlot::rpQueuedReplot);
  return saved;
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
