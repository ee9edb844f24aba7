// SPDX-License-Identifier: GPL-3.0-or-later
#include "AppStart.h"

#include <QObject>
#include <QTimer>

#include "MainWindow.h"
#include "StartupGuard.h"

namespace oceanrl::ui {

std::unique_ptr<MainWindow> openAppWindow(const AppStartOptions& options) {
  bool clean = options.clean;
  if (!clean) {
    if (const std::optional<StartupStage> stage = StartupGuard::unfinishedStart())
      clean = askStartClean(nullptr, *stage);
  }
  QString backup, moveError;
  if (clean) backup = StartupGuard::moveSavedStateAside(&moveError);
  StartupGuard::begin();
  auto window = std::make_unique<MainWindow>();
  window->loadSettings();
  window->show();
  // The frame is known once the window manager has framed the window: fit it then.
  for (const int ms : {150, 600})
    QTimer::singleShot(ms, window.get(), [w = window.get()] { w->fitFrameToScreen(); });
  // Said once the restore has finished, so the file's "Opened …" does not hide it.
  QString note;
  if (!moveError.isEmpty())
    note = QObject::tr("Could not start clean: %1").arg(moveError);
  else if (!backup.isEmpty())
    note =
        QObject::tr("Started clean with the defaults: the saved state is kept in %1").arg(backup);
  MainWindow* w = window.get();
  const QStringList files = options.files;
  auto finished = [w, note, files] {
    StartupGuard::finish();
    if (!note.isEmpty()) w->showMessage(note, 60000);
    if (!files.isEmpty()) w->openPaths(files);  // after the last state, which it replaces
  };
  if (!window->restoring())
    finished();
  else
    QObject::connect(w, &MainWindow::restoreFinished, w, finished, Qt::SingleShotConnection);
  return window;
}

}  // namespace oceanrl::ui
