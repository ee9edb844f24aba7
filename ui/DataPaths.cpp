// SPDX-License-Identifier: GPL-3.0-or-later
#include "DataPaths.h"

#include <QFileInfo>

#include "ocean/DataFiles.h"

namespace oceanrl::ui {
namespace {

QStringList toQt(const std::vector<std::string>& list) {
  QStringList out;
  for (const std::string& s : list) out << QString::fromStdString(s);
  return out;
}

}  // namespace

QStringList dataDirectories() { return toQt(bundledDataDirectories()); }

QStringList presetDirectories() { return toQt(oceanrl::presetDirectories()); }

QString findDataFile(const QString& fileName) {
  return QString::fromStdString(findBundledDataFile(fileName.toStdString()));
}

QString resolveDataFile(const QString& path, const QString& baseDir) {
  const DataFileChoice choice = oceanrl::resolveDataFile(path.toStdString(), baseDir.toStdString());
  const QFileInfo chosen(QString::fromStdString(choice.path));
  return chosen.isFile() ? chosen.absoluteFilePath() : path;
}

QStringList bundledPresets() { return toQt(oceanrl::bundledPresets()); }

}  // namespace oceanrl::ui
