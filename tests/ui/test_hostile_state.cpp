// SPDX-License-Identifier: GPL-3.0-or-later
// The app survives a hostile saved state, as a user starts it (openAppWindow): a settings
// value nested 300,000 deep, a study file nested as deep as the last study, and data files
// that crash or hang the netCDF library as the last data file.
#include <gtest/gtest.h>

#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QTemporaryDir>
#include <memory>

#include "AppStart.h"
#include "ExperimentsPanel.h"
#include "FieldLoader.h"
#include "HostileFiles.h"
#include "MainWindow.h"
#include "SettingsStore.h"
#include "StartupGuard.h"
#include "TrainingPanel.h"
#include "UiTestSupport.h"
#include "io/ConfigJson.h"

namespace oceanrl::ui {
namespace {

class HostileState : public ::testing::Test {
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
  // The app as a user starts it, up and restored; errors to the status bar.
  std::unique_ptr<MainWindow> start() {
    std::unique_ptr<MainWindow> window = openAppWindow({});
    window->setQuietErrors(true);
    EXPECT_TRUE(test::waitFor([&] { return !window->restoring(); }, 60000));
    return window;
  }
  QTemporaryDir dir;
};

// The saved settings' version is JSON nested 300,000 deep (its message once dumped it, and
// overflowed the stack): the app starts on its defaults.
TEST_F(HostileState, ADeepSettingsValueStartsOnTheDefaults) {
  const std::string text = "{\"version\":" + test::deepJson(300000).toStdString() + "," +
                           settingsToJson(SettingsStore::firstStartSettings()).dump().substr(1);
  test::saveRunSettingsValue(QByteArray::fromStdString(text));
  std::unique_ptr<MainWindow> window = start();
  ASSERT_TRUE(window->field());
  EXPECT_EQ(window->panel()->settings().learner.episodes,
            SettingsStore::firstStartSettings().learner.episodes);
  EXPECT_FALSE(QFileInfo::exists(StartupGuard::markerPath()));
}

// The last study's base settings are JSON nested 300,000 deep: refused; the tab opens a
// bundled study.
TEST_F(HostileState, ADeepLastStudyIsRefusedAndTheTabOpensABundledStudy) {
  const QString deep = dir.filePath("deep-study.json");
  {
    QFile f(deep);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("{\"name\": \"deep\", \"seeds\": 1, \"base\": " + test::deepJson(300000) + "}");
  }
  QSettings().setValue("experiments/study", deep);
  QSettings().sync();
  std::unique_ptr<MainWindow> window = start();
  ASSERT_TRUE(window->field());
  EXPECT_TRUE(window->experiments()->plan().has_value());
  EXPECT_FALSE(QFileInfo::exists(StartupGuard::markerPath()));
}

// The HDF5 file that crashes the library (tests/fuzz-regressions) is the last data file:
// refused with one message (the reader's child process crashes, not the app); the window
// opens on the bundled field.
TEST_F(HostileState, TheHdf5CrashFileAsTheLastFileIsRefused) {
  OCEANRL_SKIP_WITHOUT_READER_PROCESS();
  const QString crash = QStringLiteral(
      OCEANRL_SOURCE_DIR "/tests/fuzz-regressions/netcdf/hdf5-dense-link-table-free-crash.nc");
  ASSERT_TRUE(QFileInfo::exists(crash));
  RunSettings s = SettingsStore::firstStartSettings();
  s.data.path = crash.toStdString();
  SettingsStore::saveRun(s);
  QSettings().sync();
  std::unique_ptr<MainWindow> window = start();
  ASSERT_TRUE(window->field());
  EXPECT_TRUE(window->currentFile().endsWith("caroms_scb_san_pedro_bay_surface_20220101.nc"));
  EXPECT_TRUE(window->lastError().contains("hdf5-dense-link-table-free-crash.nc"))
      << window->lastError().toStdString();
  EXPECT_FALSE(hasLibraryText(window->lastError()));
  EXPECT_FALSE(QFileInfo::exists(StartupGuard::markerPath()));
}

}  // namespace
}  // namespace oceanrl::ui
