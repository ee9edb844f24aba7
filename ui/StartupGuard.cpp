// SPDX-License-Identifier: GPL-3.0-or-later
#include "StartupGuard.h"

#include <signal.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QSettings>
#include <QStandardPaths>
#include <QUrl>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace oceanrl::ui {
namespace {

bool gActive = false;

QString tr(const char* text) { return QCoreApplication::translate("StartupGuard", text); }

const char* kindName(StartupStage::Kind k) {
  switch (k) {
    case StartupStage::Kind::Study:
      return "study";
    case StartupStage::Kind::DataFile:
      return "file";
    case StartupStage::Kind::Settings:
      break;
  }
  return "settings";
}

// Whether process `pid` runs and is this program (its executable is ours).
bool isRunningOceanrl(long long pid) {
  if (pid <= 0 || pid > 0x7fffffff) return false;
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM) return false;
  const QString exe = QFileInfo(QStringLiteral("/proc/%1/exe").arg(pid)).symLinkTarget();
  const QString self = QFileInfo(QStringLiteral("/proc/self/exe")).symLinkTarget();
  return exe.isEmpty() || self.isEmpty() || exe == self;  // without /proc: trust the pid
}

void writeMarker(const StartupStage& stage) {
  QSaveFile f(StartupGuard::markerPath());
  QDir().mkpath(QFileInfo(f.fileName()).absolutePath());
  if (!f.open(QIODevice::WriteOnly)) return;  // no marker: the next start cannot ask
  f.write("pid=" + QByteArray::number(stage.pid) + "\nrestoring=" + kindName(stage.kind) +
          "\npath=" + QUrl::toPercentEncoding(stage.path) + "\n");
  f.commit();
}

}  // namespace

QString StartupGuard::settingsPath() {
  // QSettings' own rule on Unix (IniFormat): CONFIG/ORGANISATION/APPLICATION.conf. Computed,
  // not asked of a QSettings, so a settings file moved aside is never read first.
  const QString config = QStandardPaths::writableLocation(QStandardPaths::GenericConfigLocation);
  const QString org = QCoreApplication::organizationName();
  const QString app = QCoreApplication::applicationName();
  return QDir(config).filePath(QStringLiteral("%1/%2.conf").arg(org.isEmpty() ? app : org, app));
}

QString StartupGuard::markerPath() {
  const QFileInfo settings(settingsPath());
  return settings.dir().filePath(settings.completeBaseName() + QStringLiteral(".starting"));
}

std::optional<StartupStage> StartupGuard::unfinishedStart() {
  QFile f(markerPath());
  if (!f.open(QIODevice::ReadOnly)) return std::nullopt;
  StartupStage stage;
  // A few short lines written by this class; anything longer is not ours.
  for (const QByteArray& line : f.read(64 * 1024).split('\n')) {
    const int eq = line.indexOf('=');
    if (eq < 0) continue;
    const QByteArray key = line.left(eq), value = line.mid(eq + 1);
    if (key == "pid") stage.pid = value.toLongLong();
    if (key == "restoring")
      stage.kind = value == "study"  ? StartupStage::Kind::Study
                   : value == "file" ? StartupStage::Kind::DataFile
                                     : StartupStage::Kind::Settings;
    if (key == "path") stage.path = QUrl::fromPercentEncoding(value);
  }
  if (stage.pid == static_cast<long long>(::getpid()) || isRunningOceanrl(stage.pid))
    return std::nullopt;  // this process, or another window starting now
  return stage;
}

void StartupGuard::begin() {
  gActive = true;
  restoring(StartupStage::Kind::Settings);
}

void StartupGuard::restoring(StartupStage::Kind kind, const QString& path) {
  if (!gActive) return;
  writeMarker({kind, path, static_cast<long long>(::getpid())});
}

void StartupGuard::finish() {
  if (!gActive) return;
  gActive = false;
  QFile::remove(markerPath());
}

bool StartupGuard::active() { return gActive; }

QString StartupGuard::moveSavedStateAside(QString* error) {
  const QString settings = settingsPath();
  if (!QFileInfo(settings).isFile()) {
    QSettings().clear();
    return QString();
  }
  const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"));
  QString backup = settings + QStringLiteral(".backup-") + stamp;
  for (int n = 2; QFileInfo::exists(backup); ++n)
    backup = settings + QStringLiteral(".backup-%1-%2").arg(stamp).arg(n);
  // A rename in the same folder: the saved state is kept byte for byte, or nothing moves.
  if (std::rename(QFile::encodeName(settings).constData(), QFile::encodeName(backup).constData()) !=
      0) {
    *error = tr("cannot move %1 aside to %2: %3")
                 .arg(settings, QFileInfo(backup).fileName(),
                      QString::fromLocal8Bit(std::strerror(errno)));
    return QString();
  }
  // A QSettings of this process may hold the old values in memory: empty it, so nothing of
  // the old state is written back.
  QSettings s;
  s.clear();
  s.sync();
  return backup;
}

QString unfinishedStartText(const StartupStage& stage) {
  switch (stage.kind) {
    case StartupStage::Kind::DataFile:
      return tr("oceanrl did not start last time while reopening %1.").arg(stage.path);
    case StartupStage::Kind::Study:
      return tr("oceanrl did not start last time while reopening the study %1.").arg(stage.path);
    case StartupStage::Kind::Settings:
      break;
  }
  return tr("oceanrl did not start last time while reopening the saved settings.");
}

bool askStartClean(QWidget* parent, const StartupStage& stage) {
  QMessageBox box(QMessageBox::Warning, tr("oceanrl did not start last time"),
                  unfinishedStartText(stage), QMessageBox::NoButton, parent);
  box.setObjectName("startCleanQuestion");
  box.setInformativeText(
      tr("Start clean opens oceanrl with its defaults and keeps the saved state in a backup "
         "file beside %1. Try again reopens the saved state.")
          .arg(StartupGuard::settingsPath()));
  QPushButton* clean = box.addButton(tr("Start clean"), QMessageBox::AcceptRole);
  clean->setObjectName("startClean");
  QPushButton* again = box.addButton(tr("Try again"), QMessageBox::RejectRole);
  again->setObjectName("tryAgain");
  box.setDefaultButton(clean);
  box.exec();
  return box.clickedButton() == clean;
}

}  // namespace oceanrl::ui
