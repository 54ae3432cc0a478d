// svs/terrain/dem_readers.h — DEM file readers.
//
// Each returns a typed error (never throws, never crashes) for a missing,
// truncated or malformed file. Voids are filled (fill_voids) and counted.
#pragma once

#include <string>

#include "svs/terrain/dem.h"

namespace svs::terrain {

// SRTM .hgt: raw big-endian int16, 1201x1201 (3 arc-second) or 3601x3601
// (1 arc-second), void = -32768. The south-west corner comes from the file
// name (N22W160.hgt -> 22N 160W); the size from the file length.
Result<DemGrid> read_hgt(const std::string& path);

// GeoTIFF DEM (int16/uint16/int32/float32 single band). Georeferencing from
// ModelTiepointTag + ModelPixelScaleTag (libgeotiff/libtiff); geographic
// (lat/lon) CRS only. PixelIsArea rasters are converted to grid registration.
// GDAL_NODATA is honoured, and -32768 is always a void.
Result<DemGrid> read_geotiff(const std::string& path);

// Dispatch on extension: .hgt, .tif/.tiff.
Result<DemGrid> read_dem(const std::string& path);

}  // namespace svs::terrain
