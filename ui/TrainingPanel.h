// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMap>
#include <QWidget>
#include <deque>
#include <string>

#include "SettingEditors.h"  // SeedEdit: seedBox()
#include "sim/Settings.h"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QScrollArea;
class QSpinBox;

namespace oceanrl::ui {

// Every setting of the mission, vehicle, episode and learner, made from the settings schema
// (one editor per descriptor, grouped, with the schema's ranges, units and help), a preset
// selector (Paper, Best and the user's own presets), the run controls (Start, Pause, Resume,
// Stop, Reset) and the progress display. The settings scroll; the run controls stay on top.
// It holds no run state of its own beyond the widgets: the window reads settings() when a
// run starts and tells the panel the run state. The data settings (file, layer, hour) are
// the window's. Threading: GUI thread only.
class TrainingPanel : public QWidget {
  Q_OBJECT

 public:
  enum class RunState { Idle, Running, Paused };

  explicit TrainingPanel(QWidget* parent = nullptr);

  // The widgets' values (data settings are left at their defaults; the window owns them).
  RunSettings settings() const;
  void setSettings(const RunSettings& s);
  MissionSettings mission() const;
  void setMission(const MissionSettings& m);

  void setRunState(RunState s);
  RunState runState() const { return state_; }
  // Progress of the current run.
  // The run's progress and its average rates since it started. The time left comes from
  // the episode rate of the last few seconds (`nowMs`, a monotonic clock; -1: the panel's
  // own), which it shows, as episodes get shorter while a policy learns; steps/s is the run's.
  void setProgress(int done, int total, double episodesPerSecond, double stepsPerSecond,
                   qint64 nowMs = -1);
  QString rateText() const;
  // The policy Start continues from (its file and what it fixes), with a Drop button;
  // empty: none, the row hidden.
  void showLoadedPolicy(const QString& text);
  QString loadedPolicyText() const;  // empty while the row is hidden
  QPushButton* dropPolicyButton() const { return dropPolicy_; }
  void setResultText(const QString& text);

  // Applies a preset by name: "paper", "best" (any case) or one the user saved. Every
  // learner setting takes the preset's value or its default; a user preset sets what its
  // file holds. An unknown name or an unreadable file changes nothing and is reported
  // through presetFailed.
  void applyPreset(const QString& name);
  // Writes the panel's settings but the mission as preset `name` into the user's config
  // folder (AppConfigLocation/presets/NAME.json, config.json's format) and lists it.
  bool savePreset(const QString& name, QString* error);
  // The folder of the user's presets.
  static QString presetFolder();

  QPushButton* startButton() const { return start_; }
  QPushButton* pauseButton() const { return pause_; }
  QPushButton* resumeButton() const { return resume_; }
  QPushButton* stopButton() const { return stop_; }
  QPushButton* resetButton() const { return reset_; }
  QSpinBox* episodesBox() const;
  QSpinBox* maxStepsBox() const;
  SeedEdit* seedBox() const;
  QComboBox* presetBox() const { return preset_; }
  // The editor of setting `path` ("learner.alpha"); nullptr if the panel has none.
  SettingEditor* editor(const std::string& path) const { return editors_.value(path); }

 signals:
  void startRequested();
  void pauseRequested();
  void resumeRequested();
  void stopRequested();
  void resetRequested();
  void missionEdited();  // a mission setting was edited by hand
  // A setting the time-optimal plan depends on besides the mission (the vehicle's speed and
  // step, the obstacle settings) was edited by hand.
  void planSettingEdited();
  void dropPolicyRequested();  // the loaded policy's Drop
  void presetFailed(const QString& message);

 private:
  QWidget* buildRunBox();
  QWidget* buildPresetRow();
  QWidget* buildSettings();
  void listPresets();
  // Selects the preset the current settings are (the one shown, else a built-in one), or
  // none ("Custom").
  void showMatchingPreset();
  void saveAsPresetDialog();

  QMap<std::string, SettingEditor*> editors_;
  QComboBox* preset_;
  QPushButton* savePreset_;
  QPushButton* start_;
  QPushButton* pause_;
  QPushButton* resume_;
  QPushButton* stop_;
  QPushButton* reset_;
  QPushButton* defaults_;
  QProgressBar* progress_;
  QLabel* rate_;
  QWidget* policyRow_ = nullptr;
  QLabel* policy_ = nullptr;
  QPushButton* dropPolicy_ = nullptr;
  // (time in ms, episodes done) of the last few seconds' progress reports.
  struct Sample {
    qint64 ms;
    int done;
  };
  std::deque<Sample> recent_;
  QLabel* result_;
  QScrollArea* scroll_;
  QWidget* settingsBox_;
  RunState state_ = RunState::Idle;
};

}  // namespace oceanrl::ui
