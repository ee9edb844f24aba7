// SPDX-License-Identifier: GPL-3.0-or-later
// The window as a user drives it: training from the panel, pause/resume/stop, closing during
// training, mission clicks on the map, files, depth choices, exports and settings.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QPointer>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>

#include "MainWindow.h"
#include "MapView.h"
#include "PlotExport.h"
#include "RunFiles.h"
#include "TrainingPanel.h"
#include "TrainingPlots.h"
#include "UiTestSupport.h"
#include "WindowTest.h"
#include "sim/ObstacleMap.h"

namespace oceanrl::ui {
namespace {

class MainWindowTest : public test::BundledWindowTest {
 protected:
  void SetUp() override {
    BundledWindowTest::SetUp();
    QTest::qWait(20);
  }

  void setSmallRun(int episodes, int maxSteps = 200) {
    BundledWindowTest::setSmallRun(episodes, maxSteps);
  }
  int episodesShown() const { return window->plots()->pointCount(); }

  // The pixel of a lon/lat on the map, after the map has laid itself out.
  QPoint pixelOf(LonLat p) {
    window->map()->replot();
    return window->map()->lonLatToPixel(p).toPoint();
  }
};

TEST_F(MainWindowTest, OpensTheBundledFieldSurfaceOnly) {
  ASSERT_TRUE(window->field());
  EXPECT_EQ(window->depthBox()->count(), 1);  // SCB has no depth interpolation
  EXPECT_FALSE(window->depthBox()->isEnabled());
  EXPECT_EQ(window->timeSlider()->maximum(), window->field()->nt() - 1);
  EXPECT_GT(window->field()->nt(), 1);
}

TEST_F(MainWindowTest, StartFromThePanelPlotsTheTrainersValues) {
  setSmallRun(40);
  QSignalSpy done(window.get(), &MainWindow::trainingFinished);
  QTest::mouseClick(window->panel()->startButton(), Qt::LeftButton);
  ASSERT_TRUE(window->isTraining() || done.count() == 1);
  ASSERT_TRUE(done.wait(20000) || done.count() == 1);
  EXPECT_TRUE(done.takeFirst().at(0).toBool());
  EXPECT_FALSE(window->isTraining());
  ASSERT_EQ(episodesShown(), 40);
  ASSERT_EQ(window->history().size(), 40u);

  RunSettings s = window->panel()->settings();
  s.mission = window->mission();
  Trainer headless(window->field(), s);
  const QCPGraph* steps = window->plots()->stepsPlot()->graph(0);
  const QCPGraph* ret = window->plots()->returnPlot()->graph(0);
  for (int k = 0; k < 40; ++k) {
    const EpisodeStats e = headless.runEpisode();
    EXPECT_DOUBLE_EQ(steps->data()->at(k)->key, k + 1);
    EXPECT_DOUBLE_EQ(steps->data()->at(k)->value, e.steps);
    EXPECT_DOUBLE_EQ(ret->data()->at(k)->value, e.ret);
  }
  // Moving average line: the first point is the first value itself.
  EXPECT_DOUBLE_EQ(window->plots()->stepsPlot()->graph(1)->data()->at(0)->value,
                   steps->data()->at(0)->value);
}

// Reset empties the learning plots and their x range goes back to the empty plot's: it
// kept the last run's 0..episodes, so the next run's first episodes sat squeezed on the left.
TEST_F(MainWindowTest, ResetEmptiesThePlotsAndTheirRange) {
  QCPAxis* x = window->plots()->stepsPlot()->xAxis;
  const QCPRange empty = x->range();
  setSmallRun(300);
  QSignalSpy done(window.get(), &MainWindow::trainingFinished);
  ASSERT_TRUE(window->startTraining());
  ASSERT_TRUE(done.wait(30000) || done.count() == 1);
  EXPECT_GT(x->range().upper, 300.0);
  QTest::mouseClick(window->panel()->resetButton(), Qt::LeftButton);
  EXPECT_EQ(episodesShown(), 0);
  EXPECT_DOUBLE_EQ(x->range().upper, empty.upper);
  EXPECT_DOUBLE_EQ(window->plots()->returnPlot()->xAxis->range().upper, empty.upper);
}

TEST_F(MainWindowTest, PauseStopsTheCountResumeContinuesStopEndsTheThread) {
  setSmallRun(10000000, 100);
  ASSERT_TRUE(window->startTraining());
  ASSERT_TRUE(test::waitFor([&] { return episodesShown() > 0; }));
  QTest::mouseClick(window->panel()->pauseButton(), Qt::LeftButton);
  QTest::qWait(150);  // the last snapshot before the pause arrives
  const int paused = episodesShown();
  QTest::qWait(300);
  EXPECT_EQ(episodesShown(), paused);
  EXPECT_EQ(static_cast<int>(window->history().size()), paused);
  EXPECT_TRUE(window->panel()->resumeButton()->isEnabled());

  QTest::mouseClick(window->panel()->resumeButton(), Qt::LeftButton);
  ASSERT_TRUE(test::waitFor([&] { return episodesShown() > paused; }));

  QSignalSpy done(window.get(), &MainWindow::trainingFinished);
  QTest::mouseClick(window->panel()->stopButton(), Qt::LeftButton);
  ASSERT_TRUE(done.wait(10000));
  EXPECT_FALSE(done.takeFirst().at(0).toBool());
  EXPECT_FALSE(window->isTraining());
  EXPECT_TRUE(window->panel()->startButton()->isEnabled());
  const int stopped = episodesShown();
  QTest::qWait(100);
  EXPECT_EQ(episodesShown(), stopped);
}

TEST_F(MainWindowTest, ClosingDuringTrainingExitsCleanly) {
  setSmallRun(10000000, 100);
  ASSERT_TRUE(window->startTraining());
  ASSERT_TRUE(test::waitFor([&] { return episodesShown() > 0; }));
  QElapsedTimer t;
  t.start();
  EXPECT_TRUE(window->close());
  EXPECT_FALSE(window->isTraining());
  EXPECT_LT(t.elapsed(), 2000);
  window.reset();  // destroying it joins nothing more and does not crash
  QTest::qWait(50);
}

TEST_F(MainWindowTest, ClicksSetStartAndGoalAtTheClickedLonLat) {
  const LonLat start{-118.60, 33.30}, goal{-117.90, 33.45};
  const FlowField& f = *window->field();
  for (LonLat p : {start, goal}) {
    const Vec2 xy = f.projection().toXY(p);
    ASSERT_TRUE(f.isWater(xy.x, xy.y));
  }
  MapView* map = window->map();
  const double degPerPx = map->xAxis->range().size() / map->mapRect().width();
  QTest::mouseClick(map, Qt::LeftButton, {}, pixelOf(start));
  QTest::mouseClick(map, Qt::RightButton, {}, pixelOf(goal));
  EXPECT_NEAR(window->mission().start.lon, start.lon, 1.5 * degPerPx);
  EXPECT_NEAR(window->mission().start.lat, start.lat, 1.5 * degPerPx);
  EXPECT_NEAR(window->mission().goal.lon, goal.lon, 1.5 * degPerPx);
  EXPECT_NEAR(window->mission().goal.lat, goal.lat, 1.5 * degPerPx);
  // The panel shows the same mission.
  EXPECT_NEAR(window->panel()->mission().start.lon, window->mission().start.lon, 1e-4);
  EXPECT_NEAR(window->panel()->mission().goal.lat, window->mission().goal.lat, 1e-4);

  // Dragging the start marker moves it.
  const LonLat moved{-118.65, 33.55};
  const QPoint from = pixelOf(window->mission().start), to = pixelOf(moved);
  QTest::mousePress(map, Qt::LeftButton, {}, from);
  QMouseEvent move(QEvent::MouseMove, QPointF(to), map->mapToGlobal(QPointF(to)), Qt::NoButton,
                   Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(map, &move);
  QTest::mouseRelease(map, Qt::LeftButton, {}, to);
  EXPECT_NEAR(window->mission().start.lon, moved.lon, 1.5 * degPerPx);
  EXPECT_NEAR(window->mission().start.lat, moved.lat, 1.5 * degPerPx);
}

TEST_F(MainWindowTest, AClickOnLandIsRefused) {
  const FlowField& f = *window->field();
  // A land node surrounded by land (the mainland in the north-east).
  LonLat land{};
  bool found = false;
  for (int j = f.ny() - 2; j > 0 && !found; --j)
    for (int i = f.nx() - 2; i > 0 && !found; --i) {
      bool all = true;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) all = all && !f.waterNode(j + dj, i + di);
      if (all) {
        land = f.projection().toLonLat({f.x0() + i * f.dx(), f.y0() + j * f.dy()});
        found = true;
      }
    }
  ASSERT_TRUE(found);
  const MissionSettings before = window->mission();
  QTest::mouseClick(window->map(), Qt::LeftButton, {}, pixelOf(land));
  EXPECT_DOUBLE_EQ(window->mission().start.lon, before.start.lon);
  EXPECT_DOUBLE_EQ(window->mission().start.lat, before.start.lat);
  EXPECT_TRUE(window->statusBar()->currentMessage().contains("refused"))
      << window->statusBar()->currentMessage().toStdString();
  EXPECT_TRUE(window->statusBar()->currentMessage().contains("land"));
  QTest::mouseClick(window->map(), Qt::RightButton, {}, pixelOf(land));
  EXPECT_DOUBLE_EQ(window->mission().goal.lon, before.goal.lon);
  EXPECT_TRUE(window->statusBar()->currentMessage().contains("Goal refused"));
}

// The obstacle set refuses at the click what the run would refuse at Start, naming its part:
// the real island where the model has water (Santa Catalina's west end), a point off the
// coast inside the clearance, and a node without data, which says "no data", not "land".
TEST_F(MainWindowTest, AClickInTheObstacleSetIsRefusedNamingItsPart) {
  const MissionSettings before = window->mission();
  ASSERT_TRUE(window->field()->isWater(LonLat{-118.58, 33.46}));  // water in the model
  QTest::mouseClick(window->map(), Qt::RightButton, {}, pixelOf({-118.58, 33.46}));
  QString said = window->statusBar()->currentMessage();
  EXPECT_TRUE(said.contains("Goal refused") && said.contains("GSHHG shoreline"))
      << said.toStdString();
  EXPECT_DOUBLE_EQ(window->mission().goal.lon, before.goal.lon);

  // A point of the clearance band in the model's water.
  const RunSettings s = window->currentRunSettings();
  const auto set = ObstacleMap::forMission(window->field(), s.environment);
  const RasterGrid& g = set->grid();
  std::optional<LonLat> band;
  for (size_t k = 0; k < g.size() && !band; ++k) {
    if (set->kinds()[k] != static_cast<std::uint8_t>(ObstacleKind::Clearance)) continue;
    const Vec2 xy{g.x0 + (static_cast<double>(k % g.nx) + 0.5) * g.cell,
                  g.y0 + (static_cast<double>(k / g.nx) + 0.5) * g.cell};
    if (window->field()->isWater(xy.x, xy.y)) band = window->field()->projection().toLonLat(xy);
  }
  ASSERT_TRUE(band);
  EXPECT_FALSE(window->setStart(*band));
  said = window->statusBar()->currentMessage();
  EXPECT_TRUE(said.contains("Start refused") && said.contains("within the clearance of 200 m"))
      << said.toStdString();
  EXPECT_DOUBLE_EQ(window->mission().start.lon, before.start.lon);

  // DOPPIO's rotated grid: its bounding box's corner holds no data.
  ASSERT_TRUE(window->openFile(
      QStringLiteral(OCEANRL_SOURCE_DIR "/data/roms_doppio_gulf_of_maine_his_20171101.nc")));
  const FlowField& f = *window->field();
  ASSERT_EQ(f.nodeKind(0, 0), FlowField::NodeKind::NoData);
  EXPECT_FALSE(window->setGoal(f.projection().toLonLat({f.x0(), f.y0()})));
  said = window->statusBar()->currentMessage();
  EXPECT_TRUE(said.contains("no data")) << said.toStdString();
  EXPECT_FALSE(said.contains("land")) << said.toStdString();
}

TEST_F(MainWindowTest, ABrokenFileIsReportedAndTheFieldKept) {
  QTemporaryDir dir;
  const QString bad = dir.filePath("broken.nc");
  QFile f(bad);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write("this is not a netcdf file");
  f.close();
  const auto before = window->field();
  EXPECT_FALSE(window->openFile(bad));
  EXPECT_FALSE(window->lastError().isEmpty());
  EXPECT_EQ(window->field(), before);
  EXPECT_FALSE(window->openFile(dir.filePath("missing.nc")));
}

TEST_F(MainWindowTest, DepthIsOfferedWhereTheFileInterpolatesIt) {
  const QString z =
      QStringLiteral(OCEANRL_SOURCE_DIR "/data/glorys12_north_atlantic_zlevels_2012.nc");
  ASSERT_TRUE(window->openFile(z)) << window->lastError().toStdString();
  ASSERT_TRUE(window->datasetInfo().depthInterpolation);
  ASSERT_GT(window->depthBox()->count(), 1);
  EXPECT_TRUE(window->depthBox()->isEnabled());
  EXPECT_TRUE(window->setDepth(false, window->depthBox()->itemData(1).toDouble()));
  EXPECT_EQ(window->field()->origin().surface, false);
}

TEST_F(MainWindowTest, ExportsMapAndPlotsAsPngSvgPdfAndTheCurveAsCsv) {
  setSmallRun(15);
  QSignalSpy done(window.get(), &MainWindow::trainingFinished);
  ASSERT_TRUE(window->startTraining());
  ASSERT_TRUE(done.wait(20000) || done.count() == 1);
  QTemporaryDir dir;
  auto head = [](const QString& p, int n) {
    QFile f(p);
    return f.open(QIODevice::ReadOnly) ? f.read(n) : QByteArray();
  };
  for (const char* ext : {"png", "svg", "pdf"}) {
    QString err;
    const QString map = dir.filePath(QStringLiteral("map.%1").arg(ext));
    ASSERT_TRUE(window->exportMap(map, &err)) << err.toStdString();
    ASSERT_TRUE(window->exportStepsPlot(dir.filePath(QStringLiteral("steps.%1").arg(ext)), &err));
    ASSERT_TRUE(window->exportReturnPlot(dir.filePath(QStringLiteral("return.%1").arg(ext)), &err));
    EXPECT_GT(QFileInfo(map).size(), 1000);
  }
  EXPECT_TRUE(head(dir.filePath("map.png"), 8).startsWith("\x89PNG"));
  EXPECT_TRUE(head(dir.filePath("map.pdf"), 5).startsWith("%PDF"));
  EXPECT_TRUE(head(dir.filePath("steps.svg"), 400).contains("<svg"));
  QString err;
  EXPECT_FALSE(window->exportMap(dir.filePath("map.bmpx"), &err));
  EXPECT_TRUE(err.contains("png"));

  const QString csv = dir.filePath("episodes.csv");
  ASSERT_TRUE(window->exportLearningCurve(csv, &err)) << err.toStdString();
  QFile f(csv);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly | QIODevice::Text));
  const QStringList lines = QString::fromUtf8(f.readAll()).trimmed().split('\n');
  ASSERT_EQ(lines.size(), 16);
  // The core's episodes.csv, as `oceanrl train` writes it, with the optimality gap column.
  EXPECT_EQ(lines[0], "episode,steps,return,reached_goal,end_lon,end_lat,optimality_gap");
  EXPECT_EQ(lines[1].count(','), 6);
  EXPECT_TRUE(lines[1].startsWith(QStringLiteral("1,%1,").arg(window->history()[0].steps)));

