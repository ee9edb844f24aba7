// SPDX-License-Identifier: GPL-3.0-or-later
// The app's saves (File > Save policy, the map and plot exports, the learning curve) are
// written whole or not at all: on a full disk they fail with the reason and the previous
// file of that name is kept.
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <QSignalSpy>
#include <QSpinBox>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "MainWindow.h"
#include "TrainingPanel.h"
#include "UiTestSupport.h"
#include "io/PolicyFile.h"

namespace oceanrl::ui {
namespace {
namespace fs = std::filesystem;

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AppSaves, OnAFullDiskEverySaveFailsWithTheReasonAndKeepsThePreviousFile) {
  const fs::path dir =
      fs::temp_directory_path() / ("oceanrl_ui_fulldisk_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=2m") != 0) {
    const int e = errno;
    fs::remove(dir);
    GTEST_SKIP() << "cannot mount a small tmpfs here (" << std::strerror(e)
                 << "); needs root or CAP_SYS_ADMIN";
  }
  struct Unmount {
    fs::path dir;
    ~Unmount() {
      ::umount2(dir.c_str(), MNT_DETACH);
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } unmount{dir};

  MainWindow window;
  window.setQuietErrors(true);
  window.resize(1000, 700);
  ASSERT_TRUE(window.openFile(QString::fromStdString(test::bundledPath())));
  window.panel()->episodesBox()->setValue(20);
  window.panel()->maxStepsBox()->setValue(300);
  QSignalSpy done(&window, &MainWindow::trainingFinished);
  ASSERT_TRUE(window.startTraining());
  ASSERT_TRUE(done.count() == 1 || done.wait(30000));
  ASSERT_TRUE(test::waitFor([&] { return !window.isTraining(); }));

  using Save = bool (MainWindow::*)(const QString&, QString*);
  const std::vector<std::pair<std::string, Save>> saves = {
      {"policy.nc", &MainWindow::savePolicy},      {"map.png", &MainWindow::exportMap},
      {"map.svg", &MainWindow::exportMap},         {"map.pdf", &MainWindow::exportMap},
      {"steps.png", &MainWindow::exportStepsPlot}, {"curve.csv", &MainWindow::exportLearningCurve}};
  std::map<std::string, std::string> before;
  for (const auto& [name, save] : saves) {
    QString error;
    ASSERT_TRUE((window.*save)(QString::fromStdString((dir / name).string()), &error))
        << name << ": " << error.toStdString();
    before[name] = readBytes(dir / name);
    ASSERT_FALSE(before[name].empty()) << name;
  }
  {
    std::ofstream filler(dir / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (filler.write(block.data(), block.size())) {
    }
  }
  for (const auto& [name, save] : saves) {
    QString error;
    EXPECT_FALSE((window.*save)(QString::fromStdString((dir / name).string()), &error)) << name;
    EXPECT_TRUE(error.contains(QString::fromStdString((dir / name).string())))
        << name << ": " << error.toStdString();
    EXPECT_TRUE(error.contains("No space left on device")) << name << ": " << error.toStdString();
    EXPECT_EQ(readBytes(dir / name), before[name]) << name;
  }
  EXPECT_NO_THROW(readPolicyFile((dir / "policy.nc").string()));
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().filename().string()[0], '.') << "left behind: " << e.path();
}

}  // namespace
}  // namespace oceanrl::ui
