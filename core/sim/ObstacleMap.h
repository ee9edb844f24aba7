// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "ocean/Bathymetry.h"
#include "ocean/FlowField.h"
#include "ocean/GshhgLand.h"
#include "ocean/NoGoAreas.h"
#include "sim/Settings.h"

namespace oceanrl {

// What keeps a vehicle out of a place, in the order a refusal names them.
enum class ObstacleKind : std::uint8_t {
  Clear = 0,
  Model = 1,      // the model's land or no data
  Coast = 2,      // land by the GSHHG shoreline
  Clearance = 3,  // closer to an obstacle than the clearance
  NoGo = 4,       // inside a no-go polygon (--no-go)
  Shallow = 5,    // shallower than the vehicle's depth plus the bottom clearance (--bathymetry)
};
const char* toString(ObstacleKind k);

// The one obstacle set of a mission: the union of the model's land and no data, the real
// shoreline (GSHHG), the no-go polygons (--no-go), water too shallow for the vehicle
// (--bathymetry) and the clearance around all of them, rasterised
// once onto square cells in the field's plane, fine enough for the clearance (a sixth of it; a
// quarter of the field's cells when there is none; at most 16 million cells). Every cell that any
// obstacle touches is blocked, and every cell any point of which may lie within the clearance of a
// blocked one (centre distance - diagonal < clearance): the set errs on the safe side, by at most
// one cell at an obstacle's edge and 1.5 cells (a quarter of the clearance) at the clearance's. The
// environment's steps and the planner's edges both test their chords with segmentIsClear(), an
// exact traversal of the cells the chord crosses, so neither a learned nor a planned path can touch
// land.
//
// With no coast and no clearance the set is the model's land alone and segmentIsClear() is
// FlowField::segmentIsClear itself (the same numbers as without this class).
//
// Immutable after construction; shared read-only between threads.
class ObstacleMap {
 public:
  ObstacleMap(const FlowField& field, const EnvironmentSettings& settings);

  // The set of `settings` on `field`, built once and shared by every environment of the
  // mission (a small cache of the sets built last, keyed by field and settings).
  static std::shared_ptr<const ObstacleMap> forMission(
      const std::shared_ptr<const FlowField>& field, const EnvironmentSettings& settings);

  // The straight segment a-b stays inside the region and off every blocked cell.
  bool segmentIsClear(double ax, double ay, double bx, double by) const {
    if (exactModel_) return field_->segmentIsClear(ax, ay, bx, by);
    const bool endsInside = (ax >= xMin_) & (ax <= xMax_) & (ay >= yMin_) & (ay <= yMax_) &
                            (bx >= xMin_) & (bx <= xMax_) & (by >= yMin_) & (by <= yMax_);
    if (!endsInside) return false;
    const double fax = (ax - grid_.x0) * invCell_, fay = (ay - grid_.y0) * invCell_;
    const double fbx = (bx - grid_.x0) * invCell_, fby = (by - grid_.y0) * invCell_;
    // Open water (most steps): a chord shorter than a block, starting in a block whose
    // neighbours are all clear, stays in them.
    const double ddx = fbx - fax, ddy = fby - fay;
    const int bi = static_cast<int>(fax * invBlock_), bj = static_cast<int>(fay * invBlock_);
    if ((ddx <= blockCells_) & (ddx >= -blockCells_) & (ddy <= blockCells_) &
        (ddy >= -blockCells_) & (blockClear_[static_cast<size_t>(bj) * blocksX_ + bi] != 0))
        [[likely]]
      return true;
    return walk(fax, fay, fbx, fby);
  }

  // Inside the region and not blocked.
  bool isClear(double x, double y) const { return kindAt(x, y) == ObstacleKind::Clear; }
  bool isClear(LonLat p) const;
  // What blocks (x, y); Model outside the region.
  ObstacleKind kindAt(double x, double y) const;
  // Metres from (x, y) to the nearest cell of the model's land or the coast, to within a
  // cell (the distance from the point's cell centre to the nearest blocked cell's edge);
  // infinite when the region has none.
  double clearanceAt(double x, double y) const;
  // The kind of the hard obstacle (Model, Coast or NoGo) nearest to (x, y) within `radius`
  // metres, and its distance; Clear when there is none.
  ObstacleKind nearestHard(double x, double y, double radius, double* distance) const;
  // a and b are clear and joined through clear cells (side to side, as chords pass).
  bool connected(Vec2 a, Vec2 b) const;
  // The least clearAnceAt() along a polyline (sampled every half cell), and where.
  double minClearance(const std::vector<Vec2>& path, Vec2* where = nullptr) const;

  const FlowField& field() const { return *field_; }
  const RasterGrid& grid() const { return grid_; }
  const std::vector<std::uint8_t>& kinds() const { return kind_; }
  double clearance() const { return clearance_; }
  bool coastOn() const { return !coastFile_.empty(); }
  const std::string& coastFile() const { return coastFile_; }  // empty: no coast
  char coastResolution() const { return coastResolution_; }
  long coastCells() const { return coastCells_; }
  // The no-go polygons (lon/lat, as read) and the one that holds (x, y), else the nearest
  // to it (nullptr when there are none).
  const std::vector<NoGoArea>& noGoAreas() const { return noGo_; }
  const NoGoArea* noGoAreaNear(double x, double y) const;
  long noGoCells() const { return noGoCells_; }
  // The bathymetry (nullptr without one), the least depth a vehicle needs (its depth plus
  // the bottom clearance) and the cells shallower than that.
  const Bathymetry* bathymetry() const { return bathymetry_.get(); }
  double shallowLimit() const { return shallowLimit_; }
  long shallowCells() const { return shallowCells_; }
  // "GSHHG full resolution (binned_GSHHS_f.nc), clearance 200 m, cells of 50 m".
  std::string describe() const;

 private:
  bool walk(double fax, double fay, double fbx, double fby) const;
  void rasterizePolygon(const std::vector<std::vector<Vec2>>& rings);
  long cellOf(double x, double y) const;  // -1 outside

  const FlowField* field_ = nullptr;
  bool exactModel_ = false;
  double xMin_ = 0, xMax_ = 0, yMin_ = 0, yMax_ = 0;
  RasterGrid grid_;
  double invCell_ = 1.0;
  std::vector<std::uint8_t> kind_;  // ObstacleKind per cell
  std::vector<float> distance_;     // centre to nearest hard cell centre, cells
  int blockCells_ = 1, blocksX_ = 1, blocksY_ = 1;
  double invBlock_ = 1.0;
  std::vector<std::uint8_t> blockClear_;  // the block and its 8 neighbours are all clear
  double clearance_ = 0.0;
  std::string coastFile_;
  char coastResolution_ = 0;
  long coastCells_ = 0;
  std::vector<NoGoArea> noGo_;
  std::vector<std::vector<std::vector<Vec2>>> noGoXY_;  // the polygons' rings in the plane
  long noGoCells_ = 0;
  std::shared_ptr<const Bathymetry> bathymetry_;
  double shallowLimit_ = 0.0;
  long shallowCells_ = 0;
  mutable std::once_flag componentsOnce_;
  mutable std::vector<int> component_;  // connected clear cells share a number; -1 blocked
};

}  // namespace oceanrl
