// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QTimer>
#include <memory>
#include <random>
#include <vector>

#include "map/CachedItem.h"
#include "ocean/FlowField.h"

namespace oceanrl::ui {

// How the map draws the current (View > Flow).
enum class FlowStyle { Arrows, Streamlines, Particles };

// Streamlines of the current at one model hour, traced across the visible map: seeds on a
// pixel grid, each line followed both ways (second-order Runge-Kutta in the field's metres,
// a step of a few pixels) until it meets land, the map's edge, slack water or another line.
// Lines are drawn thicker and brighter where the current is faster, with a head at their
// middle pointing downstream. Laid in pixels at every view change, so their density stays
// the same at any zoom. Threading: GUI thread only.
class StreamlinesItem : public CachedItem {
 public:
  explicit StreamlinesItem(QCustomPlot* plot) : CachedItem(plot) {}
  void setField(std::shared_ptr<const FlowField> f, int t, double maxSpeed);
  int lineCount() const { return lines_; }  // of the last drawing

 protected:
  void paintAll(QCPPainter* painter) override;

 private:
  std::shared_ptr<const FlowField> field_;
  int t_ = 0;
  double maxSpeed_ = 0.0;
  int lines_ = 0;
};

// Particles carried by the current at one model hour, each with a short fading trail, moved
// by a timer on the GUI thread (20 frames a second) while the item is shown and running.
// Particles are kept in the field's metres: a pan or zoom keeps them where they are, and those
// that leave the view, reach land or grow old are sown again at random on the visible water.
// A frame repaints only the item's own layer. Exports draw the trails as vector lines.
class ParticlesItem : public QCPAbstractItem {
 public:
  static constexpr int kTrail = 10;  // positions kept per particle

  explicit ParticlesItem(QCustomPlot* plot);
  double selectTest(const QPointF&, bool, QVariant*) const override { return -1; }
  void setField(std::shared_ptr<const FlowField> f, int t, double maxSpeed);
  // The animation runs while this is on (the map shown, the style chosen) and a field is set.
  void setRunning(bool on);
  bool running() const { return timer_.isActive(); }
  // One frame: every particle moves on (public for tests and benches).
  void advance();
  int particleCount() const { return static_cast<int>(particles_.size()); }
  // Where each live particle is now, in the field's metres.
  std::vector<Vec2> positions() const;
  int framesDrawn() const { return frames_; }

 protected:
  void draw(QCPPainter* painter) override;

 private:
  struct Particle {
    Vec2 trail[kTrail];  // trail[(head - k) mod kTrail] is k frames ago
    int head = 0, length = 0, age = 0, life = 0;
  };
  void sow(Particle& p, const QRectF& view, bool randomAge);
  QRectF viewInMetres() const;
  double metresPerPixel() const;

  std::shared_ptr<const FlowField> field_;
  int t_ = 0;
  double maxSpeed_ = 0.0;
  std::vector<Particle> particles_;
  std::mt19937 rng_{12345};
  QTimer timer_;
  int frames_ = 0;
};

}  // namespace oceanrl::ui
