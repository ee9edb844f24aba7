// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QElapsedTimer>
#include <QMainWindow>
#include <QTimer>
#include <memory>
#include <optional>
#include <vector>

#include "BaselinePlanner.h"
#include "TrainingWorker.h"
#include "io/PolicyFile.h"
#include "ocean/FlowField.h"
#include "ocean/OceanReader.h"
#include "rl/Trainer.h"
#include "sim/Settings.h"

class QAction;
class QComboBox;
class QLabel;
class QMenu;
class QSlider;
class QThread;

namespace oceanrl::ui {

class ExperimentsPanel;
class MapView;
class TrainingPanel;
class TrainingPlots;

// The desktop app: a NetCDF current field on the map (depth and hour chosen in the toolbar),
// the mission set on the map, the training panel on the left and, below, the live learning
// curves and the Experiments panel (parameter studies). Training runs in a TrainingWorker
// on its own QThread; its snapshots are applied here and the views are redrawn by one
// coalescing timer at most ~30 times a second. The time-optimal path of the mission is
// planned by a BaselinePlanner thread whenever the field, hour or mission changes and when
// a run starts; it is drawn on the map and as the optimal step count on the steps plot, and
// the optimality gap (greedy steps / optimal steps) is shown when training ends. Policies
// are saved (File > Save policy, policy.nc) and loaded, replayed greedily on the current
// field and hour, and can seed the next run.
//
// Threading: GUI thread only. The worker is created, controlled (through its atomic flags)
// and destroyed here; it is stopped and joined before the window closes, as are the
// planner and a running study. After a run the window keeps its Trainer (handed over by
// the joined worker) for Save policy.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // The bundled Southern California Bight file, looked up next to the executable, in the
  // install's share/oceanrl/data, the source tree and the current directory; empty if none.
  static QString bundledDataPath();

  // Opens a file and shows it; on failure keeps the current field and reports the problem
  // (dialog, or status bar only with setQuietErrors). Returns whether the file was loaded.
  bool openFile(const QString& path);
  // Chooses the slice shown and trained on: depth in metres (ignored when surface).
  bool setDepth(bool surface, double depthMetres);
  void setTimeIndex(int index);

  // Mission proposals, as from the map; refused (status bar message) on land or outside.
  bool setStart(LonLat p);
  bool setGoal(LonLat p);
  const MissionSettings& mission() const { return mission_; }

  // Run control, as the panel's buttons.
  bool startTraining();
  void pauseTraining();
  void resumeTraining();
  void stopTraining();
  void resetResults();
  bool isTraining() const { return thread_ != nullptr; }

  bool exportMap(const QString& path, QString* error = nullptr);
  bool exportStepsPlot(const QString& path, QString* error = nullptr);
  bool exportReturnPlot(const QString& path, QString* error = nullptr);
  bool exportLearningCurve(const QString& path, QString* error = nullptr);

  // Writes the learned policy: the last finished run's on this thread, or the running
  // one's on the worker thread (reported in the status bar when written). False with
  // *error when there is nothing to save or the file cannot be written.
  bool savePolicy(const QString& path, QString* error = nullptr);
  // Reads a policy.nc, takes its mission and settings, replays it greedily on the current
  // field and hour (path on the map, steps and travel time in the panel) and offers it as
  // the start of the next run. A damaged file, another version or a mission that does not
  // fit this field is reported and changes nothing. Returns whether it was loaded.
  bool loadPolicy(const QString& path);
  // The policy loaded last (null if none, or after another file was opened).
  const PolicyData* loadedPolicy() const { return loadedPolicy_.get(); }
  // Whether Start continues from the loaded policy's weights (File menu; on after a load).
  bool continuesFromPolicy() const;
  void setContinueFromPolicy(bool on);

  // The greedy rollout shown (end of a run, or a loaded policy's replay).
  const std::optional<RolloutResult>& lastGreedy() const { return lastGreedy_; }
  // The time-optimal baseline of the mission shown, once planned.
  const std::optional<OptimalBaseline>& baseline() const { return baseline_; }
  bool baselinePending() const;
  // Greedy steps / optimal steps; nullopt when either is not known or the greedy path
  // does not reach the goal ("n/a").
  std::optional<double> optimalityGap() const;
  QString resultText() const { return resultText_; }
  ExperimentsPanel* experiments() const { return experiments_; }
  QAction* optimalPathAction() const { return showOptimal_; }

