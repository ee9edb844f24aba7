#include "sim/RunData.h"

namespace oceanrl {

SliceRequest sliceRequestForRun(const RunSettings& s, const DatasetInfo&) {
  SliceRequest request;
  request.surface = s.data.surface;
  request.depthMetres = s.data.depthMetres;
  request.timeIndex = std::nullopt;
  return request;
}

std::shared_ptr<const FlowField> loadRunField(const RunSettings& s, const std::string& path) {
  const auto reader = openOceanFile(path);
  return std::make_shared<const FlowField>(reader->read(sliceRequestForRun(s, reader->info())));
}

}  // namespace oceanrl
