#pragma once

#include <memory>
#include <string>

#include "ocean/FlowField.h"
#include "ocean/OceanReader.h"
#include "sim/Settings.h"

namespace oceanrl {

// The slice of the data file a run with these settings reads. `path` is the file as found
// on disk (the settings' own path may name a bundled copy).
SliceRequest sliceRequestForRun(const RunSettings& s, const DatasetInfo& info);

// Opens the run's data file and reads the slice it needs. Throws DataError.
std::shared_ptr<const FlowField> loadRunField(const RunSettings& s, const std::string& path);

}  // namespace oceanrl
