// SPDX-License-Identifier: GPL-3.0-or-later
// The app as a mission planner: File > Export mission writes the greedy and the time-optimal
// path in every format of the command line (read back by GDAL and as a QGroundControl plan),
// all files or none, and asks before it replaces files; the mission dock's readout is the
// core's distance and its ETA table the greedy path's waypoints and times.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QPointer>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QTimer>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "../cli/CliRunner.h"
#include "MainWindow.h"
#include "MissionActions.h"
#include "MissionPanel.h"
#include "TrainingPanel.h"
#include "UiTestSupport.h"
#include "io/MissionExport.h"
#include "sim/Environment.h"

namespace oceanrl::ui {
namespace {

namespace fs = std::filesystem;
using oceanrl::testing::FreshDir;
using oceanrl::testing::readFile;
using oceanrl::testing::runShell;

const QStringList kAllFiles = {"greedy_path.csv",  "greedy_path.geojson",   "greedy_path.gpx",
                               "greedy_path.kml",  "mission.plan",          "optimal_mission.plan",
                               "optimal_path.csv", "optimal_path.geojson",  "optimal_path.gpx",
                               "optimal_path.kml", "optimal_waypoints.csv", "waypoints.csv"};

QStringList filesIn(const fs::path& dir) {
  QStringList names =
      QDir(QString::fromStdString(dir.string()))
          .entryList(QDir::Files | QDir::Dirs | QDir::Hidden | QDir::NoDotAndDotDot);
  names.sort();
  return names;
}

// `ogrinfo -ro -al` of a file: the feature count of `layer`, or of each line's points with
// `linePoints` (geometry summary "LINESTRING : N points"); -1 when GDAL cannot read it.
long ogrCount(const fs::path& file, const std::string& layer, bool linePoints = false) {
  const std::string summary = linePoints ? " -geom=SUMMARY " : " -so ";
  const auto r = runShell("ogrinfo -ro -al" + summary + "'" + file.string() + "' 2>&1");
  if (r.exitCode != 0) return -1;
  const std::regex re =
      linePoints ? std::regex("LINESTRING : ([0-9]+) points")
                 : std::regex("Layer name: " + layer + "\\n(?:.*\\n)*?Feature Count: ([0-9]+)");
  std::smatch m;
  return std::regex_search(r.output, m, re) ? std::stol(m[1]) : -1;
}

// Answers the message boxes the app opens, in order, and records their texts.
class BoxAnswers : public QObject {
 public:
  explicit BoxAnswers(QList<QMessageBox::StandardButton> answers) : answers_(std::move(answers)) {
    connect(&timer_, &QTimer::timeout, this, [this] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (!box || box == last_ || answers_.isEmpty()) return;
      last_ = box;
      texts << box->text();
      QAbstractButton* button = box->button(answers_.takeFirst());
      button ? button->click() : box->reject();
    });
    timer_.start(10);
  }
  QStringList texts;

 private:
  QList<QMessageBox::StandardButton> answers_;
  QPointer<QMessageBox> last_;
  QTimer timer_;
};

class MissionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window = test::firstStartWindow<MainWindow>();
    ASSERT_TRUE(window->field()) << window->lastError().toStdString();
    missions = window->missions();
  }
  void TearDown() override {
    window.reset();
    QSettings().clear();
  }
  bool waitForBaseline() {
    return test::waitFor([&] { return !window->baselinePending() && window->baseline(); });
  }
  // A short run on the app's first-start settings, and the time-optimal plan.
  void train(int episodes = 60) {
    window->panel()->episodesBox()->setValue(episodes);
    QSignalSpy done(window.get(), &MainWindow::trainingFinished);
    ASSERT_TRUE(window->startTraining());
    ASSERT_TRUE(done.count() == 1 || done.wait(300000));
    ASSERT_TRUE(window->lastGreedy());
    ASSERT_TRUE(waitForBaseline());
    ASSERT_TRUE(window->baseline()->reachable);
  }
  std::vector<Waypoint> greedyWaypoints() const {
    return waypointsAlongPath(window->lastGreedy()->path, MissionActions::kWaypointSpacingMetres);
  }

  std::unique_ptr<MainWindow> window;
  MissionActions* missions = nullptr;
};

