// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ocean/FlowField.h"
#include "sim/Settings.h"

namespace oceanrl {

// The (x, y) box, metres in the field's plane, that a run's tile coder spans.
struct TileBox {
  double xMin = 0.0, xMax = 0.0, yMin = 0.0, yMax = 0.0;
};

// TileRegion::Field: the field's whole region (the paper's choice: tile widths follow the
// file). TileRegion::Mission: the box around the start, the goal and the time-optimal path
// (a grid plan in the run's currents: its fixed hour, or time-varying from the start hour),
// widened on every side by learner.tileMargin times the start-goal distance and clipped to
// the field, so tile widths follow the mission. An unreachable goal leaves the box around
// start and goal. Deterministic: the same field and settings give the same box, so a
// policy's tiles can be rebuilt; policy files store the box itself.
TileBox tiledRegion(const FlowField& field, const RunSettings& settings);

}  // namespace oceanrl
