// svs/terrain/mosaic.h — several DEM grids side by side as one grid.
//
// SRTM tiles share their edge rows and columns (N22W160's east column is
// N22W159's west column), so a mosaic places every tile on one lattice and
// keeps each shared sample once: no seam, no duplicated row. Voids are
// re-filled on the whole mosaic so a void run crossing a tile edge is
// interpolated from both sides.
#pragma once

#include <string>
#include <vector>

#include "svs/terrain/dem.h"
#include "svs/terrain/dem_readers.h"

namespace svs::terrain {

// All grids must have the same sample spacing (within 1e-6 of a step) and lie
// on one lattice. Cells no grid covers become voids (filled). Error kRange /
// kUnsupported names the offending grid.
Result<DemGrid> mosaic_dems(const std::vector<DemGrid>& grids);

// read_dem on every path, then mosaic_dems. One path: that grid as read.
Result<DemGrid> read_dem_mosaic(const std::vector<std::string>& paths, const DemReadOptions& options = {});

}  // namespace svs::terrain
