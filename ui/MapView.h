// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <qcustomplot.h>

#include <QColor>
#include <QImage>
#include <QString>
#include <memory>
#include <vector>

#include "TrainingWorker.h"
#include "map/FlowItems.h"
#include "map/ObstacleOutlines.h"
#include "ocean/FlowField.h"
#include "plan/OptimalPlanner.h"
#include "rl/Episode.h"

namespace oceanrl::ui {

class VectorFieldItem;
class PolicyArrowsItem;
class EndPointsItem;
class CoastItem;

// The map: current speed as a colour map with a colour bar, direction arrows whose grid is
// laid in screen pixels (so their density follows the zoom), land as filled coastline
// polygons, nodes without data hatched, lon/lat axes kept at the true aspect (1 deg of
// longitude is cos(lat) deg of latitude on screen), wheel zoom and drag pan, the mission
// (start, goal, dashed goal circle) and training overlays (latest episode path, end points of
// past episodes, greedy path, greedy action arrows, value function) and the time-optimal
// path of the mission; a legend in the emptiest corner names what is drawn.
//
// Two buffered layers: "field" (rasters, coast, arrows) and "paths" (paths, end points,
// markers). MapView::replot() redraws only the paths layer when nothing else changed since
// the last full redraw (the training refresh); any view change redraws everything.
//
// Mouse: left click = set start, right click = set goal, drag a marker to move it, drag
// elsewhere to pan, wheel to zoom; fitToField() restores the full view. The view only proposes
// positions (startPicked/goalPicked); the owner validates them and calls setMission().
//
// Threading: GUI thread only. It shares the FlowField read-only with the training worker.
class MapView : public QCustomPlot {
  Q_OBJECT

 public:
  explicit MapView(QWidget* parent = nullptr);
  ~MapView() override;

  // Shows `field` at model time `timeIndex` and fits the view to it.
  void setField(std::shared_ptr<const FlowField> field, int timeIndex = 0);
  void setTimeIndex(int timeIndex);
  const std::shared_ptr<const FlowField>& field() const { return field_; }
  int timeIndex() const { return timeIndex_; }

  void setMission(LonLat start, LonLat goal, double goalRadiusMetres);
  void setMissionVisible(bool visible);
  void setMarkersEditable(bool editable) { editable_ = editable; }

  void setCurrentPath(const std::vector<PathPoint>& path);
  void setGreedyPath(const std::vector<PathPoint>& path);
  // The time-optimal baseline of the mission (kept by clearTrainingResults; cleared by
  // setField and by an empty path).
  void setOptimalPath(const std::vector<PlanPoint>& path);
  void setOptimalPathVisible(bool on);
  // A path read by File > Check a path (empty: none); kept until another is checked.
  void setCheckedPath(const std::vector<LonLat>& points);
  int checkedPathPoints() const;
  bool optimalPathVisible() const { return optimalPathVisible_; }
  void addEndPoints(const std::vector<EpisodeStats>& episodes);
  void clearTrainingResults();
  void setPolicyOverlay(const PolicyOverlay& overlay);
  // Episodes learned by the policy the overlays show; -1 while none is shown.
  int policyOverlayEpisode() const { return hasOverlay_ ? overlayEpisode_ : -1; }

  // The current drawn or not, in the style View > Flow chooses (arrows by default).
  void setCurrentArrowsVisible(bool on);
  void setFlowStyle(FlowStyle style);
  FlowStyle flowStyle() const { return flowStyle_; }
  StreamlinesItem* streamlines() const { return streamlines_; }
  ParticlesItem* particles() const { return particles_; }
  // The GSHHG shoreline over the model's land (when one is installed); what was read, or why
  // nothing was, for the View menu.
  void setShorelineVisible(bool on);
  const QString& shorelineSource() const { return shorelineSource_; }
  bool hasShoreline() const;
  // The mission's obstacle set beyond the model's land (map/ObstacleOutlines: land by the
  // real shoreline, the clearance band, shallow water, no-go areas); nullptr: none. Shown
  // unless View > Obstacles is off. What is drawn, for the tests and the legend.
  void setObstacles(std::shared_ptr<const ObstacleOutlines> obstacles);
  void setObstaclesVisible(bool on);
  const CoastItem& coastLayer() const;
  int noGoAreasShown() const;
  void setPolicyArrowsVisible(bool on);
  void setValueMapVisible(bool on);
  bool valueMapVisible() const { return valueMapVisible_; }

