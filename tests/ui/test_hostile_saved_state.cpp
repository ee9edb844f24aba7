// SPDX-License-Identifier: GPL-3.0-or-later
// The app reopens its last state: a hostile saved value (JSON nested 300,000 deep, a deep
// last study file) is dropped with a message, and the app starts.
#include <gtest/gtest.h>

#include <QSettings>
#include <QTemporaryDir>
#include <fstream>
#include <string>

#include "ExperimentsPanel.h"
#include "MainWindow.h"
#include "SettingsStore.h"
#include "UiTestSupport.h"

namespace oceanrl::ui {
namespace {

std::string nested(int depth, bool objects) {
  std::string s;
  for (int k = 0; k < depth; ++k) s += objects ? "{\"a\":" : "[";
  s += "1";
  for (int k = 0; k < depth; ++k) s += objects ? "}" : "]";
  return s;
}

TEST(HostileSavedState, ADeepSavedSettingsValueIsDroppedWithAMessage) {
  for (const bool objects : {false, true}) {
    QSettings().setValue("run/settings", QByteArray::fromStdString(nested(300000, objects)));
    QString problem;
    EXPECT_FALSE(SettingsStore::loadRun(&problem));
    EXPECT_TRUE(problem.contains("JSON nested deeper than 64 levels")) << problem.toStdString();
    EXPECT_TRUE(problem.contains("saved settings")) << problem.toStdString();
    EXPECT_FALSE(QSettings().contains("run/settings"));  // dropped: the next start is clean
  }
  QSettings().setValue("run/settings", QByteArray(R"({"learner": {"alpha": 0.1, "alpha": 0.2}})"));
  QString problem;
  EXPECT_FALSE(SettingsStore::loadRun(&problem));
  EXPECT_TRUE(problem.contains("key 'alpha' appears twice")) << problem.toStdString();
}

TEST(HostileSavedState, TheWindowStartsOnADeepSavedValue) {
  QSettings().setValue("run/settings",
                       QByteArray::fromStdString("{\"learner\": " + nested(300000, true) + "}"));
  {
    MainWindow window;
    window.setQuietErrors(true);
    window.loadSettings();  // as the app starts: the file is read off the GUI thread
    ASSERT_TRUE(test::waitFor([&] { return !window.restoring(); }));
    EXPECT_TRUE(window.field());  // on the bundled file, as on a first start
  }
  EXPECT_FALSE(QSettings().contains("run/settings"));
  QSettings().clear();
}

TEST(HostileSavedState, ADeepLastStudyFileIsNotReopened) {
  QTemporaryDir dir;
  const QString study = dir.filePath("deep.json");
  std::ofstream(study.toStdString())
      << "{\"name\": \"s\", \"base\": " << nested(300000, false) << "}";
  QSettings().setValue("experiments/study", study);
  {
    ExperimentsPanel panel;  // restores the last study as the app starts
    panel.setQuietErrors(true);
    if (panel.plan()) EXPECT_NE(panel.plan()->name(), "s");
  }
  QSettings().remove("experiments");
}

}  // namespace
}  // namespace oceanrl::ui
