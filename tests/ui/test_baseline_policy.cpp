// SPDX-License-Identifier: GPL-3.0-or-later
// The time-optimal baseline and policy files in the app: the plan for the bundled SCB
// mission drawn on the map and on the steps plot (compared with a direct core call), the
// optimality gap at the end of training, and Save policy -> Load policy giving the trained
// greedy path bit for bit; a damaged policy file is refused and changes nothing.
#include <gtest/gtest.h>

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include "MainWindow.h"
#include "MapView.h"
#include "SettingEditors.h"
#include "TrainingPanel.h"
#include "TrainingPlots.h"
#include "UiTestSupport.h"
#include "WindowTest.h"
#include "io/PolicyFile.h"
#include "map/CoastItem.h"
#include "map/MapLegend.h"
#include "plan/OptimalPlanner.h"
#include "sim/Environment.h"
#include "sim/ObstacleMap.h"

namespace oceanrl::ui {
namespace {

class AppBaselineTest : public test::BundledWindowTest {
 protected:
  void SetUp() override {
    BundledWindowTest::SetUp();
    if (HasFatalFailure()) return;
    ASSERT_TRUE(waitForBaseline());
  }

  bool train(int episodes, int maxSteps = 400) {
    setSmallRun(episodes, maxSteps);
    QSignalSpy done(window.get(), &MainWindow::trainingFinished);
    if (!window->startTraining()) return false;
    return (done.count() == 1 || done.wait(30000)) && waitForBaseline();
  }
  RunSettings windowSettings() const {
    RunSettings s = window->panel()->settings();
    s.mission = window->mission();
    s.data.timeIndex = window->timeSlider()->value();
    return s;
  }
};

TEST_F(AppBaselineTest, OptimalPathOfTheBundledMissionIsDrawnOnTheMapAndTheStepsPlot) {
  const Environment env(window->field(), windowSettings());
  const OptimalPath direct = planTimeOptimal(env, PlannerOptions{});
  ASSERT_TRUE(direct.reachable);
  const int steps = optimalSteps(direct.travelTime, windowSettings().vehicle.dt);
  ASSERT_GT(steps, 0);

  const OptimalBaseline& b = *window->baseline();
  EXPECT_TRUE(b.reachable);
  EXPECT_DOUBLE_EQ(b.travelTime, direct.travelTime);
  EXPECT_EQ(b.steps, steps);
  // The map layer holds every point of the plan, in lon/lat.
  const QCPCurve* layer = window->map()->optimalPathCurve();
  ASSERT_EQ(layer->dataCount(), static_cast<int>(direct.path.size()));
  for (int k = 0; k < layer->dataCount(); ++k) {
    EXPECT_DOUBLE_EQ(layer->data()->at(k)->key, direct.path[k].lon);
    EXPECT_DOUBLE_EQ(layer->data()->at(k)->value, direct.path[k].lat);
  }
  EXPECT_TRUE(layer->visible());
  EXPECT_TRUE(window->map()->legend->hasItemWithPlottable(layer));
  // The steps plot: a dashed horizontal line at the optimal step count, named in the legend.
  EXPECT_EQ(window->plots()->optimalSteps(), steps);
  const QCPGraph* line = window->plots()->stepsCurve().referenceGraph();
  ASSERT_EQ(line->dataCount(), 2);
  EXPECT_DOUBLE_EQ(line->data()->at(0)->value, steps);
  EXPECT_DOUBLE_EQ(line->data()->at(1)->value, steps);
  EXPECT_EQ(line->pen().style(), Qt::DashLine);
  EXPECT_TRUE(window->plots()->stepsPlot()->legend->hasItemWithPlottable(line));
  EXPECT_TRUE(window->resultText().contains(QString::number(steps)))
      << window->resultText().toStdString();

  // The toggle hides the layer; a new goal plans again.
  window->optimalPathAction()->setChecked(false);
  EXPECT_FALSE(layer->visible());
  window->optimalPathAction()->setChecked(true);
  ASSERT_TRUE(window->setGoal({-118.25, 33.50}));
  EXPECT_TRUE(window->baselinePending());
  ASSERT_TRUE(waitForBaseline());
  EXPECT_NE(window->baseline()->travelTime, direct.travelTime);
}

TEST_F(AppBaselineTest, TrainingEndShowsTheOptimalityGap) {
  ASSERT_TRUE(train(40));
  ASSERT_TRUE(window->lastGreedy());
  const RolloutResult& g = *window->lastGreedy();
  const int best = window->baseline()->steps;
  if (g.reachedGoal) {
    ASSERT_TRUE(window->optimalityGap());
    EXPECT_DOUBLE_EQ(*window->optimalityGap(), static_cast<double>(g.steps) / best);
    EXPECT_TRUE(window->resultText().contains("Optimality gap: " +
                                              QString::number(*window->optimalityGap(), 'f', 3)));
  } else {
    EXPECT_FALSE(window->optimalityGap());
    EXPECT_TRUE(window->resultText().contains("Optimality gap: n/a"));
  }
  // A greedy path that misses the goal (1 episode, 30 steps) gives n/a.
  ASSERT_TRUE(train(1, 30));
  ASSERT_FALSE(window->lastGreedy()->reachedGoal);
  EXPECT_FALSE(window->optimalityGap());
  EXPECT_TRUE(window->resultText().contains("Optimality gap: n/a"))
      << window->resultText().toStdString();
}

TEST_F(AppBaselineTest, SavedPolicyLoadsBackToTheSameGreedyPathAndContinuesTraining) {
  window->panel()->seedBox()->setValue(5);
  ASSERT_TRUE(train(60));
  const RolloutResult trained = *window->lastGreedy();
  // The trainer that saved it, headless, gives the same path too.
  Trainer headless(window->field(), [&] {
    RunSettings s = windowSettings();
    s.data.path = window->currentFile().toStdString();
    return s;
  }());
  for (int k = 0; k < 60; ++k) headless.runEpisode();
  const RolloutResult reference = headless.greedyRollout();
  ASSERT_EQ(reference.path.size(), trained.path.size());

  QTemporaryDir dir;
  const QString file = dir.filePath("policy.nc");
  QString error;
  ASSERT_TRUE(window->savePolicy(file, &error)) << error.toStdString();
  ASSERT_GT(QFileInfo(file).size(), 1000);

  // A fresh window (other settings, other mission) loads it.
  window.reset();
  window = std::make_unique<MainWindow>();
  window->setQuietErrors(true);
  ASSERT_TRUE(window->openFile(QString::fromStdString(test::bundledPath())));
  window->panel()->seedBox()->setValue(99);
  ASSERT_TRUE(window->setStart({-118.60, 33.30}));
  ASSERT_TRUE(window->loadPolicy(file)) << window->lastError().toStdString();
  EXPECT_EQ(window->panel()->settings().learner.seed, 5u);
  EXPECT_DOUBLE_EQ(window->mission().start.lon, MissionSettings{}.start.lon);
  ASSERT_TRUE(window->lastGreedy());
  const RolloutResult& replay = *window->lastGreedy();
  EXPECT_EQ(replay.steps, trained.steps);
  EXPECT_EQ(replay.reachedGoal, trained.reachedGoal);
  EXPECT_DOUBLE_EQ(replay.travelTime, trained.travelTime);
  ASSERT_EQ(replay.path.size(), trained.path.size());
  const QCPCurve* layer = window->map()->greedyPathCurve();
  ASSERT_EQ(layer->dataCount(), static_cast<int>(trained.path.size()));
  for (size_t k = 0; k < trained.path.size(); ++k) {
    ASSERT_EQ(replay.path[k].x, trained.path[k].x) << k;  // bit for bit
    ASSERT_EQ(replay.path[k].y, trained.path[k].y) << k;
    ASSERT_EQ(replay.path[k].action, reference.path[k].action) << k;
    ASSERT_EQ(layer->data()->at(static_cast<int>(k))->key, trained.path[k].position.lon);
  }
  EXPECT_TRUE(window->resultText().contains(QString::number(trained.steps)));

  // Start continues from the policy: the first episode is the headless trainer's with the
  // same weights.
  ASSERT_TRUE(window->continuesFromPolicy());
  window->panel()->episodesBox()->setValue(1);
  QSignalSpy done(window.get(), &MainWindow::trainingFinished);
  ASSERT_TRUE(window->startTraining());
  ASSERT_TRUE(done.count() == 1 || done.wait(20000));
  ASSERT_EQ(window->history().size(), 1u);
  RunSettings s = window->loadedPolicy()->settings;
  s.learner.episodes = 1;
  Trainer seeded(window->field(), s);
  seeded.learner().setWeights(window->loadedPolicy()->weights);
  const EpisodeStats first = seeded.runEpisode();
  EXPECT_EQ(window->history()[0].steps, first.steps);
  EXPECT_DOUBLE_EQ(window->history()[0].ret, first.ret);
  Trainer fresh(window->field(), s);
  const EpisodeStats unseeded = fresh.runEpisode();  // so the weights did matter
  EXPECT_TRUE(unseeded.steps != first.steps || unseeded.endXY.x != first.endXY.x ||
              unseeded.endXY.y != first.endXY.y);
}

TEST_F(AppBaselineTest, ADamagedPolicyIsRefusedAndChangesNothing) {
  ASSERT_TRUE(train(20));
  QTemporaryDir dir;
  const QString good = dir.filePath("policy.nc");
  ASSERT_TRUE(window->savePolicy(good));
  QFile in(good);
  ASSERT_TRUE(in.open(QIODevice::ReadOnly));
  const QByteArray bytes = in.readAll();
  const QString truncated = dir.filePath("truncated.nc");
  QFile out(truncated);
  ASSERT_TRUE(out.open(QIODevice::WriteOnly));
  out.write(bytes.left(bytes.size() / 3));
  out.close();
  const QString text = dir.filePath("text.nc");
  QFile t(text);
  ASSERT_TRUE(t.open(QIODevice::WriteOnly));
  t.write("not a policy at all");
  t.close();

  const MissionSettings mission = window->mission();
  const RunSettings settings = window->panel()->settings();
  const RolloutResult greedy = *window->lastGreedy();
  const int greedyPoints = window->map()->greedyPathCurve()->dataCount();
  for (const QString& bad : {truncated, text, dir.filePath("missing.nc")}) {
    window->setQuietErrors(true);
    EXPECT_FALSE(window->loadPolicy(bad)) << bad.toStdString();
    EXPECT_TRUE(window->lastError().contains(QFileInfo(bad).fileName()))
        << window->lastError().toStdString();
    EXPECT_EQ(window->loadedPolicy(), nullptr);
    EXPECT_DOUBLE_EQ(window->mission().start.lon, mission.start.lon);
    EXPECT_DOUBLE_EQ(window->mission().goal.lat, mission.goal.lat);
    EXPECT_EQ(window->panel()->settings().learner.seed, settings.learner.seed);
    EXPECT_EQ(window->panel()->settings().learner.episodes, settings.learner.episodes);
    ASSERT_TRUE(window->lastGreedy());
    EXPECT_EQ(window->lastGreedy()->steps, greedy.steps);
    EXPECT_EQ(window->map()->greedyPathCurve()->dataCount(), greedyPoints);
    EXPECT_EQ(window->history().size(), 20u);
  }
  // Nothing to save in a fresh window.
  MainWindow fresh;
  fresh.setQuietErrors(true);
  QString error;
  EXPECT_FALSE(fresh.savePolicy(dir.filePath("none.nc"), &error));
  EXPECT_TRUE(error.contains("train")) << error.toStdString();
}

// A loaded policy that Start continues from is said in the panel, with what it fixes, and
// one click on Drop goes back to a fresh learner: Start then numbers episodes from 1.
TEST_F(AppBaselineTest, TheLoadedPolicyIsShownInThePanelAndDropGoesBackToAFreshLearner) {
  ASSERT_TRUE(train(30));
  QTemporaryDir dir;
  const QString file = dir.filePath("mine.nc");
  QString error;
  ASSERT_TRUE(window->savePolicy(file, &error)) << error.toStdString();
  EXPECT_TRUE(window->panel()->loadedPolicyText().isEmpty());
  ASSERT_TRUE(window->loadPolicy(file)) << window->lastError().toStdString();
  ASSERT_TRUE(window->continuesFromPolicy());
  const QString said = window->panel()->loadedPolicyText();
  EXPECT_TRUE(said.contains("mine.nc") && said.contains("30 episodes") && said.contains("tiles"))
      << said.toStdString();
  auto* label = window->panel()->findChild<QLabel*>("loadedPolicy");
  ASSERT_TRUE(label);
  EXPECT_TRUE(label->isVisibleTo(window.get()));
  QTest::mouseClick(window->panel()->dropPolicyButton(), Qt::LeftButton);
  EXPECT_FALSE(window->continuesFromPolicy());
  EXPECT_TRUE(window->panel()->loadedPolicyText().isEmpty());
  EXPECT_FALSE(label->isVisibleTo(window.get()));
  ASSERT_TRUE(train(20));
  ASSERT_FALSE(window->history().empty());
  EXPECT_EQ(window->history().front().episode, 1);
  EXPECT_EQ(window->history().size(), 20u);
}

// Files given to the app (`oceanrl FIELD.nc POLICY.nc`, Open with, a drop) are told apart
// by their header: the field is opened, then the policy loaded on it.
TEST_F(AppBaselineTest, FilesGivenToTheAppOpenTheFieldAndLoadThePolicyOnIt) {
  ASSERT_TRUE(train(30));
  QTemporaryDir dir;
  const QString policy = dir.filePath("saved.nc");
  QString error;
  ASSERT_TRUE(window->savePolicy(policy, &error)) << error.toStdString();
  const QString scb = window->currentFile();
  EXPECT_TRUE(looksLikePolicyFile(policy.toStdString()));
  EXPECT_FALSE(looksLikePolicyFile(scb.toStdString()));
  ASSERT_TRUE(window->openFile(
      QStringLiteral(OCEANRL_SOURCE_DIR "/data/roms_doppio_gulf_of_maine_his_20171101.nc")));
  ASSERT_EQ(window->loadedPolicy(), nullptr);
  window->openPaths({policy, scb});  // in any order
  ASSERT_TRUE(test::waitFor([&] { return window->loadedPolicy() != nullptr; }))
      << window->lastError().toStdString();
  EXPECT_EQ(QFileInfo(window->currentFile()).fileName(), QFileInfo(scb).fileName());
  EXPECT_TRUE(window->panel()->loadedPolicyText().contains("saved.nc"));
}

// The no-go areas of the settings (environment.no_go) are drawn on the map when a run
// starts: a shipping lane south of Catalina shows as a red hatched area where a person
// looks, and the run keeps out of it.
TEST_F(AppBaselineTest, ANoGoAreaIsDrawnWhereItIsAndTheRunKeepsOutOfIt) {
  QTemporaryDir dir;
  const QString lane = dir.filePath("lane.geojson");
  {
    QFile f(lane);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(
        R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":)"
        R"({"name":"shipping lane"},"geometry":{"type":"Polygon","coordinates":[[)"
        R"([-118.45,33.2],[-118.35,33.2],[-118.35,33.31],[-118.45,33.31],[-118.45,33.2]]]}}]})");
  }
  MapView* map = window->map();
  const QPoint inLane(static_cast<int>(map->xAxis->coordToPixel(-118.40)),
                      static_cast<int>(map->yAxis->coordToPixel(33.27)));
  map->replot(QCustomPlot::rpImmediateRefresh);
  const QColor before = map->toPixmap(0, 0, 1.0).toImage().pixelColor(inLane);
  RunSettings s = window->panel()->settings();
  s.environment.noGo = lane.toStdString();
  window->panel()->setSettings(s);
  ASSERT_EQ(window->panel()->settings().environment.noGo, lane.toStdString());
  ASSERT_TRUE(train(30));
  EXPECT_EQ(map->noGoAreasShown(), 1);
  map->replot(QCustomPlot::rpImmediateRefresh);
  const QImage image = map->toPixmap(0, 0, 1.0).toImage();
  ASSERT_TRUE(image.rect().contains(inLane));
  // The same pixel turned red: the currents' blue under the lane's red.
  const QColor c = image.pixelColor(inLane);
  EXPECT_GT(c.red() - before.red(), 40)
      << before.name().toStdString() << " -> " << c.name().toStdString();
  EXPECT_LT(c.blue() - before.blue(), 0)
      << before.name().toStdString() << " -> " << c.name().toStdString();
  ASSERT_TRUE(window->lastGreedy());
  for (const PathPoint& p : window->lastGreedy()->path) {
    const LonLat ll = window->field()->projection().toLonLat({p.x, p.y});
    EXPECT_FALSE(ll.lon > -118.45 && ll.lon < -118.35 && ll.lat > 33.2 && ll.lat < 33.31)
        << ll.lon << "," << ll.lat;
  }
}

// The obstacle set is drawn as the environment and the planner test it: on the default
// settings the clearance band shows in orange over the currents where the set has it (the
// pixel is the currents' colour under the band's, as a person sees it) and the legend names
// it; a clearance edited by hand in the panel is planned and drawn again without a run;
// View > Obstacles hides the layer.
TEST_F(AppBaselineTest, TheClearanceBandIsDrawnWhereTheSetHasItAndFollowsAnEdit) {
  MapView* map = window->map();
  ASSERT_TRUE(map->coastLayer().obstacles());
  EXPECT_TRUE(map->coastLayer().clearanceShown());
  EXPECT_TRUE(map->coastLayer().coastLandShown());  // Catalina's west end, water in the model
  auto legendNames = [&] {
    QStringList names;
    for (int i = 0; i < map->legend->itemCount(); ++i)
      if (auto* item = dynamic_cast<SymbolLegendItem*>(map->legend->item(i))) names << item->name();
    return names;
  };
  EXPECT_TRUE(legendNames().contains("Clearance (200 m)"))
      << legendNames().join(", ").toStdString();

  // A cell of the band whose neighbours two cells around are band too.
  const auto set = ObstacleMap::forMission(window->field(), windowSettings().environment);
  const RasterGrid& g = set->grid();
  auto band = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < g.nx && j < g.ny &&
           set->kinds()[static_cast<size_t>(j) * g.nx + i] ==
               static_cast<std::uint8_t>(ObstacleKind::Clearance);
  };
  std::optional<LonLat> spot;
  for (int j = 0; j < g.ny && !spot; ++j)
    for (int i = 0; i < g.nx && !spot; ++i) {
      bool wide = true;
      for (int b = -2; b <= 2 && wide; ++b)
        for (int a = -2; a <= 2 && wide; ++a) wide = band(i + a, j + b);
      if (wide)
        spot = window->field()->projection().toLonLat(
            {g.x0 + (i + 0.5) * g.cell, g.y0 + (j + 0.5) * g.cell});
    }
  ASSERT_TRUE(spot);
  map->setCurrentArrowsVisible(false);
  map->xAxis->setRange(spot->lon - 0.006, spot->lon + 0.006);
  map->yAxis->setRange(spot->lat - 0.005, spot->lat + 0.005);
  auto pixel = [&] {
    map->replot(QCustomPlot::rpImmediateRefresh);
    const QPoint at(static_cast<int>(map->xAxis->coordToPixel(spot->lon)),
                    static_cast<int>(map->yAxis->coordToPixel(spot->lat)));
    const QImage image = map->toPixmap(0, 0, 1.0).toImage();
    EXPECT_TRUE(image.rect().contains(at));
    return image.pixelColor(at);
  };
  QAction* obstacles = nullptr;
  for (QAction* a : window->findChildren<QAction*>())
    if (a->text() == "&Obstacles") obstacles = a;
  ASSERT_TRUE(obstacles);
  ASSERT_TRUE(obstacles->isChecked());
  const QColor withBand = pixel();
  obstacles->trigger();
  EXPECT_FALSE(map->coastLayer().clearanceShown());
  EXPECT_FALSE(legendNames().contains("Clearance (200 m)"));
  const QColor under = pixel();
  obstacles->trigger();
  ASSERT_TRUE(map->coastLayer().clearanceShown());
  // Source-over of the band's colour on the currents' own.
  const QColor o = CoastItem::clearanceColor();
  const double a = o.alphaF();
  auto blend = [&](int src, int dst) { return src * a + dst * (1.0 - a); };
  EXPECT_NEAR(withBand.red(), blend(o.red(), under.red()), 6);
  EXPECT_NEAR(withBand.green(), blend(o.green(), under.green()), 6);
  EXPECT_NEAR(withBand.blue(), blend(o.blue(), under.blue()), 6);
  EXPECT_EQ(pixel(), withBand);

