// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QPolygonF>
#include <memory>
#include <vector>

#include "sim/ObstacleMap.h"

namespace oceanrl::ui {

// What a mission's obstacle set (sim/ObstacleMap) adds to the model's land, as lon/lat
// loops for the map: the land by the real shoreline where the model has water, the band
// within the clearance, water too shallow for the vehicle, and the no-go polygons as read.
// The loops are the outlines of the set's own cells (maskOutlines over its raster, straight
// runs merged), so the map shows what the environment and the planner test, cell for cell.
struct ObstacleOutlines {
  std::vector<QPolygonF> coast;              // odd-even loops
  std::vector<QPolygonF> clearance;          // odd-even loops
  std::vector<QPolygonF> shallow;            // odd-even loops
  std::vector<std::vector<QPolygonF>> noGo;  // rings per area
  double clearanceMetres = 0.0;
  double shallowLimitMetres = 0.0;  // the least depth the vehicle needs (with --bathymetry)
  bool empty() const {
    return coast.empty() && clearance.empty() && shallow.empty() && noGo.empty();
  }
};

// The outlines of `obstacles` (nullptr: nullptr). Built once per set and kept while the set
// lives, so asking again for the same set is free. Safe to call from any thread; the result
// is immutable. A few hundred milliseconds for a set of 16 million cells.
std::shared_ptr<const ObstacleOutlines> obstacleOutlinesOf(
    const std::shared_ptr<const ObstacleMap>& obstacles);

}  // namespace oceanrl::ui
