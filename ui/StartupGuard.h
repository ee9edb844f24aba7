// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <optional>

class QWidget;

namespace oceanrl::ui {

// What a start-up was reopening: the saved settings, the last study or the last data file.
struct StartupStage {
  enum class Kind { Settings, Study, DataFile };
  Kind kind = Kind::Settings;
  QString path;  // the study or data file
  long long pid = 0;
};

// Notices a start-up that did not finish. While the app reopens its last state, a marker
// beside its settings file (oceanrl.conf -> oceanrl.starting) says what it is reopening; it
// is removed once the window is up and the restore finished, and on a clean exit. A marker
// left by a process that no longer runs is a start that crashed or was killed, and the next
// start offers to start clean: the settings file is moved aside to a backup (never deleted)
// and the app opens with its defaults.
//
// Threading: GUI thread only. Only a start guarded by begin() writes the marker, so windows
// made by tests and scripts leave no marker.
class StartupGuard {
 public:
  // The app's settings file (QSettings' file for the organisation and application names).
  static QString settingsPath();
  static QString markerPath();

  // The stage of a start that did not finish: a marker whose process is gone. nullopt when
  // there is none, or when the marker's process still runs (another window starting).
  static std::optional<StartupStage> unfinishedStart();

  // Starts guarding this process's start-up: the marker says "the saved settings".
  static void begin();
  // Says what the start-up reopens now (a no-op unless begin() was called).
  static void restoring(StartupStage::Kind kind, const QString& path = QString());
  // The restore finished, or the app exits cleanly: the marker goes.
  static void finish();
  static bool active();

  // Moves the settings file aside to oceanrl.conf.backup-YYYYMMDD-HHMMSS (the next free
  // name) and leaves the settings empty. Returns the backup's path; empty when nothing was
  // saved, or (with *error) when the move failed, in which case nothing is changed.
  static QString moveSavedStateAside(QString* error);
};

// "oceanrl did not start last time while reopening FILE."
QString unfinishedStartText(const StartupStage& stage);

// Asks whether to start clean after `stage` did not finish (a modal dialog with "Start
// clean" and "Try again"); true = start clean.
bool askStartClean(QWidget* parent, const StartupStage& stage);

}  // namespace oceanrl::ui
