// SPDX-License-Identifier: GPL-3.0-or-later
// The Experiments panel as a user drives it: a tiny study (2 values x 2 seeds x 20 episodes)
// runs to completion with a live table whose rows match the written summary.csv (and the
// summary `merge` writes); Cancel stops a long study, which then resumes without training its
// finished runs again; reopening shows the results; closing during a study writes the
// summary of the finished runs; the controls keep their places.
#include <gtest/gtest.h>
#include <qcustomplot.h>

#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <map>
#include <set>

#include "DataPaths.h"
#include "ExperimentsPanel.h"
#include "MainWindow.h"
#include "UiTestSupport.h"
#include "experiments/Study.h"

namespace oceanrl::ui {
namespace {

QString writeStudy(const QTemporaryDir& dir, int episodes, int maxSteps) {
  const QString path = dir.filePath("tiny.json");
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::WriteOnly));
  f.write(QStringLiteral(R"({
  "name": "tiny",
  "seeds": 2,
  "base": {"data": {"path": "data/caroms_scb_san_pedro_bay_surface_20220101.nc"},
           "learner": {"episodes": %1}, "environment": {"max_steps": %2}},
  "parameters": [{"name": "learner.epsilon", "values": [0.05, 0.25]}]
})")
              .arg(episodes)
              .arg(maxSteps)
              .toUtf8());
  return path;
}

QStringList readLines(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) return {};
  return QString::fromUtf8(f.readAll()).trimmed().split('\n');
}

TEST(ExperimentsPanel, OffersTheBundledFig7Study) {
  const QStringList presets = bundledPresets();
  ASSERT_FALSE(presets.isEmpty());
  EXPECT_TRUE(std::any_of(presets.begin(), presets.end(),
                          [](const QString& p) { return p.endsWith("paper_fig7.json"); }));
  ExperimentsPanel panel;
  ASSERT_TRUE(panel.plan());
  EXPECT_EQ(panel.plan()->name(), "paper_fig7");  // the default choice
  EXPECT_EQ(panel.plan()->runs().size(), 72u);    // 2 conditions x 12 values x 3 seeds
  EXPECT_EQ(panel.table()->rowCount(), 72);
  EXPECT_EQ(panel.panelBox()->count(), 6);  // surface/5 m x epsilon/alpha/lambda
  panel.setSeedsOverride(1);
  EXPECT_EQ(panel.table()->rowCount(), 24);
}

