// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <string>

#include "ocean/FlowField.h"
#include "ocean/OceanReader.h"
#include "sim/Settings.h"

namespace oceanrl {

// The slice of the data file a run with these settings reads: the one model time of a
// fixed-time run; for a time-varying run the times from the start hour to the first one at
// or after start + maxSteps * dt (every time when looping past the last time or tiling
// time); data.timeRangeFirst..Last (inclusive) when set. SettingsError when the file lacks
// those times.
SliceRequest sliceRequestForRun(const RunSettings& s, const DatasetInfo& info);

// Opens the run's data file and reads the slice it needs (every model time with
// `everyTime`). Throws DataError, and SettingsError for a time index or range the file
// does not have.
std::shared_ptr<const FlowField> loadRunField(const RunSettings& s, const std::string& path,
                                              bool everyTime = false);

// Peak memory, in bytes, of reading `times` model times of the file `info` describes at
// one depth: the double-precision native slice while it is built, the float FlowField,
// coordinates, masks and one time's read buffers. An estimate from the sizes alone.
double estimatedLoadBytes(const DatasetInfo& info, int times);

}  // namespace oceanrl
