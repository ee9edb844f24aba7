// SPDX-License-Identifier: GPL-3.0-or-later
// Watching the learner and the hours: the Watch pace sends every episode with its path and
// the vehicle drives each one, Pause stops it, the pace switches both ways mid-run; the play
// control steps through the hours until the user picks one; a replay of a time-varying run
// shows the hour of the vehicle's clock, a loaded time-varying policy's too; a stopped run's steps
// plot ends at its last episode.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QImage>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QToolButton>
#include <cmath>
#include <set>

#include "DataToolBar.h"
#include "MainWindow.h"
#include "MapView.h"
#include "RunView.h"
#include "TrainingPanel.h"
#include "TrainingPlots.h"
#include "UiTestSupport.h"
#include "WindowTest.h"
#include "map/AgentMarker.h"

namespace oceanrl::ui {
namespace {

class WatchTest : public test::BundledWindowTest {
 protected:
  void SetUp() override {
    BundledWindowTest::SetUp();
    bar = window->findChild<DataToolBar*>();
    view = window->findChild<RunView*>();
    ASSERT_TRUE(bar && view);
    agent = view->agent();
  }
  bool runToEnd(int timeoutMs = 300000) {
    QSignalSpy done(window.get(), &MainWindow::trainingFinished);
    if (!window->startTraining()) return false;
    return done.count() == 1 || done.wait(timeoutMs);
  }