  // Fits the whole field in the view at the true aspect.
  void fitToField();

  QPointF lonLatToPixel(LonLat p) const;
  LonLat pixelToLonLat(QPointF px) const;
  // "lon -118.4123°, lat 33.5012°  u 0.123 m/s  v -0.045 m/s  speed 0.131 m/s" (or land).
  QString describePoint(LonLat p) const;

  // Redraws the paths layer alone when only paths, end points or markers changed since the
  // last full redraw, else everything (hides QCustomPlot::replot for calls through MapView).
  void replot(QCustomPlot::RefreshPriority priority = QCustomPlot::rpRefreshHint);
  // Paints of the field layer and of the paths layer into the screen (not exports).
  struct Redraws {
    int field = 0, paths = 0;
  };
  Redraws redraws() const;

  // The caption of exported images: file, hour, depth, mission, then `note` (e.g. the gap).
  void setCaptionNote(const QString& note) { captionNote_ = note; }
  QString caption() const;

  static QColor landColor();
  static QColor noDataColor();
  static QColor outsideColor() { return QColor(236, 238, 241); }
  // The colour of the slowest and of the fastest current.
  QColor speedColor(double fraction) const;

  // The plot's axis rectangle (the map area) in widget pixels.
  QRect mapRect() const;

  // The path layers (for exports and tests): lon as key, lat as value.
  const QCPCurve* currentPathCurve() const { return currentPath_; }
  const QCPCurve* greedyPathCurve() const { return greedyPath_; }
  const QCPCurve* optimalPathCurve() const { return optimalPath_; }

 signals:
  void startPicked(oceanrl::LonLat p);
  void goalPicked(oceanrl::LonLat p);
  void hovered(const QString& text);

 protected:
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void hideEvent(QHideEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  enum class Drag { None, Start, Goal };
  void rebuildSpeedMap();
  void applyFlow();
  void enforceAspect();
  void updateMissionItems();
  double aspectRatio() const;
  void updateLegend();
  void placeLegend();
  void setPathData(QCPCurve* curve, QCPItemTracer* end, const std::vector<LonLat>& points);
  void markStaticChanged() { staticDirty_ = true; }
  void redrawField() {  // the field layer changed: redraw it at the next frame
    markStaticChanged();
    QCustomPlot::replot(rpQueuedReplot);
  }

  std::shared_ptr<const FlowField> field_;
  int timeIndex_ = 0;
  double speedScaleMax_ = 1.0;
  QCPColorGradient speedGradient_;
  QCPColorMap* speedMap_ = nullptr;
  QCPColorMap* valueMap_ = nullptr;
  QCPColorScale* colorScale_ = nullptr;
  VectorFieldItem* currents_ = nullptr;
  StreamlinesItem* streamlines_ = nullptr;
  ParticlesItem* particles_ = nullptr;  // on its own layer ("flow"), replotted alone
  FlowStyle flowStyle_ = FlowStyle::Arrows;
  bool currentsOn_ = true;
  PolicyArrowsItem* policyArrows_ = nullptr;
  EndPointsItem* endPoints_ = nullptr;
  CoastItem* coast_ = nullptr;
  QCPItemTracer* currentEnd_ = nullptr;
  QCPItemTracer* greedyEnd_ = nullptr;
  QCPCurve* currentPath_ = nullptr;
  QCPCurve* greedyPath_ = nullptr;
  QCPCurve* optimalPath_ = nullptr;
  QCPCurve* checkedPath_ = nullptr;
  QCPItemTracer* startMarker_ = nullptr;
  QCPItemTracer* goalMarker_ = nullptr;
  QCPItemText* startLabel_ = nullptr;
  QCPItemText* goalLabel_ = nullptr;
  QCPItemEllipse* goalCircle_ = nullptr;
  LonLat start_{}, goal_{};
  double goalRadius_ = 0.0;
  bool missionVisible_ = false;
  bool editable_ = true;
  bool valueMapVisible_ = false;
  bool optimalPathVisible_ = true;
  QString shorelineSource_;
  bool userNavigated_ = false;
  bool hasOverlay_ = false;
  int overlayEpisode_ = 0;
  bool inAspect_ = false;
  Drag drag_ = Drag::None;
  QPoint pressPos_;
  bool pressed_ = false;
  bool staticDirty_ = true;
  QCPRange shownX_, shownY_;  // the view of the last full redraw
  QRect shownRect_;
  QString captionNote_;
};

}  // namespace oceanrl::ui