TEST_F(MissionTest, ExportAfterTrainingWritesEveryFile) {
  train();
  ASSERT_TRUE(missions->exportAction()->isEnabled());
  FreshDir dir("mission_export");
  ASSERT_TRUE(missions->exportInteractively(QString::fromStdString(dir.path().string())))
      << window->statusBar()->currentMessage().toStdString();
  EXPECT_EQ(filesIn(dir.path()), kAllFiles);  // and no staging folder left behind
  for (const QString& name : kAllFiles)
    EXPECT_GT(fs::file_size(dir.path() / name.toStdString()), 100u) << name.toStdString();
  EXPECT_TRUE(window->statusBar()->currentMessage().contains("mission.plan"));
  // The same writers as the command line: the greedy path's CSV has one row per point.
  const std::string csv = readFile((dir.path() / "greedy_path.csv").string());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'),
            static_cast<long>(window->lastGreedy()->path.size()) + 1);
}

TEST_F(MissionTest, GpxAndGeoJsonOpenInGdalWithTheirPoints) {
  if (runShell("command -v ogrinfo >/dev/null 2>&1").exitCode != 0)
    GTEST_SKIP() << "ogrinfo (gdal-bin) is not installed; packaging/install-deps.sh installs it";
  train();
  FreshDir dir("mission_gdal");
  QString error;
  ASSERT_TRUE(missions->exportTo(QString::fromStdString(dir.path().string()), &error))
      << error.toStdString();
  const long greedyPoints = static_cast<long>(window->lastGreedy()->path.size());
  const long optimalPoints = static_cast<long>(window->baseline()->path.size());
  EXPECT_EQ(ogrCount(dir.path() / "greedy_path.gpx", "track_points"), greedyPoints);
  EXPECT_EQ(ogrCount(dir.path() / "greedy_path.gpx", "waypoints"), 2);  // start and goal
  EXPECT_EQ(ogrCount(dir.path() / "optimal_path.gpx", "track_points"), optimalPoints);
  EXPECT_EQ(ogrCount(dir.path() / "greedy_path.geojson", "greedy_path"), 3);  // line, 2 points
  EXPECT_EQ(ogrCount(dir.path() / "greedy_path.geojson", "", true), greedyPoints);
  EXPECT_EQ(ogrCount(dir.path() / "optimal_path.geojson", "", true), optimalPoints);
  EXPECT_EQ(ogrCount(dir.path() / "optimal_path.kml", "", true), optimalPoints);
}

TEST_F(MissionTest, PlanIsJsonWithOneMissionItemPerWaypoint) {
  train();
  FreshDir dir("mission_plan");
  QString error;
  ASSERT_TRUE(missions->exportTo(QString::fromStdString(dir.path().string()), &error))
      << error.toStdString();
  const auto plan = nlohmann::json::parse(readFile((dir.path() / "mission.plan").string()));
  EXPECT_EQ(plan["fileType"], "Plan");
  const auto& items = plan["mission"]["items"];
  const std::vector<Waypoint> waypoints = greedyWaypoints();
  ASSERT_EQ(items.size(), waypoints.size());
  ASSERT_GE(items.size(), 2u);
  EXPECT_EQ(items[0]["command"], kMavCmdNavWaypoint);
  EXPECT_NEAR(items.back()["params"][4].get<double>(), waypoints.back().position.lat, 1e-6);
  EXPECT_NEAR(items.back()["params"][5].get<double>(), waypoints.back().position.lon, 1e-6);
  const auto optimal =
      nlohmann::json::parse(readFile((dir.path() / "optimal_mission.plan").string()));
  EXPECT_GE(optimal["mission"]["items"].size(), 2u);
  // The optimal path's last waypoint is the plan's end on the goal circle.
  const PlanPoint& end = window->baseline()->path.back();
  EXPECT_NEAR(optimal["mission"]["items"].back()["params"][4].get<double>(), end.lat, 1e-6);
}

