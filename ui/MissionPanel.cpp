// SPDX-License-Identifier: GPL-3.0-or-later
#include "MissionPanel.h"

#include <QDateTime>
#include <QEvent>
#include <QFontMetrics>
#include <QHeaderView>
#include <QLabel>
#include <QResizeEvent>
#include <QTableWidget>
#include <QTimeZone>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace oceanrl::ui {
namespace {

enum Column { kIndex, kLon, kLat, kDistance, kElapsed, kEta, kColumns };

QString degrees(double v, char positive, char negative) {
  return QStringLiteral("%1° %2")
      .arg(std::abs(v), 0, 'f', 4)
      .arg(QChar(v < 0 ? negative : positive));
}

QString lonLatText(LonLat p) { return degrees(p.lon, 'E', 'W') + ", " + degrees(p.lat, 'N', 'S'); }

// N, NNE, ... for a compass bearing.
QString compassPoint(double bearingDeg) {
  static const char* points[] = {"N", "NNE", "NE", "ENE", "E", "ESE", "SE", "SSE",
                                 "S", "SSW", "SW", "WSW", "W", "WNW", "NW", "NNW"};
  return points[static_cast<int>(std::floor(bearingDeg / 22.5 + 0.5)) % 16];
}

}  // namespace

MissionPanel::MissionPanel(QWidget* parent)
    : QWidget(parent),
      readout_(new QLabel),
      optimal_(new QLabel),
      greedy_(new QLabel),
      table_(new QTableWidget(0, kColumns)) {
  for (QLabel* l : {readout_, optimal_, greedy_}) {
    l->setWordWrap(true);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  }
  table_->setHorizontalHeaderLabels(
      {tr("#"), tr("lon"), tr("lat"), tr("along km"), tr("elapsed h:mm"), tr("ETA (UTC)")});
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  table_->setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  // Fixed sections sized once from each column's fixed text format: ResizeToContents
  // measured every cell's size hint on every refresh, seconds per hour change.
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  table_->horizontalHeader()->setStretchLastSection(false);
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  sizeColumns();
  table_->setToolTip(
      tr("One row per waypoint of waypoints.csv (every 1 km along the greedy "
         "path): arrival time after the start and as a UTC clock time from "
         "the model time the mission starts at"));
  // Beside the table in a wide dock (below the map), above it in a narrow one.
  auto* info = new QWidget;
  auto* column = new QVBoxLayout(info);
  column->setContentsMargins(0, 0, 0, 0);
  for (QLabel* l : {readout_, optimal_, greedy_}) column->addWidget(l);
  info->setMinimumWidth(fontMetrics().averageCharWidth() * 44);
  info->setMaximumWidth(fontMetrics().averageCharWidth() * 60);
  info->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Maximum);
  layout_ = new QBoxLayout(QBoxLayout::TopToBottom, this);
  layout_->addWidget(info, 0, Qt::AlignTop);
  layout_->addWidget(table_, 1);
  clearGreedy(tr("No path yet"));
}

void MissionPanel::sizeColumns() {
  // The widest text each column can hold: its header or its format's widest value.
  static const char* widest[kColumns] = {"9999",    "-180.0000", "-90.0000",
                                         "99999.9", "9999:59",   "2022-12-31 23:59"};
  const QFontMetrics cell(table_->font());
  const QFontMetrics header(table_->horizontalHeader()->font());
  const int pad = 3 * cell.averageCharWidth();
  for (int c = 0; c < kColumns; ++c) {
    const QString title = table_->horizontalHeaderItem(c)->text();
    const int w = std::max(cell.horizontalAdvance(QString::fromLatin1(widest[c])),
                           header.horizontalAdvance(title));
    table_->horizontalHeader()->resizeSection(c, w + pad);
  }
}

void MissionPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::FontChange || event->type() == QEvent::StyleChange) sizeColumns();
  QWidget::changeEvent(event);
}

void MissionPanel::resizeEvent(QResizeEvent* event) {
  layout_->setDirection(event->size().width() >= 760 ? QBoxLayout::LeftToRight
                                                     : QBoxLayout::TopToBottom);
  QWidget::resizeEvent(event);
}

void MissionPanel::showMission(const MissionSettings& m, const MissionLeg* leg) {
  QString text = tr("Start %1\nGoal %2").arg(lonLatText(m.start), lonLatText(m.goal));
  if (leg)
    text += tr("\nDistance %1 km, initial bearing %2° (%3)")
                .arg(leg->distanceMetres / 1000.0, 0, 'f', 1)
                .arg(leg->bearingDeg, 0, 'f', 0)
                .arg(compassPoint(leg->bearingDeg));
  readout_->setText(text);
}

void MissionPanel::showOptimal(const QString& text) { optimal_->setText(text); }

void MissionPanel::showGreedy(const QString& summary, const std::vector<Waypoint>& waypoints,
                              double startUnixSeconds) {
  greedy_->setText(summary);
  // One repaint for the whole table, and the items of the rows already there reused (their
  // text set only where it changed).
  table_->setUpdatesEnabled(false);
  table_->setRowCount(static_cast<int>(waypoints.size()));
  for (int r = 0; r < table_->rowCount(); ++r) {
    const Waypoint& w = waypoints[static_cast<size_t>(r)];
    const QStringList cells = {QString::number(r),
                               QString::number(w.position.lon, 'f', 4),
                               QString::number(w.position.lat, 'f', 4),
                               QString::number(w.distanceMetres / 1000.0, 'f', 1),
                               hoursMinutes(w.elapsed),
                               utcClock(startUnixSeconds + w.elapsed)};
    for (int c = 0; c < kColumns; ++c) {
      if (QTableWidgetItem* item = table_->item(r, c)) {
        if (item->text() != cells[c]) item->setText(cells[c]);
        continue;
      }
      auto* item = new QTableWidgetItem(cells[c]);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(r, c, item);
    }
  }
  table_->setEnabled(true);
  table_->setUpdatesEnabled(true);
}

void MissionPanel::clearGreedy(const QString& why) {
  greedy_->setText(why);
  table_->setRowCount(0);
  table_->setEnabled(false);
}

QString MissionPanel::hoursMinutes(double seconds) {
  const long minutes = std::lround(seconds / 60.0);
  return QStringLiteral("%1:%2").arg(minutes / 60).arg(minutes % 60, 2, 10, QChar('0'));
}

QString MissionPanel::utcClock(double unixSeconds) {
  return QDateTime::fromSecsSinceEpoch(static_cast<qint64>(std::llround(unixSeconds)),
                                       QTimeZone::utc())
      .toString(QStringLiteral("yyyy-MM-dd HH:mm"));
}

}  // namespace oceanrl::ui
