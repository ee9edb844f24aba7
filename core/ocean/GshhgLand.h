// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ocean/Projection.h"

namespace oceanrl {

// A raster of square cells in a field's local plane: cell (i, j) covers
// [x0 + i * cell, x0 + (i + 1) * cell) x [y0 + j * cell, y0 + (j + 1) * cell), row-major.
struct RasterGrid {
  double x0 = 0.0, y0 = 0.0, cell = 1.0;
  int nx = 0, ny = 0;
  size_t size() const { return static_cast<size_t>(nx) * static_cast<size_t>(ny); }
};

// GSHHG's land on `grid` (in the plane of `projection`), read from one binned GSHHG file
// (binned_GSHHS_<r>.nc, as Debian's gmt-gshhg packages install them). GSHHG's levels are
// followed: 1 shoreline of land in the sea, 2 lake, 3 island in a lake, 4 pond in such an
// island; odd levels are land. A cell is land when its centre is at an odd level, or when any
// shoreline (of any level) passes through it, so every point on GSHHG land lies in a land
// cell (the raster errs on the safe side by at most one cell).
//
// Method: for each bin of the file and each raster row, the level at the row's centre line
// starts from the bin's south-west corner (the file's node levels), changes at each shoreline
// that meets the bin's west edge below the row, then at each shoreline the row crosses inside
// the bin, in order; crossing a line of level k from a level >= k gives k - 1, else k.
// Returns the number of land cells marked (1 in `land`, which must have grid.size()
// entries). DataError for a file that is not a binned GSHHG file.
long rasterizeGshhgLand(const std::string& path, const LocalProjection& projection,
                        const RasterGrid& grid, std::vector<std::uint8_t>* land);

// Nominal detail of a GSHHG resolution in metres (GMT's documentation: full 40 m, high 200 m,
// intermediate 1 km, low 5 km, crude 25 km); 0 for an unknown letter.
double gshhgDetailMetres(char resolution);

// The installed GSHHG file of resolution `resolution` (f, h, i, l, c), or, for 0, the
// coarsest one whose detail is no coarser than `cellMetres` (full where cells are finer than
// the high resolution's detail), falling back to the nearest finer, then coarser, installed
// one. Looks where findGshhgFile() does. Empty when none is installed.
std::string findGshhgLandFile(double cellMetres, char resolution = 0);

}  // namespace oceanrl
