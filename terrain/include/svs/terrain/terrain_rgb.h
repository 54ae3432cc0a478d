// svs/terrain/terrain_rgb.h — Mapbox terrain-RGB tiles (PNG/WebP raster).
//
// Height is packed in the colour channels: h = -10000 + 0.1 * (R*65536 + G*256 + B)
// metres. The raster carries no georeferencing; the caller gives the bounds
// (a tile's lat/lon extent from its z/x/y).
#pragma once

#include <string>

#include "svs/terrain/dem.h"

namespace svs::terrain {

struct TerrainRgbOptions {
  double lat_north_deg = 1.0;
  double lat_south_deg = 0.0;
  double lon_west_deg = 0.0;
  double lon_east_deg = 1.0;
  // Adds one column and one row (copies of the last ones) so a 512x512 tile
  // becomes the 513x513 grid that martini and delatin mesh (2^n + 1 samples).
  bool backfill_to_odd = false;
};

// Error kIo for a missing/unreadable file, kFormat for fewer than 3 channels.
Result<DemGrid> read_terrain_rgb(const std::string& path, const TerrainRgbOptions& options = {});

}  // namespace svs::terrain
