// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// NetCDF files a hostile user would give, made with the netCDF-C and HDF5 C APIs: a valid
// current file first, then the hostile part added or the bytes damaged. Core and command-line
// tests read them (tests/core/test_isolated_read.cpp, tests/cli/test_hostile_files_cli.cpp).
#include <hdf5.h>
#include <netcdf.h>
#include <netcdf_filter.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace oceanrl::testing {

inline void ncCheck(int status, const char* what) {
  if (status != NC_NOERR)
    throw std::runtime_error(std::string("test file: ") + what + ": " + nc_strerror(status));
}

struct CurrentFileShape {
  int nx = 12, ny = 10, nt = 2;
  int format = NC_NETCDF4;  // or NC_CLASSIC_MODEL, 0 (CDF-1), NC_64BIT_OFFSET
  bool deflate = false;
  bool writeVelocity = true;  // false: the values are never written (fill, or holes)
  nc_type velocityType = NC_FLOAT;
  unsigned filter = 0;  // an HDF5 filter id to put on the velocity (netCDF-4)
};

// A regular-grid current file (time, lat, lon; u, v in m/s) of `shape` that GridReader reads.
inline void writeCurrentFile(const std::string& path, const CurrentFileShape& shape = {}) {
  int nc = -1;
  ncCheck(nc_create(path.c_str(), NC_CLOBBER | shape.format, &nc), "create");
  if (!shape.writeVelocity && shape.format != NC_NETCDF4) nc_set_fill(nc, NC_NOFILL, nullptr);
  int dTime = -1, dLat = -1, dLon = -1;
  ncCheck(nc_def_dim(nc, "time", size_t(shape.nt), &dTime), "time");
  ncCheck(nc_def_dim(nc, "lat", size_t(shape.ny), &dLat), "lat");
  ncCheck(nc_def_dim(nc, "lon", size_t(shape.nx), &dLon), "lon");
  int vTime = -1, vLat = -1, vLon = -1, vU = -1, vV = -1;
  ncCheck(nc_def_var(nc, "time", NC_DOUBLE, 1, &dTime, &vTime), "time var");
  ncCheck(nc_def_var(nc, "lat", NC_DOUBLE, 1, &dLat, &vLat), "lat var");
  ncCheck(nc_def_var(nc, "lon", NC_DOUBLE, 1, &dLon, &vLon), "lon var");
  const std::string hours = "hours since 2020-01-01 00:00:00";
  nc_put_att_text(nc, vTime, "units", hours.size(), hours.c_str());
  nc_put_att_text(nc, vLat, "units", 13, "degrees_north");
  nc_put_att_text(nc, vLon, "units", 12, "degrees_east");
  const int dims[3] = {dTime, dLat, dLon};
  for (const char* name : {"u", "v"}) {
    int id = -1;
    ncCheck(nc_def_var(nc, name, shape.velocityType, 3, dims, &id), name);
    nc_put_att_text(nc, id, "units", 5, "m s-1");
    if (shape.format == NC_NETCDF4) {
      if (shape.deflate) {
        const size_t chunk[3] = {1, std::min<size_t>(size_t(shape.ny), 1024),
                                 std::min<size_t>(size_t(shape.nx), 1024)};
        ncCheck(nc_def_var_chunking(nc, id, NC_CHUNKED, chunk), "chunking");
      }
      if (shape.deflate) ncCheck(nc_def_var_deflate(nc, id, 0, 1, 9), "deflate");
      if (shape.filter != 0) ncCheck(nc_def_var_filter(nc, id, shape.filter, 0, nullptr), "filter");
    }
    (std::string(name) == "u" ? vU : vV) = id;
  }
  ncCheck(nc_enddef(nc), "enddef");
  std::vector<double> t(size_t(shape.nt)), lat(size_t(shape.ny)), lon(size_t(shape.nx));
  for (size_t k = 0; k < t.size(); ++k) t[k] = double(k);
  // 0.01 degree apart, closer on large grids so they stay within 10 degrees
  const double latStep = std::min(0.01, 10.0 / double(lat.size()));
  const double lonStep = std::min(0.01, 10.0 / double(lon.size()));
  for (size_t k = 0; k < lat.size(); ++k) lat[k] = 33.0 + latStep * double(k);
  for (size_t k = 0; k < lon.size(); ++k) lon[k] = -118.5 + lonStep * double(k);
  ncCheck(nc_put_var_double(nc, vTime, t.data()), "time values");
  ncCheck(nc_put_var_double(nc, vLat, lat.data()), "lat values");
  ncCheck(nc_put_var_double(nc, vLon, lon.data()), "lon values");
  if (shape.writeVelocity && shape.velocityType == NC_FLOAT) {
    // In blocks of rows, as the chunks are laid out, so a large file needs little memory.
    const size_t rows = std::min<size_t>(size_t(shape.ny), 1024);
    std::vector<float> values(rows * size_t(shape.nx), 0.0f);
    if (!shape.deflate)
      for (size_t k = 0; k < values.size(); ++k) values[k] = 0.1f + 0.001f * float(k % 97);
    for (int vid : {vU, vV})
      for (int k = 0; k < shape.nt; ++k)
        for (size_t j = 0; j < size_t(shape.ny); j += rows) {
          const size_t start[3] = {size_t(k), j, 0};
          const size_t count[3] = {1, std::min(rows, size_t(shape.ny) - j), size_t(shape.nx)};
          ncCheck(nc_put_vara_float(nc, vid, start, count, values.data()), "velocity values");
        }
  } else if (shape.writeVelocity && shape.velocityType == NC_CHAR) {
    const std::vector<char> text(size_t(shape.nx) * size_t(shape.ny) * size_t(shape.nt), 'x');
    for (int vid : {vU, vV}) ncCheck(nc_put_var_text(nc, vid, text.data()), "text values");
  }
  ncCheck(nc_close(nc), "close");
}

