// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QElapsedTimer>
#include <QMainWindow>
#include <QTimer>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "BaselinePlanner.h"
#include "DataToolBar.h"
#include "FieldLoader.h"
#include "FieldSession.h"
#include "PathCheckActions.h"
#include "PolicyActions.h"
#include "RunView.h"
#include "SettingsStore.h"
#include "TrainingController.h"

class QAction;
class QComboBox;
class QLabel;
class QMenu;
class QSlider;

namespace oceanrl::ui {

class ExperimentsPanel;
class LoadIndicator;
class MapView;
class MissionActions;
class TrainingPanel;
class TrainingPlots;

// The desktop app's window: layout, menus and the wiring between the model objects and the
// views. The model lives in FieldSession (file, slice, hour, mission), TrainingController
// (the run on its worker thread, history, greedy path, the last Trainer), PolicyActions
// (policy files) and SettingsStore (persistence); the time-optimal baseline is planned by a
// BaselinePlanner whenever the field, hour or mission changes. Snapshots of a run are
// applied to the map and the learning curves, redrawn by one coalescing timer at most ~30
// times a second.
//
// Files are read off the GUI thread (FieldLoader), with a busy indicator and Cancel in the
// status bar (LoadIndicator); the field shown stays until a new one has been read.
//
// Threading: GUI thread only; the controllers own their threads and stop and join them
// before the window closes.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // The bundled Southern California Bight file, looked up next to the executable, in the
  // install's share/oceanrl/data, the source tree and the current directory; empty if none.
  static QString bundledDataPath();
  static constexpr const char* kBundledFile = "caroms_scb_san_pedro_bay_surface_20220101.nc";

  // Starts reading a file off the GUI thread (File > Open, recent files, drops); once read
  // it is shown, and on failure the current field stays and the problem is reported
  // (dialog, or status bar only with setQuietErrors). Returns the load's number.
  int requestOpen(const QString& path);
  // Starts reading another slice of the open file: depth in metres (ignored when surface).
  int requestDepth(bool surface, double depthMetres);
  // For tests and scripts: requestOpen / requestDepth, then waits (events are processed)
  // until that load has ended. Returns whether it was read and shown.
  bool openFile(const QString& path);
  // Files given to the app (`oceanrl FILE…`, a file manager's Open with, a drop): the first
  // current field is opened, then the first policy file (io/looksLikePolicyFile) loaded on it
  // (a policy alone: on the field shown). Errors get the usual message.
  void openPaths(const QStringList& paths);
  // Shrinks and moves the window so that its frame (title bar and borders, known once the
  // window manager has framed it) lies within the screen's free area: sized to that area
  // without its frame, the status bar, where refusals appear, was below a 700 px screen.
  // Nothing when it fits.
  void fitFrameToScreen();
  bool setDepth(bool surface, double depthMetres);
  // Waits until load `number` has ended (read, failed or cancelled); true when it was read.
  bool waitForLoad(int number);
  bool isLoading() const { return loader_->busy(); }
  // Abandons the load in progress (as its Cancel button): the field shown stays.
  bool cancelLoad() { return loader_->cancel(); }
  FieldLoader* loader() const { return loader_; }
  LoadIndicator* loadIndicator() const { return loadIndicator_; }
  // Whether loadSettings() is still reopening the last state (its data file is being read).
  bool restoring() const { return restoring_; }
  // Shows a message in the status bar for `ms` milliseconds.
  void showMessage(const QString& text, int ms = 15000);
  void setTimeIndex(int index) { data_->setTimeIndex(index); }

  // Mission proposals, as from the map; refused (status bar message) on land or outside.
  bool setStart(LonLat p) { return setMissionPoint(true, p); }
  bool setGoal(LonLat p) { return setMissionPoint(false, p); }
  const MissionSettings& mission() const { return session_->mission(); }

  // Run control, as the panel's buttons. Start continues from the loaded policy when
  // continuesFromPolicy(); trainMore() continues the last run's learner (Run > Train more).
  bool startTraining();
  bool trainMore();
  void pauseTraining() { training_->pause(); }
  void resumeTraining();
  void stopTraining();
  void resetResults();
  bool isTraining() const { return training_->isRunning(); }
  TrainingController* training() const { return training_; }
  // Every setting Start would train with: the panel's, the ones it cannot show, the data.
  RunSettings currentRunSettings() const { return session_->withData(store_.fromPanel(*panel_)); }

  bool exportMap(const QString& path, QString* error = nullptr) {
    return view_->exportMap(path, error);
  }
  bool exportStepsPlot(const QString& path, QString* error = nullptr) {
    return view_->exportStepsPlot(path, error);
  }
  bool exportReturnPlot(const QString& path, QString* error = nullptr) {
    return view_->exportReturnPlot(path, error);
  }
  bool exportLearningCurve(const QString& path, QString* error = nullptr) {
    return view_->exportLearningCurve(path, error, baseline() ? baseline()->steps : -1);
  }