TEST(ExperimentsPanel, ATinyStudyRunsToTheEndAndTheTableMatchesSummaryCsv) {
  QTemporaryDir dir;
  ExperimentsPanel panel;
  panel.setQuietErrors(true);
  panel.resize(1200, 400);
  panel.show();
  ASSERT_TRUE(panel.loadStudy(writeStudy(dir, 20, 150))) << panel.lastError().toStdString();
  ASSERT_EQ(panel.table()->rowCount(), 4);
  const QString out = dir.filePath("study");
  panel.setOutputFolder(out);
  panel.setThreads(2);
  QSignalSpy finished(&panel, &ExperimentsPanel::finished);
  QTest::mouseClick(panel.runButton(), Qt::LeftButton);
  EXPECT_TRUE(panel.isRunning() || finished.count() == 1);
  ASSERT_TRUE(finished.count() == 1 || finished.wait(60000));
  ASSERT_EQ(panel.state(), ExperimentsPanel::State::Finished) << panel.lastError().toStdString();

  const QStringList lines = readLines(out + "/summary.csv");
  ASSERT_EQ(lines.size(), 5);
  const QStringList header = lines[0].split(',');
  const auto col = [&](const char* name) { return header.indexOf(name); };
  ASSERT_GE(col("greedy_steps"), 0);
  for (int k = 1; k < lines.size(); ++k) {
    const QStringList row = lines[k].split(',');
    int r = -1;
    for (int i = 0; i < panel.table()->rowCount(); ++i)
      if (panel.table()->item(i, ExperimentsPanel::kPoint)->toolTip() == row[col("run")]) r = i;
    ASSERT_GE(r, 0) << row[col("run")].toStdString();
    auto cell = [&](int c) { return panel.table()->item(r, c)->text(); };
    EXPECT_EQ(cell(ExperimentsPanel::kPoint), row[col("point")]);
    EXPECT_EQ(cell(ExperimentsPanel::kValue), row[col("value")]);
    EXPECT_EQ(cell(ExperimentsPanel::kSeed), row[col("seed")]);
    EXPECT_EQ(cell(ExperimentsPanel::kStatus), "done");
    EXPECT_EQ(cell(ExperimentsPanel::kEpisodes), "20 / 20");
    EXPECT_NEAR(cell(ExperimentsPanel::kFinalSteps).toDouble(),
                row[col("final_mean_steps")].toDouble(), 0.051);
    EXPECT_EQ(cell(ExperimentsPanel::kGreedySteps), row[col("greedy_steps")]);
    const QString gap = row[col("optimality_gap")];
    if (gap.isEmpty()) {
      EXPECT_EQ(cell(ExperimentsPanel::kGap), "n/a");
    } else {
      EXPECT_NEAR(cell(ExperimentsPanel::kGap).toDouble(), gap.toDouble(), 0.0006);
    }
  }
  EXPECT_EQ(readLines(out + "/curves.csv").size(), 1 + 2 * 20);
  EXPECT_GT(QFileInfo(out + "/plots/sweep.png").size(), 1000);
  EXPECT_TRUE(QFileInfo(out + "/runs/base_epsilon_0.05_seed1/policy.nc").isFile());
  // One curve per value in the plot, over the 20 episodes.
  ASSERT_EQ(panel.curvesPlot()->graphCount(), 2);
  EXPECT_EQ(panel.curvesPlot()->graph(0)->dataCount(), 20);
  EXPECT_EQ(panel.curvesPlot()->graph(1)->name(), "epsilon = 0.25");

  // The app's summary is the one `oceanrl merge` writes from the folder.
  const QStringList fromApp = readLines(out + "/summary.csv");
  QFile::remove(out + "/summary.csv");
  EXPECT_TRUE(Study::open(out.toStdString(), {}).finish(false, false).written);
  EXPECT_EQ(readLines(out + "/summary.csv"), fromApp);

  // The same folder again trains nothing: every run is kept.
  const QDateTime kept =
      QFileInfo(out + "/runs/base_epsilon_0.05_seed1/summary.json").lastModified();
  QSignalSpy again(&panel, &ExperimentsPanel::finished);
  ASSERT_TRUE(panel.start());
  ASSERT_TRUE(again.count() == 1 || again.wait(20000));
  EXPECT_EQ(panel.state(), ExperimentsPanel::State::Finished) << panel.lastError().toStdString();
  EXPECT_EQ(QFileInfo(out + "/runs/base_epsilon_0.05_seed1/summary.json").lastModified(), kept);
}

