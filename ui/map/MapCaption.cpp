// SPDX-License-Identifier: GPL-3.0-or-later
#include "map/MapCaption.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QFileInfo>
#include <QStringList>

namespace oceanrl::ui {

QString mapCaption(const FlowField* field, int timeIndex,
                   const std::optional<std::pair<LonLat, LonLat>>& mission, const QString& note) {
  auto tr = [](const char* text) { return QCoreApplication::translate("MapView", text); };
  QStringList parts;
  if (field) {
    const FlowField& f = *field;
    parts << QFileInfo(QString::fromStdString(f.origin().path)).fileName();
    QString hour = tr("hour %1").arg(f.firstTimeIndex() + timeIndex);
    if (timeIndex >= 0 && timeIndex < static_cast<int>(f.times().size()))
      hour +=
          QStringLiteral(" (%1 UTC)")
              .arg(QDateTime::fromSecsSinceEpoch(static_cast<qint64>(f.times()[timeIndex]), Qt::UTC)
                       .toString(QStringLiteral("yyyy-MM-dd HH:mm")));
    parts << hour;
    parts << (f.origin().verticalLabel.empty() ? tr("surface")
                                               : QString::fromStdString(f.origin().verticalLabel));
    if (mission)
      parts << tr("start %1, %2 → goal %3, %4")
                   .arg(mission->first.lon, 0, 'f', 4)
                   .arg(mission->first.lat, 0, 'f', 4)
                   .arg(mission->second.lon, 0, 'f', 4)
                   .arg(mission->second.lat, 0, 'f', 4);
  }
  if (!note.isEmpty()) parts << note;
  parts.removeAll(QString());
  return parts.join(QStringLiteral("  ·  "));
}

}  // namespace oceanrl::ui
