#pragma once

#include <QElapsedTimer>
#include <QMainWindow>
#include <QTimer>
#include <memory>
#include <vector>

#include "TrainingWorker.h"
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

class MapView;
class TrainingPanel;
class TrainingPlots;

// The desktop app: a NetCDF current field on the map (depth and hour chosen in the toolbar),
// the mission set on the map, the training panel on the left and the live learning curves
// below. Training runs in a TrainingWorker on its own QThread; its snapshots are applied
// here and the views are redrawn by one coalescing timer at most ~30 times a second.
//
// Threading: GUI thread only. The worker is created, controlled (through its atomic flags)
// and destroyed here; it is stopped and joined before the window closes.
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
  void setQuietErrors(bool quiet) { quietErrors_ = quiet; }
  // Don't read or write QSettings (tests that must not touch the user's settings).
  void loadSettings();
  void saveSettings() const;

 signals:
  void trainingFinished(bool completed);
  void fileLoaded(const QString& path);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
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
  int snapshots_ = 0;
  int refreshes_ = 0;
  bool quietErrors_ = false;
  bool stopping_ = false;
  QString lastError_;
};

}  // namespace oceanrl::ui
