// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <gtest/gtest.h>

#include "rl/Episode.h"

namespace oceanrl::testing {

// Two rollouts are the same path bit for bit: every step's action, position and heading.
inline void expectSamePath(const RolloutResult& a, const RolloutResult& b) {
  ASSERT_EQ(a.path.size(), b.path.size());
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.reachedGoal, b.reachedGoal);
  EXPECT_EQ(a.ret, b.ret);
  EXPECT_EQ(a.travelTime, b.travelTime);
  for (size_t k = 0; k < a.path.size(); ++k) {
    ASSERT_EQ(a.path[k].x, b.path[k].x) << "step " << k;
    ASSERT_EQ(a.path[k].y, b.path[k].y) << "step " << k;
    ASSERT_EQ(a.path[k].action, b.path[k].action) << "step " << k;
    ASSERT_EQ(a.path[k].heading, b.path[k].heading) << "step " << k;
  }
}

}  // namespace oceanrl::testing
