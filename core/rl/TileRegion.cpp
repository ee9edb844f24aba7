// SPDX-License-Identifier: GPL-3.0-or-later
#include "rl/TileRegion.h"

#include <algorithm>
#include <memory>

#include "plan/OptimalPlanner.h"
#include "sim/Environment.h"

namespace oceanrl {

TileBox tiledRegion(const FlowField& field, const RunSettings& settings) {
  const TileBox whole{field.xMin(), field.xMax(), field.yMin(), field.yMax()};
  if (settings.learner.tileRegion == TileRegion::Field) return whole;
  // The environment borrows the field for the plan only.
  const Environment env(std::shared_ptr<const FlowField>(&field, [](const FlowField*) {}),
                        settings);
  const MissionXY& m = env.mission();
  TileBox b{std::min(m.start.x, m.goal.x), std::max(m.start.x, m.goal.x),
            std::min(m.start.y, m.goal.y), std::max(m.start.y, m.goal.y)};
  PlannerOptions coarse;  // the grid path is close enough for a box: no refinement
  coarse.resolution = 200;
  coarse.refine = false;
  for (const PlanPoint& p : planTimeOptimal(env, coarse).path) {
    b.xMin = std::min(b.xMin, p.x);
    b.xMax = std::max(b.xMax, p.x);
    b.yMin = std::min(b.yMin, p.y);
    b.yMax = std::max(b.yMax, p.y);
  }
  const double margin = settings.learner.tileMargin * m.distance;
  b.xMin = std::max(whole.xMin, b.xMin - margin);
  b.xMax = std::min(whole.xMax, b.xMax + margin);
  b.yMin = std::max(whole.yMin, b.yMin - margin);
  b.yMax = std::min(whole.yMax, b.yMax + margin);
  return b;
}

}  // namespace oceanrl