TEST(ExperimentsPanel, CancelStopsAStudyMidWay) {
  QTemporaryDir dir;
  ExperimentsPanel panel;
  panel.setQuietErrors(true);
  ASSERT_TRUE(panel.loadStudy(writeStudy(dir, 1000000, 60)));
  const QString out = dir.filePath("study");
  panel.setOutputFolder(out);
  panel.setThreads(2);
  QSignalSpy finished(&panel, &ExperimentsPanel::finished);
  ASSERT_TRUE(panel.start());
  // Live rows: some run reports episodes while it trains.
  int training = -1;
  ASSERT_TRUE(test::waitFor(
      [&] {
        for (int r = 0; r < panel.table()->rowCount(); ++r)
          if (panel.table()->item(r, ExperimentsPanel::kStatus)->text() == "training" &&
              !panel.table()->item(r, ExperimentsPanel::kEpisodes)->text().isEmpty())
            training = r;
        return training >= 0;
      },
      60000))  // a progress report comes every few hundred episodes: slow under a sanitizer
      << panel.statusText().toStdString() << " " << panel.lastError().toStdString();
  EXPECT_TRUE(
      panel.table()->item(training, ExperimentsPanel::kEpisodes)->text().endsWith("/ 1000000"));
  EXPECT_FALSE(panel.table()->item(training, ExperimentsPanel::kFinalSteps)->text().isEmpty());
  QElapsedTimer t;
  t.start();
  QTest::mouseClick(panel.cancelButton(), Qt::LeftButton);
  ASSERT_TRUE(finished.count() == 1 || finished.wait(10000));
  EXPECT_LT(t.elapsed(), 5000);
  EXPECT_EQ(panel.state(), ExperimentsPanel::State::Cancelled);
  EXPECT_FALSE(QFileInfo::exists(out + "/summary.csv"));
  for (int r = 0; r < panel.table()->rowCount(); ++r)
    EXPECT_EQ(panel.table()->item(r, ExperimentsPanel::kStatus)->text(), "cancelled");
  EXPECT_TRUE(panel.runButton()->isEnabled());
}

TEST(ExperimentsPanel, ClosingTheWindowDuringAStudyExitsCleanly) {
  QTemporaryDir dir;
  auto window = std::make_unique<MainWindow>();
  window->setQuietErrors(true);
  ASSERT_TRUE(window->openFile(QString::fromStdString(test::bundledPath())));
  window->show();
  ExperimentsPanel* panel = window->experiments();
  ASSERT_TRUE(panel->loadStudy(writeStudy(dir, 1000000, 60)));
  panel->setOutputFolder(dir.filePath("study"));
  ASSERT_TRUE(panel->start());
  ASSERT_TRUE(test::waitFor([&] {
    for (int r = 0; r < panel->table()->rowCount(); ++r)
      if (!panel->table()->item(r, ExperimentsPanel::kEpisodes)->text().isEmpty()) return true;
    return false;
  }));
  QElapsedTimer t;
  t.start();
  EXPECT_TRUE(window->close());
  window.reset();
  EXPECT_LT(t.elapsed(), 5000);
  QTest::qWait(50);
}

// Starts the tiny study with one thread and cancels it once run 0 is done (run 1 trains).
void runUntilFirstDoneThenCancel(ExperimentsPanel& panel, const QString& study,
                                 const QString& out) {
  ASSERT_TRUE(panel.loadStudy(study)) << panel.lastError().toStdString();
  panel.setOutputFolder(out);
  panel.setThreads(1);
  QSignalSpy finished(&panel, &ExperimentsPanel::finished);
  ASSERT_TRUE(panel.start());
  ASSERT_TRUE(test::waitFor([&] { return panel.runState(0) == RunState::Done; }, 60000));
  QTest::mouseClick(panel.cancelButton(), Qt::LeftButton);
  ASSERT_TRUE(finished.count() == 1 || finished.wait(20000));
  ASSERT_EQ(panel.state(), ExperimentsPanel::State::Cancelled) << panel.lastError().toStdString();
}

