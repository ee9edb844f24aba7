// SPDX-License-Identifier: GPL-3.0-or-later
// The app's results are those of the command line: the app opens on the best preset, Start
// on it reproduces `oceanrl train --preset best` step for step, a loaded policy shows its
// settings and Start trains on from it with its own settings, and the smaller promises of
// the window (Train more, no stale text, docks, the policy folder, hours never mixed).
#include <gtest/gtest.h>

#include <QAction>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <nlohmann/json.hpp>

#include "../cli/CliRunner.h"
#include "MainWindow.h"
#include "MapView.h"
#include "TrainingPanel.h"
#include "UiTestSupport.h"
#include "io/ConfigJson.h"
#include "map/MapCaption.h"
#include "sim/Presets.h"

namespace oceanrl::ui {
namespace {

class ContinueTest : public ::testing::Test {
 protected:
  // A window as on a first start: no saved settings.
  void SetUp() override {
    QSettings().clear();
    window = std::make_unique<MainWindow>();
    window->setQuietErrors(true);
    window->resize(1400, 900);
    window->loadSettings();
    ASSERT_TRUE(test::waitFor([&] { return !window->restoring(); }));
    ASSERT_TRUE(window->field()) << window->lastError().toStdString();
  }
  void TearDown() override {
    window.reset();
    QSettings().clear();
  }
  bool runToEnd(int timeoutMs = 300000) {
    QSignalSpy done(window.get(), &MainWindow::trainingFinished);
    if (!window->startTraining()) return false;
    return done.count() == 1 || done.wait(timeoutMs);
  }
  bool waitForBaseline() {
    return test::waitFor([&] { return !window->baselinePending() && window->baseline(); });
  }

