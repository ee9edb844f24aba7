// SPDX-License-Identifier: GPL-3.0-or-later
#include "DataPaths.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QSet>

#include "ocean/DataFiles.h"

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
  const QString exeDir =
      QCoreApplication::instance() ? QCoreApplication::applicationDirPath() : QString();
#ifdef OCEANRL_SOURCE_DIR
  const std::string source = OCEANRL_SOURCE_DIR;
#else
  const std::string source;
#endif
  QStringList out;
  for (const std::string& d : bundledDataDirectories(exeDir.toStdString(), source))
    out << QString::fromStdString(d);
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
  std::vector<std::string> dirs;
  for (const QString& d : dataDirectories()) dirs.push_back(d.toStdString());
  const DataFileChoice choice =
      oceanrl::resolveDataFile(path.toStdString(), dirs, baseDir.toStdString());
  const QFileInfo chosen(QString::fromStdString(choice.path));
  return chosen.isFile() ? chosen.absoluteFilePath() : path;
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
