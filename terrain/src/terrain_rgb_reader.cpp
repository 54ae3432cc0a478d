// terrain_rgb_reader.cpp — Mapbox terrain-RGB rasters through OpenImageIO.
#include <filesystem>
#include <memory>
#include <system_error>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "svs/terrain/terrain_rgb.h"

namespace svs::terrain {

Result<DemGrid> read_terrain_rgb(const std::string& path, const TerrainRgbOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return make_error(ErrorCode::kIo, "terrain-RGB " + path + ": not found or not a regular file");
  }
  auto input = OIIO::ImageInput::open(path);
  if (!input) {
    return make_error(ErrorCode::kFormat, "terrain-RGB " + path + ": cannot decode (" + OIIO::geterror() + ")");
  }
  const OIIO::ImageSpec& spec = input->spec();
  const int w = spec.width, h = spec.height, channels = spec.nchannels;
  if (channels < 3 || w < 2 || h < 2 || w > 65536 || h > 65536) {
    return make_error(ErrorCode::kFormat, "terrain-RGB " + path + ": need an RGB(A) raster of at least 2x2, got " +
                                              std::to_string(w) + "x" + std::to_string(h) + "x" +
                                              std::to_string(channels));
  }
  std::vector<unsigned char> pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) *
                                    static_cast<std::size_t>(channels));
  if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, pixels.data())) {
    return make_error(ErrorCode::kIo, "terrain-RGB " + path + ": read failed (" + input->geterror() + ")");
  }
  input->close();
  const int extra = options.backfill_to_odd ? 1 : 0;
  DemGrid grid;
  grid.width = w + extra;
  grid.height = h + extra;
  grid.lat_north_deg = options.lat_north_deg;
  grid.lat_south_deg = options.lat_south_deg;
  grid.lon_west_deg = options.lon_west_deg;
  grid.lon_east_deg = options.lon_east_deg;
  grid.source = path;
  const std::size_t n = static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
  grid.heights_m.resize(n);
  grid.void_mask.assign(n, 0);
  for (int r = 0; r < grid.height; ++r) {
    const int sr = r < h ? r : h - 1;
    for (int c = 0; c < grid.width; ++c) {
      const int sc = c < w ? c : w - 1;
      const unsigned char* p = &pixels[(static_cast<std::size_t>(sr) * static_cast<std::size_t>(w) +
                                        static_cast<std::size_t>(sc)) * static_cast<std::size_t>(channels)];
      const double v = -10000.0 + 0.1 * (p[0] * 65536.0 + p[1] * 256.0 + p[2]);
      grid.heights_m[static_cast<std::size_t>(r) * static_cast<std::size_t>(grid.width) +
                     static_cast<std::size_t>(c)] = static_cast<float>(v);
    }
  }
  return grid;
}

}  // namespace svs::terrain