  MapView* map() const { return map_; }
  TrainingPanel* panel() const { return panel_; }
  TrainingPlots* plots() const { return plots_; }
  const std::vector<EpisodeStats>& history() const { return history_; }
  const std::shared_ptr<const FlowField>& field() const { return field_; }
  const DatasetInfo& datasetInfo() const { return info_; }
  const QString& currentFile() const { return path_; }
  QComboBox* depthBox() const { return depth_; }
  QSlider* timeSlider() const { return time_; }
  const QString& lastError() const { return lastError_; }
  int snapshotsReceived() const { return snapshots_; }
  int refreshes() const { return refreshes_; }

  // Errors go to the status bar only (no dialog): for tests and scripted use.
  void setQuietErrors(bool quiet);
  // Don't read or write QSettings (tests that must not touch the user's settings).
  void loadSettings();
  void saveSettings() const;

 signals:
  void trainingFinished(bool completed);
  void fileLoaded(const QString& path);
  void baselineReady();  // a time-optimal plan for the mission shown has arrived

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  // setStart / setGoal: refused during training or on land (status-bar message).
  bool setMissionPoint(bool start, LonLat p);
  void buildActions();
  void buildLayout();
  void showError(const QString& title, const QString& text);
  void showStatus(const QString& text);
  bool loadSlice(bool surface, double depthMetres);
  void fillDepthChoices();
  void updateTimeLabel();
  void applyMission(const MissionSettings& m);
  double goalRadiusMetres(const MissionSettings& m) const;
  QString landCheck(LonLat p) const;  // empty when p is open water
  void chooseMissionForField();
  void onMissionEdited();
  void onSnapshot(const TrainingSnapshot& s);
  void onOverlay(const PolicyOverlay& o);
  void onGreedyPath(const RolloutResult& r);
  void onWorkerFinished(bool completed);
  void shutdownWorker();
  void scheduleRefresh();
  void refresh();
  void updateOverlayRequest();
  void addRecentFile(const QString& path);
  void rebuildRecentMenu();
  RunSettings currentRunSettings() const;  // panel + mission + data slice and hour
  void requestBaseline(const RunSettings& settings);
  void onBaselinePlanned(const OptimalBaseline& b);
  void updateResultText();
  void exportDialog(const QString& title, bool (MainWindow::*fn)(const QString&, QString*),
                    const QString& baseName);

  MapView* map_;
  TrainingPanel* panel_;
  TrainingPlots* plots_;
  QComboBox* depth_;
  QSlider* time_;
  QLabel* timeLabel_;
  QLabel* hoverLabel_;
  QLabel* dataLabel_;
  QMenu* recentMenu_;
  QAction* showCurrents_;
  QAction* showPolicy_;
  QAction* showValue_;
  QAction* showOptimal_;
  QAction* savePolicy_;
  QAction* continueFromPolicy_;
  ExperimentsPanel* experiments_;
  BaselinePlanner* planner_;
  QTimer refreshTimer_;
  QElapsedTimer sinceRefresh_;

  std::unique_ptr<OceanReader> reader_;
  DatasetInfo info_;
  QString path_;
  bool surface_ = true;
  double depthMetres_ = 0.0;
  std::shared_ptr<const FlowField> field_;
  MissionSettings mission_;
  QStringList recent_;

  QThread* thread_ = nullptr;
  TrainingWorker* worker_ = nullptr;
  std::vector<EpisodeStats> history_;
  std::unique_ptr<Trainer> trainer_;  // the last finished run's, for Save policy
  std::shared_ptr<const PolicyData> loadedPolicy_;
  QString loadedPolicyPath_;
  std::optional<RolloutResult> lastGreedy_;
  std::optional<OptimalBaseline> baseline_;
  QString resultText_;
  int snapshots_ = 0;
  int refreshes_ = 0;
  bool quietErrors_ = false;
  bool stopping_ = false;
  QString lastError_;
};

}  // namespace oceanrl::ui
