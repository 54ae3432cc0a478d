// pyramid.cpp — tile blobs and the pyramid file reader (format in
// docs/formats/terrain-pyramid.md; all integers little-endian).
#include "svs/terrain/pyramid.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <utility>

#include <zlib.h>

#include "pyramid_layout.h"
#include "svs/terrain/dem.h"

namespace svs::terrain {

std::string TileKey::to_string() const {
  return (region != 0 ? "R" + std::to_string(region) + "/" : std::string()) + "L" + std::to_string(level) + "/x" +
         std::to_string(x) + "/y" + std::to_string(y);
}

int PyramidInfo::sample_col(const TileKey& k, int i) const {
  const long long c = (static_cast<long long>(k.x) * kTileCells + i) * stride(k.level);
  return static_cast<int>(std::min<long long>(c, width - 1));
}
int PyramidInfo::sample_row(const TileKey& k, int j) const {
  const long long r = (static_cast<long long>(k.y) * kTileCells + j) * stride(k.level);
  return static_cast<int>(std::min<long long>(r, height - 1));
}
int PyramidInfo::tiles_x(int level) const {
  const int span = kTileCells * stride(level);
  return std::max(1, (width - 1 + span - 1) / span);
}
int PyramidInfo::tiles_y(int level) const {
  const int span = kTileCells * stride(level);
  return std::max(1, (height - 1 + span - 1) / span);
}

std::uint32_t crc32_of(const void* data, std::size_t size, std::uint32_t seed) {
  return static_cast<std::uint32_t>(
      ::crc32(seed, static_cast<const Bytef*>(data), static_cast<uInt>(size)));
}

// ---- tile blob ----
namespace {

constexpr std::size_t kSamples = static_cast<std::size_t>(kTileSamples) * kTileSamples;

template <typename T>
void put(std::vector<std::uint8_t>& out, const T& v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), p, p + sizeof(T));
}
template <typename T>
void put_array(std::vector<std::uint8_t>& out, const std::vector<T>& v, std::size_t count) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
  out.insert(out.end(), p, p + count * sizeof(T));
}

struct Cursor {
  const std::uint8_t* p;
  std::size_t left;
  template <typename T>
  bool get(T& v) {
    if (left < sizeof(T)) return false;
    std::memcpy(&v, p, sizeof(T));
    p += sizeof(T);
    left -= sizeof(T);
    return true;
  }
  template <typename T>
  bool get_array(std::vector<T>& v, std::size_t count) {
    if (left < count * sizeof(T)) return false;
    v.resize(count);
    std::memcpy(v.data(), p, count * sizeof(T));
    p += count * sizeof(T);
    left -= count * sizeof(T);
    return true;
  }
};

}  // namespace

std::vector<std::uint8_t> encode_tile(const TerrainTile& t) {
  assert(t.heights_m.size() == kSamples && t.void_flags.size() == kSamples &&
         t.normals_en.size() == 2 * kSamples && t.curvature_per_m.size() == kSamples &&
         t.horizons.size() == kTileHorizonAzimuths * kSamples && t.ambient_occlusion.size() == kSamples);
  std::vector<std::uint8_t> out;
  out.reserve(layout::kTileHeaderBytes + kSamples * (4 + 1 + 2 + 4 + kTileHorizonAzimuths + 1));
  put(out, layout::kTileMagic);
  put(out, static_cast<std::uint8_t>(t.key.level));
  put(out, static_cast<std::uint8_t>(t.void_count > 0 ? 1 : 0));
  put(out, static_cast<std::uint16_t>(kTileSamples));
  put(out, static_cast<std::uint32_t>(t.key.x));
  put(out, static_cast<std::uint32_t>(t.key.y));
  put(out, t.geometric_error_m);
  put(out, t.min_height_m);
  put(out, t.max_height_m);
  put(out, t.void_count);
  put_array(out, t.heights_m, kSamples);
  put_array(out, t.void_flags, kSamples);
  put_array(out, t.normals_en, 2 * kSamples);
  put_array(out, t.curvature_per_m, kSamples);
  put_array(out, t.horizons, kTileHorizonAzimuths * kSamples);
  put_array(out, t.ambient_occlusion, kSamples);
  return out;
}

