// pyramid_layout.h — on-disk structs of the pyramid file (private; the
// format is documented in docs/formats/terrain-pyramid.md). Little-endian,
// naturally aligned, no padding surprises (static_asserts below).
#pragma once

#include <cstddef>
#include <cstdint>

namespace svs::terrain::layout {

inline constexpr char kFileMagic[8] = {'S', 'V', 'S', 'T', 'P', 'Y', 'R', '\0'};
inline constexpr std::uint32_t kTileMagic = 0x4C545653u;  // "SVTL"
inline constexpr std::size_t kTileHeaderBytes = 32;

struct FileHeader {
  char magic[8];
  std::uint32_t version;
  std::uint32_t header_bytes;  // sizeof(FileHeader)
  std::uint32_t tile_samples;
  std::uint32_t horizon_azimuths;
  std::uint32_t max_level;
  std::uint32_t width;
  std::uint32_t height;
  std::uint32_t tile_count;
  double lat_north_deg;
  double lat_south_deg;
  double lon_west_deg;
  double lon_east_deg;
  std::uint64_t index_offset;
  std::uint32_t input_fingerprint;
  std::uint32_t void_count;
  std::uint32_t region_count;  // version 2; the grid fields above repeat region 0's
  std::uint8_t reserved[32];
  std::uint32_t header_crc32;  // of every byte before it
};
static_assert(sizeof(FileHeader) == 128);
static_assert(offsetof(FileHeader, region_count) == 88);

// Version 2: after the index CRC, region_count of these, then every region's
// source names (name_bytes each, back to back), then a CRC32 of table and names.
struct RegionEntry {
  std::uint32_t max_level;
  std::uint32_t width;
  std::uint32_t height;
  std::uint32_t void_count;
  double lat_north_deg;
  double lat_south_deg;
  double lon_west_deg;
  double lon_east_deg;
  std::uint32_t tile_count;
  std::uint32_t name_bytes;
  std::uint8_t reserved[8];
};
static_assert(sizeof(RegionEntry) == 64);

struct IndexEntry {
  std::uint8_t level;
  std::uint8_t flags;
  std::uint16_t region;  // version 2; 0 in version 1
  std::uint32_t x;
  std::uint32_t y;
  std::uint32_t stored_bytes;
  std::uint64_t offset;
  std::uint32_t raw_bytes;
  std::uint32_t crc32;
  float geometric_error_m;
  float min_height_m;
  float max_height_m;
  std::uint32_t reserved1;
};
static_assert(sizeof(IndexEntry) == 48);

}  // namespace svs::terrain::layout
