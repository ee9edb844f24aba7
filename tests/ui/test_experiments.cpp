// SPDX-License-Identifier: GPL-3.0-or-later
// The Experiments panel as a user drives it: a tiny study (2 values x 2 seeds x 20 episodes)
// runs to completion with a live table whose rows match the written summary.csv; Cancel
// stops a long study; closing the window during a study exits cleanly.
#include <gtest/gtest.h>
#include <qcustomplot.h>

#include <QComboBox>
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>

#include "DataPaths.h"
#include "ExperimentsPanel.h"
#include "MainWindow.h"
#include "UiTestSupport.h"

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

  // The same folder again is refused with a message (its runs hold results).
  QSignalSpy again(&panel, &ExperimentsPanel::finished);
  ASSERT_TRUE(panel.start());
  ASSERT_TRUE(again.count() == 1 || again.wait(20000));
  EXPECT_EQ(panel.state(), ExperimentsPanel::State::Failed);
  EXPECT_TRUE(panel.lastError().contains("already holds results"))
      << panel.lastError().toStdString();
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
  ASSERT_TRUE(test::waitFor([&] {
    for (int r = 0; r < panel.table()->rowCount(); ++r)
      if (panel.table()->item(r, ExperimentsPanel::kStatus)->text() == "training") training = r;
    return training >= 0;
  }));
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

}  // namespace
}  // namespace oceanrl::ui
