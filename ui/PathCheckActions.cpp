// SPDX-License-Identifier: GPL-3.0-or-later
#include "PathCheckActions.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QThread>
#include <exception>

#include "HandOver.h"
#include "MapView.h"
#include "ocean/IsolatedRead.h"
#include "sim/ObstacleMap.h"

namespace oceanrl::ui {

PathCheckActions::PathCheckActions(FieldOf field, SettingsOf settings, MapView* map,
                                   QObject* parent)
    : QObject(parent), field_(std::move(field)), settings_(std::move(settings)), map_(map) {}

PathCheckActions::~PathCheckActions() { cancel(); }

void PathCheckActions::addActions(QMenu* file, QWidget* dialogParent) {
  dialogParent_ = dialogParent;
  file->addAction(tr("Check a &path…"), this, [this] {
    const QString p = QFileDialog::getOpenFileName(
        dialogParent_, tr("Check a path against the obstacles and the currents"), QString(),
        tr("Paths (*.gpx *.geojson *.json *.kml *.csv *.plan);;All files (*)"));
    if (p.isEmpty()) return;
    start(p, [this, p](const QString& text, bool clear, bool failed) {
      if (quiet_) return;
      const QString title = failed ? tr("Cannot check %1").arg(QFileInfo(p).fileName())
                            : clear
                                ? tr("%1 keeps out of every obstacle").arg(QFileInfo(p).fileName())
                                : tr("%1 crosses obstacles").arg(QFileInfo(p).fileName());
      if (failed || !clear)
        QMessageBox::warning(dialogParent_, title, text);
      else
        QMessageBox::information(dialogParent_, title, text);
    });
  });
}

void PathCheckActions::cancel() {
  if (!thread_) return;
  cancelled_->store(true);  // kills a reading process (ocean/IsolatedRead)
  thread_->wait();
  settleHandOvers();
  delete thread_;
  thread_ = nullptr;
}

void PathCheckActions::start(const QString& path, Done done) {
  cancel();
  const auto field = field_();
  if (!field) {
    lastText_ = tr("Open a current field first");
    return done(lastText_, false, true);
  }
  const RunSettings settings = settings_();
  orderHandOvers();
  auto cancelled = std::make_shared<std::atomic<bool>>(false);
  cancelled_ = cancelled;
  const std::uint64_t number = ++number_;
  QThread* thread = QThread::create([this, path, field, settings, cancelled, done, number] {
    QString text;
    bool clear = false, failed = false;
    std::vector<LonLat> points;
    try {
      const ReadCancellation stopOnCancel(*cancelled);
      const PathFile file = readPathFile(path.toStdString());
      points = file.points;
      const PathCheck check = checkPath(field, settings, file.points);
      const auto obstacles = ObstacleMap::forMission(field, settings.environment);
      text = QStringLiteral("%1 (%2)\nobstacles: %3\n%4")
                 .arg(QFileInfo(path).fileName(), QString::fromStdString(file.format),
                      QString::fromStdString(obstacles->describe()),
                      QString::fromStdString(pathCheckText(check)));
      clear = check.clear();
    } catch (const std::exception& e) {
      text = QString::fromStdString(e.what());
      failed = true;
    }
    // Handed over under the lock the thread checkers see (ui/HandOver.h), even when
    // cancelled: what this thread touched is ordered before the GUI thread deletes it.
    if (cancelled->load()) return handOver([] {});
    handOver([&] {
      QMetaObject::invokeMethod(
          this,
          [this, number, text, clear, failed, points, done] {
            if (!thread_ || number_ != number) return;  // cancelled since
            thread_->wait();
            delete thread_;
            thread_ = nullptr;
            lastText_ = text.trimmed();
            if (!failed) map_->setCheckedPath(points);
            done(lastText_, clear, failed);
          },
          Qt::QueuedConnection);
    });
  });
  thread->setObjectName("path-check");
  thread_ = thread;
  thread->start();
}

std::optional<bool> PathCheckActions::checkNow(const QString& path) {
  std::optional<bool> result;
  start(path, [&result](const QString&, bool clear, bool failed) {
    if (!failed) result = clear;
  });
  while (!result && checking()) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
  return result;
}

}  // namespace oceanrl::ui
