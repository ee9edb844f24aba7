// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "io/PathFile.h"
#include "plan/PathCheck.h"

class QMenu;
class QThread;
class QWidget;

namespace oceanrl::ui {

class MapView;

// File > Check a path…: a path another tool wrote (GPX, GeoJSON, KML, waypoint CSV,
// QGroundControl plan) checked against the obstacles and currents of the settings shown, as
// `oceanrl check` does (core/plan/PathCheck). The path is drawn on the map and the check
// shown in a dialog (the status bar only when quiet).
//
// Threading: GUI thread, except the read and the check, which run on a thread of their own
// (a hostile file may take its reader's time limit); a newer check or the window closing
// cancels one still reading.
class PathCheckActions : public QObject {
  Q_OBJECT
 public:
  using FieldOf = std::function<std::shared_ptr<const FlowField>()>;
  using SettingsOf = std::function<RunSettings()>;
  PathCheckActions(FieldOf field, SettingsOf settings, MapView* map, QObject* parent = nullptr);
  ~PathCheckActions() override;
  void addActions(QMenu* file, QWidget* dialogParent);

  // Starts checking `path`; `done` gets the text shown (or the error) and whether the path
  // keeps out of every obstacle.
  using Done = std::function<void(const QString& text, bool clear, bool failed)>;
  void start(const QString& path, Done done);
  // Checks and waits (the window responsive meanwhile); the text is lastText().
  std::optional<bool> checkNow(const QString& path);
  void cancel();
  bool checking() const { return thread_ != nullptr; }
  const QString& lastText() const { return lastText_; }
  void setQuiet(bool quiet) { quiet_ = quiet; }

 private:
  FieldOf field_;
  SettingsOf settings_;
  MapView* map_;
  QThread* thread_ = nullptr;
  std::shared_ptr<std::atomic<bool>> cancelled_;
  std::uint64_t number_ = 0;
  QString lastText_;
  bool quiet_ = false;
  QWidget* dialogParent_ = nullptr;
};

}  // namespace oceanrl::ui
