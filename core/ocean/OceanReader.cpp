// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/OceanReader.h"

#include "ocean/FileSeries.h"
#include "ocean/GridReader.h"
#include "ocean/IsolatedOceanReader.h"
#include "ocean/IsolatedRead.h"
#include "ocean/NcVariable.h"
#include "ocean/NetcdfErrors.h"
#include "ocean/RomsReader.h"

namespace oceanrl {

std::unique_ptr<OceanReader> openOceanFileHere(const std::string& path,
                                               const std::string& gridPath) {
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
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& e) {
      const std::string problem = netcdfProblemOf(e);
      throw DataError(path + ": cannot read the file's structure (" +
                      (problem.empty() ? std::string(e.what()) : problem) + ")");
    }
  }
  if (roms) return std::make_unique<RomsReader>(path, gridPath);
  return std::make_unique<GridReader>(path);
}

std::unique_ptr<OceanReader> openOceanFile(const std::string& path, const std::string& gridPath) {
  if (isFileSeries(path)) return openFileSeries(seriesFiles(path), gridPath);
  if (!readsInChildProcess()) return openOceanFileHere(path, gridPath);
  return std::make_unique<IsolatedOceanReader>(path, gridPath);
}

FlowField loadFlowField(const std::string& path, const SliceRequest& request) {
  if (isFileSeries(path) || !readsInChildProcess()) return openOceanFile(path)->read(request);
  return readIsolated(path, "", request);  // open and read in one child
}

FlowField loadFlowFieldFromMemory(std::string_view bytes, const SliceRequest& request,
                                  const std::string& displayName) {
  const InMemoryNetcdfFile memory(displayName, bytes);
  return loadFlowField(displayName, request);
}

}  // namespace oceanrl