  DataToolBar* bar = nullptr;
  RunView* view = nullptr;
  AgentMarker* agent = nullptr;
};

TEST_F(WatchTest, WatchPaceShowsEveryEpisodesPathInOrderAndIsSlowerThanFullSpeed) {
  const int episodes = 8, rate = 20;
  setSmallRun(episodes, 100);
  bar->setPace(rate);
  std::vector<TrainingSnapshot> snapshots;
  QObject::connect(window->training(), &TrainingController::snapshot, window.get(),
                   [&](const TrainingSnapshot& s) { snapshots.push_back(s); });
  std::vector<int> driven;  // the episodes the vehicle drove on the map
  QObject::connect(agent, &AgentMarker::started, window.get(),
                   [&](int episode) { driven.push_back(episode); });
  ASSERT_TRUE(runToEnd());
  ASSERT_EQ(window->history().size(), size_t(episodes));

  int expected = 1;
  for (const TrainingSnapshot& s : snapshots) {
    if (s.newEpisodes.empty()) continue;  // the one sent at the end
    ASSERT_EQ(s.newEpisodes.size(), 1u) << "snapshot after episode " << expected - 1;
    const EpisodeStats& e = s.newEpisodes.front();
    EXPECT_EQ(e.episode, expected);
    EXPECT_EQ(s.latestPathEpisode, e.episode);
    ASSERT_FALSE(s.latestPath.empty());
    EXPECT_NEAR(s.latestPath.back().position.lon, e.end.lon, 1e-9);
    EXPECT_NEAR(s.latestPath.back().position.lat, e.end.lat, 1e-9);
    ++expected;
  }
  EXPECT_EQ(expected, episodes + 1);
  std::vector<int> all(episodes);
  for (int k = 0; k < episodes; ++k) all[k] = k + 1;
  EXPECT_EQ(driven, all);
  // Each episode takes at least 1/rate: the reported rate cannot exceed the pace (the
  // first episode does not wait before it is sent).
  const TrainingSnapshot& last = snapshots.back();
  ASSERT_EQ(last.episodesDone, episodes);
  EXPECT_LE(last.episodesPerSecond, rate * double(episodes) / (episodes - 1));

  bar->setPace(0);  // the same run at full speed: many times the pace, paths not all sent
  snapshots.clear();
  driven.clear();
  ASSERT_TRUE(runToEnd());
  EXPECT_GT(snapshots.back().episodesPerSecond, 4.0 * rate);
  EXPECT_TRUE(driven.empty());
}

TEST_F(WatchTest, SwitchingToFullSpeedMidRunFinishesTheRun) {
  const int episodes = 300;
  setSmallRun(episodes, 100);
  bar->setPace(1);  // 300 s at this pace
  QSignalSpy done(window.get(), &MainWindow::trainingFinished);
  ASSERT_TRUE(window->startTraining());
  ASSERT_TRUE(test::waitFor([&] { return window->history().size() >= 2; }));
  EXPECT_TRUE(agent->visible());
  bar->paceBox()->setCurrentIndex(0);  // as the user: Full speed
  EXPECT_EQ(window->training()->watchRate(), 0);
  ASSERT_TRUE(done.count() == 1 || done.wait(60000));
  EXPECT_EQ(done.first().first().toBool(), true);
  EXPECT_EQ(window->history().size(), size_t(episodes));
  EXPECT_FALSE(agent->visible());
}

TEST_F(WatchTest, SwitchingToWatchMidRunSendsEachEpisodeWithItsPath) {
  setSmallRun(10000000, 50);
  ASSERT_TRUE(window->startTraining());
  ASSERT_TRUE(test::waitFor([&] { return window->history().size() >= 100; }));
  std::vector<TrainingSnapshot> snapshots;
  QObject::connect(window->training(), &TrainingController::snapshot, window.get(),
                   [&](const TrainingSnapshot& s) { snapshots.push_back(s); });
  bar->setPace(30);
  // Snapshots already on their way when the pace changed may hold many episodes.
  ASSERT_TRUE(test::waitFor([&] { return snapshots.size() >= 8; }));
  QSignalSpy done(window.get(), &MainWindow::trainingFinished);
  window->stopTraining();
  ASSERT_TRUE(done.count() == 1 || done.wait(10000));
  for (size_t k = 4; k + 1 < snapshots.size(); ++k) {
    ASSERT_EQ(snapshots[k].newEpisodes.size(), 1u) << k;
    EXPECT_EQ(snapshots[k].latestPathEpisode, snapshots[k].newEpisodes.front().episode);
    EXPECT_EQ(snapshots[k].newEpisodes.front().episode,
              snapshots[k - 1].newEpisodes.front().episode + 1);
  }
}

TEST_F(WatchTest, PauseInWatchStopsTheMarker) {
  setSmallRun(1000, 300);
  bar->setPace(2);
  QSignalSpy paused(window->training(), &TrainingController::paused);
  ASSERT_TRUE(window->startTraining());
  ASSERT_TRUE(test::waitFor([&] { return agent->playing() && agent->index() > 0; }));
  window->pauseTraining();
  EXPECT_FALSE(agent->playing());
  EXPECT_TRUE(agent->visible());
  ASSERT_TRUE(paused.count() == 1 || paused.wait(10000));  // the worker stops too
  const LonLat at = agent->position();
  const int index = agent->index();
  const size_t done = window->history().size();
  QTest::qWait(300);
  EXPECT_EQ(agent->position().lon, at.lon);
  EXPECT_EQ(agent->position().lat, at.lat);
  EXPECT_EQ(agent->index(), index);
  EXPECT_EQ(window->history().size(), done);
  window->resumeTraining();
  EXPECT_TRUE(agent->playing());
  QSignalSpy finished(window.get(), &MainWindow::trainingFinished);
  window->stopTraining();
  ASSERT_TRUE(finished.count() == 1 || finished.wait(10000));
  EXPECT_LT(window->history().size(), 1000u);
  EXPECT_FALSE(agent->visible());
}

TEST_F(WatchTest, PlayControlAdvancesTheHourAndStopsWhenTheUserPicksAnHour) {
  const int nt = window->field()->nt();
  ASSERT_GT(nt, 4);
  window->setTimeIndex(nt - 1);
  bar->setPlayIntervalMs(30);
  bar->playButton()->click();
  ASSERT_TRUE(bar->isPlaying());
  // Round again after the last hour, the map and the slider going along.
  ASSERT_TRUE(test::waitFor([&] {
    const int v = window->timeSlider()->value();
    return v >= 3 && v < nt - 1;
  }));
  EXPECT_EQ(window->map()->timeIndex(), window->timeSlider()->value());
  window->setTimeIndex(1);  // the user picks an hour
  EXPECT_FALSE(bar->isPlaying());
  QTest::qWait(100);
  EXPECT_EQ(window->map()->timeIndex(), 1);
  EXPECT_EQ(window->timeSlider()->value(), 1);

  bar->playButton()->click();
  ASSERT_TRUE(test::waitFor([&] { return window->timeSlider()->value() >= 3; }));
  window->timeSlider()->triggerAction(QAbstractSlider::SliderSingleStepAdd);  // a key, a click
  EXPECT_FALSE(bar->isPlaying());
  const int hour = window->timeSlider()->value();
  QTest::qWait(100);
  EXPECT_EQ(window->map()->timeIndex(), hour);
}

// The model hour nearest a clock `elapsed` seconds after hour `start` (no loop).
int nearestHour(const FlowField& f, int start, double elapsed) {
  const double t = f.times()[start] + elapsed;
  int best = 0;
  for (int k = 1; k < f.nt(); ++k)
    if (std::abs(f.times()[k] - t) <= std::abs(f.times()[best] - t)) best = k;  // ties: later
  return best;
}

// Replays the greedy path shown and checks that the map and the slider follow the hour of
// the vehicle's clock from `startHour` through at least two hours, then return to the hour
// chosen, with the result text unchanged.
void expectReplayFollowsTheClock(MainWindow& window, RunView& view, AgentMarker& agent,
                                 int startHour) {
  const std::vector<PathPoint>& path = window.lastGreedy()->path;
  const QString result = window.resultText();
  std::vector<std::pair<int, int>> seen;  // (point reached, hour shown)
  const QMetaObject::Connection c =
      QObject::connect(&agent, &AgentMarker::moved, &window, [&](int index) {
        seen.emplace_back(index, window.map()->timeIndex());
        EXPECT_EQ(window.timeSlider()->value(), window.map()->timeIndex());
      });
  ASSERT_TRUE(view.replayGreedy(2));
  ASSERT_TRUE(test::waitFor([&] { return !view.replaying(); }));
  QObject::disconnect(c);
  ASSERT_GT(seen.size(), 3u);
  std::set<int> hours;
  for (const auto& [index, hour] : seen) {
    EXPECT_EQ(hour, nearestHour(*window.field(), startHour, path[index].elapsed))
        << "point " << index;
    hours.insert(hour);
  }
  EXPECT_GE(hours.size(), 2u);
  EXPECT_EQ(window.map()->timeIndex(), startHour);
  EXPECT_EQ(window.timeSlider()->value(), startHour);
  EXPECT_EQ(window.resultText().toStdString(), result.toStdString());
}

// The Replay marker leaves the map when the replay ends, and an exported map never has
// it: an export in the middle of a replay is the same picture as one after it.
TEST_F(WatchTest, TheReplayMarkerLeavesTheMapAndStaysOutOfExports) {
  setSmallRun(30, 300);
  ASSERT_TRUE(runToEnd());
  ASSERT_TRUE(window->lastGreedy());
  ASSERT_TRUE(waitForBaseline());
  QTemporaryDir dir;
  ASSERT_TRUE(view->replayGreedy(20));
  ASSERT_TRUE(test::waitFor([&] { return agent->index() > 2; }));
  agent->pause();
  ASSERT_TRUE(agent->visible());
  const QString during = dir.filePath("during.png"), after = dir.filePath("after.png");
  ASSERT_TRUE(window->exportMap(during));
  EXPECT_TRUE(agent->visible());  // still on the screen's map
  agent->resume();
  ASSERT_TRUE(test::waitFor([&] { return !view->replaying(); }));
  EXPECT_FALSE(agent->visible());
  ASSERT_TRUE(window->exportMap(after));
  const QImage a(during), b(after);
  ASSERT_FALSE(a.isNull());
  EXPECT_EQ(a, b);
}

TEST_F(WatchTest, TimeVaryingReplayShowsTheHourOfTheVehiclesClock) {
  auto* timeVarying = window->panel()->editor("data.time_varying")->findChild<QCheckBox*>();
  ASSERT_TRUE(timeVarying);
  timeVarying->setChecked(true);
  setSmallRun(30, 300);
  ASSERT_TRUE(window->currentRunSettings().data.timeVarying);
  ASSERT_TRUE(runToEnd());
  ASSERT_TRUE(window->lastGreedy());
  ASSERT_GT(window->lastGreedy()->path.back().elapsed, 2 * 3600.0);  // two hours at least
  ASSERT_TRUE(waitForBaseline());
  ASSERT_TRUE(bar->replayButton()->isEnabled());
  expectReplayFollowsTheClock(*window, *view, *agent, 0);
}

TEST_F(WatchTest, ALoadedTimeVaryingPolicyReplaysThroughTheHoursToo) {
  auto* timeVarying = window->panel()->editor("data.time_varying")->findChild<QCheckBox*>();
  ASSERT_TRUE(timeVarying);
  timeVarying->setChecked(true);
  setSmallRun(30, 300);
  ASSERT_TRUE(runToEnd());
  QTemporaryDir dir;
  const QString file = dir.filePath("policy.nc");
  QString error;
  ASSERT_TRUE(window->savePolicy(file, &error)) << error.toStdString();
  timeVarying->setChecked(false);  // the panel as the user left it: fixed hour
  ASSERT_FALSE(window->currentRunSettings().data.timeVarying);

  ASSERT_TRUE(window->loadPolicy(file)) << window->lastError().toStdString();
  EXPECT_TRUE(window->currentRunSettings().data.timeVarying);  // the policy's own mode
  EXPECT_TRUE(window->training()->greedyTimeVarying());
  ASSERT_TRUE(window->lastGreedy());
  ASSERT_GT(window->lastGreedy()->path.back().elapsed, 2 * 3600.0);
  ASSERT_TRUE(waitForBaseline());
  ASSERT_TRUE(bar->replayButton()->isEnabled());
  expectReplayFollowsTheClock(*window, *view, *agent, 0);
}

TEST_F(WatchTest, ReplayOfAFixedHourRunKeepsTheHour) {
  setSmallRun(20, 200);
  window->setTimeIndex(2);
  ASSERT_TRUE(runToEnd());
  std::set<int> hours;
  QObject::connect(agent, &AgentMarker::moved, window.get(),
                   [&](int) { hours.insert(window->map()->timeIndex()); });
  ASSERT_TRUE(view->replayGreedy(2));
  ASSERT_TRUE(test::waitFor([&] { return !view->replaying(); }));
  EXPECT_EQ(hours, std::set<int>{2});
}

TEST_F(WatchTest, StopEndsTheStepsPlotAtTheLastEpisode) {
  setSmallRun(10000000, 50);
  QSignalSpy done(window.get(), &MainWindow::trainingFinished);
  ASSERT_TRUE(window->startTraining());
  ASSERT_TRUE(test::waitFor([&] { return window->history().size() >= 50; }));
  window->stopTraining();
  ASSERT_TRUE(done.count() == 1 || done.wait(10000));
  QTest::qWait(150);  // the coalesced redraw
  const double n = double(window->history().size());
  const QCPRange x = window->plots()->stepsPlot()->xAxis->range();
  EXPECT_GE(x.upper, n);
  EXPECT_LE(x.upper, n * 1.05 + 1);
}

}  // namespace
}  // namespace oceanrl::ui
