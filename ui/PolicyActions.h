// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "TrainingController.h"
#include "io/PolicyFile.h"

class QAction;
class QThread;
class QMenu;
class QWidget;

namespace oceanrl::ui {

class FieldSession;

// File > Save policy, Load policy and "Start from the loaded policy": a loaded policy's
// file, its full settings (also those the panel has no widget for) and its greedy replay on
// the session's field and hour, and the run that continues training from its weights.
//
// Threading: GUI thread only, except the policy file's read, which runs on a thread of its
// own (startLoad): a hostile file may take its reader's whole time limit.
class PolicyActions : public QObject {
  Q_OBJECT

 public:
  PolicyActions(const FieldSession* session, TrainingController* training,
                QObject* parent = nullptr);

  // The File menu's Save policy…, Load policy… (dialogs opening in the user's documents
  // folder) and the "Start from the loaded policy" toggle.
  void addActions(QMenu* menu, QWidget* dialogParent);
  // Where Save policy proposes to write: the user's documents folder.
  static QString defaultPath();
  // A policy is loaded and the toggle is on: Start continues from it.
  bool continues() const;
  // What the panel says while continues(): the file and what the policy fixes.
  QString continuesText() const;
  void setContinues(bool on);

  // Save policy: the training controller's learned policy.
  bool save(const QString& path, QString* error);

  struct Loaded {
    RunSettings settings;     // the policy's, with the session's data (file, slice, hour)
    RolloutResult replay;     // its greedy path on the session's field and hour
    bool layoutFits = false;  // its tiles cover this field's region: Start can continue
    PolicyOverlay overlay;    // its value and greedy actions over the field
    QString status;           // what was loaded, for the status bar
  };
  // Reads a policy off the GUI thread, then (on the GUI thread) replays it and calls `done`
  // with the result, or nullopt and the error. A damaged file, another version or a mission
  // that does not fit the field is an error (naming the file) and changes nothing. A load
  // still reading is cancelled (its reading process killed) by a new one or by cancelLoad().
  using LoadDone = std::function<void(std::optional<Loaded> loaded, const QString& error)>;
  void startLoad(const QString& path, LoadDone done);
  bool loading() const { return reading_ != nullptr; }
  void cancelLoad();
  ~PolicyActions() override;
  void forget();

  const PolicyData* policy() const { return policy_.get(); }
  const QString& path() const { return path_; }
  // The loaded policy's full settings as stored (nullopt when none is loaded).
  const std::optional<RunSettings>& settings() const { return settings_; }

  // The run that trains on from the loaded policy's weights with `shown`: the panel's
  // settings over the policy's full settings (SettingsStore::fromPanel after the load put
  // settings() in the panel) and the session's data; episodes numbered after the policy's.
  // Nullopt with *error when its tile layout does not fit this field (requireSameLayout).
  std::optional<TrainingRequest> continueRequest(const RunSettings& shown, QString* error) const;

 signals:
  void saveChosen(const QString& path);
  void continuesChanged(bool on);  // continues() changed (a load, the toggle, forget())
  void loadChosen(const QString& path);

 private:
  const FieldSession* session_;
  TrainingController* training_;
  std::shared_ptr<const PolicyData> policy_;
  std::optional<RunSettings> settings_;
  QString path_;
  QAction* continue_ = nullptr;
  // The replay of a policy read off the GUI thread: `error` when the read failed.
  std::optional<Loaded> finishLoad(const QString& path, std::shared_ptr<PolicyData> policy,
                                   QString* error);
  QThread* reading_ = nullptr;
  std::uint64_t loadNumber_ = 0;
  std::shared_ptr<std::atomic<bool>> readCancelled_;
};

}  // namespace oceanrl::ui