TEST_F(MissionTest, EtaTableLastRowIsTheGreedyStepsTimesDt) {
  train();
  const QTableWidget* table = missions->panel()->etaTable();
  const std::vector<Waypoint> waypoints = greedyWaypoints();
  ASSERT_EQ(table->rowCount(), static_cast<int>(waypoints.size()));
  const int last = table->rowCount() - 1;
  const double dt = window->currentRunSettings().vehicle.dt;
  const double steps = window->lastGreedy()->steps;
  EXPECT_EQ(table->item(last, 4)->text(), MissionPanel::hoursMinutes(steps * dt));
  EXPECT_EQ(table->item(last, 0)->text(), QString::number(last));
  // The ETA is the field's model time of the start plus the elapsed time.
  const double start = missionStartTime(*window->field(), window->currentRunSettings());
  EXPECT_EQ(table->item(last, 5)->text(), MissionPanel::utcClock(start + steps * dt));
  EXPECT_EQ(table->item(0, 4)->text(), "0:00");
  EXPECT_EQ(table->item(1, 3)->text(), "1.0");  // a waypoint every kilometre
}

TEST_F(MissionTest, ReadoutDistanceIsTheCoresAndTheOptimalTimeShows) {
  ASSERT_TRUE(waitForBaseline());
  const MissionXY core = resolveMission(*window->field(), window->mission());
  const QString readout = missions->panel()->readout()->text();
  EXPECT_TRUE(readout.contains(QString("Distance %1 km").arg(core.distance / 1000.0, 0, 'f', 1)))
      << readout.toStdString();
  const MissionLeg leg = missionLeg(*window->field(), window->mission());
  EXPECT_DOUBLE_EQ(leg.distanceMetres, core.distance);
  // Start west of the goal, at about the same latitude: a bearing near east.
  EXPECT_NEAR(leg.bearingDeg, 90.0, 10.0);
  const QString optimalSteps = QString("= %1 steps").arg(window->baseline()->steps);
  bool shown = false;
  for (const QLabel* l : missions->panel()->findChildren<QLabel*>())
    shown = shown || l->text().contains(optimalSteps);
  EXPECT_TRUE(shown);
}

TEST_F(MissionTest, AMissionChangeClearsTheEtaTableAndAPolicyFillsIt) {
  train();
  ASSERT_GT(missions->panel()->etaTable()->rowCount(), 0);
  FreshDir dir("mission_policy");
  const QString policy = QString::fromStdString((dir.path() / "policy.nc").string());
  ASSERT_TRUE(window->savePolicy(policy));
  const MissionSettings trained = window->mission();
  MissionSettings moved = trained;
  moved.goal.lat += 0.02;
  ASSERT_TRUE(window->setGoal(moved.goal)) << window->lastError().toStdString();
  EXPECT_EQ(missions->panel()->etaTable()->rowCount(), 0);
  EXPECT_TRUE(missions->panel()->greedyLabel()->text().startsWith("No path yet"));
  EXPECT_FALSE(missions->hasGreedy());

  ASSERT_TRUE(window->loadPolicy(policy)) << window->lastError().toStdString();
  ASSERT_TRUE(missions->hasGreedy());
  EXPECT_EQ(missions->panel()->etaTable()->rowCount(), static_cast<int>(greedyWaypoints().size()));
}

TEST_F(MissionTest, ExportIsDisabledWithoutAPathAndSaysWhy) {
  MainWindow empty;  // no field: no path of either kind
  ASSERT_TRUE(empty.missions()->exportAction());
  EXPECT_FALSE(empty.missions()->exportAction()->isEnabled());
  EXPECT_TRUE(empty.missions()->exportAction()->toolTip().contains("No path"));
  EXPECT_TRUE(empty.missions()->panel()->greedyLabel()->text().startsWith("No path yet"));
  // The dock is closable and comes back from the View menu.
  auto* dock = window->findChild<QDockWidget*>("missionDock");
  ASSERT_TRUE(dock);
  EXPECT_TRUE(window->viewMenu()->actions().contains(dock->toggleViewAction()));
}

