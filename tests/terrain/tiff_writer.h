// tiff_writer.h — a minimal little-endian GeoTIFF writer for tests.
//
// Writes uncompressed single-band rasters, striped or tiled, with the GeoTIFF
// tags the reader looks at. Independent of libtiff on purpose: the bytes are
// laid out here from the TIFF 6.0 and GeoTIFF 1.0 specifications, so a reader
// bug cannot hide behind the same library writing and reading.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace svs::test {

struct GeoTiffSpec {
  std::uint32_t width = 4;
  std::uint32_t height = 3;
  std::uint16_t bits_per_sample = 16;
  std::uint16_t sample_format = 2;  // 1 uint, 2 int, 3 IEEE float
  std::vector<unsigned char> samples;  // row-major, little-endian, width*height*bits/8;
                                       // empty: no image data written, sizes still claimed
  std::uint32_t tile_size = 0;         // 0: striped
  std::uint32_t rows_per_strip = 2;
  double pixel_scale[2] = {0.25, 0.25};
  double tiepoint[6] = {0, 0, 0, 10.0, 50.0, 0};  // I J K X Y Z
  bool write_pixel_scale = true;
  bool write_tiepoint = true;
  std::uint16_t model_type = 2;   // GTModelTypeGeoKey; 0 omits the key
  std::uint16_t raster_type = 1;  // GTRasterTypeGeoKey (1 area, 2 point); 0 omits
  std::string gdal_nodata;        // empty omits the tag
};

template <typename T>
std::vector<unsigned char> to_le_bytes(const std::vector<T>& values) {
  std::vector<unsigned char> out(values.size() * sizeof(T));
  std::memcpy(out.data(), values.data(), out.size());  // test hosts are little-endian (x86, arm)
  return out;
}

