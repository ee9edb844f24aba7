// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

namespace oceanrl {

// The points of `sweep --only`: "3", "0-9", "1,4,7-9" (ranges inclusive, spaces allowed
// around the numbers) as sorted indices without repeats, each in [0, count). Throws
// std::invalid_argument with a message naming the text for anything else: an empty item, a reversed
// range, a number out of range.
std::vector<int> parseIndexList(const std::string& text, int count);

// CPUs this process may use: the size of its sched_getaffinity set (taskset, cgroups,
// Slurm's and PBS's CPU binding), capped by SLURM_CPUS_PER_TASK when that holds a positive
// number. At least 1. An explicit --threads N overrides it at the caller.
int availableCpus();

}  // namespace oceanrl
