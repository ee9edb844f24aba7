// SPDX-License-Identifier: GPL-3.0-or-later
// Data files are read off the GUI thread: the window shows and answers while a file loads,
// Cancel keeps the field shown, a result after Cancel is dropped, every load path uses the
// worker, and a failure is one message in the user's words.
#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMimeData>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QThread>
#include <QUrl>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
#include <new>
#include <thread>
#include <vector>

#include "AppStart.h"
#include "Errors.h"
#include "FieldLoader.h"
#include "HostileFiles.h"
#include "LoadIndicator.h"
#include "MainWindow.h"
#include "SettingsStore.h"
#include "StartupGuard.h"
#include "UiTestSupport.h"

namespace oceanrl::ui {
namespace {

using namespace std::chrono_literals;

const QString kGlorys =
    QStringLiteral(OCEANRL_SOURCE_DIR "/data/glorys12_north_atlantic_zlevels_2012.nc");

QString bundled() { return QString::fromStdString(test::bundledPath()); }

// A load hook that holds every load of a file named `name` until the load is cancelled or
// `release` is set: a file that hangs the library, as an HDF5 group cycle or a deflate bomb
// does when read in the app's process.
struct Hang {
  QString name;
  std::atomic<bool> release{false};
  std::atomic<int> entered{0};
};

FieldLoadHook hangOn(const std::shared_ptr<Hang>& hang) {
  return [hang](const FieldLoadRequest& r, const std::atomic<bool>& cancelled) {
    if (QFileInfo(r.path).fileName() != hang->name) return;
    ++hang->entered;
    while (!cancelled && !hang->release) std::this_thread::sleep_for(5ms);
  };
}

// The saved state of a user whose last data file is `path`.
void saveLastFile(const QString& path) {
  RunSettings s = SettingsStore::firstStartSettings();
  s.data.path = path.toStdString();
  SettingsStore::saveRun(s);
  QSettings().sync();
}

class FieldLoading : public ::testing::Test {
 protected:
  void SetUp() override {
    QSettings().clear();
    QFile::remove(StartupGuard::markerPath());
  }
  void TearDown() override {
    StartupGuard::finish();
    setFieldLoadHook({});
    QSettings().clear();
    QFile::remove(StartupGuard::markerPath());
  }
  QTemporaryDir dir;
};

// The last file hangs the reader: the window appears at once, says it is loading, answers
// events, and Cancel gives a usable app; the restore counts as finished (the marker goes).
TEST_F(FieldLoading, TheWindowAppearsWhileTheLastFileHangsAndCancelKeepsTheAppUsable) {
  const QString last = dir.filePath("hangs.nc");
  ASSERT_TRUE(QFile::copy(bundled(), last));
  saveLastFile(last);
  auto hang = std::make_shared<Hang>();
  hang->name = "hangs.nc";
  setFieldLoadHook(hangOn(hang));

  QElapsedTimer sinceStart;
  sinceStart.start();
  std::unique_ptr<MainWindow> window = openAppWindow({});
  window->setQuietErrors(true);
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  const qint64 shownMs = sinceStart.elapsed();
  RecordProperty("window_shown_ms", static_cast<int>(shownMs));
  EXPECT_LT(shownMs, 3000);
  ASSERT_TRUE(test::waitFor([&] { return hang->entered.load() == 1; }, 5000));
  EXPECT_TRUE(window->isLoading());
  EXPECT_TRUE(window->restoring());
  EXPECT_TRUE(window->loadIndicator()->isVisible());
  EXPECT_TRUE(window->loadIndicator()->text().contains("hangs.nc"))
      << window->loadIndicator()->text().toStdString();
  EXPECT_TRUE(QFileInfo::exists(StartupGuard::markerPath()));  // still reopening

  // The event loop answers while the file loads: ten 20 ms waits take well under 2 s.
  QElapsedTimer answering;
  answering.start();
  for (int k = 0; k < 10; ++k) QTest::qWait(20);
  EXPECT_LT(answering.elapsed(), 2000);
  EXPECT_TRUE(window->isLoading());

  QTest::mouseClick(window->loadIndicator()->cancelButton(), Qt::LeftButton);
  EXPECT_FALSE(window->isLoading());
  EXPECT_FALSE(window->restoring());
  EXPECT_FALSE(window->loadIndicator()->isVisible());
  EXPECT_FALSE(QFileInfo::exists(StartupGuard::markerPath()));
  EXPECT_TRUE(window->statusBar()->currentMessage().contains("cancelled"))
      << window->statusBar()->currentMessage().toStdString();
  // Usable: another file opens and shows.
  ASSERT_TRUE(window->openFile(bundled())) << window->lastError().toStdString();
  EXPECT_TRUE(window->field());
  EXPECT_TRUE(window->currentFile().endsWith("caroms_scb_san_pedro_bay_surface_20220101.nc"));
}

// Cancel keeps the field shown; the load's result, when the library returns at last, is
// dropped.
TEST_F(FieldLoading, ACancelledLoadKeepsTheFieldAndItsLateResultIsDropped) {
  auto window = test::firstStartWindow<MainWindow>();
  ASSERT_TRUE(window->field());
  const auto before = window->field();
  const QString file = window->currentFile();
  const QString late = dir.filePath("late.nc");
  ASSERT_TRUE(QFile::copy(kGlorys, late));
  auto hang = std::make_shared<Hang>();
  hang->name = "late.nc";
  hang->release = false;
  // Held until released, whether cancelled or not: the library returns after the Cancel.
  setFieldLoadHook([hang](const FieldLoadRequest& r, const std::atomic<bool>&) {
    if (QFileInfo(r.path).fileName() != hang->name) return;
    ++hang->entered;
    while (!hang->release) std::this_thread::sleep_for(5ms);
  });
  window->requestOpen(late);
  ASSERT_TRUE(test::waitFor([&] { return hang->entered.load() == 1; }, 5000));
  ASSERT_TRUE(window->cancelLoad());
  EXPECT_EQ(window->field(), before);
  hang->release = true;
  ASSERT_TRUE(test::waitFor([&] { return window->loader()->runningThreads() == 0; }, 20000));
  QTest::qWait(50);  // any queued result is delivered now
  EXPECT_EQ(window->field(), before);
  EXPECT_EQ(window->currentFile(), file);
  EXPECT_FALSE(window->isLoading());
}

// Start-up, File > Open, the recent files, a drop and the depth box all read on a worker
// thread, never on the GUI thread.
TEST_F(FieldLoading, EveryLoadPathReadsOffTheGuiThread) {
  struct Seen {
    std::mutex mutex;
    std::vector<std::pair<QString, bool>> loads;  // path, on the GUI thread
  };
  auto seen = std::make_shared<Seen>();
  QThread* gui = QCoreApplication::instance()->thread();
  setFieldLoadHook([seen, gui](const FieldLoadRequest& r, const std::atomic<bool>&) {
    const std::lock_guard<std::mutex> lock(seen->mutex);
    seen->loads.emplace_back(QFileInfo(r.path).fileName(), QThread::currentThread() == gui);
  });
  const QString z = dir.filePath("z.nc");
  ASSERT_TRUE(QFile::copy(kGlorys, z));
  saveLastFile(z);
  auto window = std::make_unique<MainWindow>();  // start-up: the last file
  window->setQuietErrors(true);
  window->loadSettings();
  ASSERT_TRUE(test::waitFor([&] { return !window->restoring(); }));
  ASSERT_TRUE(window->currentFile().endsWith("z.nc")) << window->lastError().toStdString();
  ASSERT_TRUE(window->openFile(bundled()));  // File > Open
  // Open recent: the z-level file again.
  QMenu* recent = nullptr;
  for (QMenu* m : window->menuBar()->findChildren<QMenu*>())
    if (m->title() == QObject::tr("Open &recent")) recent = m;
  ASSERT_TRUE(recent);
  QAction* zEntry = nullptr;
  for (QAction* a : recent->actions())
    if (a->text() == "z.nc") zEntry = a;
  ASSERT_TRUE(zEntry);
  QSignalSpy ended(window.get(), &MainWindow::loadEnded);
  zEntry->trigger();
  ASSERT_TRUE(ended.wait(20000));
  EXPECT_TRUE(window->currentFile().endsWith("z.nc"));
  // The depth box of the z-level file.
  ASSERT_GT(window->depthBox()->count(), 1);
  window->depthBox()->setCurrentIndex(1);
  emit window->depthBox()->activated(1);
  ASSERT_TRUE(ended.wait(20000));
  EXPECT_FALSE(window->field()->origin().surface);
  // A file dropped on the window.
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(bundled())});
  // As a drag: the window accepts the entering drag, then the drop.
  QDragEnterEvent enter(QPoint(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(window.get(), &enter);
  EXPECT_TRUE(enter.isAccepted());
  QDropEvent drop(QPointF(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(window.get(), &drop);
  ASSERT_TRUE(ended.wait(20000));
  EXPECT_TRUE(window->currentFile().endsWith("caroms_scb_san_pedro_bay_surface_20220101.nc"));

  const std::lock_guard<std::mutex> lock(seen->mutex);
  std::vector<QString> names;
  for (const auto& [name, onGui] : seen->loads) {
    names.push_back(name);
    EXPECT_FALSE(onGui) << name.toStdString() << " was read on the GUI thread";
  }
  const QString scb = QFileInfo(bundled()).fileName();
  EXPECT_EQ(names, (std::vector<QString>{"z.nc", scb, "z.nc", "z.nc", scb}));
}

// A file of the top two s-levels serves a few metres: the depth box offers only depths with
// data (it offered 5 to 1000 m, every one of them no data), and each one loads with water.
TEST_F(FieldLoading, TheDepthBoxOffersOnlyTheDepthsTheFileServes) {
  auto window = test::firstStartWindow<MainWindow>();
  window->setQuietErrors(true);
  const QString his = QString::fromStdString((std::filesystem::path(OCEANRL_SOURCE_DIR) / "data" /
                                              "roms_wcofs_ncal_offshore_his_20220728.nc")
                                                 .string());
  ASSERT_TRUE(window->openFile(his)) << window->lastError().toStdString();
  QComboBox* depth = window->depthBox();
  ASSERT_GT(depth->count(), 1) << "the file serves the top metres";
  QSignalSpy ended(window.get(), &MainWindow::loadEnded);
  for (int k = 1; k < depth->count(); ++k) {
    const double metres = depth->itemData(k).toDouble();
    EXPECT_LE(metres, 2.3 + 1e-9) << depth->itemText(k).toStdString();
    depth->setCurrentIndex(k);
    emit depth->activated(k);
    ASSERT_TRUE(ended.wait(20000)) << depth->itemText(k).toStdString();
    ASSERT_TRUE(window->field());
    EXPECT_FALSE(window->field()->origin().surface);
    const auto* water = window->field()->waterData();
    const std::size_t nodes = std::size_t(window->field()->nx()) * window->field()->ny();
    EXPECT_GT(std::count(water, water + nodes, std::uint8_t(1)), 0)
        << depth->itemText(k).toStdString()
        << " has no water: " << window->lastError().toStdString();
  }
}

// A damaged netCDF-4 chunk: one message naming the file in the user's words, never
// "NetCDF: HDF error / file: ncVar.cpp line:1650"; the field shown stays.
TEST_F(FieldLoading, ADamagedChunkIsOneMessageWithoutLibraryText) {
  auto window = test::firstStartWindow<MainWindow>();
  const auto before = window->field();
  const QString damaged = dir.filePath("damaged-chunk.nc");
  test::writeDeflatedCopy(test::bundledPath(), damaged.toStdString());
  test::damageMiddle(damaged);
  EXPECT_FALSE(window->openFile(damaged));
  const QString error = window->lastError();
  EXPECT_TRUE(error.contains(damaged)) << error.toStdString();
  EXPECT_TRUE(error.contains("damaged")) << error.toStdString();
  for (const char* library : {"NetCDF:", "HDF", "ncVar.cpp", "line:"})
    EXPECT_FALSE(error.contains(library)) << error.toStdString();
  EXPECT_FALSE(hasLibraryText(window->statusBar()->currentMessage()));
  EXPECT_EQ(window->field(), before);
}

// What a reader throws becomes the user's words: the program's own messages pass, library
// text and raw exceptions do not (a folder named HDF5 in the path is not library text).
TEST(FieldLoadMessages, OnlyTheProgramsOwnWordsReachTheUser) {
  const QString path = "/data/HDF5 runs/m.nc";
  auto textOf = [&](auto thrower) {
    try {
      thrower();
    } catch (...) {
      return loadFailureText(path);
    }
    return QString();
  };
  const QString own = path + ": the time dimension 'time' is empty";
  EXPECT_EQ(textOf([&] { throw DataError(own.toStdString()); }), own);
  const QString lib = textOf([&] {
    throw DataError((path + ": cannot read variable 'u': NetCDF: HDF error\nfile: ncVar.cpp "
                            " line:1650")
                        .toStdString());
  });
  EXPECT_TRUE(lib.contains(path));
  EXPECT_FALSE(hasLibraryText(QString(lib).remove(path))) << lib.toStdString();
  EXPECT_TRUE(textOf([] { throw std::bad_alloc(); }).contains("memory"));
  EXPECT_TRUE(
      textOf([] { throw std::runtime_error("basic_filebuf::xsgetn error"); }).contains("damaged"));
  EXPECT_TRUE(textOf([] { throw 7; }).contains(path));
  for (const char* text : {"NetCDF: HDF error", "file: ncVar.cpp  line:1650", "H5Dread failed",
                           "HDF5-DIAG: Error detected", "NativeSlice"})
    EXPECT_TRUE(hasLibraryText(text)) << text;
  EXPECT_FALSE(hasLibraryText("m.nc: model times are not strictly increasing (time 3)"));
}

// A last data file the reader refuses (a file that crashed or hung the library, refused by
// the reader's child process): the window opens on the bundled field and says why.
TEST_F(FieldLoading, ARefusedLastFileOpensTheBundledFieldAndSaysWhy) {
  const QString last = dir.filePath("crashes-the-library.nc");
  ASSERT_TRUE(QFile::copy(bundled(), last));
  saveLastFile(last);
  setFieldLoadHook([](const FieldLoadRequest& r, const std::atomic<bool>&) {
    if (r.path.endsWith("crashes-the-library.nc"))
      throw DataError(r.path.toStdString() +
                      ": the netCDF library crashed reading this file (it is damaged)");
  });
  std::unique_ptr<MainWindow> window = openAppWindow({});
  window->setQuietErrors(true);
  ASSERT_TRUE(test::waitFor([&] { return !window->restoring(); }));
  ASSERT_TRUE(window->field());
  EXPECT_TRUE(window->currentFile().endsWith("caroms_scb_san_pedro_bay_surface_20220101.nc"));
  EXPECT_TRUE(window->lastError().contains("crashes-the-library.nc"))
      << window->lastError().toStdString();
  EXPECT_FALSE(QFileInfo::exists(StartupGuard::markerPath()));
}

}  // namespace
}  // namespace oceanrl::ui
