// dem_readers.cpp — choose a DEM reader by file extension.
#include "svs/terrain/dem_readers.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace svs::terrain {

Result<DemGrid> read_dem(const std::string& path, const DemReadOptions& options) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".hgt") return read_hgt(path);
  if (ext == ".tif" || ext == ".tiff") return read_geotiff(path, options);
  return make_error(ErrorCode::kUnsupported,
                    "DEM " + path + ": unknown extension '" + ext + "' (expected .hgt, .tif, .tiff)");
}

}  // namespace svs::terrain
