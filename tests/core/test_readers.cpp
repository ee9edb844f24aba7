// SPDX-License-Identifier: GPL-3.0-or-later
// Reader tests against the bundled real files. Expected values are computed here from the raw
// numbers printed by `ncdump -v VAR FILE` (quoted in comments), unpacked and rotated by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <netcdf>

#include "ocean/CfTime.h"
#include "ocean/DatasetReport.h"
#include "ocean/GridReader.h"
#include "ocean/OceanReader.h"
#include "ocean/Resample.h"
#include "ocean/RomsReader.h"

namespace oceanrl {
namespace {

std::string dataFile(const std::string& name) { return OCEANRL_SOURCE_DIR "/data/" + name; }

SliceRequest atDepth(double metres) {
  SliceRequest r;
  r.surface = false;
  r.depthMetres = metres;
  return r;
}

double unpack(double raw, double scale, double offset) { return raw * scale + offset; }

// Grid angle of +xi from east from the two neighbouring points, as the readers compute it.
double angleFrom(double lonW, double latW, double lonE, double latE, double latMid) {
  return std::atan2(latE - latW, (lonE - lonW) * std::cos(latMid * kDegToRad));
}

Vec2 rotate(double u, double v, double angle) {
  return {u * std::cos(angle) - v * std::sin(angle), u * std::sin(angle) + v * std::cos(angle)};
}

size_t at(const NativeSlice& s, int j, int i) { return static_cast<size_t>(j) * s.nx + i; }

// --- Regular grids ---------------------------------------------------------------------------

TEST(ReaderCaroms, ValuesLandAndTimes) {
  auto reader = openOceanFile(dataFile("caroms_scb_san_pedro_bay_surface_20220101.nc"));
  const FlowField f = reader->read({});
  ASSERT_EQ(f.nx(), 38);
  ASSERT_EQ(f.ny(), 19);
  ASSERT_EQ(f.nt(), 25);
  // water_u/water_v(time=0, lat=10, lon=20) = 0.08640172, -0.1006451 (lat ascending).
  EXPECT_NEAR(f.u(0, 10, 20), 0.08640172, 1e-6);
  EXPECT_NEAR(f.v(0, 10, 20), -0.1006451, 1e-6);
  EXPECT_NEAR(f.u(0, 2, 30), 0.05409501, 1e-6);
  EXPECT_NEAR(f.v(0, 2, 30), -0.1619397, 1e-6);
  EXPECT_NEAR(f.u(24, 10, 20), 0.1148179, 1e-6);
  // (lat=5, lon=10) is -9999 (land) in ncdump.
  EXPECT_FALSE(f.waterNode(5, 10));
  EXPECT_TRUE(f.waterNode(10, 20));
  EXPECT_NEAR(f.landFraction(), 0.25, 0.02);
  EXPECT_EQ(isoUtc(f.times().front()), "2022-01-01T19:00:00Z");
  EXPECT_EQ(isoUtc(f.times().back()), "2022-01-02T19:00:00Z");
  EXPECT_EQ(f.origin().uVariable, "water_u");
  EXPECT_EQ(f.origin().family, "regular grid");
  EXPECT_EQ(f.origin().verticalLabel, "surface");
  // Node spacing 0.03 deg of longitude at the region's centre latitude.
  EXPECT_NEAR(f.dx(), 0.03 * f.projection().metresPerDegLon(), 1.0);
}

TEST(ReaderRtofs, ValuesLandAndTimes) {
  const FlowField f = loadFlowField(dataFile("rtofs_washington_coast_surface_20241028.nc"), {});
  ASSERT_EQ(f.nt(), 64);
  // water_u/v(0, lat=10, lon=5) = -0.02548302, 0.2329361; (0, 30, 30) is 1.26765e30 (land).
  EXPECT_NEAR(f.u(0, 10, 5), -0.02548302, 1e-6);
  EXPECT_NEAR(f.v(0, 10, 5), 0.2329361, 1e-6);
  EXPECT_NEAR(f.u(0, 20, 17), -0.156044, 1e-6);
  EXPECT_NEAR(f.v(0, 20, 17), -0.3896077, 1e-6);
  EXPECT_FALSE(f.waterNode(30, 30));
  EXPECT_EQ(isoUtc(f.times().front()), "2024-10-28T03:00:00Z");
  EXPECT_EQ(isoUtc(f.times().back()), "2024-11-05T00:00:00Z");
}

TEST(ReaderGlorys, PackedValuesBothTimesAndDepth) {
  auto reader = openOceanFile(dataFile("glorys12_north_atlantic_zlevels_2012.nc"));
  const DatasetInfo info = reader->info();
  ASSERT_EQ(info.times.size(), 2u);  // despite valid_max == first time
  EXPECT_EQ(isoUtc(info.times[0]), "2012-01-01T12:00:00Z");
  EXPECT_EQ(isoUtc(info.times[1]), "2012-12-31T12:00:00Z");
  EXPECT_TRUE(info.depthInterpolation);
  ASSERT_EQ(info.levels.size(), 5u);
  const double scale = 0.000610370188951492;
  const FlowField surface = reader->read({});
  // uo raw (t0, d0, lat 6, lon 9) = 278, vo = -100; uo (t1, d0) = 157.
  EXPECT_NEAR(surface.u(0, 6, 9), 278 * scale, 1e-6);
  EXPECT_NEAR(surface.v(0, 6, 9), -100 * scale, 1e-6);
  EXPECT_NEAR(surface.u(1, 6, 9), 157 * scale, 1e-6);
  // (d0, lat 0, lon 14) is the fill -32767: land.
  EXPECT_FALSE(surface.waterNode(0, 14));
  // 20 m lies between depth[0] = 6.23941 m (uo 278) and depth[1] = 35.4284 m (uo 210).
  const FlowField at20 = reader->read(atDepth(20.0));
  const double w = (20.0 - info.levels[0]) / (info.levels[1] - info.levels[0]);
  EXPECT_NEAR(at20.u(0, 6, 9), (278 + w * (210 - 278)) * scale, 1e-6);
  EXPECT_NEAR(at20.v(0, 6, 9), (-100 + w * (-126 + 100)) * scale, 1e-6);
  // Shallower than the first level: the first level.
  EXPECT_NEAR(reader->read(atDepth(2.0)).u(0, 6, 9), 278 * scale, 1e-6);
  EXPECT_THROW(reader->read(atDepth(5000.0)), DataError);
}

TEST(ReaderHfRadar, NanGapsAreNotWater) {
  const FlowField f =
      loadFlowField(dataFile("hfradar_santa_barbara_channel_2km_20171031T16.nc"), {});
  ASSERT_EQ(f.nt(), 1);
  EXPECT_EQ(isoUtc(f.times()[0]), "2017-10-31T16:00:00Z");
  // u/v(0, lat 23, lon 67) = -0.05, 0.04; (23, 68) is NaN with data all around: a radar gap.
  EXPECT_NEAR(f.u(0, 23, 67), -0.05, 1e-6);
  EXPECT_NEAR(f.v(0, 23, 67), 0.04, 1e-6);
  EXPECT_TRUE(f.waterNode(23, 67));
  EXPECT_FALSE(f.waterNode(23, 68));
  EXPECT_FALSE(f.waterNode(10, 59));
  EXPECT_NEAR(f.landFraction(), 0.58, 0.02);
}

TEST(ReaderSfbofs, Int64NanosecondTimesAndDepth) {
  auto reader = openOceanFile(dataFile("sfbofs_sf_bay_entrance_regulargrid_20220727.nc"));
  const DatasetInfo info = reader->info();
  ASSERT_EQ(info.times.size(), 2u);
  EXPECT_EQ(isoUtc(info.times[0]), "2022-07-27T09:00:00Z");
  // 3,607,031,249,984 ns after 09:00.
  EXPECT_NEAR(info.times[1] - info.times[0], 3607.031249984, 1e-6);
  const FlowField f = reader->read({});
  // u_eastward/v_northward(t0, Depth 0, ny 5, nx 5) = 0.08440407, 1.24755; Depth 1 (2 m):
  // 0.06946946, 1.023429.
  EXPECT_NEAR(f.u(0, 5, 5), 0.08440407, 1e-6);
  EXPECT_NEAR(f.v(0, 5, 5), 1.24755, 1e-6);
  EXPECT_NEAR(f.u(1, 5, 5), -0.03117677, 1e-6);
  // -99999 fill at (1, 0), (2, 0), (3, 1).
  EXPECT_FALSE(f.waterNode(1, 0));
  EXPECT_FALSE(f.waterNode(3, 1));
  EXPECT_TRUE(f.waterNode(5, 5));
  const FlowField at1 = reader->read(atDepth(1.0));
  EXPECT_NEAR(at1.u(0, 5, 5), 0.5 * (0.08440407 + 0.06946946), 1e-6);
  EXPECT_NEAR(at1.v(0, 5, 5), 0.5 * (1.24755 + 1.023429), 1e-6);
}

TEST(ReaderArctic, ProjectionAxesRotatedToEastNorth) {
  GridReader reader(dataFile("roms_arctic20km_zlevels_polarstereo_20160201.nc"));
  SliceRequest first;
  first.timeIndex = 0;
  const NativeSlice s = reader.readNative(first);
  // u/v raw (t0, depth 0, Y 25, X 45) = 273, -51, scale 0.0003052223f; longitude/latitude at
  // X 44, 46: 17.1028/73.90179 and 18.15008/74.14688; latitude at X 45: 74.02497.
  const double scale = static_cast<double>(0.0003052223f);
  const double angle = angleFrom(17.1028, 73.90179, 18.15008, 74.14688, 74.02497);
  EXPECT_NEAR(angle * 180 / kPi, 42.0, 3.0);  // roughly lon 17.6E against lon_0 58E
  const Vec2 expected = rotate(273 * scale, -51 * scale, angle);
  EXPECT_NEAR(s.east[0][at(s, 25, 45)], expected.x, 2e-4);
  EXPECT_NEAR(s.north[0][at(s, 25, 45)], expected.y, 2e-4);
  // mask(0, 11) = 0: land.
  EXPECT_TRUE(std::isnan(s.east[0][at(s, 0, 11)]));
  // The resampled field at that point is an interpolation of the surrounding native points:
  // the eddying 20 km field varies by 0.3 m/s between neighbours, so check it stays within
  // the range of the 3x3 native neighbourhood.
  const FlowField f = reader.read(first);
  const Vec2 p = f.projection().toXY({17.62237, 74.02497});
  ASSERT_TRUE(f.isWater(p.x, p.y));
  double eLo = 1e9, eHi = -1e9, nLo = 1e9, nHi = -1e9;
  for (int j = 24; j <= 26; ++j)
    for (int i = 44; i <= 46; ++i) {
      eLo = std::min(eLo, s.east[0][at(s, j, i)]);
      eHi = std::max(eHi, s.east[0][at(s, j, i)]);
      nLo = std::min(nLo, s.north[0][at(s, j, i)]);
      nHi = std::max(nHi, s.north[0][at(s, j, i)]);
    }
  EXPECT_GE(f.velocity(p.x, p.y, 0).x, eLo);
  EXPECT_LE(f.velocity(p.x, p.y, 0).x, eHi);
  EXPECT_GE(f.velocity(p.x, p.y, 0).y, nLo);
  EXPECT_LE(f.velocity(p.x, p.y, 0).y, nHi);
  EXPECT_EQ(reader.info().times.size(), 5u);
  EXPECT_EQ(isoUtc(reader.info().times[0]), "2016-02-01T12:00:00Z");
  // 6.5 m: halfway between the 3 m level (raw u 296, v -48) and the 10 m level (327, -49).
  SliceRequest deepRequest = atDepth(6.5);
  deepRequest.timeIndex = 0;
  const NativeSlice deep = reader.readNative(deepRequest);
  const Vec2 mid = rotate(0.5 * (296 + 327) * scale, 0.5 * (-48 - 49) * scale, angle);
  EXPECT_NEAR(deep.east[0][at(deep, 25, 45)], mid.x, 2e-4);
  EXPECT_NEAR(deep.north[0][at(deep, 25, 45)], mid.y, 2e-4);
}

// --- Native ROMS -----------------------------------------------------------------------------

TEST(RomsDoppio, SurfaceAveragedRotatedAndMasked) {
  RomsReader reader(dataFile("roms_doppio_gulf_of_maine_his_20171101.nc"));
  const DatasetInfo info = reader.info();
  EXPECT_EQ(info.family, "ROMS native (C-grid)");
  EXPECT_FALSE(info.depthInterpolation);
  EXPECT_EQ(info.times.size(), 25u);
  EXPECT_EQ(isoUtc(info.times[0]), "2017-11-01T00:00:00Z");
  EXPECT_EQ(isoUtc(info.times[24]), "2017-11-02T00:00:00Z");
  SliceRequest first;
  first.timeIndex = 0;
  const NativeSlice s = reader.readNative(first);
  // Surface s_rho = 19. Raw u(0,19,10,11) = -1299, u(0,19,10,12) = -2266; v(0,19,9,12) = -4752,
  // v(0,19,10,12) = -5009. lon_rho raw (10,11) -2346, (10,13) 1107; lat_rho raw -371, 2267,
  // (10,12) 948. All masks raw 32766 (water).
  auto uu = [](double r) { return unpack(r, 2.83876915945733e-05, -0.152676640126987); };
  auto vv = [](double r) { return unpack(r, 3.74117137022921e-05, -0.0123057455333855); };
  auto lon = [](double r) { return unpack(r, 4.02660253898494e-05, -69.1905744543911); };
  auto lat = [](double r) { return unpack(r, 2.81458693253936e-05, 43.5870712429841); };
  const double u = 0.5 * (uu(-1299) + uu(-2266)), v = 0.5 * (vv(-4752) + vv(-5009));
  const double angle = angleFrom(lon(-2346), lat(-371), lon(1107), lat(2267), lat(948));
  EXPECT_NEAR(angle * 180 / kPi, 36.0, 3.0);
  const Vec2 expected = rotate(u, v, angle);
  EXPECT_NEAR(s.east[0][at(s, 10, 12)], expected.x, 1e-5);
  EXPECT_NEAR(s.north[0][at(s, 10, 12)], expected.y, 1e-5);
  EXPECT_NEAR(s.lon[at(s, 10, 12)], lon(-620), 1e-9);
  // mask_rho(11, 24) raw -32767 -> 0: land.
  EXPECT_TRUE(std::isnan(s.east[0][at(s, 11, 24)]));
  // Depth needs Cs_r/hc: a clear error naming them; the surface still works.
  try {
    reader.read(atDepth(10.0));
    FAIL() << "no exception";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("Cs_r"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hc"), std::string::npos) << e.what();
  }
  const FlowField f = reader.read({});
  EXPECT_EQ(f.nt(), 25);
  EXPECT_GT(f.maxSpeed(), 0.5);
  EXPECT_LT(f.maxSpeed(), 1.5);
}

TEST(RomsNordic, CutOutNegativeScalesAngleAndDepth) {
  RomsReader reader(dataFile("roms_nordic4km_norway_avg_subset_20160202.nc"));
  const DatasetInfo info = reader.info();
  EXPECT_TRUE(info.depthInterpolation);
  ASSERT_EQ(info.times.size(), 3u);
  EXPECT_EQ(isoUtc(info.times[0]), "2016-02-02T12:00:00Z");
  SliceRequest first;
  first.timeIndex = 0;
  const NativeSlice s = reader.readNative(first);
  auto uu = [](double r) { return unpack(r, double(-2.378769e-05f), double(0.3410598f)); };
  auto vv = [](double r) { return unpack(r, double(-2.352055e-05f), double(0.1586902f)); };
  // angle raw (10,15) = 1203, scale -4.42241597130484e-06, offset 0.77288618683815 (radians).
  const double angle = unpack(1203, -4.42241597130484e-06, 0.77288618683815);
  // Surface (s 34): u(10,14) 10414, u(10,15) 7831, v(9,15) -3083, v(10,15) 2182.
  const Vec2 surf = rotate(0.5 * (uu(10414) + uu(7831)), 0.5 * (vv(-3083) + vv(2182)), angle);
  EXPECT_NEAR(s.east[0][at(s, 10, 15)], surf.x, 1e-5);
  EXPECT_NEAR(s.north[0][at(s, 10, 15)], surf.y, 1e-5);
  // mask_rho(0, 0) raw 32766 -> 0.00002: land, even though raw u there unpacks to 0.34 m/s.
  EXPECT_TRUE(std::isnan(s.east[0][at(s, 0, 0)]));
  // Column 0 has no u face to its left: no data.
  for (int j = 0; j < s.ny; ++j) EXPECT_TRUE(std::isnan(s.east[0][at(s, j, 0)]));

  // Depth: Vtransform 2, hc 30 (raw 0 + add_offset 30). Cs_r raw (32) -32633, (33) -32702;
  // h raw 28627; zeta raw -28263; s_rho(32) = -0.0714285714285714, s_rho(33) = -0.0428571...
  const double cs32 = unpack(-32633, -1.41243098925812e-05, -0.463226376171926);
  const double cs33 = unpack(-32702, -1.41243098925812e-05, -0.463226376171926);
  const double h = unpack(28627, -0.0478392235854239, 1577.5);
  const double zeta = unpack(-28263, double(-1.768878e-05f), double(-0.1219174f));
  const double hc = 30.0;
  auto zOf = [&](double sr, double cs) {
    const double z0 = (hc * sr + h * cs) / (hc + h);
    return zeta + (zeta + h) * z0;
  };
  const double d32 = zeta - zOf(-0.0714285714285714, cs32);
  const double d33 = zeta - zOf(-0.0428571428571429, cs33);
  ASSERT_LT(d33, d32);
  const double target = 0.5 * (d32 + d33);
  // Levels 32/33: u(10,14) 10458/10409, u(10,15) 8583/8073, v(9,15) -1938/-2653,
  // v(10,15) 2184/2181.
  const Vec2 e32 = rotate(0.5 * (uu(10458) + uu(8583)), 0.5 * (vv(-1938) + vv(2184)), angle);
  const Vec2 e33 = rotate(0.5 * (uu(10409) + uu(8073)), 0.5 * (vv(-2653) + vv(2181)), angle);
  const NativeSlice deep = reader.readNative([&] {
    SliceRequest r = atDepth(target);
    r.timeIndex = 0;
    return r;
  }());
  EXPECT_NEAR(deep.east[0][at(deep, 10, 15)], 0.5 * (e32.x + e33.x), 1e-5);
  EXPECT_NEAR(deep.north[0][at(deep, 10, 15)], 0.5 * (e32.y + e33.y), 1e-5);
  EXPECT_THROW(reader.read(atDepth(20000.0)), DataError);
}

// The history file holds the top 2 of 40 s-levels: it serves the top 2.3 m over the deepest
// water and nothing below, and says so.
TEST(RomsWcofs, TheDeepestDepthServedIsThatOfTheDeepestLevelHeld) {
  RomsReader his(dataFile("roms_wcofs_ncal_offshore_his_20220728.nc"));
  const DatasetInfo info = his.info();
  ASSERT_TRUE(std::isfinite(info.deepestMetres));
  EXPECT_NEAR(info.deepestMetres, 2.3, 0.1);
  EXPECT_NE(info.depthNote.find("data down to 2.3 m"), std::string::npos) << info.depthNote;
  auto waterAt = [&](double metres) {
    SliceRequest r;
    r.surface = false;
    r.depthMetres = metres;
    r.timeIndex = 0;
    try {
      const FlowField f = his.read(r);
      const std::size_t n = std::size_t(f.nx()) * f.ny();
      return static_cast<long>(std::count(f.waterData(), f.waterData() + n, std::uint8_t(1)));
    } catch (const DataError&) {
      return 0L;
    }
  };
  EXPECT_GT(waterAt(2.0), 0);
  EXPECT_EQ(waterAt(info.deepestMetres + 0.5), 0);
  // A z-level file: its deepest level.
  EXPECT_NEAR(
      openOceanFile(dataFile("glorys12_north_atlantic_zlevels_2012.nc"))->info().deepestMetres,
      3867.57, 0.01);
}

TEST(RomsWcofs, HistoryAndSurfaceFilesAgreeAtTheSurface) {
  RomsReader his(dataFile("roms_wcofs_ncal_offshore_his_20220728.nc"));
  RomsReader sur(dataFile("roms_wcofs_ncal_offshore_surface_20220728.nc"));
  EXPECT_EQ(sur.info().uVariable, "u_sur");
  EXPECT_EQ(isoUtc(his.info().times[1]), "2022-07-28T03:00:00Z");  // int64 hours 0, 3
  EXPECT_EQ(isoUtc(sur.info().times[1]), "2022-07-28T01:00:00Z");
  SliceRequest first;
  first.timeIndex = 0;
  const NativeSlice a = his.readNative(first), b = sur.readNative(first);
  // u(0, s 1, 5, 4) = -0.1666797, u(.., 5, 5) = -0.155669, v(4, 5) = -0.2568585,
  // v(5, 5) = -0.2415563; lon/lat_rho (5,4) -126.588910485487/38.1195372848379,
  // (5,6) -126.504417720566/38.146567264669, lat (5,5) 38.1330630075107.
  const double angle = angleFrom(-126.588910485487, 38.1195372848379, -126.504417720566,
                                 38.146567264669, 38.1330630075107);
  EXPECT_NEAR(angle * 180 / kPi, 22.0, 3.0);
  const Vec2 e = rotate(0.5 * (-0.1666797 - 0.155669), 0.5 * (-0.2568585 - 0.2415563), angle);
  EXPECT_NEAR(a.east[0][at(a, 5, 5)], e.x, 1e-6);
  EXPECT_NEAR(a.north[0][at(a, 5, 5)], e.y, 1e-6);
  EXPECT_NEAR(b.east[0][at(b, 5, 5)], e.x, 1e-6);
  EXPECT_NEAR(b.north[0][at(b, 5, 5)], e.y, 1e-6);
  EXPECT_THROW(sur.read(atDepth(5.0)), DataError);
  // Only the top two s-levels are present: below them, no data.
  const NativeSlice deep = his.readNative([&] {
    SliceRequest r = atDepth(500.0);
    r.timeIndex = 0;
    return r;
  }());
  EXPECT_TRUE(std::isnan(deep.east[0][at(deep, 5, 5)]));
}

// --- Resampler -------------------------------------------------------------------------------

TEST(GridResample, RotatedGridReproducesAnAffineField) {
  // A 30x20 grid rotated 30 degrees, ~1 km spacing, with u = 0.1 + 1e-5 x, v = -2e-5 y in the
  // local plane: bilinear interpolation reproduces affine fields exactly.
  NativeSlice s;
  s.nx = 30;
  s.ny = 20;
  const LocalProjection proj(-120.0, 34.0);
  const double a = 30 * kDegToRad;
  for (int j = 0; j < s.ny; ++j)
    for (int i = 0; i < s.nx; ++i) {
      const Vec2 p{1000.0 * (i * std::cos(a) - j * std::sin(a)),
                   1000.0 * (i * std::sin(a) + j * std::cos(a))};
      const LonLat ll = proj.toLonLat(p);
      s.lon.push_back(ll.lon);
      s.lat.push_back(ll.lat);
    }
  s.times = {0.0};
  s.east.resize(1);
  s.north.resize(1);
  GridMapping mapping;
  FlowField probe = [&] {
    NativeSlice t = s;
    t.east[0].assign(s.lon.size(), 0.0);
    t.north[0].assign(s.lon.size(), 0.0);
    return resampleCurvilinear(t);
  }();
  const LocalProjection& target = probe.projection();
  for (size_t k = 0; k < s.lon.size(); ++k) {
    const Vec2 p = target.toXY({s.lon[k], s.lat[k]});
    s.east[0].push_back(0.1 + 1e-5 * p.x);
    s.north[0].push_back(-2e-5 * p.y);
  }
  s.east[0][at(s, 10, 10)] = std::nan("");  // one missing corner
  const FlowField f = buildFlowField(s, &mapping);
  EXPECT_TRUE(mapping.resampled);
  EXPECT_NEAR(f.dx(), 1000.0, 20.0);
  int water = 0, checked = 0;
  for (int j = 0; j < f.ny(); ++j)
    for (int i = 0; i < f.nx(); ++i) {
      if (!f.waterNode(j, i)) continue;
      ++water;
      const double x = f.x0() + i * f.dx(), y = f.y0() + j * f.dy();
      EXPECT_NEAR(f.u(0, j, i), 0.1 + 1e-5 * x, 1e-4);
      EXPECT_NEAR(f.v(0, j, i), -2e-5 * y, 1e-4);
      ++checked;
    }
  EXPECT_GT(water, 300);
  // Nodes near the missing corner are not water.
  const Vec2 hole = target.toXY({s.lon[at(s, 10, 10)], s.lat[at(s, 10, 10)]});
  EXPECT_FALSE(f.isWater(hole.x, hole.y));
  // Outside the rotated grid (bounding-box corner) is not water.
  EXPECT_FALSE(f.waterNode(0, 0));
}

TEST(GridResample, RegularGridIsUsedDirectly) {
  std::vector<double> lon, lat;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) {
      lon.push_back(10 + 0.1 * i);
      lat.push_back(50 - 0.1 * j);  // descending: flipped by the builder
    }
  EXPECT_TRUE(isRegularLonLatGrid(lon, lat, 4, 3));
  lon[5] += 0.05;
  EXPECT_FALSE(isRegularLonLatGrid(lon, lat, 4, 3));
}

// --- Reports and bad input -------------------------------------------------------------------

TEST(ReaderReport, DescribesDatasetAndPoints) {
  auto reader = openOceanFile(dataFile("caroms_scb_san_pedro_bay_surface_20220101.nc"));
  const FlowField f = reader->read({});
  const std::string text = describeDataset(reader->info(), f);
  EXPECT_NE(text.find("regular grid"), std::string::npos);
  EXPECT_NE(text.find("water_u / water_v"), std::string::npos);
  EXPECT_NE(text.find("38 x 19"), std::string::npos);
  EXPECT_NE(text.find("2022-01-01T19:00:00Z"), std::string::npos);
  EXPECT_NE(text.find("25,"), std::string::npos);
  EXPECT_NE(text.find("step 1 h"), std::string::npos);
  EXPECT_NE(text.find("Land/no data"), std::string::npos);
  // Node (lat 10, lon 20) is at 33.55N, lon -118.74 + 20*0.03.
  const std::string water = describePoint(f, {-118.74 + 20 * 0.03, 33.55});
  EXPECT_NE(water.find("u = 0.086 m/s east, v = -0.101 m/s north"), std::string::npos) << water;
  EXPECT_NE(describePoint(f, {-118.74 + 10 * 0.03, 33.25 + 5 * 0.03}).find("land / no data"),
            std::string::npos);
  EXPECT_NE(describePoint(f, {-100.0, 20.0}).find("outside the region"), std::string::npos);
  for (const char* name :
       {"roms_doppio_gulf_of_maine_his_20171101.nc", "roms_nordic4km_norway_avg_subset_20160202.nc",
        "glorys12_north_atlantic_zlevels_2012.nc",
        "roms_arctic20km_zlevels_polarstereo_20160201.nc"}) {
    auto r = openOceanFile(dataFile(name));
    SliceRequest one;
    one.timeIndex = 0;
    EXPECT_FALSE(describeDataset(r->info(), r->read(one)).empty());
  }
}

std::string errorOf(const std::string& path) {
  try {
    openOceanFile(path)->read({});
  } catch (const DataError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReaderBadInput, MissingTextTruncatedAndNoVelocities) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "oceanrl_reader_tests";
  fs::create_directories(dir);
  const std::string missing = (dir / "does_not_exist.nc").string();
  EXPECT_NE(errorOf(missing).find("file not found"), std::string::npos);
  EXPECT_NE(errorOf(missing).find("does_not_exist.nc"), std::string::npos);

  const std::string text = (dir / "notes.nc").string();
  std::ofstream(text) << "these are not currents\n";
  EXPECT_NE(errorOf(text).find("not a NetCDF file"), std::string::npos) << errorOf(text);

  for (const char* name : {"roms_doppio_gulf_of_maine_his_20171101.nc",        // netCDF-4/HDF5
                           "caroms_scb_san_pedro_bay_surface_20220101.nc"}) {  // netCDF-3
    std::ifstream in(dataFile(name), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    const std::string half = (dir / (std::string("half_") + name)).string();
    std::ofstream(half, std::ios::binary).write(bytes.data(), bytes.size() / 2);
    const std::string message = errorOf(half);
    EXPECT_NE(message.find(half), std::string::npos) << message;
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
  }

  // A valid NetCDF file that holds no currents.
  const std::string plain = (dir / "temperature_only.nc").string();
  {
    netCDF::NcFile out(plain, netCDF::NcFile::replace);
    auto y = out.addDim("lat", 2), x = out.addDim("lon", 3);
    auto t = out.addVar("temp", netCDF::ncFloat, {y, x});
    const float values[6] = {1, 2, 3, 4, 5, 6};
    t.putVar(values);
  }
  const std::string message = errorOf(plain);
  EXPECT_NE(message.find("no velocity variables"), std::string::npos) << message;
  EXPECT_NE(message.find("temperature_only.nc"), std::string::npos) << message;
  fs::remove_all(dir);
}

TEST(ReaderBadInput, ImpossibleRequests) {
  auto reader = openOceanFile(dataFile("caroms_scb_san_pedro_bay_surface_20220101.nc"));
  SliceRequest late;
  late.timeIndex = 25;
  try {
    reader->read(late);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("time index 25 out of range"), std::string::npos);
  }
  try {
    reader->read(atDepth(5));
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("surface currents only"), std::string::npos);
  }
}

}  // namespace
}  // namespace oceanrl