  // The run-folder reader used by `oceanrl render` reads it back.
  RunOverlay run;
  ASSERT_TRUE(readRunFolder(dir.path(), &run, &err)) << err.toStdString();
  ASSERT_EQ(run.episodes.size(), 15u);
  EXPECT_EQ(run.episodes[14].steps, window->history()[14].steps);
  EXPECT_NEAR(run.episodes[14].end.lon, window->history()[14].end.lon, 1e-6);
}

TEST_F(MainWindowTest, TrainingPlotsForTheCommandLine) {
  std::vector<EpisodeStats> eps;
  for (int k = 1; k <= 300; ++k) {
    EpisodeStats e;
    e.episode = k;
    e.steps = 1000 / k + 5;
    e.ret = -0.1 * e.steps;
    e.reachedGoal = k > 50;
    eps.push_back(e);
  }
  QTemporaryDir dir;
  QString err;
  ASSERT_TRUE(writeTrainingPlots(eps, dir.path(), &err)) << err.toStdString();
  for (const char* name : {"steps.png", "return.png", "steps.pdf", "return.svg"})
    EXPECT_GT(QFileInfo(dir.filePath(name)).size(), 1000) << name;
  EXPECT_FALSE(writeTrainingPlots(eps, "/proc/no/such/dir", &err));
  EXPECT_FALSE(err.isEmpty());
}

