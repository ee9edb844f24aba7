// SPDX-License-Identifier: GPL-3.0-or-later
#include "map/ObstacleOutlines.h"

#include <mutex>

#include "map/CoastItem.h"

namespace oceanrl::ui {

namespace {

std::shared_ptr<const ObstacleOutlines> build(const ObstacleMap& obstacles) {
  auto out = std::make_shared<ObstacleOutlines>();
  const RasterGrid& g = obstacles.grid();
  const LocalProjection& projection = obstacles.field().projection();
  // Outline vertices are in cell units with cell (i, j)'s centre at (i, j).
  auto toLonLat = [&](std::vector<QPolygonF> loops) {
    for (QPolygonF& loop : loops)
      for (QPointF& p : loop) {
        const LonLat q =
            projection.toLonLat({g.x0 + (p.x() + 0.5) * g.cell, g.y0 + (p.y() + 0.5) * g.cell});
        p = QPointF(q.lon, q.lat);
      }
    return loops;
  };
  auto of = [&](ObstacleKind k) {
    return toLonLat(valueOutlines(obstacles.kinds(), g.nx, g.ny, static_cast<std::uint8_t>(k)));
  };
  if (obstacles.coastCells() > 0) out->coast = of(ObstacleKind::Coast);
  if (obstacles.clearance() > 0.0) out->clearance = of(ObstacleKind::Clearance);
  if (obstacles.shallowCells() > 0) out->shallow = of(ObstacleKind::Shallow);
  for (const NoGoArea& a : obstacles.noGoAreas()) {
    auto& rings = out->noGo.emplace_back();
    for (const auto& ring : a.rings) {
      QPolygonF poly;
      poly.reserve(static_cast<int>(ring.size()));
      for (const LonLat& p : ring) poly << QPointF(p.lon, p.lat);
      rings.push_back(std::move(poly));
    }
  }
  out->clearanceMetres = obstacles.clearance();
  out->shallowLimitMetres = obstacles.bathymetry() ? obstacles.shallowLimit() : 0.0;
  return out;
}

}  // namespace

std::shared_ptr<const ObstacleOutlines> obstacleOutlinesOf(
    const std::shared_ptr<const ObstacleMap>& obstacles) {
  if (!obstacles) return nullptr;
  // The sets of the last few missions (ObstacleMap::forMission keeps as many), while they live.
  struct Entry {
    std::weak_ptr<const ObstacleMap> set;
    std::shared_ptr<const ObstacleOutlines> outlines;
  };
  static std::mutex mutex;
  static std::vector<Entry> cache;
  {
    std::lock_guard lock(mutex);
    for (const Entry& e : cache)
      if (e.set.lock() == obstacles) return e.outlines;
  }
  std::shared_ptr<const ObstacleOutlines> outlines = build(*obstacles);
  std::lock_guard lock(mutex);
  std::erase_if(cache, [](const Entry& e) { return e.set.expired(); });
  if (cache.size() >= 4) cache.erase(cache.begin());
  cache.push_back({obstacles, outlines});
  return outlines;
}

}  // namespace oceanrl::ui