  std::unique_ptr<MainWindow> window;
};

TEST_F(ContinueTest, FirstStartIsTheBestPreset) {
  RunSettings best;
  applyPreset("best", &best);
  const RunSettings s = window->currentRunSettings();
  EXPECT_EQ(settingsToJson(s)["learner"], settingsToJson(best)["learner"]);
  EXPECT_EQ(window->panel()->settings().learner.tiles, 70);
  EXPECT_EQ(window->panel()->presetBox()->currentData().toString(), QStringLiteral("best"));
  ASSERT_TRUE(s.learner.epsilonFinal && s.learner.alphaFinal);  // beyond what the panel shows
  EXPECT_EQ(*s.learner.alphaFinal, 0.02);
  EXPECT_EQ(s.learner.initialValue, 100.0);
}

TEST_F(ContinueTest, StartReproducesTheCommandLinesBestPreset) {
  const int episodes = 300, seed = 7;
  testing::TempDir dir("app_best");
  const testing::CliResult cli =
      testing::runCli("train --data " + testing::dataFile(testing::kScb) +
                      " --preset best --seed 7 --episodes 300 --quiet --out " + dir / "run");
  ASSERT_EQ(cli.exitCode, 0) << cli.output;
  const auto summary = nlohmann::json::parse(testing::readFile(dir / "run/summary.json"));
  const RunSettings cliSettings =
      settingsFromJson(nlohmann::json::parse(testing::readFile(dir / "run/config.json")));

  window->panel()->seedBox()->setValue(seed);
  window->panel()->episodesBox()->setValue(episodes);
  EXPECT_EQ(settingsToJson(window->currentRunSettings())["learner"],
            settingsToJson(cliSettings)["learner"]);
  ASSERT_TRUE(runToEnd());
  ASSERT_TRUE(window->lastGreedy());
  EXPECT_EQ(window->lastGreedy()->steps, summary["greedy"]["steps"].get<int>());
  EXPECT_EQ(window->lastGreedy()->reachedGoal, summary["greedy"]["reached_goal"].get<bool>());
  ASSERT_EQ(window->history().size(), size_t(episodes));
}

TEST_F(ContinueTest, StartOnTheDefaultsReachesTheGoal) {
  ASSERT_TRUE(runToEnd(900000));
  ASSERT_TRUE(window->lastGreedy());
  EXPECT_TRUE(window->lastGreedy()->reachedGoal) << window->resultText().toStdString();
}

TEST_F(ContinueTest, LoadedPolicyShowsItsSettingsAndStartTrainsOnWithThem) {
  window->panel()->seedBox()->setValue(3);
  window->panel()->episodesBox()->setValue(40);
  ASSERT_TRUE(runToEnd());
  QTemporaryDir dir;
  const QString file = dir.filePath("policy.nc");
  ASSERT_TRUE(window->savePolicy(file));

  // A window on the paper settings loads it: the panel shows the policy's settings and
  // the ones it cannot show come from the policy too.
  window.reset();
  window = std::make_unique<MainWindow>();
  window->setQuietErrors(true);
  ASSERT_TRUE(window->openFile(QString::fromStdString(test::bundledPath())));
  ASSERT_FALSE(window->currentRunSettings().learner.alphaFinal);
  ASSERT_TRUE(window->loadPolicy(file)) << window->lastError().toStdString();
  EXPECT_EQ(window->panel()->settings().learner.seed, 3u);
  EXPECT_EQ(window->panel()->settings().learner.tiles, 70);
  const RunSettings policySettings = window->loadedPolicy()->settings;
  ASSERT_TRUE(policySettings.learner.epsilonFinal);
  EXPECT_EQ(settingsToJson(window->currentRunSettings())["learner"],
            settingsToJson(policySettings)["learner"]);

  ASSERT_TRUE(window->continuesFromPolicy());
  window->panel()->episodesBox()->setValue(2);
  ASSERT_TRUE(runToEnd());
  ASSERT_EQ(window->history().size(), 2u);
  EXPECT_EQ(window->history()[0].episode, 41);  // numbered after the policy's 40
  EXPECT_EQ(window->history()[1].episode, 42);
  // The policy's schedule: epsilon anneals to its epsilon_final over the run.
  ASSERT_TRUE(window->training()->trainer());
  EXPECT_EQ(window->training()->trainer()->epsilon(), *policySettings.learner.epsilonFinal);
  RunSettings s = policySettings;
  s.learner.episodes = 2;
  Trainer seeded(window->field(), s);
  seeded.learner().setWeights(window->loadedPolicy()->weights);
  EXPECT_EQ(window->history()[0].steps, seeded.runEpisode().steps);
  EXPECT_EQ(window->history()[1].steps, seeded.runEpisode().steps);
}

TEST_F(ContinueTest, TrainMoreContinuesTheLastRun) {
  window->panel()->episodesBox()->setValue(20);
  EXPECT_FALSE(window->trainMoreAction()->isEnabled());
  ASSERT_TRUE(runToEnd());
  ASSERT_TRUE(window->trainMoreAction()->isEnabled());
  const std::vector<double> weights = window->training()->trainer()->learner().weights();
  QSignalSpy done(window.get(), &MainWindow::trainingFinished);
  window->trainMoreAction()->trigger();
  ASSERT_TRUE(done.count() == 1 || done.wait(120000));
  ASSERT_EQ(window->history().size(), 20u);
  EXPECT_EQ(window->history().front().episode, 21);
  Trainer more(window->field(), window->currentRunSettings());
  more.learner().setWeights(weights);
  EXPECT_EQ(window->history().front().steps, more.runEpisode().steps);
}

bool rateSaysTimeLeft(const TrainingPanel* panel) {
  for (const QLabel* l : panel->findChildren<QLabel*>())
    if (l->text().contains(" left")) return true;
  return false;
}

TEST_F(ContinueTest, PauseAndStopLeaveNoTimeLeftText) {
  window->panel()->episodesBox()->setValue(10000000);
  window->panel()->maxStepsBox()->setValue(100);
  ASSERT_TRUE(window->startTraining());
  ASSERT_TRUE(test::waitFor([&] { return rateSaysTimeLeft(window->panel()); }));
  window->pauseTraining();
  QTest::qWait(200);  // the snapshot sent at the pause arrives
  EXPECT_FALSE(rateSaysTimeLeft(window->panel()));
  window->resumeTraining();
  ASSERT_TRUE(test::waitFor([&] { return rateSaysTimeLeft(window->panel()); }));
  QSignalSpy done(window.get(), &MainWindow::trainingFinished);
  window->stopTraining();
  ASSERT_TRUE(done.count() == 1 || done.wait(10000));
  QTest::qWait(50);
  EXPECT_FALSE(rateSaysTimeLeft(window->panel()));
}

TEST_F(ContinueTest, OpeningAFileClearsTheHoverReadoutWhichKeepsItsWidth) {
  window->hoverLabel()->setText("-118.5°, 33.4°: 0.31 m/s east of the old file");
  ASSERT_TRUE(window->openFile(QString::fromStdString(test::bundledPath())));
  EXPECT_TRUE(window->hoverLabel()->text().isEmpty());
  // The readout keeps room for its text (it was once squeezed to nothing); that it shows
  // beside a long message is ScreenTruth.TheHoverReadoutIsVisibleAndHoldsItsText.
  EXPECT_NE(window->hoverLabel()->sizePolicy().horizontalPolicy(), QSizePolicy::Ignored);
  EXPECT_GE(window->hoverLabel()->minimumWidth(),
            window->hoverLabel()->fontMetrics().horizontalAdvance("-118.5000°, 33.4000°"));
}

TEST_F(ContinueTest, AutoPlacedStartAndGoalAreConnectedThroughWater) {
  const QString z =
      QStringLiteral(OCEANRL_SOURCE_DIR "/data/glorys12_north_atlantic_zlevels_2012.nc");
  ASSERT_TRUE(window->openFile(z)) << window->lastError().toStdString();
  const MissionSettings& m = window->mission();
  EXPECT_TRUE(window->field()->isWater(m.start));
  EXPECT_TRUE(window->field()->isWater(m.goal));
  EXPECT_TRUE(window->field()->connectedThroughWater(m.start, m.goal));
}

TEST_F(ContinueTest, AGoalInWaterNotConnectedToTheStartIsRefusedAtTheClick) {
  // The first bundled file with water that the mission's start cannot reach.
  std::optional<LonLat> cut;
  for (const char* name : {"caroms_scb_san_pedro_bay_surface_20220101.nc",
                           "sfbofs_sf_bay_entrance_regulargrid_20220727.nc",
                           "roms_nordic4km_norway_avg_subset_20160202.nc",
                           "glorys12_north_atlantic_zlevels_2012.nc"}) {
    ASSERT_TRUE(window->openFile(QStringLiteral(OCEANRL_SOURCE_DIR "/data/") + name));
    const FlowField& f = *window->field();
    for (int j = 0; j < f.ny() && !cut; ++j)
      for (int i = 0; i < f.nx() && !cut; ++i) {
        const LonLat p = f.projection().toLonLat({f.x0() + i * f.dx(), f.y0() + j * f.dy()});
        if (f.waterNode(j, i) && !f.connectedThroughWater(window->mission().start, p)) cut = p;
      }
    if (cut) break;
  }
  if (!cut) GTEST_SKIP() << "all water of the bundled files is connected";
  // Refused where it is clicked, the mission kept.
  const MissionSettings before = window->mission();
  EXPECT_FALSE(window->setGoal(*cut));
  const QString said = window->statusBar()->currentMessage();
  EXPECT_TRUE(said.contains("Goal refused") && said.contains("not connected"))
      << said.toStdString();
  EXPECT_DOUBLE_EQ(window->mission().goal.lon, before.goal.lon);
  EXPECT_DOUBLE_EQ(window->mission().goal.lat, before.goal.lat);
  // A start moved there is kept (so that both can be moved, one after the other), and Start
  // says why it cannot train.
  ASSERT_TRUE(window->setStart(*cut));
  EXPECT_TRUE(window->statusBar()->currentMessage().contains("not connected"))
      << window->statusBar()->currentMessage().toStdString();
  EXPECT_TRUE(window->resultText().contains("not connected")) << window->resultText().toStdString();
  EXPECT_FALSE(window->startTraining());
  EXPECT_TRUE(window->lastError().contains("not connected"));
}

TEST_F(ContinueTest, SavePolicyProposesTheDocumentsFolder) {
  const QString docs = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  EXPECT_EQ(MainWindow::defaultPolicyPath(), QDir(docs).filePath("policy.nc"));
  EXPECT_FALSE(MainWindow::defaultPolicyPath().contains("/data/"));
}

TEST_F(ContinueTest, DocksCloseAndComeBackFromTheViewMenu) {
  window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  const auto docks = window->findChildren<QDockWidget*>();
  ASSERT_EQ(docks.size(), 4);
  for (QDockWidget* d : docks) {
    EXPECT_TRUE(d->features() & QDockWidget::DockWidgetClosable) << d->objectName().toStdString();
    ASSERT_TRUE(window->viewMenu()->actions().contains(d->toggleViewAction()));
    d->close();
    EXPECT_FALSE(d->isVisible());
    d->toggleViewAction()->trigger();
    EXPECT_TRUE(d->isVisible()) << d->objectName().toStdString();
  }
}

TEST_F(ContinueTest, AnotherHourNeverMixesTheGreedyPathOfOneHourWithThePlanOfAnother) {
  window->panel()->episodesBox()->setValue(60);
  ASSERT_TRUE(runToEnd());
  ASSERT_TRUE(waitForBaseline());
  ASSERT_TRUE(window->lastGreedy());
  window->setTimeIndex(5);
  ASSERT_TRUE(waitForBaseline());
  EXPECT_EQ(window->baseline()->settings.data.timeIndex, 5);
  EXPECT_FALSE(window->optimalityGap());
  // One numbering: the hour's time index, as the toolbar, the caption and --time-index say.
  EXPECT_TRUE(window->resultText().contains("hour 0")) << window->resultText().toStdString();
  EXPECT_TRUE(window->resultText().contains("hour 5")) << window->resultText().toStdString();
  EXPECT_TRUE(window->timeLabelText().contains("hour 5 of 0–24"))
      << window->timeLabelText().toStdString();
  EXPECT_TRUE(mapCaption(window->field().get(), 5, std::nullopt, QString()).contains("hour 5 ("));
  EXPECT_FALSE(window->resultText().contains("Optimality gap: 0"));
  window->setTimeIndex(0);  // back in the hour it was trained in: the gap again
  ASSERT_TRUE(waitForBaseline());
  EXPECT_EQ(window->optimalityGap().has_value(), window->lastGreedy()->reachedGoal);
}

}  // namespace
}  // namespace oceanrl::ui
