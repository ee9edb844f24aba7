// SPDX-License-Identifier: GPL-3.0-or-later
#include "AgentMarker.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

namespace oceanrl::ui {

AgentMarker::AgentMarker(QCustomPlot* map) : QObject(map), map_(map) {
  item_ = new QCPItemTracer(map);
  item_->setLayer(QStringLiteral("paths"));
  item_->setStyle(QCPItemTracer::tsSquare);
  item_->setSize(11);
  item_->setPen(QPen(Qt::white, 2.0));
  item_->setBrush(QColor(20, 20, 20));
  item_->setSelectable(false);
  item_->position->setType(QCPItemPosition::ptPlotCoords);
  item_->setVisible(false);
  timer_.setInterval(33);
  connect(&timer_, &QTimer::timeout, this, &AgentMarker::advance);
}

bool AgentMarker::visible() const { return item_->visible(); }

void AgentMarker::setShown(bool on) { item_->setVisible(on); }

void AgentMarker::play(std::vector<PathPoint> path, int durationMs, int episode) {
  path_ = std::move(path);
  durationMs_ = std::max(1, durationMs);
  episode_ = episode;
  index_ = 0;
  doneMs_ = 0;
  paused_ = false;
  if (path_.empty()) return stop();
  item_->setVisible(true);
  clock_.start();
  timer_.start();
  emit started(episode);
  advance();
}

void AgentMarker::pause() {
  if (!timer_.isActive()) return;
  doneMs_ += clock_.elapsed();
  timer_.stop();
  paused_ = true;
}

void AgentMarker::resume() {
  if (!paused_) return;
  paused_ = false;
  clock_.start();
  timer_.start();
}

void AgentMarker::stop() {
  const bool moving = timer_.isActive() || paused_;
  timer_.stop();
  paused_ = false;
  item_->setVisible(false);
  if (moving) emit finished();
}

LonLat AgentMarker::position() const {
  return {item_->position->coords().x(), item_->position->coords().y()};
}

void AgentMarker::advance() {
  const double progress = std::min(1.0, double(doneMs_ + clock_.elapsed()) / durationMs_);
  const double at = progress * double(path_.size() - 1);
  index_ = std::min(static_cast<int>(at), static_cast<int>(path_.size()) - 1);
  const LonLat a = path_[index_].position;
  const LonLat b = path_[std::min(index_ + 1, static_cast<int>(path_.size()) - 1)].position;
  const double f = at - index_;
  item_->position->setCoords(a.lon + f * (b.lon - a.lon), a.lat + f * (b.lat - a.lat));
  emit moved(index_);
  if (progress >= 1.0) {
    timer_.stop();
    emit finished();
  }
}

}  // namespace oceanrl::ui
