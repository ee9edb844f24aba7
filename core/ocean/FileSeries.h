// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ocean/OceanReader.h"

namespace oceanrl {

// A time series split over several files of one family and grid, named as a comma-separated
// list ("a.nc,b.nc"), a glob ("ocean_his_*.nc", expanded here in sorted order, since the
// shell may not) or both ("jan/*.nc,feb/*.nc"). An existing file of that exact name is
// always one file, never a series.
bool isFileSeries(const std::string& spec);

// The files of a series in the order given, each glob expanded in sorted order. DataError
// for a glob that matches no file. A single name gives itself.
std::vector<std::string> seriesFiles(const std::string& spec);

// The files concatenated by time into one FlowField. Opening checks that the files share
// family and grid, sorts them by first time and refuses overlaps, repeated times and gaps
// (a step across a boundary longer than the files' own step by more than 1%), naming both
// files. Time indices of a SliceRequest count over the whole series; read() opens only the
// files holding the requested hours and reads only those hours from each. The result is
// water only where every loaded hour has data, as for one file.
std::unique_ptr<OceanReader> openFileSeries(const std::vector<std::string>& paths,
                                            const std::string& gridPath = "");

}  // namespace oceanrl
