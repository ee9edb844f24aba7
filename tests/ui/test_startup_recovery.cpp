// SPDX-License-Identifier: GPL-3.0-or-later
// After a start that did not finish, the app offers to start clean: the saved state is
// moved aside to a backup (never deleted) and the app opens with its defaults; "Try again"
// reopens the saved state. `oceanrl --clean-start` / `--reset` do the same from the
// command line.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QProcess>
#include <QProcessEnvironment>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QUrl>
#include <atomic>
#include <memory>
#include <mutex>

#include "../cli/CliRunner.h"
#include "AppStart.h"
#include "FieldLoader.h"
#include "HostileFiles.h"
#include "MainWindow.h"
#include "SettingsStore.h"
#include "StartupGuard.h"
#include "TrainingPanel.h"
#include "UiTestSupport.h"

namespace oceanrl::ui {
namespace {

QString bundled() { return QString::fromStdString(test::bundledPath()); }

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeFile(const QString& path, const QByteArray& bytes) {
  QDir().mkpath(QFileInfo(path).absolutePath());
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(bytes);
}

// The marker a start leaves when it dies while reopening `path` (pid: a process long gone).
void leaveMarker(const char* restoring, const QString& path) {
  writeFile(StartupGuard::markerPath(), QByteArray("pid=999999999\nrestoring=") + restoring +
                                            "\npath=" + QUrl::toPercentEncoding(path) + "\n");
}

// Answers the start-clean question with the button named `button` ("startClean" or
// "tryAgain") once it shows; *asked receives its text.
void answerStartClean(const char* button, QString* asked) {
  auto* timer = new QTimer;
  timer->setInterval(20);
  QObject::connect(timer, &QTimer::timeout, [timer, button, asked] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box || box->objectName() != "startCleanQuestion") return;
    *asked = box->text();
    if (auto* b = box->findChild<QPushButton*>(button)) b->click();
    timer->stop();
    timer->deleteLater();
  });
  timer->start();
}

QStringList backupsOf(const QString& settings) {
  const QFileInfo s(settings);
  return s.dir().entryList({s.fileName() + ".backup-*"}, QDir::Files);
}

class StartClean : public ::testing::Test {
 protected:
  void SetUp() override {
    QSettings().clear();
    QSettings().sync();
    clearBackups();
    QFile::remove(StartupGuard::markerPath());
    // A user's saved state: the last file (a copy of the bundled one) and 1234 episodes.
    last = dir.filePath("last.nc");
    ASSERT_TRUE(QFile::copy(bundled(), last));
    RunSettings s = SettingsStore::firstStartSettings();
    s.learner.episodes = 1234;
    s.data.path = last.toStdString();
    SettingsStore::saveRun(s);
    QSettings().sync();
    planted = readAll(StartupGuard::settingsPath());
    ASSERT_FALSE(planted.isEmpty());
  }
  void TearDown() override {
    StartupGuard::finish();
    setFieldLoadHook({});
    QSettings().clear();
    clearBackups();
    QFile::remove(StartupGuard::markerPath());
  }
  void clearBackups() {
    const QFileInfo s(StartupGuard::settingsPath());
    for (const QString& b : backupsOf(s.filePath())) QFile::remove(s.dir().filePath(b));
  }
  QTemporaryDir dir;
  QString last;
  QByteArray planted;
};

TEST_F(StartClean, TheSettingsPathIsTheFileQSettingsWrites) {
  EXPECT_EQ(StartupGuard::settingsPath(), QSettings().fileName());
  EXPECT_EQ(QFileInfo(StartupGuard::markerPath()).dir(), QFileInfo(QSettings().fileName()).dir());
}

// A previous start died while reopening the last file (its marker is left): the next start
// asks, naming the file; Start clean moves the saved state aside, byte for byte, and opens
// with the defaults.
TEST_F(StartClean, AnUnfinishedStartAsksAndStartCleanKeepsTheStateInABackup) {
  leaveMarker("file", last);
  QString asked;
  answerStartClean("startClean", &asked);
  std::unique_ptr<MainWindow> window = openAppWindow({});
  window->setQuietErrors(true);
  EXPECT_TRUE(asked.contains("oceanrl did not start last time while reopening " + last))
      << asked.toStdString();
  ASSERT_TRUE(test::waitFor([&] { return !window->restoring(); }));
  const QStringList backups = backupsOf(StartupGuard::settingsPath());
  ASSERT_EQ(backups.size(), 1) << backups.join(' ').toStdString();
  const QString backup = QFileInfo(StartupGuard::settingsPath()).dir().filePath(backups[0]);
  EXPECT_EQ(readAll(backup), planted);
  EXPECT_EQ(window->panel()->settings().learner.episodes,
            SettingsStore::firstStartSettings().learner.episodes);
  EXPECT_TRUE(window->currentFile().endsWith("caroms_scb_san_pedro_bay_surface_20220101.nc"));
  EXPECT_TRUE(window->statusBar()->currentMessage().contains(backup))
      << window->statusBar()->currentMessage().toStdString();
  EXPECT_FALSE(QFileInfo::exists(StartupGuard::markerPath()));
  // The state written on exit is the clean one; the backup is untouched.
  window->close();
  EXPECT_EQ(readAll(backup), planted);
  EXPECT_FALSE(SettingsStore::loadRun()->data.path == last.toStdString());
}

