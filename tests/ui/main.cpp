// SPDX-License-Identifier: GPL-3.0-or-later
// Entry of the UI tests: one QApplication (offscreen unless a platform is set) for all tests.
#include <gtest/gtest.h>

#include <QApplication>
#include <QSettings>
#include <QTemporaryDir>

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  // Each test process gets its own settings folder: ctest runs tests in parallel, and one
  // process clearing shared settings would break another's persistence test.
  QTemporaryDir configHome;
  qputenv("XDG_CONFIG_HOME", configHome.path().toLocal8Bit());
  QApplication app(argc, argv);
  // Never touch the user's own settings.
  QApplication::setOrganizationName("oceanrl-tests");
  QApplication::setApplicationName("oceanrl-ui-tests");
  QSettings().clear();
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
