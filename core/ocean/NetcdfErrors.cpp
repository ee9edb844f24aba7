// SPDX-License-Identifier: GPL-3.0-or-later
#include "ocean/NetcdfErrors.h"

#include <netcdf.h>
#include <netcdf_filter.h>

#include <netcdf>
#include <vector>

namespace oceanrl {
namespace {

// Registered HDF5 filter ids (https://portal.hdfgroup.org/documentation/hdf5-docs/
// registered_filter_plugins.html) of the filters NetCDF files use.
std::string filterName(unsigned id) {
  switch (id) {
    case 1:
      return "deflate (zlib)";
    case 2:
      return "shuffle";
    case 3:
      return "fletcher32";
    case 4:
      return "szip";
    case 5:
      return "nbit";
    case 6:
      return "scaleoffset";
    case 307:
      return "bzip2";
    case 32001:
      return "blosc";
    case 32004:
      return "lz4";
    case 32008:
      return "bitshuffle";
    case 32013:
      return "zfp";
    case 32015:
      return "zstd";
    case 32017:
      return "sz";
    case 32026:
      return "blosc2";
    default:
      return "";
  }
}

std::string problemOfCode(int code) {
  switch (code) {
    case NC_EHDFERR:
      return "its HDF5 data is damaged (the NetCDF-4/HDF5 library cannot decode it)";
    case NC_ECHAR:
      return "it holds text (char) where numbers are needed";
    case NC_ENOMEM:
      return "the NetCDF library ran out of memory reading it";
    case NC_ETRUNC:
      return "the file is truncated or damaged";
    case NC_EFILTER:
    case NC_ENOFILTER:
      return "it is compressed with a filter this system's HDF5 does not have";
    case NC_ENOTNC:
      return "not a NetCDF file, or a damaged one";
    default:
      return "the NetCDF library cannot read it (error " + std::to_string(code) +
             "): the file is damaged or of a kind this program does not read";
  }
}

}  // namespace

std::string missingFilterOf(const netCDF::NcVar& var) {
  try {
    const int ncid = var.getParentGroup().getId(), varid = var.getId();
    size_t n = 0;
    if (nc_inq_var_filter_ids(ncid, varid, &n, nullptr) != NC_NOERR || n == 0 || n > 64) return {};
    std::vector<unsigned> ids(n);
    if (nc_inq_var_filter_ids(ncid, varid, &n, ids.data()) != NC_NOERR) return {};
    for (const unsigned id : ids) {
      if (nc_inq_filter_avail(ncid, id) == NC_NOERR) continue;
      const std::string name = filterName(id);
      return (name.empty() ? "an unknown filter" : "the " + name + " filter") + " (HDF5 filter " +
             std::to_string(id) + ")";
    }
  } catch (const std::exception&) {
  }
  return {};
}

std::string netcdfProblemOf(const std::exception& e) {
  const auto* nc = dynamic_cast<const netCDF::exceptions::NcException*>(&e);
  if (nc == nullptr) return {};
  return problemOfCode(nc->errorCode());
}

std::string netcdfProblemOf(const std::exception& e, const netCDF::NcVar& var) {
  const auto* nc = dynamic_cast<const netCDF::exceptions::NcException*>(&e);
  if (nc == nullptr) return {};
  const int code = nc->errorCode();
  if (code == NC_EFILTER || code == NC_ENOFILTER || code == NC_EHDFERR) {
    const std::string missing = missingFilterOf(var);
    if (!missing.empty())
      return "it is compressed with " + missing + ", which this system's HDF5 does not have";
  }
  return problemOfCode(code);
}

}  // namespace oceanrl

#include "Errors.h"
#include "ocean/IsolatedRead.h"

namespace oceanrl {

std::size_t requireReadable(const netCDF::NcVar& var, const std::string& path,
                            const std::vector<std::size_t>& count, std::size_t bytesPerValue) {
  const std::string name = var.getName();
  const netCDF::NcType type = var.getType();
  if (type == netCDF::ncChar || type == netCDF::ncString)
    throw DataError(path + ": variable '" + name + "' holds text (" + type.getName() +
                    "), not numbers");
  double values = 1;
  std::string shape;
  for (const std::size_t c : count) {
    values *= double(c);
    shape += (shape.empty() ? "" : " x ") + std::to_string(c);
  }
  requireReadMemory(path, values * double(bytesPerValue),
                    "variable '" + name + "' (" + (shape.empty() ? "1" : shape) + " values)");
  return static_cast<std::size_t>(values);
}

}  // namespace oceanrl
