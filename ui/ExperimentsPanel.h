// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QTimer>
#include <QWidget>
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "experiments/Sweep.h"
#include "experiments/SweepResults.h"
#include "experiments/SweepRunner.h"

class QCheckBox;
class QComboBox;
class QCustomPlot;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace oceanrl::ui {

// The Experiments panel: a parameter study (core/experiments, docs/EXPERIMENTS.md) run from
// the app. The user picks a bundled study or opens a study JSON, chooses the output folder
// (and optionally fewer episodes or seeds for a quick look) and runs it; a live table lists
// every run (point, value, seed, status, episodes done, final mean steps, greedy steps,
// optimality gap) and a plot draws, per value of the chosen parameter, the mean over seeds
// of the steps per episode. At the end the folder gets what `oceanrl sweep` writes:
// runs/<run>/ (by the SweepRunner), summary.csv, curves.csv and plots/sweep.png|svg|pdf.
//
// Threading contract: a GUI-thread widget. start() runs the SweepRunner on one std::thread
// owned by the panel (the runner's own pool trains the runs). Its progress callback only
// queues the SweepProgress values under a mutex; a 30 Hz timer on the GUI thread applies
// them. The end of the study is posted back with a queued invocation (value types only).
// cancel() is an atomic request honoured between episodes; shutdown() (and the destructor)
// cancels and joins, so the window can close during a study.
class ExperimentsPanel : public QWidget {
  Q_OBJECT

 public:
  enum class State { Idle, Running, Finished, Cancelled, Failed };

  explicit ExperimentsPanel(QWidget* parent = nullptr);
  ~ExperimentsPanel() override;

  // Reads a study file (bundled or the user's). On failure keeps the current study and
  // reports the problem. Returns whether it was loaded.
  bool loadStudy(const QString& path);
  void setOutputFolder(const QString& dir);
  QString outputFolder() const;
  void setEpisodesOverride(int episodes);  // 0 = as the study says
  void setSeedsOverride(int seeds);        // 0 = as the study says
  void setThreads(int threads);

  bool start();
  void cancel();
  void shutdown();
  State state() const { return state_; }
  bool isRunning() const { return state_ == State::Running; }

  const std::optional<SweepPlan>& plan() const { return plan_; }
  QTableWidget* table() const { return table_; }
  QCustomPlot* curvesPlot() const { return curves_; }
  QComboBox* panelBox() const { return panelBox_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  const QString& lastError() const { return lastError_; }
  QString statusText() const;

  // Errors go to the status line only (no dialog): for tests and scripted use.
  void setQuietErrors(bool quiet) { quietErrors_ = quiet; }

  enum Column { kPoint, kValue, kSeed, kStatus, kEpisodes, kFinalSteps, kGreedySteps, kGap };

 signals:
  void finished(oceanrl::ui::ExperimentsPanel::State state);
  void statusChanged(const QString& text);

 private:
  struct Sample {
    int episode = 0;
    double meanSteps = 0.0;
  };
  struct RunView {
    QString status;
    int episodesDone = 0;
    int episodesTotal = 0;
    double meanStepsLast100 = 0.0;
    std::optional<int> greedySteps;
    std::optional<double> gap;    // nullopt = not known yet; NaN = n/a (missed the goal)
    std::vector<Sample> samples;  // live curve
  };

  void choosePreset(int index);
  void openStudyDialog();
  void chooseFolderDialog();
  std::optional<SweepPlan> buildPlan(QString* error) const;
  void fillTable();
  void fillPanels();
  void setRow(int run);
  void drainProgress();
  void readRunSummary(int run);
  void onStudyDone(std::vector<SweepRunResult> results, QString error, bool cancelled);
  void redrawCurves();
  void setState(State s);
  void setStatus(const QString& text);
  void showError(const QString& title, const QString& text);

  QComboBox* preset_;
  QPushButton* open_;
  QLabel* studyLabel_;
  QLineEdit* folder_;
  QPushButton* browse_;
  QSpinBox* episodes_;
  QSpinBox* seeds_;
  QSpinBox* threads_;
  QCheckBox* overwrite_;
  QPushButton* run_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  QTableWidget* table_;
  QComboBox* panelBox_;
  QCustomPlot* curves_;
  QTimer drainTimer_;

  QString studyPath_;
  nlohmann::json studyConfig_;
  std::optional<SweepPlan> plan_;  // the study with the overrides, as last run or shown
  std::vector<RunView> runs_;
  std::vector<SweepCurve> finalCurves_;
  State state_ = State::Idle;
  bool quietErrors_ = false;
  QString lastError_;

  // Shared with the study thread.
  std::thread thread_;
  std::mutex mutex_;
  std::vector<SweepProgress> queue_;  // guarded by mutex_
  SweepRunner* runner_ = nullptr;     // guarded by mutex_; alive while the thread runs it
  std::atomic<bool> cancelRequested_{false};
};

}  // namespace oceanrl::ui