TEST_F(StartClean, TryAgainReopensTheSavedState) {
  leaveMarker("settings", QString());
  QString asked;
  answerStartClean("tryAgain", &asked);
  std::unique_ptr<MainWindow> window = openAppWindow({});
  window->setQuietErrors(true);
  EXPECT_TRUE(asked.contains("while reopening the saved settings")) << asked.toStdString();
  ASSERT_TRUE(test::waitFor([&] { return !window->restoring(); }));
  EXPECT_EQ(window->panel()->settings().learner.episodes, 1234);
  EXPECT_EQ(window->currentFile(), QFileInfo(last).absoluteFilePath());
  EXPECT_TRUE(backupsOf(StartupGuard::settingsPath()).isEmpty());
  EXPECT_FALSE(QFileInfo::exists(StartupGuard::markerPath()));
}

TEST_F(StartClean, TheCleanStartOptionMovesTheStateAsideWithoutAsking) {
  std::unique_ptr<MainWindow> window = openAppWindow({/*clean=*/true});
  window->setQuietErrors(true);
  ASSERT_TRUE(test::waitFor([&] { return !window->restoring(); }));
  ASSERT_EQ(backupsOf(StartupGuard::settingsPath()).size(), 1);
  EXPECT_NE(window->panel()->settings().learner.episodes, 1234);
}

TEST_F(StartClean, OnlyAMarkerOfAProcessThatIsGoneIsAnUnfinishedStart) {
  EXPECT_FALSE(StartupGuard::unfinishedStart());
  leaveMarker("study", "/x/deep study.json");
  const auto stage = StartupGuard::unfinishedStart();
  ASSERT_TRUE(stage);
  EXPECT_EQ(stage->kind, StartupStage::Kind::Study);
  EXPECT_EQ(stage->path, "/x/deep study.json");
  EXPECT_TRUE(unfinishedStartText(*stage).contains("the study /x/deep study.json"));
  // This process's own start (another window of it starting now) is not a failed one.
  writeFile(StartupGuard::markerPath(),
            "pid=" + QByteArray::number(QCoreApplication::applicationPid()) + "\nrestoring=file\n");
  EXPECT_FALSE(StartupGuard::unfinishedStart());
}

// While the start-up reads the last file, the marker names it; once the restore has
// finished it is gone.
TEST_F(StartClean, TheMarkerNamesWhatTheStartReopens) {
  auto marker = std::make_shared<QByteArray>();
  auto mutex = std::make_shared<std::mutex>();
  setFieldLoadHook([marker, mutex](const FieldLoadRequest&, const std::atomic<bool>&) {
    const std::lock_guard<std::mutex> lock(*mutex);
    if (marker->isEmpty()) *marker = readAll(StartupGuard::markerPath());
  });
  std::unique_ptr<MainWindow> window = openAppWindow({});
  window->setQuietErrors(true);
  ASSERT_TRUE(test::waitFor([&] { return !window->restoring(); }));
  const std::lock_guard<std::mutex> lock(*mutex);
  EXPECT_TRUE(marker->contains("restoring=file")) << marker->toStdString();
  EXPECT_TRUE(marker->contains(QUrl::toPercentEncoding(QFileInfo(last).absoluteFilePath())));
  EXPECT_FALSE(QFileInfo::exists(StartupGuard::markerPath()));
}

TEST(StartCleanCli, HelpNamesTheCleanStartSwitches) {
  const testing::CliResult r = testing::runCli("--help");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.output.find("--clean-start"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--reset"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("backup"), std::string::npos) << r.output;
}

// The real program with a hostile saved state (a settings value nested 300,000 deep, the
// HDF5 crash file as the last data file): `--clean-start` and `--reset` move it aside
// untouched and the window comes up on the defaults.
TEST(StartCleanCli, CleanStartAndResetMoveAHostileStateAsideAndTheAppComesUp) {
  for (const char* option : {"--clean-start", "--reset"}) {
    SCOPED_TRACE(option);
    QTemporaryDir config;
    const QString conf = config.filePath("oceanrl/oceanrl.conf");
    {
      QSettings hostile(conf, QSettings::IniFormat);
      hostile.setValue("run/settings", test::deepJson(300000));
      hostile.setValue(
          "data/recent",
          QStringList{QStringLiteral(OCEANRL_SOURCE_DIR "/tests/fuzz-regressions/netcdf/"
                                                        "hdf5-dense-link-table-free-crash.nc")});
    }
    const QByteArray planted = readAll(conf);
    ASSERT_GT(planted.size(), 300000);
    QProcess app;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_CONFIG_HOME", config.path());
    env.insert("QT_QPA_PLATFORM", "offscreen");
    app.setProcessEnvironment(env);
    app.start(OCEANRL_EXE, {option});
    ASSERT_TRUE(app.waitForStarted());
    const QString marker = config.filePath("oceanrl/oceanrl.starting");
    auto backups = [&] { return backupsOf(conf); };
    // Up: the state moved aside and the restore finished (the marker gone), still running.
    ASSERT_TRUE(test::waitFor(
        [&] {
          return app.state() != QProcess::Running ||
                 (backups().size() == 1 && !QFileInfo::exists(marker));
        },
        30000));
    ASSERT_EQ(app.state(), QProcess::Running) << app.readAllStandardError().toStdString();
    QTest::qWait(300);
    EXPECT_EQ(app.state(), QProcess::Running);
    app.terminate();
    app.waitForFinished(10000);
    const QStringList found = backups();
    ASSERT_EQ(found.size(), 1);
    EXPECT_EQ(readAll(config.filePath("oceanrl/" + found[0])), planted);
  }
}

}  // namespace
}  // namespace oceanrl::ui
