// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <vector>

#include "rl/Episode.h"

class QCustomPlot;
class QCPItemTracer;

namespace oceanrl::ui {

// The vehicle on the map: a marker on the map's "paths" layer that moves along a path from
// its first point to its last in a given time (an episode of the Watch pace, a replay of
// the greedy path). moved() says which point it has reached after every step of the
// animation (~30 a second), so the owner can draw the trail behind it, advance the hour
// shown with the vehicle's clock and redraw.
// Threading: GUI thread only.
class AgentMarker : public QObject {
  Q_OBJECT

 public:
  explicit AgentMarker(QCustomPlot* map);

  // Moves the marker along `path` in `durationMs` (restarts when one is playing); `episode`
  // names the path (started()), 0 = a replay.
  void play(std::vector<PathPoint> path, int durationMs, int episode = 0);
  // Stops the marker where it is; resume() goes on from there.
  void pause();
  void resume();
  // Ends the animation and hides the marker.
  void stop();

  bool playing() const { return timer_.isActive(); }
  bool paused() const { return paused_; }
  bool visible() const;
  // Shows or hides the marker without changing the animation (an export leaves it out).
  void setShown(bool on);
  int episode() const { return episode_; }
  const std::vector<PathPoint>& path() const { return path_; }
  // The point of path() the marker has reached, and where it is (between two points).
  int index() const { return index_; }
  LonLat position() const;

 signals:
  void started(int episode);
  void moved(int index);
  void finished();

 private:
  void advance();

  QCustomPlot* map_;
  QCPItemTracer* item_;
  QTimer timer_;
  QElapsedTimer clock_;
  std::vector<PathPoint> path_;
  qint64 doneMs_ = 0;  // animation time before the last resume
  int durationMs_ = 1;
  int index_ = 0;
  int episode_ = 0;
  bool paused_ = false;
};

}  // namespace oceanrl::ui
