#include "DataPaths.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QSet>

namespace oceanrl::ui {
namespace {

QStringList baseDirectories() {
  QStringList dirs;
  const QString exeDir =
      QCoreApplication::instance() ? QCoreApplication::applicationDirPath() : QString();
  if (!exeDir.isEmpty()) {
    dirs << exeDir << exeDir + "/../share/oceanrl";
    QDir up(exeDir);
    for (int k = 0; k < 4 && up.cdUp(); ++k) dirs << up.absolutePath();
  }
#ifdef OCEANRL_INSTALL_DATADIR
  dirs << QStringLiteral(OCEANRL_INSTALL_DATADIR);
#endif
#ifdef OCEANRL_SOURCE_DIR
  dirs << QStringLiteral(OCEANRL_SOURCE_DIR);
#endif
  dirs << QDir::currentPath();
  return dirs;
}

}  // namespace

QStringList dataDirectories() {
  QStringList out;
  for (const QString& d : baseDirectories()) out << d + "/data";
  return out;
}

QStringList presetDirectories() {
  QStringList out;
  for (const QString& d : baseDirectories()) out << d + "/resources/sweeps" << d + "/sweeps";
  return out;
}

QString findDataFile(const QString& fileName) {
  for (const QString& d : dataDirectories()) {
    const QFileInfo f(QDir(d).filePath(fileName));
    if (f.isFile()) return f.canonicalFilePath();
  }
  return QString();
}

QString resolveDataFile(const QString& path, const QString& baseDir) {
  if (QFileInfo(path).isFile()) return QFileInfo(path).absoluteFilePath();
  if (!baseDir.isEmpty() && QFileInfo(path).isRelative()) {
    const QFileInfo near(QDir(baseDir).filePath(path));
    if (near.isFile()) return near.absoluteFilePath();
  }
  const QString bundled = findDataFile(QFileInfo(path).fileName());
  return bundled.isEmpty() ? path : bundled;
}

QStringList bundledPresets() {
  QStringList out;
  QSet<QString> names;
  for (const QString& d : presetDirectories()) {
    const QDir dir(d);
    for (const QFileInfo& f : dir.entryInfoList({"*.json"}, QDir::Files, QDir::Name)) {
      if (names.contains(f.fileName())) continue;
      names.insert(f.fileName());
      out << f.canonicalFilePath();
    }
  }
  return out;
}

}  // namespace oceanrl::ui