Result<TerrainTile> decode_tile(const std::uint8_t* data, std::size_t size) {
  Cursor c{data, size};
  std::uint32_t magic = 0, x = 0, y = 0;
  std::uint8_t level = 0, flags = 0;
  std::uint16_t samples = 0;
  TerrainTile t;
  if (!c.get(magic) || magic != layout::kTileMagic) return make_error(ErrorCode::kFormat, "tile: bad magic");
  if (!c.get(level) || !c.get(flags) || !c.get(samples) || !c.get(x) || !c.get(y) ||
      !c.get(t.geometric_error_m) || !c.get(t.min_height_m) || !c.get(t.max_height_m) || !c.get(t.void_count)) {
    return make_error(ErrorCode::kFormat, "tile: header truncated");
  }
  if (samples != kTileSamples) {
    return make_error(ErrorCode::kUnsupported, "tile: " + std::to_string(samples) + " samples per side (expected " +
                                                   std::to_string(kTileSamples) + ")");
  }
  t.key = {level, static_cast<int>(x), static_cast<int>(y)};
  if (!c.get_array(t.heights_m, kSamples) || !c.get_array(t.void_flags, kSamples) ||
      !c.get_array(t.normals_en, 2 * kSamples) || !c.get_array(t.curvature_per_m, kSamples) ||
      !c.get_array(t.horizons, kTileHorizonAzimuths * kSamples) || !c.get_array(t.ambient_occlusion, kSamples)) {
    return make_error(ErrorCode::kFormat, "tile " + t.key.to_string() + ": body truncated");
  }
  if (c.left != 0) return make_error(ErrorCode::kFormat, "tile " + t.key.to_string() + ": trailing bytes");
  return t;
}

// ---- reader ----

Pyramid::~Pyramid() {
  if (fd_ >= 0) ::close(fd_);
}
Pyramid::Pyramid(Pyramid&& o) noexcept
    : fd_(std::exchange(o.fd_, -1)),
      path_(std::move(o.path_)),
      regions_(std::move(o.regions_)),
      index_(std::move(o.index_)),
      lookup_(std::move(o.lookup_)), level_base_(std::move(o.level_base_)) {}
Pyramid& Pyramid::operator=(Pyramid&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(o.fd_, -1);
    path_ = std::move(o.path_);
    regions_ = std::move(o.regions_);
    index_ = std::move(o.index_);
    lookup_ = std::move(o.lookup_);
    level_base_ = std::move(o.level_base_);
  }
  return *this;
}

namespace {

bool read_at(int fd, void* dst, std::size_t n, std::uint64_t offset) {
  auto* p = static_cast<std::uint8_t*>(dst);
  while (n > 0) {
    const ssize_t got = ::pread(fd, p, n, static_cast<off_t>(offset));
    if (got <= 0) return false;
    p += got;
    n -= static_cast<std::size_t>(got);
    offset += static_cast<std::uint64_t>(got);
  }
  return true;
}

// A region's grid from the header (version 1, and region 0) or a region table entry: the same field names.
template <typename Grid>
PyramidInfo grid_info(const Grid& g, std::uint32_t fingerprint) {
  PyramidInfo info;
  info.max_level = static_cast<int>(g.max_level);
  info.width = static_cast<int>(g.width);
  info.height = static_cast<int>(g.height);
  info.lat_north_deg = g.lat_north_deg;
  info.lat_south_deg = g.lat_south_deg;
  info.lon_west_deg = g.lon_west_deg;
  info.lon_east_deg = g.lon_east_deg;
  info.input_fingerprint = fingerprint;
  info.void_count = g.void_count;
  return info;
}

bool grid_plausible(std::uint32_t max_level, std::uint32_t width, std::uint32_t height) {
  return max_level <= 24 && width >= 2 && height >= 2 && (width - 1) / kTileCells < (1u << 25) &&
         (height - 1) / kTileCells < (1u << 25);
}

}  // namespace

