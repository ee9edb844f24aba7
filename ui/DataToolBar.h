// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QToolBar>

class QComboBox;
class QLabel;
class QSlider;

namespace oceanrl::ui {

class FieldSession;

// The window's data toolbar: the slice of the file (surface or a depth) and the model hour
// of the open FieldSession. It only shows the session and says what the user chose.
// Threading: GUI thread only.
class DataToolBar : public QToolBar {
  Q_OBJECT

 public:
  explicit DataToolBar(QWidget* parent = nullptr);

  // Depth choices, hour range and hour of `session` (no signals are sent).
  void showSession(const FieldSession& session);
  void showTime(const FieldSession& session);
  QComboBox* depthBox() const { return depth_; }
  QSlider* timeSlider() const { return time_; }
  // As the user moving the slider to `index` (timeChosen is sent).
  void setTimeIndex(int index);

 signals:
  void depthChosen(bool surface, double depthMetres);
  void timeChosen(int index);

 private:
  QComboBox* depth_;
  QSlider* time_;
  QLabel* timeLabel_;
};

}  // namespace oceanrl::ui
