// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

#include "sim/Settings.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace oceanrl::ui {

// Every setting of the mission, vehicle, episode and learner, the run controls (Start, Pause,
// Resume, Stop, Reset) and the progress display. It holds no run state of its own beyond the
// widgets: the window reads settings() when a run starts and tells the panel the run state.
// Threading: GUI thread only.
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
  void setProgress(int done, int total, double episodesPerSecond, double stepsPerSecond);
  void setResultText(const QString& text);

  QPushButton* startButton() const { return start_; }
  QPushButton* pauseButton() const { return pause_; }
  QPushButton* resumeButton() const { return resume_; }
  QPushButton* stopButton() const { return stop_; }
  QPushButton* resetButton() const { return reset_; }
  QSpinBox* episodesBox() const { return episodes_; }
  QSpinBox* maxStepsBox() const { return maxSteps_; }
  QSpinBox* seedBox() const { return seed_; }

 signals:
  void startRequested();
  void pauseRequested();
  void resumeRequested();
  void stopRequested();
  void resetRequested();
  void missionEdited();  // a mission spin box was edited by hand

 private:
  QDoubleSpinBox* startLon_;
  QDoubleSpinBox* startLat_;
  QDoubleSpinBox* goalLon_;
  QDoubleSpinBox* goalLat_;
  QDoubleSpinBox* radiusFraction_;
  QDoubleSpinBox* radiusMetres_;
  QDoubleSpinBox* vmax_;
  QDoubleSpinBox* dt_;
  QDoubleSpinBox* turn_;
  QSpinBox* rk4_;
  QComboBox* heading_;
  QSpinBox* maxSteps_;
  QComboBox* obstacle_;
  QCheckBox* timeVarying_;
  QComboBox* pastLast_;
  QSpinBox* episodes_;
  QDoubleSpinBox* epsilon_;
  QDoubleSpinBox* alpha_;
  QDoubleSpinBox* lambda_;
  QDoubleSpinBox* gamma_;
  QSpinBox* seed_;
  QSpinBox* tilings_;
  QSpinBox* tiles_;
  QCheckBox* tileHeading_;
  QCheckBox* tileTime_;
  QSpinBox* timeTiles_;
  QPushButton* start_;
  QPushButton* pause_;
  QPushButton* resume_;
  QPushButton* stop_;
  QPushButton* reset_;
  QPushButton* defaults_;
  QProgressBar* progress_;
  QLabel* rate_;
  QLabel* result_;
  QList<QWidget*> settingWidgets_;
  RunState state_ = RunState::Idle;
};

}  // namespace oceanrl::ui
