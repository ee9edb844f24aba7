// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <optional>

#include "sim/Settings.h"

namespace oceanrl::ui {

class TrainingPanel;

// The app's persistence, in QSettings: the run settings as one JSON value (config.json's
// format, core/io/ConfigJson.h: data file, slice and hour, mission, vehicle, learner) and the
// window's own state (geometry, docks, recent files, map layers).
//
// It also keeps the full settings last shown in the panel, so a value the panel's boxes
// would round (a value with more decimals than its box shows) is not changed between
// the panel and a run: fromPanel() is the panel's values over the full settings, for every
// value the user has not changed since.
//
// Threading: GUI thread only.
class SettingsStore {
 public:
  struct WindowState {
    QByteArray geometry, dockState;
    QStringList recent;
    bool currents = true, policy = false, value = false;
    int flow = 0;  // View > Flow: 0 arrows, 1 streamlines, 2 particles
  };

  // The saved run settings; nullopt on a first start. A saved value that cannot be read
  // (not JSON, nested too deep, settings of another version) is removed and nullopt
  // returned, with the reason in *problem, or on stderr when problem is null.
  static std::optional<RunSettings> loadRun(QString* problem = nullptr);
  static void saveRun(const RunSettings& s);
  static WindowState loadWindow();
  static void saveWindow(const WindowState& w);
  // `recent` with `path` first, at most 8 files.
  static QStringList withRecent(QStringList recent, const QString& path);
  // The data file to open: the saved one if it still exists, else the bundled one.
  static QString fileToOpen(const std::optional<RunSettings>& saved, const QString& bundled);
  // What the app starts with when nothing is saved: the core's best preset.
  static RunSettings firstStartSettings();

  // Shows `full` in the panel and remembers it.
  void applyToPanel(TrainingPanel* panel, const RunSettings& full);
  // The panel's vehicle, episode and learner values; where the panel shows a value of the
  // settings last applied only rounded and the user left it alone, that value.
  RunSettings fromPanel(const TrainingPanel& panel) const;

 private:
  std::optional<RunSettings> full_;   // as applied
  std::optional<RunSettings> shown_;  // as the panel gave it back right after
};

}  // namespace oceanrl::ui