  // Clearance 0, typed in the panel: planned again, the band gone (the plan's time changes
  // little: the band is narrow beside this mission's route).
  const double travel200 = window->baseline()->travelTime;
  SettingEditor* editor = window->panel()->editor("environment.clearance_m");
  ASSERT_TRUE(editor);
  auto* box = editor->findChild<QDoubleSpinBox*>();
  ASSERT_TRUE(box);
  box->setValue(0.0);
  emit box->editingFinished();
  ASSERT_TRUE(test::waitFor([&] {
    return !window->baselinePending() && window->baseline() &&
           window->baseline()->settings.environment.clearanceMetres == 0.0;
  }));
  EXPECT_FALSE(map->coastLayer().clearanceShown());
  EXPECT_TRUE(map->coastLayer().coastLandShown());
  EXPECT_EQ(pixel(), under);
  ASSERT_TRUE(window->baseline()->reachable);
  EXPECT_NE(window->baseline()->travelTime, travel200);
  EXPECT_NEAR(window->baseline()->travelTime, travel200, 0.01 * travel200);
}

// The obstacle settings are picked, not only typed: the coast from its usual values (none
// takes the real coast out of the set and off the map at once), the no-go areas and the
// bathymetry with a file button beside each.
TEST_F(AppBaselineTest, TheObstacleSettingsHaveTheirChoicesAndFileButtons) {
  TrainingPanel* panel = window->panel();
  auto* coast = panel->editor("environment.coast")->findChild<QComboBox*>();
  ASSERT_TRUE(coast);
  QStringList offered;
  for (int i = 0; i < coast->count(); ++i) offered << coast->itemText(i);
  EXPECT_EQ(offered,
            QStringList({"gshhg", "gshhg:f", "gshhg:h", "gshhg:i", "gshhg:l", "gshhg:c", "none"}));
  EXPECT_EQ(coast->currentText(), "gshhg");
  for (const char* path : {"environment.no_go", "environment.bathymetry"}) {
    auto* pick = panel->editor(path)->findChild<QToolButton*>();
    ASSERT_TRUE(pick) << path;
    EXPECT_TRUE(pick->isVisibleTo(panel)) << path;
  }
  EXPECT_FALSE(panel->editor("environment.clearance_m")->findChild<QToolButton*>());

  ASSERT_TRUE(window->map()->coastLayer().coastLandShown());
  coast->setCurrentIndex(coast->findText("none"));
  emit coast->activated(coast->currentIndex());
  EXPECT_EQ(panel->settings().environment.coast, "none");
  ASSERT_TRUE(test::waitFor([&] {
    return !window->baselinePending() && window->baseline() &&
           window->baseline()->settings.environment.coast == "none";
  }));
  EXPECT_FALSE(window->map()->coastLayer().coastLandShown());
  EXPECT_TRUE(window->map()->coastLayer().clearanceShown());  // round the model's land
}

// File > Check a path: a route another tool drew straight across Catalina is reported with
// its crossing and drawn on the map; the default mission's own exported greedy path passes.
TEST_F(AppBaselineTest, CheckAPathReportsACrossingAndDrawsThePath) {
  window->setQuietErrors(true);
  QTemporaryDir dir;
  const QString gpx = dir.filePath("across.gpx");
  {
    QFile f(gpx);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(
        R"(<?xml version="1.0"?><gpx version="1.1" creator="x" xmlns="http://www.topografix.com/GPX/1/1">)"
        R"(<rte><rtept lat="33.38" lon="-118.70"/><rtept lat="33.42" lon="-118.45"/>)"
        R"(<rtept lat="33.36" lon="-118.17"/></rte></gpx>)");
  }
  const auto across = window->pathChecks()->checkNow(gpx);
  ASSERT_TRUE(across.has_value()) << window->pathChecks()->lastText().toStdString();
  EXPECT_FALSE(*across);
  const std::string text = window->pathChecks()->lastText().toStdString();
  EXPECT_NE(text.find("crossings: 1"), std::string::npos) << text;
  EXPECT_NE(text.find("result: the path crosses 1 obstacle"), std::string::npos) << text;
  EXPECT_EQ(window->map()->checkedPathPoints(), 3);
  const auto missing = window->pathChecks()->checkNow(dir.filePath("none.gpx"));
  EXPECT_FALSE(missing.has_value());
  EXPECT_NE(window->pathChecks()->lastText().indexOf("file not found"), -1);
}

}  // namespace
}  // namespace oceanrl::ui