Result<Pyramid> Pyramid::open(const std::string& path) {
  Pyramid pyr;
  pyr.path_ = path;
  pyr.fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (pyr.fd_ < 0) return make_error(ErrorCode::kIo, "pyramid " + path + ": cannot open");
  layout::FileHeader h{};
  if (!read_at(pyr.fd_, &h, sizeof h, 0)) return make_error(ErrorCode::kIo, "pyramid " + path + ": header truncated");
  if (std::memcmp(h.magic, layout::kFileMagic, sizeof h.magic) != 0) {
    return make_error(ErrorCode::kFormat, "pyramid " + path + ": not an SVS terrain pyramid (bad magic)");
  }
  if (h.version != 1 && h.version != kPyramidVersion) {
    return make_error(ErrorCode::kUnsupported, "pyramid " + path + ": format version " + std::to_string(h.version) +
                                                   " (this build reads 1 and " + std::to_string(kPyramidVersion) +
                                                   "); rerun svs prep");
  }
  if (crc32_of(&h, offsetof(layout::FileHeader, header_crc32)) != h.header_crc32) {
    return make_error(ErrorCode::kFormat, "pyramid " + path + ": header CRC32 mismatch");
  }
  const std::uint32_t region_count = h.version == 1 ? 1 : h.region_count;
  if (h.tile_samples != kTileSamples || h.horizon_azimuths != kTileHorizonAzimuths ||
      !grid_plausible(h.max_level, h.width, h.height) || h.tile_count == 0 || h.tile_count > (1u << 24) ||
      region_count == 0 || region_count > static_cast<std::uint32_t>(kMaxPyramidRegions)) {
    return make_error(ErrorCode::kFormat, "pyramid " + path + ": header values out of range");
  }
  std::vector<layout::IndexEntry> raw(h.tile_count);
  std::uint32_t index_crc = 0;
  const std::uint64_t index_end = h.index_offset + raw.size() * sizeof(layout::IndexEntry);
  if (!read_at(pyr.fd_, raw.data(), raw.size() * sizeof(layout::IndexEntry), h.index_offset) ||
      !read_at(pyr.fd_, &index_crc, sizeof index_crc, index_end)) {
    return make_error(ErrorCode::kIo, "pyramid " + path + ": index truncated");
  }
  if (crc32_of(raw.data(), raw.size() * sizeof(layout::IndexEntry)) != index_crc) {
    return make_error(ErrorCode::kFormat, "pyramid " + path + ": index CRC32 mismatch");
  }
  if (h.version == 1) {
    pyr.regions_.push_back(grid_info(h, h.input_fingerprint));
  } else {
    std::vector<layout::RegionEntry> table(region_count);
    const std::uint64_t table_offset = index_end + sizeof index_crc;
    if (!read_at(pyr.fd_, table.data(), table.size() * sizeof(layout::RegionEntry), table_offset)) {
      return make_error(ErrorCode::kIo, "pyramid " + path + ": region table truncated");
    }
    std::size_t name_total = 0;
    for (const layout::RegionEntry& r : table) name_total += r.name_bytes;
    if (name_total > (1u << 20)) return make_error(ErrorCode::kFormat, "pyramid " + path + ": region names too long");
    std::string names(name_total, '\0');
    std::uint32_t table_crc = 0;
    const std::uint64_t names_offset = table_offset + table.size() * sizeof(layout::RegionEntry);
    if (!read_at(pyr.fd_, names.data(), names.size(), names_offset) ||
        !read_at(pyr.fd_, &table_crc, sizeof table_crc, names_offset + names.size())) {
      return make_error(ErrorCode::kIo, "pyramid " + path + ": region table truncated");
    }
    if (crc32_of(names.data(), names.size(), crc32_of(table.data(), table.size() * sizeof(layout::RegionEntry))) !=
        table_crc) {
      return make_error(ErrorCode::kFormat, "pyramid " + path + ": region table CRC32 mismatch");
    }
    std::size_t name_at = 0;
    for (const layout::RegionEntry& r : table) {
      if (!grid_plausible(r.max_level, r.width, r.height)) {
        return make_error(ErrorCode::kFormat, "pyramid " + path + ": region " + std::to_string(pyr.regions_.size()) +
                                                  " grid out of range");
      }
      PyramidInfo info = grid_info(r, h.input_fingerprint);
      info.sources = names.substr(name_at, r.name_bytes);
      name_at += r.name_bytes;
      pyr.regions_.push_back(std::move(info));
    }
  }
  std::size_t slots = 0;
  for (const PyramidInfo& info : pyr.regions_) {
    std::vector<std::size_t>& base = pyr.level_base_.emplace_back(static_cast<std::size_t>(info.max_level) + 2, slots);
    for (int l = 0; l <= info.max_level; ++l) {
      base[static_cast<std::size_t>(l) + 1] = base[static_cast<std::size_t>(l)] +
                                              static_cast<std::size_t>(info.tiles_x(l)) *
                                                  static_cast<std::size_t>(info.tiles_y(l));
    }
    slots = base.back();
  }
  pyr.lookup_.assign(slots, -1);
  pyr.index_.reserve(raw.size());
  for (const layout::IndexEntry& e : raw) {
    TileIndexEntry t;
    t.key = {e.level, static_cast<int>(e.x), static_cast<int>(e.y), h.version == 1 ? 0 : static_cast<int>(e.region)};
    if (static_cast<std::size_t>(t.key.region) >= pyr.regions_.size()) {
      return make_error(ErrorCode::kFormat, "pyramid " + path + ": index names tile " + t.key.to_string() +
                                                " of a region the table does not have");
    }
    const PyramidInfo& info = pyr.regions_[static_cast<std::size_t>(t.key.region)];
    if (t.key.level > info.max_level || t.key.x >= info.tiles_x(t.key.level) || t.key.y >= info.tiles_y(t.key.level)) {
      return make_error(ErrorCode::kFormat, "pyramid " + path + ": index names tile " + t.key.to_string() +
                                                " outside the pyramid");
    }
    t.flags = e.flags;
    t.offset = e.offset;
    t.stored_bytes = e.stored_bytes;
    t.raw_bytes = e.raw_bytes;
    t.crc32 = e.crc32;
    t.geometric_error_m = e.geometric_error_m;
    t.min_height_m = e.min_height_m;
    t.max_height_m = e.max_height_m;
    const std::size_t slot =
        pyr.level_base_[static_cast<std::size_t>(t.key.region)][static_cast<std::size_t>(t.key.level)] +
        static_cast<std::size_t>(t.key.y) * static_cast<std::size_t>(info.tiles_x(t.key.level)) +
        static_cast<std::size_t>(t.key.x);
    pyr.lookup_[slot] = static_cast<int>(pyr.index_.size());
    pyr.index_.push_back(t);
  }
  return pyr;
}

