// SPDX-License-Identifier: GPL-3.0-or-later
// Test helper: hostile saved state for the app's start-up tests. Files a user may have as
// the last data file or study, and the saved settings file itself.
#pragma once

#include <gtest/gtest.h>
#include <netcdf.h>

#include <QByteArray>
#include <QFile>
#include <QSettings>
#include <QString>
#include <string>
#include <vector>

namespace oceanrl::ui::test {

inline void checkNc(int rc) { ASSERT_EQ(rc, NC_NOERR) << nc_strerror(rc); }

// Copies the NetCDF file `src` to `dst` as netCDF-4 with every variable of two or more
// dimensions deflated (so its data lives in compressed chunks).
inline void writeDeflatedCopy(const std::string& src, const std::string& dst) {
  int in = 0, out = 0;
  checkNc(nc_open(src.c_str(), NC_NOWRITE, &in));
  checkNc(nc_create(dst.c_str(), NC_CLOBBER | NC_NETCDF4, &out));
  int ndims = 0, nvars = 0, natts = 0, unlimited = -1;
  checkNc(nc_inq(in, &ndims, &nvars, &natts, &unlimited));
  for (int d = 0; d < ndims; ++d) {
    char name[NC_MAX_NAME + 1];
    size_t len = 0;
    int id = 0;
    checkNc(nc_inq_dim(in, d, name, &len));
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
    if (nd >= 2) checkNc(nc_def_var_deflate(out, id, 1, 1, 9));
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
    size_t count = 1, typeSize = 0;
    for (int d = 0; d < nd; ++d) {
      size_t len = 0;
      checkNc(nc_inq_dimlen(in, dims[d], &len));
      count *= len;
    }
    checkNc(nc_inq_type(in, type, nullptr, &typeSize));
    std::vector<char> bytes(count * typeSize);
    checkNc(nc_get_var(in, v, bytes.data()));
    checkNc(nc_put_var(out, v, bytes.data()));
  }
  checkNc(nc_close(out));
  checkNc(nc_close(in));
}

// Overwrites `n` bytes in the middle of `path` (inside a deflated chunk of a file written by
// writeDeflatedCopy): netCDF then fails with "NetCDF: HDF error" and its source line.
inline void damageMiddle(const QString& path, int n = 2000) {
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::ReadWrite));
  ASSERT_TRUE(f.seek(f.size() / 2));
  f.write(QByteArray(n, 'Z'));
}

// JSON nested `depth` deep: [[[...]]].
inline QByteArray deepJson(int depth) { return QByteArray(depth, '[') + QByteArray(depth, ']'); }

// The saved run settings (SettingsStore's key) as `value`, as a hostile settings file holds.
inline void saveRunSettingsValue(const QByteArray& value) {
  QSettings().setValue("run/settings", value);
  QSettings().sync();
}

}  // namespace oceanrl::ui::test
