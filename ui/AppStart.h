// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>
#include <memory>

namespace oceanrl::ui {

class MainWindow;

// How the desktop app opens (`oceanrl`, `oceanrl --clean-start`).
struct AppStartOptions {
  // Start with the defaults; the saved state is moved aside to a backup file first.
  bool clean = false;
  // Files to open once the window is up (`oceanrl FILE…`): MainWindow::openPaths.
  QStringList files;
};

// Opens the app's window as a user starts it: when the previous start did not finish
// (StartupGuard), asks whether to start clean; moves the saved state aside when starting
// clean; then, with the start-up guarded, makes the window, reopens the last state
// (loadSettings: its data file is read off the GUI thread) and shows the window. The
// guard's marker goes once the window is up and the restore has finished. Call
// StartupGuard::finish() on exit as well.
std::unique_ptr<MainWindow> openAppWindow(const AppStartOptions& options);

}  // namespace oceanrl::ui