const TileIndexEntry* Pyramid::find(const TileKey& key) const {
  if (key.region < 0 || static_cast<std::size_t>(key.region) >= regions_.size()) return nullptr;
  const PyramidInfo& info = regions_[static_cast<std::size_t>(key.region)];
  if (key.level < 0 || key.level > info.max_level || key.x < 0 || key.y < 0 || key.x >= info.tiles_x(key.level) ||
      key.y >= info.tiles_y(key.level)) {
    return nullptr;
  }
  const std::size_t slot = level_base_[static_cast<std::size_t>(key.region)][static_cast<std::size_t>(key.level)] +
                           static_cast<std::size_t>(key.y) * static_cast<std::size_t>(info.tiles_x(key.level)) +
                           static_cast<std::size_t>(key.x);
  const int i = lookup_[slot];
  return i < 0 ? nullptr : &index_[static_cast<std::size_t>(i)];
}

Result<TerrainTile> Pyramid::read_tile(const TileIndexEntry& entry) const {
  const std::string name = "pyramid " + path_ + ": tile " + entry.key.to_string();
  if (entry.stored_bytes == 0 || entry.stored_bytes > (64u << 20) || entry.raw_bytes > (64u << 20)) {
    return make_error(ErrorCode::kFormat, name + ": implausible size");
  }
  std::vector<std::uint8_t> stored(entry.stored_bytes);
  if (!read_at(fd_, stored.data(), stored.size(), entry.offset)) return make_error(ErrorCode::kIo, name + ": short read");
  const std::uint32_t crc = crc32_of(stored.data(), stored.size());
  if (crc != entry.crc32) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " (index 0x%08x, data 0x%08x)", entry.crc32, crc);
    return make_error(ErrorCode::kFormat, name + ": CRC32 mismatch, tile is corrupt" + buf);
  }
  std::vector<std::uint8_t> raw(entry.raw_bytes);
  uLongf raw_len = static_cast<uLongf>(raw.size());
  if (::uncompress(raw.data(), &raw_len, stored.data(), static_cast<uLong>(stored.size())) != Z_OK ||
      raw_len != raw.size()) {
    return make_error(ErrorCode::kFormat, name + ": inflate failed");
  }
  auto tile = decode_tile(raw.data(), raw.size());
  if (!tile) return make_error(tile.error().code, name + ": " + tile.error().message);
  tile->key.region = entry.key.region;  // the blob names level, x, y; the region is the index's
  if (!(tile->key == entry.key)) return make_error(ErrorCode::kFormat, name + ": blob holds " + tile->key.to_string());
  // A valid CRC only says the bytes are as written: heights that are not
  // terrain (NaN, +-1e30, beyond dem.h's plausible range) make the tile bad,
  // reported and counted like a corrupt one, never drawn as a hole or a wall.
  std::size_t implausible = 0;
  for (const float h : tile->heights_m) implausible += plausible_height_m(h) ? 0 : 1;  // NaN is not plausible
  if (implausible > 0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, ": %zu of %zu heights are not finite or outside %.0f..%.0f m, tile is bad", implausible,
                  tile->heights_m.size(), kMinPlausibleHeightM, kMaxPlausibleHeightM);
    return make_error(ErrorCode::kFormat, name + buf);
  }
  return tile;
}

}  // namespace svs::terrain