// Opens a netCDF-4 file with HDF5 for a change and closes it again.
template <class Change>
void changeWithHdf5(const std::string& path, Change change) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("test file: HDF5 cannot open " + path);
  change(file);
  H5Fclose(file);
}

// A netCDF-4 current file whose root group holds an external link to its own root.
inline void writeExternalLinkToSelf(const std::string& path) {
  writeCurrentFile(path);
  const std::string absolute = std::filesystem::absolute(path).string();
  changeWithHdf5(path, [&](hid_t file) {
    if (H5Lcreate_external(absolute.c_str(), "/", file, "loop", H5P_DEFAULT, H5P_DEFAULT) < 0)
      throw std::runtime_error("test file: external link");
  });
}

// A netCDF-4 current file with a group cycle: a group hard-linked to itself (`toRoot`
// false: /g/self is /g) or to the root (/g/up is /).
inline void writeGroupCycle(const std::string& path, bool toRoot) {
  writeCurrentFile(path);
  changeWithHdf5(path, [&](hid_t file) {
    const hid_t g = H5Gcreate2(file, "g", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Gclose(g);
    const herr_t r = toRoot ? H5Lcreate_hard(file, "/", file, "/g/up", H5P_DEFAULT, H5P_DEFAULT)
                            : H5Lcreate_hard(file, "/g", file, "/g/self", H5P_DEFAULT, H5P_DEFAULT);
    if (r < 0) throw std::runtime_error("test file: hard link");
  });
}

inline std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

// A netCDF-4 current file behind a user block of `bytes` (512, 1024, ...): HDF5 finds its
// signature at that offset and takes it as the base of every address, as ncdump does.
inline void writeWithUserBlock(const std::string& path, std::size_t bytes = 512) {
  writeCurrentFile(path);
  std::string block(bytes, ' ');
  const std::string note = "oceanrl test: a user block before the HDF5 data\n";
  block.replace(0, note.size(), note);
  writeBytes(path, block + bytesOf(path));
}

// A netCDF-4 current file with deflated velocity chunks whose first chunk of u is
// overwritten with other bytes in its middle.
inline void writeDamagedChunk(const std::string& path) {
  CurrentFileShape shape;
  shape.nx = 64;
  shape.ny = 48;
  shape.deflate = true;
  writeCurrentFile(path, shape);
  haddr_t address = 0;
  hsize_t size = 0;
  changeWithHdf5(path, [&](hid_t file) {
    const hid_t u = H5Dopen2(file, "u", H5P_DEFAULT);
    const hsize_t offset[3] = {0, 0, 0};
    unsigned mask = 0;
    if (H5Dget_chunk_info_by_coord(u, offset, &mask, &address, &size) < 0 || size < 8)
      throw std::runtime_error("test file: chunk info");
    H5Dclose(u);
  });
  std::string bytes = bytesOf(path);
  for (hsize_t k = 2; k < size; ++k) bytes[address + k] = char(0xA5 ^ (k * 7));
  writeBytes(path, bytes);
}

// A netCDF-4 current file whose velocity is compressed with the zstd filter (HDF5 filter
// 32015), made in a child process that registers a pass-through filter of that id, so this
// process (like a system without the plugin) has no such filter.
inline void writeMissingFilter(const std::string& path) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    static const H5Z_class2_t passThrough = {
        H5Z_CLASS_T_VERS,
        H5Z_filter_t(32015),
        1,
        1,
        "zstd (test stand-in)",
        nullptr,
        nullptr,
        [](unsigned, size_t, const unsigned[], size_t nbytes, size_t*, void**) { return nbytes; }};
    int rc = 1;
    if (H5Zregister(&passThrough) >= 0) {
      try {
        CurrentFileShape shape;
        shape.filter = 32015;
        writeCurrentFile(path, shape);
        rc = 0;
      } catch (...) {
      }
    }
    ::_exit(rc);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("test file: cannot write the zstd file");
}

