// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <set>
#include <string>

#include "Args.h"
#include "ocean/FlowField.h"
#include "sim/Settings.h"

namespace oceanrl::cli {

// Options every command that runs a mission shares (data slice, mission, vehicle, learner),
// so `train`, `optimal`, `evaluate` and `sweep` spell them the same way.
const std::set<std::string>& runValueOptions();
const std::set<std::string>& runSwitches();

// Applies --data --depth --surface --time-index --time-varying --past-last-time.
void applyDataOptions(const Args& args, RunSettings* s);
// Applies the mission, vehicle, environment and learner options.
void applyRunOptions(const Args& args, RunSettings* s);
// One help block listing the shared options with their defaults.
std::string runOptionsHelp();

// Finds a data file by the one rule of oceanrl::resolveDataFile (as given; else beside
// `baseDir`; else, for a bare file name or "data/NAME" only, the bundled file, noted once
// on stderr).
std::string resolveDataPath(const std::string& path, const std::string& baseDir = {});

// Reads the slice the settings ask for: the chosen depth at the hours the run can reach
// (sliceRequestForRun), or at every model time with `everyTime`. Throws DataError.
std::shared_ptr<const FlowField> loadField(const RunSettings& s, bool everyTime = false);

// Prints `oceanrl CMD: message` to stderr and returns the exit code for the exception in
// flight (2 usage, 1 data/settings, 1 anything else). Use inside a catch (...) block.
int reportFailure(const char* command);

}  // namespace oceanrl::cli