  // Writes the learned policy (the last run's, or the running one's between episodes).
  bool savePolicy(const QString& path, QString* error = nullptr);
  // Where File > Save policy proposes to write: the user's documents folder.
  static QString defaultPolicyPath() { return PolicyActions::defaultPath(); }
  // Reads a policy.nc, shows its settings and mission, replays it greedily on the current
  // field and hour and offers it as the start of the next run. A damaged file, another
  // version or a mission that does not fit this field is reported and changes nothing.
  // The file is read off the GUI thread: startPolicyLoad (File > Load policy) returns at once
  // and calls `then` with the outcome; loadPolicy waits for it, the window responsive.
  bool loadPolicy(const QString& path);
  void startPolicyLoad(const QString& path, std::function<void(bool loaded)> then);
  bool loadingPolicy() const { return policies_->loading(); }
  const PolicyData* loadedPolicy() const { return policies_->policy(); }
  bool continuesFromPolicy() const { return policies_->continues(); }
  void setContinueFromPolicy(bool on) { policies_->setContinues(on); }

  const std::optional<RolloutResult>& lastGreedy() const { return training_->greedy(); }
  const std::optional<OptimalBaseline>& baseline() const { return planner_->latest(); }
  bool baselinePending() const { return planner_->pending(); }
  std::optional<double> optimalityGap() const {
    return optimalityGapOf(training_->greedy(), training_->greedyTimeIndex(), planner_->latest());
  }
  QString resultText() const { return resultText_; }
  ExperimentsPanel* experiments() const { return experiments_; }
  QAction* optimalPathAction() const { return showOptimal_; }
  QAction* trainMoreAction() const { return trainMore_; }
  QMenu* viewMenu() const { return viewMenu_; }

  MapView* map() const { return map_; }
  PathCheckActions* pathChecks() const { return pathChecks_; }
  MissionActions* missions() const { return missions_; }
  TrainingPanel* panel() const { return panel_; }
  TrainingPlots* plots() const { return plots_; }
  QLabel* hoverLabel() const { return hoverLabel_; }
  const std::vector<EpisodeStats>& history() const { return training_->history(); }
  const std::shared_ptr<const FlowField>& field() const { return session_->field(); }
  const DatasetInfo& datasetInfo() const { return session_->info(); }
  const QString& currentFile() const { return session_->path(); }
  QComboBox* depthBox() const { return data_->depthBox(); }
  QSlider* timeSlider() const { return data_->timeSlider(); }
  QString timeLabelText() const { return data_->timeLabelText(); }
  const QString& lastError() const { return lastError_; }
  int snapshotsReceived() const { return training_->snapshotsReceived(); }
  int refreshes() const { return refreshes_; }

  // Errors go to the status bar only (no dialog): for tests and scripted use.
  void setQuietErrors(bool quiet);
  // Restores (or on a first start: the best preset) and saves the settings (QSettings).
  void loadSettings();
  void saveSettings() const;

 signals:
  void trainingFinished(bool completed);
  void fileLoaded(const QString& path);
  void baselineReady();  // a time-optimal plan for the mission shown has arrived
  void policyLoaded();   // loadPolicy() shows a policy's greedy path
  // Load `number` has ended: read and shown (`ok`), failed or cancelled.
  void loadEnded(int number, bool ok);
  // loadSettings() has reopened the last state (or given up on its data file).
  void restoreFinished();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void sizeBottomDocks(bool onlyShrink = false);
  bool docksPlaced_ = false;  // the bottom docks sized at the first show, or restored
  bool setMissionPoint(bool start, LonLat p);
  int startLoad(FieldLoadRequest request);
  void wireLoading();
  void onLoaded(const FieldLoadRequest& request, const LoadedField& loaded);
  void onLoadFailed(const FieldLoadRequest& request, const QString& error);
  void onLoadCancelled(const FieldLoadRequest& request, bool replaced);
  void endLoad(const FieldLoadRequest& request, bool ok);
  void buildActions();
  void buildLayout();
  void wireTraining();
  void showError(const QString& title, const QString& text);
  void showStatus(const QString& text);
  void showSlice();
  void applyMission(const MissionSettings& m);
  void onMissionEdited();
  // Applies `m` unless a point is on land or outside (`what` names the point proposed).
  bool proposeMission(const MissionSettings& m, const QString& what);
  bool launch(std::optional<TrainingRequest> request, const QString& what);
  void onFinished(bool completed);
  void scheduleRefresh();
  void refresh();
  void requestBaseline();
  void updateResultText();
  void rebuildRecentMenu();

  FieldSession* session_;
  FieldLoader* loader_;
  LoadIndicator* loadIndicator_ = nullptr;
  TrainingController* training_;
  PolicyActions* policies_;
  PathCheckActions* pathChecks_ = nullptr;
  MissionActions* missions_;
  BaselinePlanner* planner_;
  RunView* view_;
  SettingsStore store_;
  MapView* map_;
  TrainingPanel* panel_;
  TrainingPlots* plots_;
  ExperimentsPanel* experiments_;
  DataToolBar* data_;
  QLabel* hoverLabel_;
  QLabel* dataLabel_;
  QMenu* recentMenu_;
  QMenu* viewMenu_;
  QAction* showCurrents_;
  QAction* showPolicy_;
  QAction* showValue_;
  QAction* showOptimal_;
  QAction* trainMore_;
  QTimer refreshTimer_;
  QElapsedTimer sinceRefresh_;
  QStringList recent_;
  QString resultText_;
  QString lastError_;
  int refreshes_ = 0;
  int endedLoad_ = 0;  // the newest load that has ended, and whether it was read
  bool endedLoadOk_ = false;
  bool restoring_ = false;
  bool quietErrors_ = false;
};

}  // namespace oceanrl::ui
