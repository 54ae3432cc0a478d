// svs/terrain/pyramid.h — the preprocessed terrain tile pyramid on disk
// (docs/formats/terrain-pyramid.md) and its reader.
//
// One quadtree of tiles per region: a region is one DEM mosaic (inputs that
// touch); DEMs far apart (Kauai and Fuji) are separate regions of one file, so
// nothing is ever sized by the bounding box of all inputs. Every tile holds 33x33 samples
// (32x32 cells) of the mosaic at its level's stride (2^(max_level-level)
// source samples), its geometric error (largest vertical deviation of its
// triangulated surface from the full-resolution samples it covers, made
// monotone: a parent's error is never below a child's), and attribute maps:
// normals, curvature, horizon angles for 8 azimuths and the ambient
// occlusion they give. Tiles are deflate-compressed; each has a CRC32 in the
// index, checked on every load, so a corrupt tile is an error value, never
// garbage on screen.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "svs/core/result.h"

namespace svs::terrain {

inline constexpr int kTileCells = 32;                 // cells per tile side
inline constexpr int kTileSamples = kTileCells + 1;   // samples per tile side
inline constexpr int kTileHorizonAzimuths = 8;            // N, NE, E, SE, S, SW, W, NW
inline constexpr std::uint32_t kPyramidVersion = 2;  // 2: regions (1 is still read)

inline constexpr int kMaxPyramidRegions = 255;

struct TileKey {
  int level = 0;
  int x = 0;  // column of tiles, west -> east
  int y = 0;  // row of tiles, north -> south
  int region = 0;  // which region's quadtree (0 in a single-mosaic pyramid)
  friend bool operator==(const TileKey&, const TileKey&) = default;
  // level 6 bits, region 8, x and y 25 each (level <= 24 and tiles < 2^25 per side, checked on open).
  std::uint64_t packed() const {
    return (static_cast<std::uint64_t>(level) << 58) | (static_cast<std::uint64_t>(region & 0xff) << 50) |
           (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x) & 0x1ffffffu) << 25) |
           static_cast<std::uint64_t>(static_cast<std::uint32_t>(y) & 0x1ffffffu);
  }
  std::string to_string() const;  // "L3/x5/y2", "R1/L3/x5/y2" outside region 0
};

struct TileKeyHash {
  std::size_t operator()(const TileKey& k) const noexcept { return std::hash<std::uint64_t>{}(k.packed()); }
};

// One region's grid: what the header says of region 0, the region table of
// every region.
struct PyramidInfo {
  int max_level = 0;          // level of the full-resolution tiles (stride 1)
  int width = 0, height = 0;  // mosaic samples
  double lat_north_deg = 0.0, lat_south_deg = 0.0, lon_west_deg = 0.0, lon_east_deg = 0.0;
  std::uint32_t input_fingerprint = 0;
  std::uint32_t void_count = 0;
  std::string sources;  // the region's input files, "+"-separated (empty in version 1 files)

  int stride(int level) const { return 1 << (max_level - level); }
  // Mosaic sample column/row of tile sample i/j (clamped onto the mosaic edge:
  // tiles past the edge collapse into zero-area cells there).
  int sample_col(const TileKey& k, int i) const;
  int sample_row(const TileKey& k, int j) const;
  double col_lon_deg(int col) const { return lon_west_deg + col * (lon_east_deg - lon_west_deg) / (width - 1); }
  double row_lat_deg(int row) const { return lat_north_deg - row * (lat_north_deg - lat_south_deg) / (height - 1); }
  int tiles_x(int level) const;
  int tiles_y(int level) const;
};

struct TileIndexEntry {
  TileKey key;
  std::uint8_t flags = 0;  // bit 0: has voids
  std::uint64_t offset = 0;
  std::uint32_t stored_bytes = 0;
  std::uint32_t raw_bytes = 0;
  std::uint32_t crc32 = 0;  // of the stored (compressed) bytes
  float geometric_error_m = 0.0f;
  float min_height_m = 0.0f;
  float max_height_m = 0.0f;
};

// A decoded tile: kTileSamples^2 samples, row-major, rows north -> south.
struct TerrainTile {
  TileKey key;
  float geometric_error_m = 0.0f;
  float min_height_m = 0.0f, max_height_m = 0.0f;
  std::uint32_t void_count = 0;
  std::vector<float> heights_m;          // orthometric
  std::vector<std::uint8_t> void_flags;  // 1: filled void ("unknown terrain")
  std::vector<std::int8_t> normals_en;   // 2 per sample: east, north components * 127 (up = sqrt(1-e^2-n^2))
  std::vector<float> curvature_per_m;    // Laplacian of height at the tile's spacing (1/m; > 0 in hollows)
  std::vector<std::uint8_t> horizons;    // kTileHorizonAzimuths per sample: elevation angle, 0..255 = 0..90 deg
  std::vector<std::uint8_t> ambient_occlusion;  // 0..255 = fully occluded .. open sky
};

// Binary tile blob <-> TerrainTile (no compression, no CRC: the pyramid file does those).
std::vector<std::uint8_t> encode_tile(const TerrainTile& tile);
Result<TerrainTile> decode_tile(const std::uint8_t* data, std::size_t size);

std::uint32_t crc32_of(const void* data, std::size_t size, std::uint32_t seed = 0);

class Pyramid {
 public:
  // Error kIo (missing/short), kFormat (magic, version, header or index CRC).
  static Result<Pyramid> open(const std::string& path);
  ~Pyramid();
  Pyramid(Pyramid&&) noexcept;
  Pyramid& operator=(Pyramid&&) noexcept;

  // Region 0 (the whole pyramid when it holds one mosaic).
  const PyramidInfo& info() const { return regions_.front(); }
  // Every region; TileKey::region indexes it. Never empty.
  const std::vector<PyramidInfo>& regions() const { return regions_; }
  const PyramidInfo& region(int r) const { return regions_[static_cast<std::size_t>(r)]; }
  const std::vector<TileIndexEntry>& index() const { return index_; }
  const TileIndexEntry* find(const TileKey& key) const;
  const std::string& path() const { return path_; }

  // Reads, CRC-checks, inflates and decodes one tile. Thread-safe (pread).
  // A corrupt tile gives Error kFormat naming the tile and both CRCs.
  Result<TerrainTile> read_tile(const TileIndexEntry& entry) const;

 private:
  Pyramid() = default;
  int fd_ = -1;
  std::string path_;
  std::vector<PyramidInfo> regions_;
  std::vector<TileIndexEntry> index_;
  std::vector<int> lookup_;  // dense per-region, per-level table -> index_ position, -1 absent
  std::vector<std::vector<std::size_t>> level_base_;  // per region: its levels' first slot in lookup_
};

}  // namespace svs::terrain
