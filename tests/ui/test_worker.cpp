// SPDX-License-Identifier: GPL-3.0-or-later
// TrainingWorker on its own thread: snapshots carry every episode exactly once, with the
// values the same Trainer gives headless, at a bounded rate.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QThread>

#include "TrainingWorker.h"
#include "UiTestSupport.h"

namespace oceanrl::ui {
namespace {

RunSettings smallRun(int episodes) {
  RunSettings s;
  s.learner.episodes = episodes;
  s.environment.maxSteps = 300;
  return s;
}

struct Collected {
  std::vector<EpisodeStats> episodes;
  int snapshots = 0;
  bool finished = false;
  bool completed = false;
  RolloutResult greedy;
  int overlays = 0;
};

// Signals are received by `ctx` on the test's thread (queued), as the window receives them.
void runWorker(TrainingWorker* w, Collected* c, QThread* thread, QObject* ctx) {
  QObject::connect(w, &TrainingWorker::snapshot, ctx, [c, w](const TrainingSnapshot& s) {
    c->episodes.insert(c->episodes.end(), s.newEpisodes.begin(), s.newEpisodes.end());
    ++c->snapshots;
    w->acknowledgeSnapshot();
  });
  QObject::connect(w, &TrainingWorker::greedyPath, ctx,
                   [c](const RolloutResult& r) { c->greedy = r; });
  QObject::connect(w, &TrainingWorker::overlay, ctx, [c](const PolicyOverlay&) { ++c->overlays; });
  QObject::connect(w, &TrainingWorker::finished, ctx, [c](bool done) {
    c->completed = done;
    c->finished = true;
  });
  w->moveToThread(thread);
  QObject::connect(thread, &QThread::started, w, &TrainingWorker::run);
  thread->start();
}

TEST(TrainingWorker, DeliversEveryEpisodeWithTheTrainersValues) {
  const auto field = test::bundledField();
  const RunSettings s = smallRun(60);
  QThread thread;
  TrainingWorker worker(field, s);
  Collected c;
  QObject ctx;
  runWorker(&worker, &c, &thread, &ctx);
  ASSERT_TRUE(test::waitFor([&] { return c.finished; }));
  thread.quit();
  thread.wait();
  EXPECT_TRUE(c.completed);
  Trainer headless(field, s);
  ASSERT_EQ(c.episodes.size(), 60u);
  for (int k = 0; k < 60; ++k) {
    const EpisodeStats e = headless.runEpisode();
    EXPECT_EQ(c.episodes[k].episode, k + 1);
    EXPECT_EQ(c.episodes[k].steps, e.steps);
    EXPECT_DOUBLE_EQ(c.episodes[k].ret, e.ret);
  }
  const RolloutResult g = headless.greedyRollout();
  EXPECT_EQ(c.greedy.steps, g.steps);
  EXPECT_EQ(c.greedy.path.size(), g.path.size());
  EXPECT_GE(c.overlays, 1);  // the final overlay always comes
}

TEST(TrainingWorker, SnapshotRateIsBoundedHoweverFastTrainingRuns) {
  const auto field = test::bundledField();
  RunSettings s = smallRun(10000000);
  s.environment.maxSteps = 5;  // ~1 microsecond episodes
  QThread thread;
  TrainingWorker worker(field, s);
  Collected c;
  QObject ctx;
  runWorker(&worker, &c, &thread, &ctx);
  // Setting up (the mission's obstacles) comes first; the rate is measured from there.
  ASSERT_TRUE(test::waitFor([&] { return !c.episodes.empty(); }));
  QElapsedTimer clock;
  clock.start();
  QTest::qWait(600);
  worker.requestStop();
  ASSERT_TRUE(test::waitFor([&] { return c.finished; }));
  const double seconds = clock.elapsed() / 1000.0;
  thread.quit();
  thread.wait();
  EXPECT_FALSE(c.completed);
  EXPECT_GT(c.episodes.size(), 1000u);
  const double rate = c.snapshots / seconds;
  EXPECT_LE(rate, 40.0) << c.snapshots << " snapshots in " << seconds << " s";
  EXPECT_GE(c.snapshots, 3);
  for (size_t k = 0; k < c.episodes.size(); ++k) ASSERT_EQ(c.episodes[k].episode, int(k + 1));
}

TEST(TrainingWorker, BadMissionFailsWithAMessage) {
  const auto field = test::bundledField();
  RunSettings s = smallRun(5);
  s.mission.start = {-118.4, 33.4};  // Santa Catalina Island
  QThread thread;
  TrainingWorker worker(field, s);
  QString message;
  bool finished = false;
  QObject ctx;
  QObject::connect(&worker, &TrainingWorker::failed, &ctx, [&](const QString& m) { message = m; });
  QObject::connect(&worker, &TrainingWorker::finished, &ctx, [&](bool) { finished = true; });
  worker.moveToThread(&thread);
  QObject::connect(&thread, &QThread::started, &worker, &TrainingWorker::run);
  thread.start();
  ASSERT_TRUE(test::waitFor([&] { return finished; }));
  thread.quit();
  thread.wait();
  EXPECT_TRUE(message.contains("start")) << message.toStdString();
}

TEST(TrainingWorker, OverlayCoversTheFieldWithLandAsNaN) {
  const auto field = test::bundledField();
  Trainer trainer(field, smallRun(3));
  for (int k = 0; k < 3; ++k) trainer.runEpisode();
  const PolicyOverlay o = TrainingWorker::sampleOverlay(trainer, 80, 20);
  ASSERT_EQ(o.value.size(), size_t(o.nx) * o.ny);
  int nan = 0, finite = 0;
  for (double v : o.value) (std::isnan(v) ? nan : finite)++;
  EXPECT_GT(nan, 0);
  EXPECT_GT(finite, nan);
  EXPECT_FALSE(o.arrows.empty());
  for (const PolicyArrow& a : o.arrows) EXPECT_LE(std::hypot(a.east, a.north), 1.0 + 1e-9);
}

}  // namespace
}  // namespace oceanrl::ui
