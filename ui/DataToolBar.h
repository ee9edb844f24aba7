// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QToolBar>

class QComboBox;
class QLabel;
class QSlider;
class QSpinBox;
class QTimer;
class QToolButton;

namespace oceanrl::ui {

class FieldSession;

// The window's data toolbar: the slice of the file (surface or a depth) and the model hour
// of the open FieldSession, a play control that steps through the hours (one every
// playIntervalMs, round again after the last) until the user touches the hour selector,
// Replay (the greedy path driven again), and the pace of training: Full speed or Watch (so
// many episodes a second, each one's path drawn). It only shows the session and says what
// the user chose.
// Threading: GUI thread only.
class DataToolBar : public QToolBar {
  Q_OBJECT

 public:
  explicit DataToolBar(QWidget* parent = nullptr);
  QString timeLabelText() const;  // the hour shown beside the slider

  // Depth choices, hour range and hour of `session` (no signals are sent).
  void showSession(const FieldSession& session);
  void showTime(const FieldSession& session);
  QComboBox* depthBox() const { return depth_; }
  QSlider* timeSlider() const { return time_; }
  // As the user moving the slider to `index` (timeChosen is sent; play stops).
  void setTimeIndex(int index);
  // Shows hour `t` (slider and label) without choosing it: a replay's clock.
  void showHour(const FieldSession& session, int t);

  // The play control: steps to the next hour (timeChosen) every playIntervalMs.
  void setPlaying(bool on);
  bool isPlaying() const;
  void setPlayIntervalMs(int ms);
  QToolButton* playButton() const { return play_; }
  QToolButton* replayButton() const { return replay_; }

  // The pace chosen: episodes per second in Watch, 0 = full speed.
  int pace() const;
  void setPace(int episodesPerSecond);
  QComboBox* paceBox() const { return pace_; }
  // The toolbar of the pace and Replay (the window places it).
  QToolBar* paceBar() const { return paceBar_; }
  QSpinBox* watchRateBox() const { return watchRate_; }

 signals:
  void depthChosen(bool surface, double depthMetres);
  void timeChosen(int index);
  void playingChanged(bool on);
  void replayRequested();
  void paceChosen(int episodesPerSecond);

 private:
  void stepHour();
  void showPlayButton(bool playing);
  QComboBox* depth_;
  QSlider* time_;
  QLabel* timeLabel_;
  QToolButton* play_;
  QTimer* playTimer_;
  QToolButton* replay_;
  QToolBar* paceBar_;
  QComboBox* pace_;
  QSpinBox* watchRate_;
};

}  // namespace oceanrl::ui
