// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <optional>
#include <utility>

#include "ocean/FlowField.h"

namespace oceanrl::ui {

// One line under an exported map: "FILE · hour N (date UTC) · depth · start → goal · note".
QString mapCaption(const FlowField* field, int timeIndex,
                   const std::optional<std::pair<LonLat, LonLat>>& mission, const QString& note);

}  // namespace oceanrl::ui
