// geotiff_reader.cpp — single-band GeoTIFF DEMs in a geographic CRS.
//
// libtiff decodes (tiled or striped, any codec it has); libgeotiff supplies the
// GeoTIFF tags and GeoKeys. libtiff's messages go to per-file handlers
// (TIFFOpenExt, libtiff >= 4.5) that keep the first error for our Error and
// drop warnings: nothing reaches stderr, and nothing global is swapped, so
// several threads may read at once.
//
// Registration: GeoTIFF's RasterPixelIsArea (the default) ties the tiepoint
// to the corner of a pixel's area, so pixel centres sit half a pixel inside;
// PixelIsPoint ties it to the sample itself. Either way the grid we return
// holds the sample centres (dem.h's grid registration).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <geotiff.h>
#include <geovalues.h>
#include <tiffio.h>
#include <xtiffio.h>

#include "svs/terrain/dem_readers.h"

namespace svs::terrain {
namespace {

constexpr ttag_t kGdalNoDataTag = 42113;  // GDAL_NODATA, ASCII
constexpr float kAlwaysVoid = -32768.0f;
// A bogus header must not make us allocate gigabytes: 100 M samples is a
// 10000x10000 raster (0.4 GB of float), beyond any tile we page.
constexpr std::uint64_t kMaxSamples = 100'000'000;
constexpr tmsize_t kMaxSingleAllocBytes = 256 * 1024 * 1024;

// ---- tag registration -------------------------------------------------------

TIFFExtendProc g_parent_extender = nullptr;

void register_gdal_tags(TIFF* tif) {
  static const TIFFFieldInfo kFields[] = {
      {kGdalNoDataTag, -1, -1, TIFF_ASCII, FIELD_CUSTOM, 1, 0,
       const_cast<char*>("GDALNoDataValue")},
  };
  TIFFMergeFieldInfo(tif, kFields, 1);
  if (g_parent_extender) g_parent_extender(tif);
}

void install_tag_extenders_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    XTIFFInitialize();  // GeoTIFF tags (tiepoints, pixel scale, keys)
    g_parent_extender = TIFFSetTagExtender(register_gdal_tags);
  });
}

// ---- message capture --------------------------------------------------------

struct Messages {
  std::string first_error;
};

std::string format_message(const char* module, const char* fmt, va_list ap) {
  char buffer[512];
  std::vsnprintf(buffer, sizeof buffer, fmt, ap);
  std::string text = module && *module ? std::string(module) + ": " + buffer : std::string(buffer);
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

int on_tiff_error(TIFF*, void* user_data, const char* module, const char* fmt, va_list ap) {
  auto* messages = static_cast<Messages*>(user_data);
  if (messages && messages->first_error.empty()) {
    messages->first_error = format_message(module, fmt, ap);
  }
  return 1;  // handled: libtiff's global handler (stderr) is not called
}

int on_tiff_warning(TIFF*, void*, const char*, const char*, va_list) {
  return 1;  // unknown private tags and the like: nothing a user can act on
}

void on_geotiff_error(GTIF*, int, const char*, ...) {}

struct TiffCloser {
  void operator()(TIFF* tif) const noexcept { TIFFClose(tif); }
};
struct GtifCloser {
  void operator()(GTIF* gtif) const noexcept { GTIFFree(gtif); }
};
struct OptionsFreer {
  void operator()(TIFFOpenOptions* o) const noexcept { TIFFOpenOptionsFree(o); }
};

// ---- sample conversion ------------------------------------------------------

enum class SampleType { kInt16, kUInt16, kInt32, kFloat32 };

std::size_t bytes_per_sample(SampleType t) {
  return (t == SampleType::kInt16 || t == SampleType::kUInt16) ? 2 : 4;
}

// Native-endian sample (libtiff has already swapped) -> metres; nullopt for a void.
struct Decoder {
  SampleType type;
  std::optional<double> no_data;

  std::optional<float> operator()(const unsigned char* p) const {
    double value = 0.0;
    switch (type) {
      case SampleType::kInt16: { std::int16_t v; std::memcpy(&v, p, 2); value = v; break; }
      case SampleType::kUInt16: { std::uint16_t v; std::memcpy(&v, p, 2); value = v; break; }
      case SampleType::kInt32: { std::int32_t v; std::memcpy(&v, p, 4); value = v; break; }
      case SampleType::kFloat32: {
        float v; std::memcpy(&v, p, 4);
        if (!std::isfinite(v)) return std::nullopt;
        value = v;
        break;
      }
    }
    if (value == kAlwaysVoid) return std::nullopt;
    if (no_data) {
      // GDAL writes the nodata value as text; compare at the sample's precision.
      if (type == SampleType::kFloat32 ? static_cast<float>(value) == static_cast<float>(*no_data)
                                       : value == std::round(*no_data)) {
        return std::nullopt;
      }
    }
    return static_cast<float>(value);
  }
};

}  // namespace

