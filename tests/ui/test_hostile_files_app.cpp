// SPDX-License-Identifier: GPL-3.0-or-later
// Data files that crash or hang the netCDF library, as the app's last data file (read by
// the reader's child process): the app starts, the window shows at once, the file is
// refused with one message or can be cancelled, and the app stays usable.
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <filesystem>
#include <memory>
#include <optional>

#include "../support/HostileFiles.h"
#include "AppStart.h"
#include "FieldLoader.h"
#include "LoadIndicator.h"
#include "MainWindow.h"
#include "SettingsStore.h"
#include "StartupGuard.h"
#include "UiTestSupport.h"

namespace oceanrl::ui {
namespace {

class HostileLastFile : public ::testing::Test {
 protected:
  void SetUp() override {
    QSettings().clear();
    QFile::remove(StartupGuard::markerPath());
  }
  void TearDown() override {
    StartupGuard::finish();
    QSettings().clear();
    QFile::remove(StartupGuard::markerPath());
  }
  static void saveLastFile(const QString& path) {
    RunSettings s = SettingsStore::firstStartSettings();
    s.data.path = path.toStdString();
    SettingsStore::saveRun(s);
    QSettings().sync();
  }
  // Starts the app on `last`; the window shows within 3 s, whatever the file does. Then the
  // file is either refused (one message naming it, the bundled field shown) or still
  // loading, and Cancel leaves a usable app.
  void startsAndStaysUsable(const QString& last) {
    saveLastFile(last);
    QElapsedTimer t;
    t.start();
    std::unique_ptr<MainWindow> window = openAppWindow({});
    window->setQuietErrors(true);
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    EXPECT_LT(t.elapsed(), 3000);
    QTest::qWait(200);
    if (window->restoring() && window->isLoading() && window->loader()->current()->path == last) {
      QTest::mouseClick(window->loadIndicator()->cancelButton(), Qt::LeftButton);
      EXPECT_FALSE(window->restoring());
      // Cancel kills the reading process: its thread ends at once, not at the time limit.
      QElapsedTimer cancelled;
      cancelled.start();
      EXPECT_TRUE(test::waitFor([&] { return window->loader()->runningThreads() == 0; }, 5000))
          << "the cancelled read still runs after " << cancelled.elapsed() << " ms";
      ASSERT_TRUE(window->openFile(QString::fromStdString(test::bundledPath())))
          << window->lastError().toStdString();
    } else {
      ASSERT_TRUE(test::waitFor([&] { return !window->restoring(); }, 120000));
      EXPECT_TRUE(window->lastError().contains(QFileInfo(last).fileName()))
          << window->lastError().toStdString();
      EXPECT_FALSE(hasLibraryText(window->lastError())) << window->lastError().toStdString();
    }
    EXPECT_TRUE(window->field());
    EXPECT_TRUE(window->currentFile().endsWith("caroms_scb_san_pedro_bay_surface_20220101.nc"));
    EXPECT_FALSE(QFileInfo::exists(StartupGuard::markerPath()));
  }
  QTemporaryDir dir;
};

TEST_F(HostileLastFile, ANetcdf4FileLinkingToItselfIsRefused) {
  OCEANRL_SKIP_WITHOUT_READER_PROCESS();
  const QString f = dir.filePath("self-link.nc");
  testing::writeExternalLinkToSelf(f.toStdString());
  saveLastFile(f);
  std::unique_ptr<MainWindow> window = openAppWindow({});
  window->setQuietErrors(true);
  ASSERT_TRUE(test::waitFor([&] { return !window->restoring(); }, 120000));
  EXPECT_TRUE(window->lastError().contains("self-link.nc")) << window->lastError().toStdString();
  EXPECT_FALSE(hasLibraryText(window->lastError()));
  EXPECT_TRUE(window->field());
}

TEST_F(HostileLastFile, AGroupCycleShowsTheWindowAndLeavesTheAppUsable) {
  OCEANRL_SKIP_WITHOUT_READER_PROCESS();
  const QString f = dir.filePath("group-cycle.nc");
  testing::writeGroupCycle(f.toStdString(), true);
  startsAndStaysUsable(f);
}

TEST_F(HostileLastFile, ADeflateBombShowsTheWindowAndLeavesTheAppUsable) {
  OCEANRL_SKIP_WITHOUT_READER_PROCESS();
  const QString f = dir.filePath("deflate-bomb.nc");
  testing::writeDeflateBomb(f.toStdString(), 16384, 8192);  // 1 GiB of values
  startsAndStaysUsable(f);
}

// File > Load policy reads the file off the GUI thread: a policy file that hangs the netCDF
// library (a group cycle) leaves the window responsive, a newer load or closing the window
// cancels it at once, and a crash file is one message naming it.
TEST_F(HostileLastFile, AHangingPolicyFileLeavesTheWindowResponsiveAndClosable) {
  OCEANRL_SKIP_WITHOUT_READER_PROCESS();
  const QString hang = dir.filePath("policy-cycle.nc");
  testing::writeGroupCycle(hang.toStdString(), true);
  std::unique_ptr<MainWindow> window = openAppWindow({});
  window->setQuietErrors(true);
  ASSERT_TRUE(test::waitFor([&] { return !window->restoring() && window->field(); }, 60000));
  QElapsedTimer t;
  t.start();
  std::optional<bool> outcome;
  window->startPolicyLoad(hang, [&](bool ok) { outcome = ok; });
  EXPECT_LT(t.elapsed(), 500);
  EXPECT_TRUE(window->loadingPolicy());
  // The event loop runs: a timer fires on time while the file is read.
  QElapsedTimer tick;
  tick.start();
  bool fired = false;
  QTimer::singleShot(100, [&] { fired = true; });
  ASSERT_TRUE(test::waitFor([&] { return fired; }, 2000));
  EXPECT_LT(tick.elapsed(), 1000);
  EXPECT_TRUE(window->loadingPolicy());
  EXPECT_FALSE(outcome.has_value());
  // A second load replaces the hanging one at once; it is the crash file, one message.
  const QString crash =
      QString::fromStdString((std::filesystem::path(OCEANRL_SOURCE_DIR) / "tests" /
                              "fuzz-regressions" / "policy" / "hdf5-crash-on-damaged-policy.nc")
                                 .string());
  if (QFileInfo::exists(crash)) {
    t.restart();
    EXPECT_FALSE(window->loadPolicy(crash));
    EXPECT_LT(t.elapsed(), 30000);
    EXPECT_TRUE(window->lastError().contains(QFileInfo(crash).fileName()))
        << window->lastError().toStdString();
    // The program's own words ("the NetCDF/HDF5 library crashed reading this file"), never
    // the library's text.
    for (const char* text : {"NetCDF:", "HDF error", "line:", ".c line", "H5"})
      EXPECT_FALSE(window->lastError().contains(text)) << window->lastError().toStdString();
    EXPECT_EQ(window->lastError().count(QFileInfo(crash).fileName()), 1)
        << window->lastError().toStdString();
    EXPECT_FALSE(outcome.has_value());  // the cancelled load never reports
    window->startPolicyLoad(hang, [&](bool ok) { outcome = ok; });
  }
  // Closing the window while it reads ends the read at once.
  t.restart();
  window->close();
  EXPECT_LT(t.elapsed(), 2000);
  EXPECT_FALSE(window->loadingPolicy());
  EXPECT_EQ(window->loadedPolicy(), nullptr);
}

}  // namespace
}  // namespace oceanrl::ui