TEST_F(MainWindowTest, MissionAndSettingsPersistBetweenRuns) {
  const LonLat start{-118.60, 33.30};
  ASSERT_TRUE(window->setStart(start));
  window->panel()->episodesBox()->setValue(1234);
  window->panel()->seedBox()->setValue(77);
  window->timeSlider()->setValue(3);
  window->close();
  window.reset();
  MainWindow second;
  second.setQuietErrors(true);
  second.loadSettings();
  ASSERT_TRUE(test::waitFor([&] { return !second.restoring(); }));
  EXPECT_DOUBLE_EQ(second.mission().start.lon, start.lon);
  EXPECT_DOUBLE_EQ(second.mission().start.lat, start.lat);
  EXPECT_EQ(second.panel()->settings().learner.episodes, 1234);
  EXPECT_EQ(second.panel()->settings().learner.seed, 77u);
  EXPECT_EQ(second.timeSlider()->value(), 3);
  EXPECT_TRUE(second.currentFile().endsWith("caroms_scb_san_pedro_bay_surface_20220101.nc"));
  QSettings().clear();
}

TEST_F(MainWindowTest, InvalidSettingsAreRefusedWithAMessage) {
  // Start and goal so close that the start is inside the goal circle.
  ASSERT_TRUE(window->setStart({-118.60, 33.30}));
  ASSERT_TRUE(window->setGoal({-118.60, 33.30}));
  EXPECT_FALSE(window->startTraining());
  EXPECT_FALSE(window->isTraining());
  EXPECT_FALSE(window->lastError().isEmpty());
}

}  // namespace
}  // namespace oceanrl::ui
