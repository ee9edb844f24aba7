// SPDX-License-Identifier: GPL-3.0-or-later
// The GSHHG shoreline reader: a hand-made binned file decodes to the points written into it,
// cut at the box, lakes left out, in either longitude convention; a file whose indices
// overrun its arrays, or that is not GSHHG at all, is refused with a DataError; and the
// installed GSHHG data draws Santa Catalina Island and the mainland coast on the bundled SCB
// field's box.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <netcdf>

#include "CoreTestSupport.h"
#include "Errors.h"
#include "ocean/Shoreline.h"

namespace oceanrl {
namespace {

using testing::Scratch;

struct Piece {
  int level;
  std::vector<LonLat> points;  // inside the bin
};

// A world of 5-degree bins with `pieces` in the bin whose south-west corner is (lonWest,
// latSouth) in 0..360 / -90..90; `pointOverrun` makes the first piece's first point lie past
// the end of the point arrays.
void writeBinnedFile(const std::string& path, double lonWest, double latSouth,
                     const std::vector<Piece>& pieces, int pointOverrun = 0) {
  const int minutes = 300, across = 72, down = 36;
  netCDF::NcFile f(path, netCDF::NcFile::replace, netCDF::NcFile::classic);
  const auto one = f.addDim("Dimension_of_scalar", 1);
  const auto bins = f.addDim("Dimension_of_bin_arrays", across * down);
  int totalPoints = 0;
  for (const Piece& p : pieces) totalPoints += static_cast<int>(p.points.size());
  const auto segs = f.addDim("Dimension_of_segment_arrays", pieces.size());
  const auto pts = f.addDim("Dimension_of_point_arrays", totalPoints);
  auto scalar = [&](const char* name, int v) { f.addVar(name, netCDF::ncInt, one).putVar(&v); };
  scalar("Bin_size_in_minutes", minutes);
  scalar("N_bins_in_360_longitude_range", across);
  scalar("N_bins_in_180_degree_latitude_range", down);
  std::vector<int> first(across * down, 0);
  std::vector<short> count(across * down, 0);
  const int row = static_cast<int>((90.0 - latSouth) / 5.0) - 1,
            column = static_cast<int>(lonWest / 5.0);
  count[row * across + column] = static_cast<short>(pieces.size());
  f.addVar("Id_of_first_segment_in_a_bin", netCDF::ncInt, bins).putVar(first.data());
  f.addVar("N_segments_in_a_bin", netCDF::ncShort, bins).putVar(count.data());
  std::vector<int> info, start;
  std::vector<short> dx, dy;
  for (const Piece& p : pieces) {
    const int n = static_cast<int>(p.points.size());
    info.push_back(n << 9 | p.level << 6 | 4 << 3 | 4);  // entry = exit = 4: inside the bin
    start.push_back(static_cast<int>(dx.size()));
    for (const LonLat& q : p.points) {
      dx.push_back(static_cast<short>(
          static_cast<std::uint16_t>(std::lround((q.lon - lonWest) / 5.0 * 65535.0))));
      dy.push_back(static_cast<short>(
          static_cast<std::uint16_t>(std::lround((q.lat - latSouth) / 5.0 * 65535.0))));
    }
  }
  start.front() += pointOverrun;
  f.addVar("Embedded_npts_levels_exit_entry_for_a_segment", netCDF::ncInt, segs)
      .putVar(info.data());
  f.addVar("Id_of_first_point_in_a_segment", netCDF::ncInt, segs).putVar(start.data());
  f.addVar("Relative_longitude_from_SW_corner_of_bin", netCDF::ncShort, pts).putVar(dx.data());
  f.addVar("Relative_latitude_from_SW_corner_of_bin", netCDF::ncShort, pts).putVar(dy.data());
}

// A coast in the bin 240-245 E (120-115 W), 30-35 N, leaving the box -119..-116 at both
// ends, and a lake (level 2) inside the box.
std::vector<Piece> coastAndLake() {
  return {{1, {{240.5, 33.0}, {242.0, 33.5}, {243.0, 33.2}, {244.5, 33.0}}},
          {2, {{242.0, 32.5}, {242.2, 32.6}, {242.1, 32.4}}}};
}

TEST(Shoreline, AHandMadeFileDecodesToItsPointsCutAtTheBoxWithoutLakes) {
  Scratch dir("shoreline_synthetic");
  const std::string file = (dir / "binned_GSHHS_i.nc").string();
  writeBinnedFile(file, 240.0, 30.0, coastAndLake());
  const Shoreline s = readGshhgShoreline(file, GeoBox{-119.0, -116.0, 32.0, 34.0}, 0.0);
  EXPECT_EQ(s.resolution, 'i');
  ASSERT_EQ(s.lines.size(), 1u);  // the lake is not a shoreline of the sea
  const std::vector<LonLat>& line = s.lines[0];
  ASSERT_EQ(line.size(), 2u);  // the two points inside the box
  const double unit = 5.0 / 65535.0;
  EXPECT_NEAR(line[0].lon, -118.0, unit);
  EXPECT_NEAR(line[0].lat, 33.5, unit);
  EXPECT_NEAR(line[1].lon, -117.0, unit);
  EXPECT_NEAR(line[1].lat, 33.2, unit);

  // The same box in 0..360 gives the same points in that convention.
  const Shoreline east = readGshhgShoreline(file, GeoBox{241.0, 244.0, 32.0, 34.0}, 0.0);
  ASSERT_EQ(east.lines.size(), 1u);
  ASSERT_EQ(east.lines[0].size(), 2u);
  EXPECT_NEAR(east.lines[0][0].lon, 242.0, unit);
  EXPECT_NEAR(east.lines[0][1].lon, 243.0, unit);

  // A box elsewhere has no shoreline.
  EXPECT_TRUE(readGshhgShoreline(file, GeoBox{10.0, 12.0, 40.0, 42.0}).lines.empty());
}

TEST(Shoreline, IndicesPastTheArraysAndOtherFilesAreRefused) {
  Scratch dir("shoreline_damaged");
  const std::string file = (dir / "binned_GSHHS_l.nc").string();
  writeBinnedFile(file, 240.0, 30.0, coastAndLake(), 1000);
  try {
    readGshhgShoreline(file, GeoBox{-119.0, -116.0, 32.0, 34.0});
    FAIL() << "a segment past the point arrays was read";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("shorter than its indices say"), std::string::npos)
        << e.what();
  }
  try {
    readGshhgShoreline(testing::kScbPath, GeoBox{-119.0, -116.0, 32.0, 34.0});
    FAIL() << "an ocean-model file was read as GSHHG";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("not a GSHHG binned file"), std::string::npos) << e.what();
  }
}