// A netCDF-4 file of `nx` x `ny` points whose velocity is never written: a few hundred KB
// that reading as a field would need nx * ny * 8 bytes for each of u and v.
inline void writeHugeUnwritten(const std::string& path, int nx, int ny) {
  CurrentFileShape shape;
  shape.nx = nx;
  shape.ny = ny;
  shape.nt = 1;
  shape.writeVelocity = false;
  writeCurrentFile(path, shape);
}

// A netCDF-3 (64-bit offset) file whose velocity data is a hole: the file is extended to its
// full length with truncate, so it takes a few hundred KB on disk however large it claims.
inline void writeSparseClassic(const std::string& path, int nx, int ny, int nt) {
  CurrentFileShape shape;
  shape.nx = nx;
  shape.ny = ny;
  shape.nt = nt;
  shape.format = NC_64BIT_OFFSET;
  shape.writeVelocity = false;
  writeCurrentFile(path, shape);
  const std::uintmax_t full =
      std::filesystem::file_size(path) + 2ull * 4ull * std::uintmax_t(nx) * ny * nt + 4096;
  std::filesystem::resize_file(path, full);
}

// A deflate bomb: u and v of nx x ny floats each, all zeros, in deflated chunks of at most
// 1024 x 1024 (for 16384 x 8192: 1 GiB of values in about 1 MB).
inline void writeDeflateBomb(const std::string& path, int nx, int ny) {
  CurrentFileShape shape;
  shape.nx = nx;
  shape.ny = ny;
  shape.nt = 1;
  shape.deflate = true;
  writeCurrentFile(path, shape);
}

// A current file whose u and v are text (char).
inline void writeCharVelocity(const std::string& path) {
  CurrentFileShape shape;
  shape.format = 0;
  shape.velocityType = NC_CHAR;
  writeCurrentFile(path, shape);
}

}  // namespace oceanrl::testing