inline std::vector<unsigned char> make_geotiff(const GeoTiffSpec& s) {
  struct Entry {
    std::uint16_t tag;
    std::uint16_t type;  // 2 ASCII, 3 SHORT, 4 LONG, 12 DOUBLE
    std::uint32_t count;
    std::vector<unsigned char> data;
  };
  const auto shorts = [](std::vector<std::uint16_t> v) { return to_le_bytes(v); };
  const auto longs = [](std::vector<std::uint32_t> v) { return to_le_bytes(v); };
  const auto doubles = [](std::vector<double> v) { return to_le_bytes(v); };

  const std::uint32_t bytes_per_sample = s.bits_per_sample / 8u;
  // Image blocks (strips or tiles), padded tiles as TIFF requires.
  std::vector<std::vector<unsigned char>> blocks;
  std::vector<std::uint32_t> counts;  // claimed byte count per block
  const bool with_data = !s.samples.empty();
  const auto sample_at = [&](std::uint32_t c, std::uint32_t r, unsigned char* out) {
    const std::size_t off = (static_cast<std::size_t>(r) * s.width + c) * bytes_per_sample;
    if (off + bytes_per_sample <= s.samples.size()) std::memcpy(out, s.samples.data() + off, bytes_per_sample);
  };
  if (s.tile_size) {
    const std::size_t tile_bytes = static_cast<std::size_t>(s.tile_size) * s.tile_size * bytes_per_sample;
    for (std::uint32_t ty = 0; ty < s.height; ty += s.tile_size) {
      for (std::uint32_t tx = 0; tx < s.width; tx += s.tile_size) {
        counts.push_back(static_cast<std::uint32_t>(tile_bytes));
        std::vector<unsigned char> tile(with_data ? tile_bytes : 0, 0);
        if (with_data)
          for (std::uint32_t r = 0; r < s.tile_size && ty + r < s.height; ++r)
            for (std::uint32_t c = 0; c < s.tile_size && tx + c < s.width; ++c)
              sample_at(tx + c, ty + r, tile.data() + (static_cast<std::size_t>(r) * s.tile_size + c) * bytes_per_sample);
        blocks.push_back(std::move(tile));
      }
    }
  } else {
    for (std::uint32_t y = 0; y < s.height; y += s.rows_per_strip) {
      const std::uint32_t rows = std::min(s.rows_per_strip, s.height - y);
      counts.push_back(rows * s.width * bytes_per_sample);
      std::vector<unsigned char> strip;
      if (with_data)
        for (std::uint32_t r = y; r < y + rows; ++r)
          for (std::uint32_t c = 0; c < s.width; ++c) {
            unsigned char b[4] = {};
            sample_at(c, r, b);
            strip.insert(strip.end(), b, b + bytes_per_sample);
          }
      blocks.push_back(std::move(strip));
    }
  }

  std::vector<Entry> entries;
  entries.push_back({256, 4, 1, longs({s.width})});
  entries.push_back({257, 4, 1, longs({s.height})});
  entries.push_back({258, 3, 1, shorts({s.bits_per_sample})});
  entries.push_back({259, 3, 1, shorts({1})});
  entries.push_back({262, 3, 1, shorts({1})});
  const std::size_t offsets_entry_tag = s.tile_size ? 324 : 273;
  const auto n_blocks = static_cast<std::uint32_t>(blocks.size());
  if (!s.tile_size) entries.push_back({273, 4, n_blocks, longs(std::vector<std::uint32_t>(n_blocks, 0))});
  entries.push_back({277, 3, 1, shorts({1})});
  if (!s.tile_size) {
    entries.push_back({278, 4, 1, longs({s.rows_per_strip})});
    entries.push_back({279, 4, n_blocks, longs(counts)});
  }
  entries.push_back({284, 3, 1, shorts({1})});
  if (s.tile_size) {
    entries.push_back({322, 4, 1, longs({s.tile_size})});
    entries.push_back({323, 4, 1, longs({s.tile_size})});
    entries.push_back({324, 4, n_blocks, longs(std::vector<std::uint32_t>(n_blocks, 0))});
    entries.push_back({325, 4, n_blocks, longs(counts)});
  }
  entries.push_back({339, 3, 1, shorts({s.sample_format})});
  if (s.write_pixel_scale) entries.push_back({33550, 12, 3, doubles({s.pixel_scale[0], s.pixel_scale[1], 0.0})});
  if (s.write_tiepoint)
    entries.push_back({33922, 12, 6, doubles({s.tiepoint[0], s.tiepoint[1], s.tiepoint[2], s.tiepoint[3],
                                              s.tiepoint[4], s.tiepoint[5]})});
  std::vector<std::uint16_t> keys = {1, 1, 0, 0};
  if (s.model_type) keys.insert(keys.end(), {1024, 0, 1, s.model_type});
  if (s.raster_type) keys.insert(keys.end(), {1025, 0, 1, s.raster_type});
  keys[3] = static_cast<std::uint16_t>((keys.size() - 4) / 4);
  if (keys[3] > 0) entries.push_back({34735, 3, static_cast<std::uint32_t>(keys.size()), shorts(keys)});
  if (!s.gdal_nodata.empty()) {
    std::vector<unsigned char> text(s.gdal_nodata.begin(), s.gdal_nodata.end());
    text.push_back(0);
    entries.push_back({42113, 2, static_cast<std::uint32_t>(text.size()), text});
  }

  // Layout: header | IFD | out-of-line values | image blocks.
  const std::uint32_t ifd_offset = 8;
  const auto ifd_bytes = static_cast<std::uint32_t>(2 + entries.size() * 12 + 4);
  std::uint32_t cursor = ifd_offset + ifd_bytes;
  std::vector<std::uint32_t> value_offsets(entries.size(), 0);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].data.size() > 4) {
      value_offsets[i] = cursor;
      cursor += static_cast<std::uint32_t>((entries[i].data.size() + 1) & ~std::size_t{1});
    }
  }
  std::vector<std::uint32_t> block_offsets;
  for (const auto& b : blocks) {
    block_offsets.push_back(cursor);
    cursor += static_cast<std::uint32_t>(b.size());
  }
  for (auto& e : entries) {
    if (e.tag == offsets_entry_tag) e.data = longs(block_offsets);
  }

  std::vector<unsigned char> out = {'I', 'I', 42, 0, 8, 0, 0, 0};
  const auto put16 = [&](std::uint16_t v) { out.push_back(static_cast<unsigned char>(v)); out.push_back(static_cast<unsigned char>(v >> 8)); };
  const auto put32 = [&](std::uint32_t v) { for (int k = 0; k < 4; ++k) out.push_back(static_cast<unsigned char>(v >> (8 * k))); };
  put16(static_cast<std::uint16_t>(entries.size()));
  for (std::size_t i = 0; i < entries.size(); ++i) {
    put16(entries[i].tag);
    put16(entries[i].type);
    put32(entries[i].count);
    if (entries[i].data.size() > 4) {
      put32(value_offsets[i]);
    } else {
      unsigned char inline_value[4] = {};
      std::memcpy(inline_value, entries[i].data.data(), entries[i].data.size());
      out.insert(out.end(), inline_value, inline_value + 4);
    }
  }
  put32(0);  // no next IFD
  for (const auto& e : entries) {
    if (e.data.size() > 4) {
      out.insert(out.end(), e.data.begin(), e.data.end());
      if (e.data.size() % 2) out.push_back(0);
    }
  }
  for (const auto& b : blocks) out.insert(out.end(), b.begin(), b.end());
  return out;
}

inline void write_file(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace svs::test
