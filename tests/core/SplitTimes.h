// SPDX-License-Identifier: GPL-3.0-or-later
// Test helper: a copy of a NetCDF file holding only some of its times, to build a time
// series split over several files.
#pragma once

#include <gtest/gtest.h>
#include <netcdf.h>

#include <string>
#include <vector>

namespace oceanrl::testing_support {

inline void checkNc(int rc) { ASSERT_EQ(rc, NC_NOERR) << nc_strerror(rc); }

// Copies `src` to `dst` keeping only the records (times) `keep`, in that order.
inline void writeTimes(const std::string& src, const std::string& dst,
                       const std::vector<int>& keep) {
  int in = 0, out = 0;
  checkNc(nc_open(src.c_str(), NC_NOWRITE, &in));
  checkNc(nc_create(dst.c_str(), NC_CLOBBER | NC_NETCDF4, &out));
  int ndims = 0, nvars = 0, natts = 0, unlimited = -1;
  checkNc(nc_inq(in, &ndims, &nvars, &natts, &unlimited));
  for (int d = 0; d < ndims; ++d) {
    char name[NC_MAX_NAME + 1];
    size_t len = 0;
    checkNc(nc_inq_dim(in, d, name, &len));
    int id = 0;
    checkNc(nc_def_dim(out, name, d == unlimited ? NC_UNLIMITED : len, &id));
  }
  for (int a = 0; a < natts; ++a) {
    char name[NC_MAX_NAME + 1];
    checkNc(nc_inq_attname(in, NC_GLOBAL, a, name));
    checkNc(nc_copy_att(in, NC_GLOBAL, name, out, NC_GLOBAL));
  }
  for (int v = 0; v < nvars; ++v) {
    char name[NC_MAX_NAME + 1];
    nc_type type;
    int nd = 0, dims[NC_MAX_VAR_DIMS], na = 0, id = 0;
    checkNc(nc_inq_var(in, v, name, &type, &nd, dims, &na));
    checkNc(nc_def_var(out, name, type, nd, dims, &id));
    for (int a = 0; a < na; ++a) {
      char att[NC_MAX_NAME + 1];
      checkNc(nc_inq_attname(in, v, a, att));
      checkNc(nc_copy_att(in, v, att, out, id));
    }
  }
  checkNc(nc_enddef(out));
  for (int v = 0; v < nvars; ++v) {
    nc_type type;
    int nd = 0, dims[NC_MAX_VAR_DIMS];
    checkNc(nc_inq_var(in, v, nullptr, &type, &nd, dims, nullptr));
    size_t typeSize = 0;
    checkNc(nc_inq_type(in, type, nullptr, &typeSize));
    std::vector<size_t> count(nd), start(nd, 0);
    size_t record = typeSize;
    for (int k = 0; k < nd; ++k) {
      checkNc(nc_inq_dimlen(in, dims[k], &count[k]));
      if (k > 0 || dims[0] != unlimited) record *= count[k];
    }
    std::vector<char> buf(record == 0 ? 1 : record);
    if (nd == 0 || dims[0] != unlimited) {
      checkNc(nc_get_var(in, v, buf.data()));
      checkNc(nc_put_var(out, v, buf.data()));
      continue;
    }
    count[0] = 1;
    for (size_t r = 0; r < keep.size(); ++r) {
      start[0] = keep[r];
      checkNc(nc_get_vara(in, v, start.data(), count.data(), buf.data()));
      start[0] = r;
      checkNc(nc_put_vara(out, v, start.data(), count.data(), buf.data()));
    }
  }
  checkNc(nc_close(out));
  checkNc(nc_close(in));
}

}  // namespace oceanrl::testing_support
