// svs/terrain/dem_readers.h — DEM file readers.
//
// Each returns a typed error (never throws, never crashes) for a missing,
// truncated or malformed file. Voids are filled (fill_voids) and counted.
#pragma once

#include <string>

#include "svs/terrain/dem.h"

namespace svs::terrain {

struct DemReadOptions {
  // A GeoTIFF with tiepoint and pixel scale but no GeoKeys (no GTModelTypeGeoKey)
  // says nothing of its CRS: refused unless the user asks to take it as
  // geographic lat/lon degrees ([terrain] assume_latlon, prep --assume-latlon).
  bool assume_latlon = false;
};

// SRTM .hgt: raw big-endian int16, 1201x1201 (3 arc-second) or 3601x3601
// (1 arc-second), void = -32768. The south-west corner comes from the file
// name (N22W160.hgt -> 22N 160W); the size from the file length.
Result<DemGrid> read_hgt(const std::string& path);

// GeoTIFF DEM (int16/uint16/int32/float32 single band). Georeferencing from
// ModelTiepointTag + ModelPixelScaleTag (libgeotiff/libtiff); geographic
// (lat/lon) CRS only. PixelIsArea rasters are converted to grid registration.
// GDAL_NODATA is honoured, and -32768 is always a void. A raster without
// GeoKeys is refused (Error kUnsupported) unless options.assume_latlon.
Result<DemGrid> read_geotiff(const std::string& path, const DemReadOptions& options = {});

// Dispatch on extension: .hgt, .tif/.tiff. Both readers apply
// check_height_range (dem.h): implausible samples become counted voids, a file
// of mostly implausible heights is refused.
Result<DemGrid> read_dem(const std::string& path, const DemReadOptions& options = {});

}  // namespace svs::terrain