Result<DemGrid> read_geotiff(const std::string& path, const DemReadOptions& read_options) {
  namespace fs = std::filesystem;
  const auto fail = [&](ErrorCode code, const std::string& why) {
    return make_error(code, "GeoTIFF " + path + ": " + why);
  };
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return fail(ErrorCode::kIo, "not found or not a regular file");
  const std::uintmax_t file_bytes = fs::file_size(path, ec);
  if (ec) return fail(ErrorCode::kIo, ec.message());
  if (file_bytes == 0) return fail(ErrorCode::kFormat, "empty file");

  install_tag_extenders_once();
  Messages messages;
  std::unique_ptr<TIFFOpenOptions, OptionsFreer> options(TIFFOpenOptionsAlloc());
  if (!options) return fail(ErrorCode::kIo, "out of memory");
  TIFFOpenOptionsSetErrorHandlerExtR(options.get(), on_tiff_error, &messages);
  TIFFOpenOptionsSetWarningHandlerExtR(options.get(), on_tiff_warning, nullptr);
  TIFFOpenOptionsSetMaxSingleMemAlloc(options.get(), kMaxSingleAllocBytes);

  const auto tiff_fail = [&](ErrorCode code, const std::string& why) {
    return fail(code, messages.first_error.empty() ? why : why + " (" + messages.first_error + ")");
  };

  std::unique_ptr<TIFF, TiffCloser> tif(TIFFOpenExt(path.c_str(), "r", options.get()));
  if (!tif) return tiff_fail(ErrorCode::kFormat, "not a readable TIFF");
  TIFF* t = tif.get();

  // ---- raster layout ----
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint16_t samples_per_pixel = 1;
  std::uint16_t bits_per_sample = 1;
  std::uint16_t sample_format = SAMPLEFORMAT_UINT;
  if (!TIFFGetField(t, TIFFTAG_IMAGEWIDTH, &width) || !TIFFGetField(t, TIFFTAG_IMAGELENGTH, &height)) {
    return tiff_fail(ErrorCode::kFormat, "no image size");
  }
  TIFFGetFieldDefaulted(t, TIFFTAG_SAMPLESPERPIXEL, &samples_per_pixel);
  TIFFGetFieldDefaulted(t, TIFFTAG_BITSPERSAMPLE, &bits_per_sample);
  TIFFGetFieldDefaulted(t, TIFFTAG_SAMPLEFORMAT, &sample_format);
  if (width < 2 || height < 2) return fail(ErrorCode::kFormat, "raster smaller than 2x2");
  if (static_cast<std::uint64_t>(width) * height > kMaxSamples) {
    return fail(ErrorCode::kRange, std::to_string(width) + "x" + std::to_string(height) +
                                       " samples is more than this reader accepts");
  }
  if (samples_per_pixel != 1) {
    return fail(ErrorCode::kUnsupported, std::to_string(samples_per_pixel) + " bands; a DEM has one");
  }
  SampleType type;
  if (bits_per_sample == 16 && sample_format == SAMPLEFORMAT_INT) type = SampleType::kInt16;
  else if (bits_per_sample == 16 && sample_format == SAMPLEFORMAT_UINT) type = SampleType::kUInt16;
  else if (bits_per_sample == 32 && sample_format == SAMPLEFORMAT_INT) type = SampleType::kInt32;
  else if (bits_per_sample == 32 && sample_format == SAMPLEFORMAT_IEEEFP) type = SampleType::kFloat32;
  else {
    return fail(ErrorCode::kUnsupported, std::to_string(bits_per_sample) + "-bit samples of format " +
                                             std::to_string(sample_format) +
                                             " (want int16, uint16, int32 or float32)");
  }

  // ---- georeferencing ----
  std::uint32_t scale_count = 0;
  double* scale = nullptr;
  std::uint32_t tie_count = 0;
  double* tie = nullptr;
  if (!TIFFGetField(t, TIFFTAG_GEOPIXELSCALE, &scale_count, &scale) || scale_count < 2 || !scale ||
      !TIFFGetField(t, TIFFTAG_GEOTIEPOINTS, &tie_count, &tie) || tie_count < 6 || !tie) {
    return fail(ErrorCode::kUnsupported,
                "no ModelPixelScaleTag + ModelTiepointTag (plain TIFF, or a ModelTransformation "
                "raster, which this reader does not handle)");
  }
  const double scale_x = scale[0];
  const double scale_y = scale[1];
  const double tie_i = tie[0], tie_j = tie[1], tie_x = tie[3], tie_y = tie[4];

  std::unique_ptr<GTIF, GtifCloser> gtif(GTIFNewEx(t, on_geotiff_error, nullptr));
  if (!gtif) return tiff_fail(ErrorCode::kFormat, "unreadable GeoKey directory");
  unsigned short model_type = 0;
  const bool has_model_type = GTIFKeyGet(gtif.get(), GTModelTypeGeoKey, &model_type, 0, 1) == 1;
  if (!has_model_type && !read_options.assume_latlon) {
    return fail(ErrorCode::kUnsupported,
                "no GeoKeys (GTModelTypeGeoKey): the raster's CRS is unknown, so its tiepoint may not be "
                "lat/lon; refused (to take it as geographic degrees: [terrain] assume_latlon = true, or "
                "svs prep --assume-latlon)");
  }
  if (has_model_type && model_type != ModelTypeGeographic) {
    return fail(ErrorCode::kUnsupported, "model type " + std::to_string(model_type) +
                                             " is not geographic lat/lon (projected rasters are "
                                             "not supported)");
  }
  unsigned short angular_units = 0;
  if (GTIFKeyGet(gtif.get(), GeogAngularUnitsGeoKey, &angular_units, 0, 1) == 1 &&
      angular_units != Angular_Degree) {
    return fail(ErrorCode::kUnsupported,
                "angular unit " + std::to_string(angular_units) + " is not degrees");
  }
  unsigned short raster_type = RasterPixelIsArea;  // the GeoTIFF default
  if (GTIFKeyGet(gtif.get(), GTRasterTypeGeoKey, &raster_type, 0, 1) != 1) {
    raster_type = RasterPixelIsArea;
  }
  const double centre_offset = raster_type == RasterPixelIsPoint ? 0.0 : 0.5;

  if (!(std::isfinite(scale_x) && std::isfinite(scale_y) && scale_x > 0.0 && scale_y != 0.0) ||
      !(std::isfinite(tie_i) && std::isfinite(tie_j) && std::isfinite(tie_x) && std::isfinite(tie_y))) {
    return fail(ErrorCode::kFormat, "pixel scale or tiepoint is not a finite positive number");
  }
  // Centre of pixel (0,0) and of the last pixel, in degrees.
  const double lon_west = tie_x + (centre_offset - tie_i) * scale_x;
  const double lat_first_row = tie_y - (centre_offset - tie_j) * scale_y;
  const double lon_east = lon_west + (width - 1.0) * scale_x;
  const double lat_last_row = lat_first_row - (height - 1.0) * scale_y;
  const double lat_north = std::max(lat_first_row, lat_last_row);
  const double lat_south = std::min(lat_first_row, lat_last_row);
  if (lat_north > 90.0 + 1e-9 || lat_south < -90.0 - 1e-9 || lon_west < -540.0 || lon_east > 540.0) {
    return fail(ErrorCode::kRange, "bounds are not geographic degrees (projected CRS without keys?)");
  }

  // ---- no-data ----
  Decoder decode{type, std::nullopt};
  char* no_data_text = nullptr;
  if (TIFFGetField(t, kGdalNoDataTag, &no_data_text) && no_data_text) {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(no_data_text, &end);
    if (end != no_data_text && errno == 0) decode.no_data = v;  // "nan" is covered by isfinite
  }

  // ---- samples ----
  // The header's size must fit the file: raw data 1:1, and no codec libtiff
  // has packs better than deflate's ~1032:1. This refuses a bogus size before
  // the grid is allocated.
  const std::size_t sample_bytes = bytes_per_sample(type);
  std::uint16_t compression = COMPRESSION_NONE;
  TIFFGetFieldDefaulted(t, TIFFTAG_COMPRESSION, &compression);
  const std::uint64_t raw_bytes = static_cast<std::uint64_t>(width) * height * sample_bytes;
  const std::uint64_t max_ratio = compression == COMPRESSION_NONE ? 1 : 1100;
  if (raw_bytes > static_cast<std::uint64_t>(file_bytes) * max_ratio) {
    return fail(ErrorCode::kFormat, std::to_string(width) + "x" + std::to_string(height) +
                                        " samples cannot fit in " + std::to_string(file_bytes) +
                                        " bytes (truncated file or bad header)");
  }
  DemGrid grid;
  grid.width = static_cast<int>(width);
  grid.height = static_cast<int>(height);
  grid.lat_north_deg = lat_north;
  grid.lat_south_deg = lat_south;
  grid.lon_west_deg = lon_west;
  grid.lon_east_deg = lon_east;
  grid.source = path;
  const std::size_t cells = static_cast<std::size_t>(width) * height;
  grid.heights_m.assign(cells, 0.0f);
  grid.void_mask.assign(cells, 0);

  const auto store = [&](std::uint32_t col, std::uint32_t row, const unsigned char* p) {
    const std::size_t i = static_cast<std::size_t>(row) * width + col;
    if (const std::optional<float> h = decode(p)) {
      grid.heights_m[i] = *h;
    } else {
      grid.void_mask[i] = 1;
    }
  };

  if (TIFFIsTiled(t)) {
    std::uint32_t tile_w = 0;
    std::uint32_t tile_h = 0;
    if (!TIFFGetField(t, TIFFTAG_TILEWIDTH, &tile_w) || !TIFFGetField(t, TIFFTAG_TILELENGTH, &tile_h) ||
        tile_w == 0 || tile_h == 0) {
      return tiff_fail(ErrorCode::kFormat, "tiled without a tile size");
    }
    const tmsize_t tile_bytes = TIFFTileSize(t);
    const std::uint64_t needed = static_cast<std::uint64_t>(tile_w) * tile_h * sample_bytes;
    if (tile_bytes <= 0 || static_cast<std::uint64_t>(tile_bytes) < needed ||
        tile_bytes > kMaxSingleAllocBytes) {
      return tiff_fail(ErrorCode::kFormat, "implausible tile size");
    }
    std::vector<unsigned char> buffer(static_cast<std::size_t>(tile_bytes));
    for (std::uint32_t y0 = 0; y0 < height; y0 += tile_h) {
      for (std::uint32_t x0 = 0; x0 < width; x0 += tile_w) {
        const ttile_t tile = TIFFComputeTile(t, x0, y0, 0, 0);
        if (TIFFReadEncodedTile(t, tile, buffer.data(), tile_bytes) < 0) {
          return tiff_fail(ErrorCode::kFormat, "cannot decode tile at " + std::to_string(x0) + "," +
                                                   std::to_string(y0));
        }
        // Edge tiles are padded to the full tile size; copy the part inside the raster.
        const std::uint32_t rows = std::min(tile_h, height - y0);
        const std::uint32_t cols = std::min(tile_w, width - x0);
        for (std::uint32_t r = 0; r < rows; ++r) {
          const unsigned char* src = buffer.data() + static_cast<std::size_t>(r) * tile_w * sample_bytes;
          for (std::uint32_t c = 0; c < cols; ++c) store(x0 + c, y0 + r, src + c * sample_bytes);
        }
      }
    }
  } else {
    std::uint32_t rows_per_strip = height;
    TIFFGetFieldDefaulted(t, TIFFTAG_ROWSPERSTRIP, &rows_per_strip);
    rows_per_strip = std::clamp<std::uint32_t>(rows_per_strip, 1, height);
    const tmsize_t strip_bytes = TIFFStripSize(t);
    const std::uint64_t row_bytes = static_cast<std::uint64_t>(width) * sample_bytes;
    if (strip_bytes <= 0 || static_cast<std::uint64_t>(strip_bytes) < row_bytes * rows_per_strip ||
        strip_bytes > kMaxSingleAllocBytes) {
      return tiff_fail(ErrorCode::kFormat, "implausible strip size");
    }
    std::vector<unsigned char> buffer(static_cast<std::size_t>(strip_bytes));
    for (std::uint32_t y0 = 0; y0 < height; y0 += rows_per_strip) {
      const tstrip_t strip = TIFFComputeStrip(t, y0, 0);
      const std::uint32_t rows = std::min(rows_per_strip, height - y0);
      const tmsize_t got = TIFFReadEncodedStrip(t, strip, buffer.data(), strip_bytes);
      if (got < 0 || static_cast<std::uint64_t>(got) < row_bytes * rows) {
        return tiff_fail(ErrorCode::kFormat, "cannot decode strip " + std::to_string(strip));
      }
      for (std::uint32_t r = 0; r < rows; ++r) {
        const unsigned char* src = buffer.data() + static_cast<std::size_t>(r) * row_bytes;
        for (std::uint32_t c = 0; c < width; ++c) store(c, y0 + r, src + c * sample_bytes);
      }
    }
  }

  // A negative y scale (rare) stores rows south to north; dem.h wants north first.
  if (scale_y < 0.0) {
    for (std::uint32_t r = 0; r < height / 2; ++r) {
      const std::size_t a = static_cast<std::size_t>(r) * width;
      const std::size_t b = static_cast<std::size_t>(height - 1 - r) * width;
      std::swap_ranges(grid.heights_m.begin() + static_cast<std::ptrdiff_t>(a),
                       grid.heights_m.begin() + static_cast<std::ptrdiff_t>(a + width),
                       grid.heights_m.begin() + static_cast<std::ptrdiff_t>(b));
      std::swap_ranges(grid.void_mask.begin() + static_cast<std::ptrdiff_t>(a),
                       grid.void_mask.begin() + static_cast<std::ptrdiff_t>(a + width),
                       grid.void_mask.begin() + static_cast<std::ptrdiff_t>(b));
    }
  }

  if (Status s = check_height_range(grid, "GeoTIFF " + path); !s) return s.error();
  fill_voids(grid);
  return grid;
}

}  // namespace svs::terrain
