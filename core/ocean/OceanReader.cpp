#include "ocean/OceanReader.h"

#include "ocean/GridReader.h"
#include "ocean/NcVariable.h"
#include "ocean/RomsReader.h"

namespace oceanrl {

std::unique_ptr<OceanReader> openOceanFile(const std::string& path) {
  bool roms = false;
  {
    const auto netcdfLock = lockNetcdf();
    auto file = openNetcdf(path);
    try {
      roms = hasDimension(*file, "xi_rho") && hasDimension(*file, "eta_rho") &&
             variableNamed(*file, "lon_rho").has_value();
    } catch (const std::exception& e) {
      throw DataError(path + ": cannot read the file's structure (" + e.what() + ")");
    }
  }
  if (roms) return std::make_unique<RomsReader>(path);
  return std::make_unique<GridReader>(path);
}

FlowField loadFlowField(const std::string& path, const SliceRequest& request) {
  return openOceanFile(path)->read(request);
}

FlowField loadFlowFieldFromMemory(std::string_view bytes, const SliceRequest& request,
                                  const std::string& displayName) {
  const InMemoryNetcdfFile memory(displayName, bytes);
  return loadFlowField(displayName, request);
}

}  // namespace oceanrl
