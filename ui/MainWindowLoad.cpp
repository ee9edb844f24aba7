// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow: reading files off the GUI thread (FieldLoader) and reopening the last state.
#include <QComboBox>
#include <QEventLoop>
#include <QFileInfo>
#include <QLabel>
#include <QSlider>
#include <algorithm>

#include "LoadIndicator.h"
#include "MainWindow.h"
#include "MapView.h"
#include "StartupGuard.h"
#include "io/PolicyFile.h"

namespace oceanrl::ui {

void MainWindow::wireLoading() {
  connect(loader_, &FieldLoader::loaded, this, &MainWindow::onLoaded);
  connect(loader_, &FieldLoader::failed, this, &MainWindow::onLoadFailed);
  connect(loader_, &FieldLoader::cancelled, this, &MainWindow::onLoadCancelled);
  connect(loadIndicator_, &LoadIndicator::cancelRequested, this, [this] { cancelLoad(); });
}

int MainWindow::startLoad(FieldLoadRequest request) {
  const QString what = request.newFile   ? tr("Loading")
                       : request.surface ? tr("Reading the surface of")
                                         : tr("Reading the %1 m slice of").arg(request.depthMetres);
  if (request.startUp)
    StartupGuard::restoring(StartupStage::Kind::DataFile,
                            QFileInfo(request.path).absoluteFilePath());
  const int number = loader_->load(request);
  loadIndicator_->start(what, request.path);
  return number;
}

int MainWindow::requestOpen(const QString& path) {
  FieldLoadRequest r;
  r.path = path;
  return startLoad(r);
}

int MainWindow::requestDepth(bool surface, double depthMetres) {
  if (session_->path().isEmpty()) return 0;
  FieldLoadRequest r;
  r.path = session_->path();
  r.newFile = false;
  r.surface = surface;
  r.depthMetres = depthMetres;
  return startLoad(r);
}

bool MainWindow::openFile(const QString& path) { return waitForLoad(requestOpen(path)); }

void MainWindow::openPaths(const QStringList& paths) {
  QString field, policy;
  for (const QString& p : paths) {
    const bool isPolicy = looksLikePolicyFile(p.toStdString());
    QString& slot = isPolicy ? policy : field;
    if (slot.isEmpty()) slot = p;
  }
  auto loadThePolicy = [this, policy] {
    if (!policy.isEmpty()) startPolicyLoad(policy, {});
  };
  if (field.isEmpty()) {
    loadThePolicy();
    return;
  }
  const int number = requestOpen(field);
  if (policy.isEmpty() || number <= 0) return;
  // The policy once its field is shown (not on a field that failed to open).
  auto* context = new QObject(this);
  connect(this, &MainWindow::loadEnded, context,
          [this, number, context, loadThePolicy](int n, bool ok) {
            if (n < number) return;
            context->deleteLater();
            if (ok && n == number) loadThePolicy();
          });
}

bool MainWindow::setDepth(bool surface, double depthMetres) {
  const int number = requestDepth(surface, depthMetres);
  return number > 0 && waitForLoad(number);
}

bool MainWindow::waitForLoad(int number) {
  if (endedLoad_ < number) {
    QEventLoop loop;
    const auto c = connect(this, &MainWindow::loadEnded, &loop, [&](int n) {
      if (n >= number) loop.quit();
    });
    loop.exec();
    disconnect(c);
  }
  return endedLoad_ == number && endedLoadOk_;
}

void MainWindow::endLoad(const FieldLoadRequest& request, bool ok) {
  if (!loader_->busy()) loadIndicator_->stop();
  endedLoad_ = std::max(endedLoad_, request.number);
  if (endedLoad_ == request.number) endedLoadOk_ = ok;
  emit loadEnded(request.number, ok);
}

void MainWindow::onLoaded(const FieldLoadRequest& request, const LoadedField& loaded) {
  session_->apply(loaded);
  training_->shutdown();
  if (request.newFile) {
    policies_->forget();
    hoverLabel_->clear();  // it spoke of the previous file
  }
  showSlice();
  data_->showSession(*session_);
  if (request.newFile) {
    recent_ = SettingsStore::withRecent(recent_, currentFile());
    rebuildRecentMenu();
    setWindowTitle(QStringLiteral("oceanrl — %1").arg(QFileInfo(currentFile()).fileName()));
    showStatus(loaded.note.isEmpty() ? tr("Opened %1").arg(currentFile()) : loaded.note);
  }
  if (request.timeIndex >= 0)
    data_->timeSlider()->setValue(std::clamp(request.timeIndex, 0, field()->nt() - 1));
  if (request.newFile) emit fileLoaded(currentFile());
  if (request.startUp && restoring_) {
    restoring_ = false;
    emit restoreFinished();
  }
  endLoad(request, true);
}

void MainWindow::onLoadFailed(const FieldLoadRequest& request, const QString& error) {
  showError(request.newFile ? tr("Cannot open file") : tr("Cannot read this slice"), error);
  data_->showSession(*session_);  // the depth box shows the slice kept
  const QString bundled = bundledDataPath();
  const bool fallBack =
      request.startUp && !bundled.isEmpty() &&
      QFileInfo(request.path).absoluteFilePath() != QFileInfo(bundled).absoluteFilePath();
  endLoad(request, false);
  if (fallBack) {
    // The last file cannot be read any more: the bundled field, at the saved hour.
    FieldLoadRequest r;
    r.path = bundled;
    r.timeIndex = request.timeIndex;
    r.startUp = true;
    startLoad(r);
  } else if (request.startUp && restoring_) {
    restoring_ = false;
    emit restoreFinished();
  }
}

void MainWindow::onLoadCancelled(const FieldLoadRequest& request, bool replaced) {
  if (!replaced) {
    data_->showSession(*session_);
    showStatus(field() ? tr("Loading %1 cancelled; the field shown is kept")
                             .arg(QFileInfo(request.path).fileName())
                       : tr("Loading %1 cancelled: open a file with File > Open")
                             .arg(QFileInfo(request.path).fileName()));
    if (request.startUp && restoring_) {
      restoring_ = false;
      emit restoreFinished();
    }
  }
  endLoad(request, false);
}

void MainWindow::loadSettings() {
  const SettingsStore::WindowState w = SettingsStore::loadWindow();
  restoreGeometry(w.geometry);
  if (!w.dockState.isEmpty() && restoreState(w.dockState)) docksPlaced_ = true;
  recent_ = w.recent;
  rebuildRecentMenu();
  showCurrents_->setChecked(w.currents);
  view_->chooseFlow(static_cast<FlowStyle>(w.flow));
  showPolicy_->setChecked(w.policy);
  showValue_->setChecked(w.value);
  QString problem;
  const std::optional<RunSettings> saved = SettingsStore::loadRun(&problem);
  const RunSettings s = saved.value_or(SettingsStore::firstStartSettings());
  if (!problem.isEmpty()) showError(tr("The saved settings were not used"), problem);
  store_.applyToPanel(panel_, s);
  session_->setMission(s.mission);
  const QString file = SettingsStore::fileToOpen(saved, bundledDataPath());
  if (file.isEmpty()) {
    showStatus(tr("The bundled data file %1 was not found: use File > Open").arg(kBundledFile));
    emit restoreFinished();
    return;
  }
  // The last file, slice and hour, read off the GUI thread: the window shows at once.
  FieldLoadRequest r;
  r.path = file;
  r.surface = s.data.surface;
  r.depthMetres = s.data.depthMetres;
  r.timeIndex = s.data.timeIndex;
  r.startUp = true;
  restoring_ = true;
  startLoad(r);
}

}  // namespace oceanrl::ui
