// SPDX-License-Identifier: GPL-3.0-or-later
// Reading only what a run needs (one hour, the reachable hours, the levels around a depth),
// and ROMS history files whose coordinates live in a separate grid file.
#include <gtest/gtest.h>
#include <netcdf.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "ocean/OceanReader.h"
#include "sim/Environment.h"
#include "sim/RunData.h"

namespace oceanrl {
namespace {
namespace fs = std::filesystem;

std::string dataFile(const std::string& name) {
  return std::string(OCEANRL_SOURCE_DIR) + "/data/" + name;
}
const std::string kDoppio = "roms_doppio_gulf_of_maine_his_20171101.nc";     // 25 hours, surface
const std::string kNordic = "roms_nordic4km_norway_avg_subset_20160202.nc";  // 35 s-levels

SliceRequest slice(std::optional<int> time, double depth = 0.0) {
  SliceRequest r;
  r.surface = depth == 0.0;
  r.depthMetres = depth;
  r.timeIndex = time;
  return r;
}

// Field `a` at its time ta equals `b` at tb, node for node (same grid, same water).
void expectSameHour(const FlowField& a, int ta, const FlowField& b, int tb) {
  ASSERT_EQ(a.nx(), b.nx());
  ASSERT_EQ(a.ny(), b.ny());
  EXPECT_DOUBLE_EQ(a.x0(), b.x0());
  EXPECT_DOUBLE_EQ(a.dx(), b.dx());
  EXPECT_DOUBLE_EQ(a.times()[ta], b.times()[tb]);
  int water = 0;
  for (int j = 0; j < a.ny(); ++j)
    for (int i = 0; i < a.nx(); ++i) {
      ASSERT_EQ(a.waterNode(j, i), b.waterNode(j, i)) << j << "," << i;
      if (!a.waterNode(j, i)) continue;
      ++water;
      ASSERT_EQ(a.u(ta, j, i), b.u(tb, j, i)) << j << "," << i;
      ASSERT_EQ(a.v(ta, j, i), b.v(tb, j, i)) << j << "," << i;
    }
  EXPECT_GT(water, 0);
}

// A water node about `fraction` of the way across the middle row.
LonLat waterPoint(const FlowField& f, double fraction) {
  for (int j = f.ny() / 2; j < f.ny(); ++j)
    for (int i = static_cast<int>(fraction * f.nx()); i < f.nx(); ++i)
      if (f.waterNode(j, i) && f.waterNode(j, i + 1 < f.nx() ? i + 1 : i))
        return f.projection().toLonLat({f.x0() + i * f.dx(), f.y0() + j * f.dy()});
  return {};
}

TEST(PartialLoad, OneHourEqualsThatHourOfTheFullLoadAtSurfaceAndDepth) {
  const auto doppio = openOceanFile(dataFile(kDoppio));
  const FlowField all = doppio->read(slice(std::nullopt));
  const FlowField one = doppio->read(slice(7));
  ASSERT_EQ(all.nt(), 25);
  EXPECT_EQ(one.nt(), 1);
  EXPECT_EQ(one.firstTimeIndex(), 7);
  expectSameHour(one, 0, all, 7);
  // s-levels: only the levels around 10 m are read, the result is the same.
  const auto nordic = openOceanFile(dataFile(kNordic));
  const FlowField allDeep = nordic->read(slice(std::nullopt, 10.0));
  const FlowField oneDeep = nordic->read(slice(2, 10.0));
  ASSERT_EQ(allDeep.nt(), 3);
  EXPECT_EQ(oneDeep.nt(), 1);
  expectSameHour(oneDeep, 0, allDeep, 2);
}

TEST(PartialLoad, OneHourOfARegularGridAtDepthEqualsTheFullLoad) {
  const auto reader = openOceanFile(dataFile("glorys12_north_atlantic_zlevels_2012.nc"));
  const int last = static_cast<int>(reader->info().times.size()) - 1;
  const double depth = 0.5 * (reader->info().levels[1] + reader->info().levels[2]);
  const FlowField all = reader->read(slice(std::nullopt, depth));
  const FlowField one = reader->read(slice(last, depth));
  EXPECT_EQ(one.nt(), 1);
  expectSameHour(one, 0, all, last);
}

TEST(PartialLoad, FixedTimeRunReadsOneHour) {
  RunSettings s;
  s.data.timeIndex = 4;
  const auto field = loadRunField(s, dataFile(kDoppio));
  EXPECT_EQ(field->nt(), 1);
  EXPECT_EQ(field->firstTimeIndex(), 4);
}

TEST(PartialLoad, TimeVaryingRunReadsOnlyTheReachableHours) {
  RunSettings s;
  s.data.timeVarying = true;
  s.data.timeIndex = 3;
  s.vehicle.dt = 300.0;
  s.environment.maxSteps = 60;  // 5 hours: hours 3..8
  const std::string path = dataFile(kDoppio);
  const SliceRequest r = sliceRequestForRun(s, openOceanFile(path)->info());
  ASSERT_TRUE(r.timeRange.has_value());
  EXPECT_EQ(r.timeRange->first, 3);
  EXPECT_EQ(r.timeRange->second, 8);
  const auto part = loadRunField(s, path);
  EXPECT_EQ(part->nt(), 6);
  EXPECT_EQ(part->firstTimeIndex(), 3);
  const auto full = std::make_shared<const FlowField>(loadFlowField(path, slice(std::nullopt)));
  for (int t = 0; t < part->nt(); ++t) expectSameHour(*part, t, *full, 3 + t);

  // The environment sees the same currents over the whole episode as on the full field.
  s.mission.start = waterPoint(*full, 0.3);
  s.mission.goal = waterPoint(*full, 0.7);
  const RunSettings onFull = s;
  Environment a(part, s), b(full, onFull);
  const Vec2 p = a.mission().start;
  for (double elapsed : {0.0, 1000.0, 9000.0, 17999.0, 18000.0}) {
    const Vec2 ca = a.current(p.x, p.y, elapsed), cb = b.current(p.x, p.y, elapsed);
    EXPECT_DOUBLE_EQ(ca.x, cb.x) << elapsed;
    EXPECT_DOUBLE_EQ(ca.y, cb.y) << elapsed;
  }
}

TEST(PartialLoad, TimeRangeIsInclusiveAndChecked) {
  RunSettings s;
  s.data.timeRangeFirst = 2;
  s.data.timeRangeLast = 5;
  s.data.timeIndex = 2;
  const auto field = loadRunField(s, dataFile(kDoppio));
  EXPECT_EQ(field->nt(), 4);
  EXPECT_EQ(field->firstTimeIndex(), 2);
  s.data.timeRangeLast = 25;
  try {
    loadRunField(s, dataFile(kDoppio));
    FAIL();
  } catch (const SettingsError& e) {
    EXPECT_NE(std::string(e.what()).find("time range 2,25 is out of range"), std::string::npos)
        << e.what();
  }
  s.data.timeRangeLast = 5;
  s.data.timeIndex = 6;
  EXPECT_THROW(loadRunField(s, dataFile(kDoppio)), SettingsError);
}

TEST(PartialLoad, LoopingRunReadsEveryHour) {
  RunSettings s;
  s.data.timeVarying = true;
  s.data.pastLastTime = PastLastTime::Loop;
  s.environment.maxSteps = 12;
  EXPECT_EQ(loadRunField(s, dataFile(kDoppio))->nt(), 25);
}

// Copies the dimensions, global attributes and the variables `keep` accepts.
void copyFile(const std::string& from, const std::string& to,
              const std::function<bool(const std::string&)>& keep) {
  int in = 0, out = 0, ndims = 0, nvars = 0, ngatts = 0, unlimited = -1;
  ASSERT_EQ(nc_open(from.c_str(), NC_NOWRITE, &in), NC_NOERR);
  ASSERT_EQ(nc_create(to.c_str(), NC_CLOBBER | NC_NETCDF4, &out), NC_NOERR);
  nc_inq(in, &ndims, &nvars, &ngatts, &unlimited);
  for (int d = 0; d < ndims; ++d) {
    char name[NC_MAX_NAME + 1];
    size_t len = 0;
    nc_inq_dim(in, d, name, &len);
    int id = 0;
    ASSERT_EQ(nc_def_dim(out, name, d == unlimited ? NC_UNLIMITED : len, &id), NC_NOERR);
  }
  for (int a = 0; a < ngatts; ++a) {
    char name[NC_MAX_NAME + 1];
    nc_inq_attname(in, NC_GLOBAL, a, name);
    nc_copy_att(in, NC_GLOBAL, name, out, NC_GLOBAL);
  }
  for (int v = 0; v < nvars; ++v) {
    char name[NC_MAX_NAME + 1];
    nc_inq_varname(in, v, name);
    if (!keep(name)) continue;
    nc_type type;
    int rank = 0, dimIds[NC_MAX_VAR_DIMS], natts = 0, id = 0;
    nc_inq_var(in, v, nullptr, &type, &rank, dimIds, &natts);
    ASSERT_EQ(nc_def_var(out, name, type, rank, dimIds, &id), NC_NOERR) << name;
    for (int a = 0; a < natts; ++a) {
      char att[NC_MAX_NAME + 1];
      nc_inq_attname(in, v, a, att);
      nc_copy_att(in, v, att, out, id);  // a _FillValue of another type is left out
    }
    size_t bytes = 0, total = 1, start[NC_MAX_VAR_DIMS] = {}, count[NC_MAX_VAR_DIMS] = {};
    nc_inq_type(in, type, nullptr, &bytes);
    for (int d = 0; d < rank; ++d) {
      nc_inq_dimlen(in, dimIds[d], &count[d]);
      total *= count[d];
    }
    std::vector<char> data(bytes * total + 1);
    ASSERT_EQ(nc_get_var(in, v, data.data()), NC_NOERR) << name;
    ASSERT_EQ(nc_put_vara(out, id, start, count, data.data()), NC_NOERR) << name;
  }
  nc_close(out);
  nc_close(in);
}

TEST(GridFile, HistoryWithoutCoordinatesReadsLikeTheOriginalWithGrid) {
  const fs::path dir = fs::temp_directory_path() / ("oceanrl_grid_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string original = dataFile(kNordic);
  const std::string grid = (dir / "grid.nc").string(), history = (dir / "his.nc").string();
  const std::set<std::string> gridVars{"lon_rho", "lat_rho", "mask_rho", "mask_u",  "mask_v",
                                       "angle",   "h",       "Cs_r",     "hc",      "Vtransform",
                                       "s_rho",   "Cs_w",    "s_w",      "lon_u",   "lat_u",
                                       "lon_v",   "lat_v",   "lon_psi",  "lat_psi", "mask_psi"};
  copyFile(original, grid, [&](const std::string& n) { return gridVars.count(n) > 0; });
  const std::set<std::string> historyVars{"u", "v", "zeta", "ocean_time"};
  copyFile(original, history, [&](const std::string& n) { return historyVars.count(n) > 0; });

  try {
    openOceanFile(history);
    FAIL() << "a history file without coordinates opened without --grid";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("--grid"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("his.nc"), std::string::npos) << e.what();
  }
  const auto withGrid = openOceanFile(history, grid);
  const auto reference = openOceanFile(original);
  EXPECT_EQ(withGrid->info().depthInterpolation, true);
  for (double depth : {0.0, 10.0}) {
    const FlowField a = withGrid->read(slice(1, depth));
    const FlowField b = reference->read(slice(1, depth));
    expectSameHour(a, 0, b, 0);
  }
  // Through the run settings (config.json's data.grid).
  RunSettings s;
  s.data.grid = grid;
  s.data.timeIndex = 1;
  expectSameHour(*loadRunField(s, history), 0, reference->read(slice(1)), 0);

  // A grid of another size is refused naming both files.
  const std::string other = (dir / "other_grid.nc").string();
  copyFile(dataFile(kDoppio), other, [&](const std::string& n) { return gridVars.count(n) > 0; });
  try {
    openOceanFile(history, other);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("does not match"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("other_grid.nc"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace oceanrl