TEST(ExperimentsPanel, ACancelledStudyResumesWithoutTrainingItsFinishedRunsAgain) {
  QTemporaryDir dir;
  const QString out = dir.filePath("study");
  ExperimentsPanel panel;
  panel.setQuietErrors(true);
  runUntilFirstDoneThenCancel(panel, writeStudy(dir, 20000, 150), out);
  // The message says what to do in the app, not on the command line.
  EXPECT_TRUE(panel.statusText().contains("Resume study")) << panel.statusText().toStdString();
  EXPECT_FALSE(panel.statusText().contains("--")) << panel.statusText().toStdString();
  EXPECT_EQ(panel.runButton()->text(), "Resume study");
  std::vector<int> kept;
  for (int r = 0; r < panel.table()->rowCount(); ++r)
    if (panel.runState(r) == RunState::Done) kept.push_back(r);
  ASSERT_FALSE(kept.empty());
  ASSERT_LT(kept.size(), 4u);
  std::map<int, QDateTime> written;
  for (const int r : kept)
    written[r] =
        QFileInfo(QStringLiteral("%1/runs/%2/summary.json")
                      .arg(out, panel.table()->item(r, ExperimentsPanel::kPoint)->toolTip()))
            .lastModified();

  QSignalSpy finished(&panel, &ExperimentsPanel::finished);
  std::set<int> trained;
  QObject::connect(&panel, &ExperimentsPanel::statusChanged, &panel, [&] {
    for (int r = 0; r < panel.table()->rowCount(); ++r)
      if (panel.runState(r) == RunState::Training) trained.insert(r);
  });
  QTest::mouseClick(panel.runButton(), Qt::LeftButton);
  // The kept runs' curves stay on the plot from the first moment of the resumed study.
  int drawn = 0;
  for (int g = 0; g < panel.curvesPlot()->graphCount(); ++g)
    drawn += panel.curvesPlot()->graph(g)->dataCount();
  EXPECT_GT(drawn, 0) << "the kept runs' curves vanished";
  ASSERT_TRUE(finished.count() == 1 || finished.wait(60000));
  ASSERT_EQ(panel.state(), ExperimentsPanel::State::Finished) << panel.lastError().toStdString();
  for (const int r : kept) {
    EXPECT_EQ(trained.count(r), 0u) << "run " << r << " was trained again";
    EXPECT_EQ(QFileInfo(QStringLiteral("%1/runs/%2/summary.json")
                            .arg(out, panel.table()->item(r, ExperimentsPanel::kPoint)->toolTip()))
                  .lastModified(),
              written[r]);
  }
  EXPECT_FALSE(trained.empty());
  EXPECT_EQ(readLines(out + "/summary.csv").size(), 5);
  for (int r = 0; r < panel.table()->rowCount(); ++r) EXPECT_EQ(panel.runState(r), RunState::Done);
  QSettings().remove("experiments");
}

TEST(ExperimentsPanel, ReopeningShowsTheResultsOfTheLastStudy) {
  QTemporaryDir dir;
  const QString out = dir.filePath("study");
  const QString study = writeStudy(dir, 20, 150);
  QStringList greedy;
  {
    ExperimentsPanel panel;
    panel.setQuietErrors(true);
    ASSERT_TRUE(panel.loadStudy(study));
    panel.setOutputFolder(out);
    QSignalSpy finished(&panel, &ExperimentsPanel::finished);
    ASSERT_TRUE(panel.start());
    ASSERT_TRUE(finished.count() == 1 || finished.wait(60000));
    ASSERT_EQ(panel.state(), ExperimentsPanel::State::Finished) << panel.lastError().toStdString();
    for (int r = 0; r < 4; ++r)
      greedy << panel.table()->item(r, ExperimentsPanel::kGreedySteps)->text();
  }
  ExperimentsPanel reopened;  // as the app starts: the last study and folder
  ASSERT_TRUE(reopened.plan());
  EXPECT_EQ(reopened.plan()->name(), "tiny");
  EXPECT_EQ(reopened.outputFolder(), out);
  ASSERT_EQ(reopened.table()->rowCount(), 4);
  for (int r = 0; r < 4; ++r) {
    EXPECT_EQ(reopened.runState(r), RunState::Done);
    EXPECT_EQ(reopened.table()->item(r, ExperimentsPanel::kStatus)->text(), "done");
    EXPECT_EQ(reopened.table()->item(r, ExperimentsPanel::kGreedySteps)->text(), greedy[r]);
  }
  EXPECT_EQ(reopened.curvesPlot()->graphCount(), 2);
  EXPECT_EQ(reopened.curvesPlot()->graph(0)->dataCount(), 20);
  EXPECT_TRUE(reopened.statusText().contains(out)) << reopened.statusText().toStdString();
  // Another, empty folder: its status and rows, not the last folder's.
  const QString elsewhere = dir.filePath("elsewhere");
  reopened.setOutputFolder(elsewhere);
  EXPECT_TRUE(reopened.statusText().contains(elsewhere)) << reopened.statusText().toStdString();
  EXPECT_FALSE(reopened.statusText().contains(out)) << reopened.statusText().toStdString();
  for (int r = 0; r < 4; ++r) EXPECT_NE(reopened.runState(r), RunState::Done);
  EXPECT_EQ(reopened.runButton()->text(), "Run study");
  QSettings().remove("experiments");  // the other tests start from the bundled study
}

