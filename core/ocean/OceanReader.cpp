// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/OceanReader.h"

#include "ocean/FileSeries.h"
#include "ocean/GridReader.h"
#include "ocean/NcVariable.h"
#include "ocean/RomsReader.h"

namespace oceanrl {

std::unique_ptr<OceanReader> openOceanFile(const std::string& path, const std::string& gridPath) {
  if (isFileSeries(path)) return openFileSeries(seriesFiles(path), gridPath);
  bool roms = false;
  {
    const auto netcdfLock = lockNetcdf();
    auto file = openNetcdf(path);
    try {
      const bool romsDims = hasDimension(*file, "xi_rho") && hasDimension(*file, "eta_rho");
      const bool coordinates = variableNamed(*file, "lon_rho").has_value();
      if (romsDims && !coordinates && gridPath.empty() && hasDimension(*file, "xi_u"))
        throw DataError(path +
                        ": ROMS file without lon_rho/lat_rho coordinates; give the model's grid "
                        "file with --grid GRID.nc");
      roms = romsDims && (coordinates || !gridPath.empty());
      if (!gridPath.empty() && !romsDims)
        throw DataError(path + ": --grid " + gridPath +
                        " applies to ROMS files only (no xi_rho/eta_rho dimensions)");
    } catch (const DataError&) {
      throw;
    } catch (const std::exception& e) {
      throw DataError(path + ": cannot read the file's structure (" + e.what() + ")");
    }
  }
  if (roms) return std::make_unique<RomsReader>(path, gridPath);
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
