// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "experiments/Study.h"

namespace oceanrl::ui {

// How a study run from the app ended, by value.
struct StudyOutcome {
  enum class End { Finished, Cancelled, Failed };
  End end = End::Failed;
  QString error;                     // End::Failed
  std::vector<SweepRecord> records;  // every finished run of the folder, in plan order
  std::vector<SweepCurve> curves;    // of the finished runs (all of them when Finished)
  bool tablesWritten = false;        // summary.csv, curves.csv
};

// Runs a core Study (prepare, run, finish) for the Experiments panel. A parentless QObject
// moved to a QThread owned by the panel: the panel connects QThread::started to run(),
// finished() to QThread::quit and QThread::finished to deleteLater of both. Reports only by
// queued signals with value types. The Study, which holds the cancel flag, is shared with the
// panel so that cancel() is safe whenever the panel calls it; the figure is drawn by the
// panel on the GUI thread from the curves.
class StudyWorker : public QObject {
  Q_OBJECT

 public:
  explicit StudyWorker(std::shared_ptr<Study> study);

 public slots:
  void run();

 signals:
  // The fields are loaded, the missions planned and the folder made; `kept` runs already
  // hold results and will not be trained again.
  void prepared(std::vector<int> kept);
  void progress(oceanrl::SweepProgress progress);
  void finished(oceanrl::ui::StudyOutcome outcome);

 private:
  std::shared_ptr<Study> study_;
};

}  // namespace oceanrl::ui

Q_DECLARE_METATYPE(oceanrl::SweepProgress)
Q_DECLARE_METATYPE(oceanrl::ui::StudyOutcome)
