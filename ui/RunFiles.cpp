// SPDX-License-Identifier: GPL-3.0-or-later
#include "RunFiles.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTextStream>
#include <exception>

#include "io/ConfigJson.h"
#include "io/RunFolder.h"

namespace oceanrl::ui {
namespace {

// Calls row(fields, lineNumber) for every data line; columns named in `wanted` must exist.
bool readCsv(const QString& path, const QStringList& wanted, QList<int>* columns,
             const std::function<bool(const QStringList&, int)>& row, QString* error) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) {
    if (error) *error = QStringLiteral("cannot read %1: %2").arg(path, f.errorString());
    return false;
  }
  QTextStream in(&f);
  const QStringList header = in.readLine().trimmed().split(',');
  columns->clear();
  for (const QString& w : wanted) {
    const int c = header.indexOf(w);
    if (c < 0) {
      if (error) *error = QStringLiteral("%1 has no column '%2'").arg(path, w);
      return false;
    }
    columns->push_back(c);
  }
  int line = 1;
  while (!in.atEnd()) {
    ++line;
    const QString text = in.readLine().trimmed();
    if (text.isEmpty()) continue;
    const QStringList fields = text.split(',');
    if (!row(fields, line)) {
      if (error)
        *error = QStringLiteral("%1 line %2 is malformed: %3").arg(path).arg(line).arg(text);
      return false;
    }
  }
  return true;
}

bool number(const QStringList& fields, int column, double* out) {
  if (column >= fields.size()) return false;
  bool ok = false;
  *out = fields[column].toDouble(&ok);
  return ok;
}

}  // namespace

bool readRunFolder(const QString& dir, RunOverlay* out, QString* error) {
  *out = RunOverlay{};
  const QDir d(dir);
  if (!d.exists()) {
    if (error) *error = QStringLiteral("run folder %1 does not exist").arg(dir);
    return false;
  }
  const QString episodes = d.filePath("episodes.csv"), greedy = d.filePath("greedy_path.csv");
  const QString config = d.filePath("config.json");
  // A FIFO or device in the folder's place is refused by name, never opened (it would block).
  for (const QString& f : {episodes, greedy, config})
    if (QFileInfo(f).exists() && !QFileInfo(f).isFile()) {
      if (error) *error = QStringLiteral("%1: not a regular file").arg(f);
      return false;
    }
  const bool haveEpisodes = QFileInfo(episodes).isFile(), haveGreedy = QFileInfo(greedy).isFile();
  if (!haveEpisodes && !haveGreedy) {
    if (error) *error = QStringLiteral("%1 has neither episodes.csv nor greedy_path.csv").arg(dir);
    return false;
  }
  if (haveEpisodes) {
    try {
      out->episodes = readEpisodesCsv(episodes.toStdString());
    } catch (const std::exception& e) {
      if (error) *error = QString::fromStdString(e.what());
      return false;
    }
  }
  QList<int> c;
  if (haveGreedy && !readCsv(
                        greedy, {"step", "time_s", "lon", "lat"}, &c,
                        [&](const QStringList& f, int) {
                          double v[4];
                          for (int k = 0; k < 4; ++k)
                            if (!number(f, c[k], &v[k])) return false;
                          PathPoint p;
                          p.step = static_cast<int>(v[0]);
                          p.elapsed = v[1];
                          p.position = {v[2], v[3]};
                          out->greedyPath.push_back(p);
                          return true;
                        },
                        error))
    return false;
  if (QFileInfo(config).isFile()) {
    try {
      out->settings = settingsFromJson(readJsonFile(config.toStdString()));
    } catch (const std::exception& e) {
      if (error) *error = QString::fromStdString(e.what());
      return false;
    }
  }
  return true;
}

}  // namespace oceanrl::ui