TEST_F(MissionTest, ExistingFilesAreReplacedOnlyAfterAsking) {
  train();
  FreshDir dir("mission_replace");
  const QString folder = QString::fromStdString(dir.path().string());
  { std::ofstream(dir.path() / "waypoints.csv") << "old\n"; }
  { std::ofstream(dir.path() / "mission.plan") << "old\n"; }
  BoxAnswers cancel({QMessageBox::Cancel});
  EXPECT_FALSE(missions->exportInteractively(folder));
  EXPECT_EQ(cancel.texts, QStringList(QString("Replace the 2 mission files in %1?").arg(folder)));
  EXPECT_EQ(readFile((dir.path() / "waypoints.csv").string()), "old\n");
  EXPECT_EQ(filesIn(dir.path()), QStringList({"mission.plan", "waypoints.csv"}));

  BoxAnswers replace({QMessageBox::Yes});
  EXPECT_TRUE(missions->exportInteractively(folder));
  EXPECT_EQ(replace.texts.size(), 1);
  EXPECT_NE(readFile((dir.path() / "waypoints.csv").string()), "old\n");
  EXPECT_EQ(filesIn(dir.path()), kAllFiles);
}

TEST_F(MissionTest, ExportIntoAReadOnlyFolderShowsAnErrorAndWritesNothing) {
  train();
  FreshDir dir("mission_readonly");
  // Root writes through permission bits: a read-only mount over a copy of the folder.
  const fs::path ro = dir.path() / "ro";
  fs::create_directories(ro);
  { std::ofstream(ro / "waypoints.csv") << "old\n"; }
  bool mounted = false;
  if (::geteuid() == 0) {
    mounted = ::mount(ro.c_str(), ro.c_str(), nullptr, MS_BIND, nullptr) == 0 &&
              ::mount(nullptr, ro.c_str(), nullptr, MS_BIND | MS_REMOUNT | MS_RDONLY, nullptr) == 0;
    if (!mounted) GTEST_SKIP() << "cannot make a read-only bind mount here (needs CAP_SYS_ADMIN)";
  } else {
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  }
  BoxAnswers boxes({QMessageBox::Yes, QMessageBox::Ok});  // replace waypoints.csv?, the error
  const bool ok = missions->exportInteractively(QString::fromStdString(ro.string()));
  const QStringList left = filesIn(ro);
  const std::string content = readFile((ro / "waypoints.csv").string());
  if (mounted) ::umount2(ro.c_str(), MNT_DETACH);
  fs::permissions(ro, fs::perms::owner_all);
  EXPECT_FALSE(ok);
  ASSERT_EQ(boxes.texts.size(), 2) << boxes.texts.join(" | ").toStdString();
  const QString shown = boxes.texts[0], error = boxes.texts[1];
  EXPECT_TRUE(shown.startsWith("Replace the mission file waypoints.csv")) << shown.toStdString();
  EXPECT_TRUE(error.contains(QString::fromStdString(ro.string()))) << error.toStdString();
  EXPECT_TRUE(error.contains("Read-only") || error.contains("ermission")) << error.toStdString();
  EXPECT_EQ(left, QStringList({"waypoints.csv"}));  // no staging folder, nothing half written
  EXPECT_EQ(content, "old\n");
}

TEST_F(MissionTest, EtaColumnsAreNotClippedAt1024x700) {
  window->resize(1024, 700);
  window->show();
  auto* dock = window->findChild<QDockWidget*>("missionDock");
  ASSERT_TRUE(dock);
  dock->show();
  dock->raise();
  train();
  QTest::qWait(50);
  const QTableWidget* table = missions->panel()->etaTable();
  ASSERT_GT(table->rowCount(), 0);
  ASSERT_TRUE(table->isVisible());
  // Every column is as wide as its header and its widest cell, and all of them fit.
  for (int c = 0; c < table->columnCount(); ++c) {
    int widest = 0;
    for (int r = 0; r < table->rowCount(); ++r)
      widest = std::max(widest, table->fontMetrics().horizontalAdvance(table->item(r, c)->text()));
    EXPECT_GT(table->columnWidth(c), widest) << c;
    EXPECT_GE(table->columnWidth(c), table->horizontalHeader()->sectionSizeHint(c)) << c;
  }
  EXPECT_LE(table->horizontalHeader()->length(), table->viewport()->width());
}

}  // namespace
}  // namespace oceanrl::ui