TEST(ExperimentsPanel, ClosingDuringAStudyWritesTheSummaryOfTheFinishedRuns) {
  QTemporaryDir dir;
  const QString out = dir.filePath("study");
  ExperimentsPanel panel;
  panel.setQuietErrors(true);  // closing does not ask
  ASSERT_TRUE(panel.loadStudy(writeStudy(dir, 20000, 150)));
  panel.setOutputFolder(out);
  panel.setThreads(1);
  ASSERT_TRUE(panel.start());
  ASSERT_TRUE(test::waitFor([&] { return panel.runState(0) == RunState::Done; }, 60000))
      << panel.statusText().toStdString() << " " << panel.lastError().toStdString();
  EXPECT_TRUE(panel.confirmClose());
  const QStringList lines = readLines(out + "/summary.csv");
  ASSERT_GE(lines.size(), 2);
  EXPECT_LT(lines.size(), 5);
  EXPECT_TRUE(lines[1].startsWith("base_epsilon_0.05_seed1,")) << lines[1].toStdString();
  QSettings().remove("experiments");
}

// The wheel over a box without focus leaves its value alone (it changed the study's episodes
// or seeds while the user scrolled past), as in the training panel.
TEST(ExperimentsPanel, TheWheelOverAnUnfocusedBoxChangesNothing) {
  ExperimentsPanel panel;
  panel.resize(900, 600);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  const QList<QSpinBox*> boxes = panel.findChildren<QSpinBox*>();
  ASSERT_GE(boxes.size(), 3);
  for (QSpinBox* box : boxes) {
    ASSERT_FALSE(box->hasFocus());
    const int before = box->value();
    QWheelEvent wheel(QPointF(5, 5), box->mapToGlobal(QPointF(5, 5)), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(box, &wheel);
    EXPECT_EQ(box->value(), before) << box->toolTip().toStdString();
  }
}

TEST(ExperimentsPanel, ALongStatusDoesNotMoveTheButtons) {
  ExperimentsPanel panel;
  panel.setQuietErrors(true);
  panel.resize(1024, 600);
  panel.show();
  QTest::qWait(20);
  const QPoint run = panel.runButton()->mapTo(&panel, QPoint());
  const QPoint cancel = panel.cancelButton()->mapTo(&panel, QPoint());
  EXPECT_FALSE(
      panel.loadStudy(QString("/no/such/folder/") + QString("very_long_name_").repeated(20)));
  QTest::qWait(20);
  EXPECT_EQ(panel.runButton()->mapTo(&panel, QPoint()), run);
  EXPECT_EQ(panel.cancelButton()->mapTo(&panel, QPoint()), cancel);
}

TEST(ExperimentsPanel, TheTableShowsEveryColumnInAWindowOf1024x700) {
  MainWindow window;
  window.setQuietErrors(true);
  window.resize(1024, 700);
  window.show();
  ExperimentsPanel* panel = window.experiments();
  for (QWidget* w = panel; w; w = w->parentWidget())
    if (auto* dock = qobject_cast<QDockWidget*>(w)) dock->raise();
  QTest::qWait(50);
  QTableWidget* table = panel->table();
  ASSERT_TRUE(table->isVisible());
  EXPECT_LE(table->horizontalHeader()->length(), table->viewport()->width())
      << "header " << table->horizontalHeader()->length() << " px, view "
      << table->viewport()->width() << " px";
  EXPECT_GE(table->horizontalHeader()->sectionSize(ExperimentsPanel::kPoint), 80);
}

// At the usual 1500x950 the curves have the dock's height beside the table, their legend is
// beside the axes instead of over them, and the seeds box shows "as the study" whole.
TEST(ExperimentsPanel, AtTheUsualSizeTheCurvesHaveRoomAndTheirLegendCoversNoAxis) {
  MainWindow window;
  window.setQuietErrors(true);
  window.resize(1500, 950);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ExperimentsPanel* panel = window.experiments();
  for (QWidget* w = panel; w; w = w->parentWidget())
    if (auto* dock = qobject_cast<QDockWidget*>(w)) dock->raise();
  QTest::qWait(50);
  QCustomPlot* plot = panel->curvesPlot();
  ASSERT_TRUE(plot->isVisible());
  plot->replot();
  const QRect axes = plot->axisRect()->rect();
  EXPECT_GE(axes.height(), 110) << "the curves' axes are " << axes.height() << " px tall";
  ASSERT_TRUE(plot->legend->visible());
  EXPECT_FALSE(plot->legend->outerRect().intersects(axes)) << "the legend covers the axes";
  QTableWidget* table = panel->table();
  EXPECT_LE(table->horizontalHeader()->length(), table->viewport()->width());
  EXPECT_GE(table->viewport()->height(), 3 * table->verticalHeader()->defaultSectionSize());
  for (QSpinBox* box : panel->findChildren<QSpinBox*>()) {
    EXPECT_GE(box->width(), box->sizeHint().width())
        << box->toolTip().toStdString() << ": " << box->text().toStdString() << " is clipped";
    const QRect at(box->mapTo(panel, QPoint(0, 0)), box->size());
    for (QLabel* label : panel->findChildren<QLabel*>()) {
      if (!label->isVisible()) continue;
      EXPECT_FALSE(QRect(label->mapTo(panel, QPoint(0, 0)), label->size()).intersects(at))
          << box->toolTip().toStdString() << " covers the label " << label->text().toStdString();
    }
  }
}

TEST(ExperimentsPanel, AFolderOfTheUsersFilesIsRefusedInTheAppsWords) {
  QTemporaryDir dir;
  ExperimentsPanel panel;
  panel.setQuietErrors(true);
  ASSERT_TRUE(panel.loadStudy(writeStudy(dir, 20, 150))) << panel.lastError().toStdString();
  const QString out = dir.filePath("mine");
  ASSERT_TRUE(QDir().mkpath(out));
  QFile notes(out + "/notes.txt");
  ASSERT_TRUE(notes.open(QIODevice::WriteOnly));
  notes.write("my notes\n");
  notes.close();
  panel.setOutputFolder(out);
  QSignalSpy finished(&panel, &ExperimentsPanel::finished);
  if (panel.start()) {
    ASSERT_TRUE(finished.count() == 1 || finished.wait(60000));
  }
  EXPECT_EQ(panel.state(), ExperimentsPanel::State::Failed);
  const QString error = panel.lastError();
  EXPECT_TRUE(error.contains(QStringLiteral("choose another output folder")))
      << error.toStdString();
  EXPECT_FALSE(error.contains(QStringLiteral("--"))) << error.toStdString();  // no CLI flags
  EXPECT_TRUE(QFile::exists(out + "/notes.txt"));
  EXPECT_EQ(QDir(out).entryList(QDir::NoDotAndDotDot | QDir::AllEntries).size(), 1);
}

}  // namespace
}  // namespace oceanrl::ui
