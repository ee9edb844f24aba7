// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;

namespace oceanrl::ui {

// What the window shows while a data file is read off the GUI thread: "Loading NAME… 3 s",
// a busy bar and Cancel. Hidden while nothing loads. It only shows; Cancel is a signal.
// Threading: GUI thread only.
class LoadIndicator : public QWidget {
  Q_OBJECT

 public:
  explicit LoadIndicator(QWidget* parent = nullptr);

  // Shows the load of `path` (`what`: "Loading", "Reading the 50 m slice of").
  void start(const QString& what, const QString& path);
  void stop();
  bool active() const { return !isHidden(); }
  QString text() const;
  QPushButton* cancelButton() const { return cancel_; }

 signals:
  void cancelRequested();

 private:
  void tick();
  QLabel* label_;
  QProgressBar* bar_;
  QPushButton* cancel_;
  QTimer timer_;
  QElapsedTimer since_;
  QString what_;
};

}  // namespace oceanrl::ui
