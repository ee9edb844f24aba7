// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QPointer>
#include <QString>
#include <QTimer>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "StudyWorker.h"
#include "SweepPlots.h"
#include "experiments/Study.h"

class QCheckBox;
class QComboBox;
class QCustomPlot;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QThread;

class QSplitter;

namespace oceanrl::ui {

// The Experiments panel: a parameter study (core/experiments/Study, docs/EXPERIMENTS.md) run
// from the app. The user picks a bundled study or opens a study JSON, chooses the output
// folder (and optionally fewer episodes or seeds for a quick look) and runs it; a live table
// lists every run (point, value, seed, status, episodes done, final mean steps, greedy
// steps, optimality gap) and a plot draws, per value of the chosen parameter, the mean over
// seeds of the steps per episode. The folder gets what `oceanrl sweep` writes. A folder that
// already holds runs of the study shows them (also after the app is reopened), and Run
// trains only the runs that are missing (a cancelled or interrupted study resumes).
//
// Threading (docs/ARCHITECTURE.md): start() moves a StudyWorker to a QThread owned by the
// panel; the worker reports progress and the outcome by queued signals with value types.
// The core Study holds the cancel flag; cancel() sets it. shutdown() (and the destructor)
// cancels and waits for the thread.
class ExperimentsPanel : public QWidget {
  Q_OBJECT

 public:
  enum class State { Idle, Running, Finished, Cancelled, Failed };

  explicit ExperimentsPanel(QWidget* parent = nullptr);
  ~ExperimentsPanel() override;

  // Reads a study file (bundled or the user's). On failure keeps the current study and
  // reports the problem. Returns whether it was loaded.
  bool loadStudy(const QString& path);
  // Shows the results the folder already holds for the current study.
  void setOutputFolder(const QString& dir);
  QString outputFolder() const;
  void setEpisodesOverride(int episodes);  // 0 = as the study says
  void setSeedsOverride(int seeds);        // 0 = as the study says
  void setThreads(int threads);

  // Trains the runs the folder does not hold yet (all of them with "Train finished runs
  // again").
  bool start();
  void cancel();
  // For the window's close: during a study asks whether to stop it; if so, stops it,
  // writes summary.csv and curves.csv of the finished runs and returns true. False: keep
  // the window open.
  bool confirmClose();
  void shutdown();
  State state() const { return state_; }
  bool isRunning() const { return state_ == State::Running; }
  RunState runState(int run) const { return runs_.at(run).state; }

  const std::optional<SweepPlan>& plan() const { return plan_; }
  QTableWidget* table() const { return table_; }
  QCustomPlot* curvesPlot() const { return curves_; }
  QComboBox* panelBox() const { return panelBox_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  const QString& lastError() const { return lastError_; }
  QString statusText() const { return statusFull_; }

  // Errors go to the status line only and closing does not ask: for tests and scripts.
  void setQuietErrors(bool quiet) { quietErrors_ = quiet; }

  enum Column { kPoint, kValue, kSeed, kStatus, kEpisodes, kFinalSteps, kGreedySteps, kGap };

 signals:
  void finished(oceanrl::ui::ExperimentsPanel::State state);
  void statusChanged(const QString& text);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void orientResults();
  struct RunView {
    RunState state = RunState::Waiting;
    int episodesDone = 0;
    int episodesTotal = 0;
    double meanStepsLast100 = 0.0;
    std::optional<int> greedySteps;
    std::optional<double> gap;  // nullopt = not known yet; NaN = n/a (missed the goal)
  };

  QWidget* buildControls();  // ExperimentsPanelLayout.cpp
  void buildTable();
  void sizeColumns();  // once per plan, from the columns' texts and formats
  void choosePreset(int index);
  void openStudyDialog();
  void chooseFolderDialog();
  std::optional<SweepPlan> buildPlan(QString* error) const;
  void rebuildPlan();
  void fillTable();
  void fillPanels();
  void setRow(int run);
  void showRecord(const SweepRecord& r);
  void showFolderResults();
  void onProgress(const SweepProgress& p);
  void onStudyDone(const StudyOutcome& outcome);
  void updateCounts();
  void redrawCurves();
  void setState(State s);
  void setStatus(const QString& text);
  void showError(const QString& title, const QString& text);
  void saveChoices() const;
  void restoreChoices();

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
  QSplitter* results_;  // the table and the curves: side by side when wide, else stacked
  QTimer replotTimer_;  // coalesces redraws of the live curves

  QString studyPath_;
  nlohmann::json studyConfig_;
  std::optional<SweepPlan> plan_;  // the study with the overrides, as last run or shown
  std::vector<RunView> runs_;
  std::vector<std::vector<LiveSample>> samples_;  // by run
  std::vector<SweepCurve> finalCurves_;
  State state_ = State::Idle;
  bool quietErrors_ = false;
  QString lastError_;
  QString statusFull_;

  // The running study: shared with the worker, which runs it on thread_.
  std::shared_ptr<Study> study_;
  QPointer<QThread> thread_;
};

}  // namespace oceanrl::ui