TEST(Shoreline, TheInstalledDataDrawsCatalinaAndTheMainlandOnTheBundledField) {
  const FlowField& f = *testing::scbSurface();
  GeoBox box{1e9, -1e9, 1e9, -1e9};
  for (const double x : {f.xMin(), f.xMax()})
    for (const double y : {f.yMin(), f.yMax()}) {
      const LonLat p = f.projection().toLonLat({x, y});
      box = {std::min(box.lonMin, p.lon), std::max(box.lonMax, p.lon), std::min(box.latMin, p.lat),
             std::max(box.latMax, p.lat)};
    }
  const std::string file = findGshhgFile(box);
  if (file.empty())
    GTEST_SKIP() << "no GSHHG data installed (packaging/install-deps.sh installs it)";
  const Shoreline s = readGshhgShoreline(file, box);
  ASSERT_FALSE(s.lines.empty()) << file;
  // Santa Catalina Island: one closed line of its own, between 118.65 and 118.25 W.
  const auto island = std::find_if(s.lines.begin(), s.lines.end(), [](const auto& line) {
    return line.size() >= 10 && std::all_of(line.begin(), line.end(), [](LonLat p) {
             return p.lon > -118.65 && p.lon < -118.25 && p.lat > 33.28 && p.lat < 33.50;
           });
  });
  ASSERT_NE(island, s.lines.end()) << "no Catalina in " << file;
  EXPECT_NEAR(island->front().lon, island->back().lon, 1e-6);  // closed
  EXPECT_NEAR(island->front().lat, island->back().lat, 1e-6);
  // The mainland: Palos Verdes and the coast of San Pedro Bay, north of 33.7 N.
  bool mainland = false;
  for (const auto& line : s.lines)
    for (const LonLat p : line)
      mainland = mainland || (p.lat > 33.70 && p.lon > -118.45 && p.lon < -118.0);
  EXPECT_TRUE(mainland);
}

}  // namespace
}  // namespace oceanrl
