// SPDX-License-Identifier: GPL-3.0-or-later
#include "StudyWorker.h"

#include <exception>

#include "HandOver.h"

namespace oceanrl::ui {

StudyWorker::StudyWorker(std::shared_ptr<Study> study) : study_(std::move(study)) {
  static const int registered = [] {
    qRegisterMetaType<oceanrl::SweepProgress>();
    qRegisterMetaType<oceanrl::ui::StudyOutcome>();
    qRegisterMetaType<std::vector<int>>();
    return 0;
  }();
  (void)registered;
  orderHandOvers();
}

void StudyWorker::run() {
  StudyOutcome outcome;
  try {
    // Emitted from the study's own threads; each signal is queued to the panel with a copy.
    study_->setProgressCallback(
        [this](const SweepProgress& p) { handOver([&] { emit progress(p); }); });
    study_->prepare();  // every file and mission checked before the folder is made
    const std::vector<int> kept = study_->finishedRuns();
    handOver([&] { emit prepared(kept); });
    if (!study_->cancelled()) study_->run();
    if (study_->cancelled()) {
      // Nothing is written: the finished runs are kept in their folders for a resume.
      outcome.end = StudyOutcome::End::Cancelled;
      outcome.records = study_->records(nullptr);
    } else {
      outcome.end = StudyOutcome::End::Finished;
      StudyTables t = study_->finish(false, false);  // the figure: the panel, on its thread
      outcome.records = std::move(t.records);
      outcome.curves = std::move(t.curves);
      outcome.tablesWritten = t.written;
    }
  } catch (const std::exception& e) {
    outcome.end = StudyOutcome::End::Failed;
    outcome.error = QString::fromStdString(e.what());
  }
  study_->setProgressCallback({});
  handOver([&] { emit finished(std::move(outcome)); });
}

}  // namespace oceanrl::ui
