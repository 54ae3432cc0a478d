// prep.cpp — the terrain preprocessor (see prep.h): mosaic -> horizon map ->
// tiles per level (heights, voids, normals, curvature, horizons/AO, geometric
// error) -> monotone errors -> deflate + CRC32 -> one file, renamed into place.
#include "svs/terrain/prep.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <system_error>
#include <thread>

#include <zlib.h>

#include "pyramid_layout.h"
#include "svs/terrain/dem_readers.h"
#include "svs/terrain/mosaic.h"
#include "svs/terrain/pyramid.h"

#include "svs/core/units.h"

namespace svs::terrain {
namespace {

constexpr double kEarthRadiusM = 6371008.8;
constexpr std::size_t kSamples = static_cast<std::size_t>(kTileSamples) * kTileSamples;


bool cancel_requested(const PrepOptions& options) { return options.cancelled && options.cancelled(); }

// Runs fn(i) for i in [0, n) on `threads` workers; reports progress from the
// calling thread. Returns false when options.cancelled stopped it (the items
// not yet started are left undone).
template <typename Fn>
bool parallel_for(std::size_t n, int threads, const char* stage, const PrepOptions& options, Fn&& fn) {
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> cancelled{false};
  const auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      if (cancelled.load() || cancel_requested(options)) {
        cancelled = true;
        break;
      }
      fn(i);
      done.fetch_add(1);
    }
  };
  std::vector<std::thread> pool;
  const int extra = std::max(0, threads - 1);
  for (int t = 0; t < extra; ++t) pool.emplace_back(worker);
  if (!options.progress) {
    worker();
  } else {
    // The caller's thread reports while the pool works (plus one worker of its own when alone).
    if (extra == 0) pool.emplace_back(worker);
    while (done.load() < n && !cancelled.load()) {
      options.progress(stage, done.load(), n);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  for (auto& t : pool) t.join();
  if (cancelled.load()) return false;
  if (options.progress) options.progress(stage, n, n);
  return true;
}

struct Mosaic {
  const DemGrid& dem;
  std::vector<double> metres_per_col;  // per row
  double metres_per_row;
  float h(int c, int r) const { return dem.at(c, r); }
};

// Horizon elevation angles for every mosaic sample, 8 azimuths, with earth
// curvature. Steps grow geometrically (x1.4) so 30 km costs ~17 lookups.
std::vector<std::uint8_t> horizon_map(const Mosaic& m, const PrepOptions& options, int threads) {
  static constexpr int kDc[kTileHorizonAzimuths] = {0, 1, 1, 1, 0, -1, -1, -1};
  static constexpr int kDr[kTileHorizonAzimuths] = {-1, -1, 0, 1, 1, 1, 0, -1};
  const int w = m.dem.width, hgt = m.dem.height;
  std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * static_cast<std::size_t>(hgt) * kTileHorizonAzimuths);
  std::vector<int> steps;
  for (double t = 1.0; t < 1e6; t = std::max(t + 1.0, std::floor(t * 1.4))) steps.push_back(static_cast<int>(t));
  const bool complete = parallel_for(static_cast<std::size_t>(hgt), threads, "horizons", options, [&](std::size_t row) {
    const int r = static_cast<int>(row);
    const double mx = m.metres_per_col[row], my = m.metres_per_row;
    for (int c = 0; c < w; ++c) {
      const double h0 = m.h(c, r);
      for (int a = 0; a < kTileHorizonAzimuths; ++a) {
        const double unit = std::hypot(kDc[a] * mx, kDr[a] * my);
        double best = 0.0;  // tangent of the elevation angle
        for (const int t : steps) {
          const double d = t * unit;
          if (d > options.horizon_max_distance_m) break;
          const int cc = c + t * kDc[a], rr = r + t * kDr[a];
          if (cc < 0 || rr < 0 || cc >= w || rr >= hgt) break;
          const double rise = m.h(cc, rr) - h0 - d * d / (2.0 * kEarthRadiusM);
          best = std::max(best, rise / d);
        }
        const double angle = std::atan(best);
        out[(row * static_cast<std::size_t>(w) + static_cast<std::size_t>(c)) * kTileHorizonAzimuths +
            static_cast<std::size_t>(a)] =
            static_cast<std::uint8_t>(std::lround(std::clamp(angle / (std::numbers::pi / 2.0), 0.0, 1.0) * 255.0));
      }
    }
  });
  if (!complete) out.clear();  // cancelled
  return out;
}

// Height of the tile's triangulated surface (SW-NE diagonals) at a mosaic
// sample inside cell (ca..cb, ra..rb).
double cell_surface(double h_nw, double h_ne, double h_sw, double h_se, double u, double v) {
  if (u + v >= 1.0) return h_se + (1.0 - u) * (h_sw - h_se) + (1.0 - v) * (h_ne - h_se);
  return h_nw + u * (h_ne - h_nw) + v * (h_sw - h_nw);
}

TerrainTile make_tile(const Mosaic& m, const PyramidInfo& info, const std::vector<std::uint8_t>& horizons,
                      const TileKey& key) {
  TerrainTile t;
  t.key = key;
  t.heights_m.resize(kSamples);
  t.void_flags.resize(kSamples);
  t.normals_en.resize(2 * kSamples);
  t.curvature_per_m.resize(kSamples);
  t.horizons.resize(kTileHorizonAzimuths * kSamples);
  t.ambient_occlusion.resize(kSamples);
  const int s = info.stride(key.level);
  const int w = m.dem.width, hgt = m.dem.height;
  const bool has_mask = m.dem.void_mask.size() == m.dem.heights_m.size();
  float lo = 1e30f, hi = -1e30f;
  for (int j = 0; j < kTileSamples; ++j) {
    const int r = info.sample_row(key, j);
    const int rn = std::max(0, r - s), rs = std::min(hgt - 1, r + s);
    for (int i = 0; i < kTileSamples; ++i) {
      const int c = info.sample_col(key, i);
      const std::size_t k = static_cast<std::size_t>(j) * kTileSamples + static_cast<std::size_t>(i);
      const std::size_t src = static_cast<std::size_t>(r) * static_cast<std::size_t>(w) + static_cast<std::size_t>(c);
      const float h = m.h(c, r);
      t.heights_m[k] = h;
      lo = std::min(lo, h);
      hi = std::max(hi, h);
      t.void_flags[k] = has_mask ? m.dem.void_mask[src] : 0;
      t.void_count += t.void_flags[k];
      // Normal and curvature at this level's spacing: the shading matches the geometry drawn.
      const int cw = std::max(0, c - s), ce = std::min(w - 1, c + s);
      const double mx = m.metres_per_col[static_cast<std::size_t>(r)], my = m.metres_per_row;
      const double dzdx = ce > cw ? (m.h(ce, r) - m.h(cw, r)) / ((ce - cw) * mx) : 0.0;
      const double dzdy = rs > rn ? (m.h(c, rn) - m.h(c, rs)) / ((rs - rn) * my) : 0.0;  // north positive
      const double len = std::sqrt(dzdx * dzdx + dzdy * dzdy + 1.0);
      t.normals_en[2 * k] = static_cast<std::int8_t>(std::lround(-dzdx / len * 127.0));
      t.normals_en[2 * k + 1] = static_cast<std::int8_t>(std::lround(-dzdy / len * 127.0));
      const double sx = s * mx, sy = s * my;
      const double lap = (m.h(ce, r) + m.h(cw, r) - 2.0 * h) / (sx * sx) + (m.h(c, rn) + m.h(c, rs) - 2.0 * h) / (sy * sy);
      t.curvature_per_m[k] = static_cast<float>(lap);
      double open = 0.0;
      for (int a = 0; a < kTileHorizonAzimuths; ++a) {
        const std::uint8_t q = horizons[src * kTileHorizonAzimuths + static_cast<std::size_t>(a)];
        t.horizons[k * kTileHorizonAzimuths + static_cast<std::size_t>(a)] = q;
        open += 1.0 - std::sin(q / 255.0 * std::numbers::pi / 2.0);
      }
      t.ambient_occlusion[k] = static_cast<std::uint8_t>(std::lround(open / kTileHorizonAzimuths * 255.0));
    }
  }
  t.min_height_m = lo;
  t.max_height_m = hi;
  // Geometric error: every mosaic sample under the tile against its surface.
  double err = 0.0;
  if (s > 1) {
    for (int j = 0; j < kTileCells; ++j) {
      const int ra = info.sample_row(key, j), rb = info.sample_row(key, j + 1);
      if (rb <= ra) continue;
      for (int i = 0; i < kTileCells; ++i) {
        const int ca = info.sample_col(key, i), cb = info.sample_col(key, i + 1);
        if (cb <= ca) continue;
        const double nw = m.h(ca, ra), ne = m.h(cb, ra), sw = m.h(ca, rb), se = m.h(cb, rb);
        for (int r = ra; r <= rb; ++r) {
          const double v = static_cast<double>(r - ra) / (rb - ra);
          for (int c = ca; c <= cb; ++c) {
            const double u = static_cast<double>(c - ca) / (cb - ca);
            err = std::max(err, std::abs(m.h(c, r) - cell_surface(nw, ne, sw, se, u, v)));
          }
        }
      }
    }
  }
  t.geometric_error_m = static_cast<float>(err);
  return t;
}

std::uint32_t file_fingerprint(const std::vector<std::string>& inputs, const PrepOptions& options,
                               std::size_t& input_bytes) {
  std::uint32_t fp = crc32_of(&kPyramidVersion, sizeof kPyramidVersion);
  const int consts[3] = {kTileSamples, kTileHorizonAzimuths, static_cast<int>(options.horizon_max_distance_m)};
  fp = crc32_of(consts, sizeof consts, fp);
  if (options.read.assume_latlon) {  // the same bytes read another way are another pyramid
    static constexpr char kAssumed[] = "assume_latlon";
    fp = crc32_of(kAssumed, sizeof kAssumed, fp);
  }
  input_bytes = 0;
  std::vector<char> buf(1 << 20);
  for (const std::string& p : inputs) {
    const std::string name = std::filesystem::path(p).filename().string();
    fp = crc32_of(name.data(), name.size(), fp);
    std::ifstream in(p, std::ios::binary);
    while (in) {
      in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
      const auto got = static_cast<std::size_t>(in.gcount());
      fp = crc32_of(buf.data(), got, fp);
      input_bytes += got;
    }
  }
  return fp;
}

int thread_count(const PrepOptions& options) {
  if (options.threads > 0) return options.threads;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

PrepSummary cancelled_in(const char* stage) {
  PrepSummary s;
  s.cancelled = true;
  s.stage = stage;
  return s;
}

// The summary of a run options.cancelled stopped while building: how far it
// got (what was counted so far, the time taken), nothing written.
PrepSummary stopped_building(const char* stage, const PrepSummary& so_far, std::chrono::steady_clock::time_point t0) {
  PrepSummary s = cancelled_in(stage);
  s.bad_tiles = so_far.bad_tiles;
  s.first_bad_tile = so_far.first_bad_tile;
  s.implausible_heights = so_far.implausible_heights;
  s.input_bytes = so_far.input_bytes;
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

// The tile-building stage's bytes for a mosaic of width x height samples: the
// mosaic (heights, void mask), the horizon map, every decoded tile and its
// compressed copy (at compressBound, what the buffer is allocated with), one
// encoded blob per worker. Matches build_region below.
std::size_t build_stage_bytes(int width, int height, int threads) {
  PyramidInfo info;
  info.width = width;
  info.height = height;
  const int cells = std::max(width, height) - 1;
  while ((kTileCells << info.max_level) < cells) ++info.max_level;
  std::size_t tiles = 0;
  for (int l = 0; l <= info.max_level; ++l) {
    tiles += static_cast<std::size_t>(info.tiles_x(l)) * static_cast<std::size_t>(info.tiles_y(l));
  }
  const std::size_t samples = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const std::size_t raw = layout::kTileHeaderBytes + kSamples * (4 + 1 + 2 + 4 + kTileHorizonAzimuths + 1);
  const std::size_t decoded = sizeof(TerrainTile) + kSamples * (4 + 1 + 2 + 4 + kTileHorizonAzimuths + 1);
  return samples * (sizeof(float) + 1 + kTileHorizonAzimuths) + static_cast<std::size_t>(height) * sizeof(double) +
         tiles * (decoded + compressBound(static_cast<uLong>(raw))) +
         static_cast<std::size_t>(std::max(1, threads)) * raw;
}

// One region's tiles, built in memory and appended to the open file.
struct RegionResult {
  PyramidInfo info;
  std::vector<layout::IndexEntry> index;
  double max_geometric_error_m = 0.0;
  // Set when options.cancelled stopped it: the stage it was in; nothing of the
  // region was added (the writer's destructor removes the temporary file).
  std::optional<const char*> cancelled_stage;
};

// Writes header, tile blobs region by region, index, region table; renames into place.
class PyramidWriter {
 public:
  explicit PyramidWriter(std::string output)
      : output_(std::move(output)), tmp_(output_ + ".tmp-" + std::to_string(::getpid())) {}
  ~PyramidWriter() {
    if (f_) {
      std::fclose(f_);
      std::error_code ec;
      std::filesystem::remove(tmp_, ec);
    }
  }
  PyramidWriter(const PyramidWriter&) = delete;
  PyramidWriter& operator=(const PyramidWriter&) = delete;

  Status open() {
    f_ = std::fopen(tmp_.c_str(), "wb");
    if (!f_) return make_error(ErrorCode::kIo, "prep: cannot write " + tmp_);
    const layout::FileHeader placeholder{};
    if (std::fwrite(&placeholder, sizeof placeholder, 1, f_) != 1) return write_failed();
    offset_ = sizeof placeholder;
    return {};
  }

  // sources: what the region table names it by (its input files).
  Result<RegionResult> append_region(const DemGrid& dem, const std::string& sources, const PrepOptions& options,
                                     int threads);

  // True once renamed into place; false when options.cancelled asked to stop
  // before the rename (the temporary removed).
  Result<bool> finish(std::uint32_t fingerprint, const PrepOptions& options);

  std::size_t tiles() const { return index_.size(); }
  const std::vector<PyramidInfo>& regions() const { return regions_; }

 private:
  Error write_failed() const { return make_error(ErrorCode::kIo, "prep: write to " + tmp_ + " failed (disk full?)"); }

  std::string output_, tmp_;
  std::FILE* f_ = nullptr;
  std::uint64_t offset_ = 0;
  std::vector<layout::IndexEntry> index_;
  std::vector<PyramidInfo> regions_;
};

Result<RegionResult> PyramidWriter::append_region(const DemGrid& dem, const std::string& sources,
                                                  const PrepOptions& options, int threads) {
  if (dem.width < 2 || dem.height < 2 ||
      dem.heights_m.size() != static_cast<std::size_t>(dem.width) * static_cast<std::size_t>(dem.height)) {
    return make_error(ErrorCode::kRange, "prep: DEM " + dem.source + " is empty or inconsistent");
  }
  if (regions_.size() >= static_cast<std::size_t>(kMaxPyramidRegions)) {
    return make_error(ErrorCode::kRange, "prep: more than " + std::to_string(kMaxPyramidRegions) +
                                             " separate regions; prep them into several pyramids");
  }
  const int region = static_cast<int>(regions_.size());
  RegionResult result;
  PyramidInfo& info = result.info;
  info.width = dem.width;
  info.height = dem.height;
  info.lat_north_deg = dem.lat_north_deg;
  info.lat_south_deg = dem.lat_south_deg;
  info.lon_west_deg = dem.lon_west_deg;
  info.lon_east_deg = dem.lon_east_deg;
  info.void_count = static_cast<std::uint32_t>(dem.void_count);
  info.sources = sources;
  const int cells = std::max(dem.width, dem.height) - 1;
  while ((kTileCells << info.max_level) < cells) ++info.max_level;

  Mosaic m{dem, {}, 0.0};
  const double mid_lat_deg = 0.5 * (dem.lat_north_deg + dem.lat_south_deg);
  m.metres_per_row = std::abs(dem.lat_step_deg()) * units::metres_per_deg_lat(mid_lat_deg);
  m.metres_per_col.resize(static_cast<std::size_t>(dem.height));
  for (int r = 0; r < dem.height; ++r) {
    m.metres_per_col[static_cast<std::size_t>(r)] =
        std::abs(dem.lon_step_deg()) * units::metres_per_deg_lon(dem.row_lat_deg(r));
  }
  const std::vector<std::uint8_t> horizons = horizon_map(m, options, threads);
  const auto cancelled = [&](const char* stage) {
    result.cancelled_stage = stage;
    return std::move(result);
  };
  if (horizons.empty()) return cancelled("horizons");

  std::vector<TileKey> keys;
  for (int l = 0; l <= info.max_level; ++l) {
    for (int y = 0; y < info.tiles_y(l); ++y) {
      for (int x = 0; x < info.tiles_x(l); ++x) keys.push_back({l, x, y, region});
    }
  }
  std::vector<TerrainTile> tiles(keys.size());
  if (!parallel_for(keys.size(), threads, "tiles", options,
                    [&](std::size_t i) { tiles[i] = make_tile(m, info, horizons, keys[i]); })) {
    return cancelled("tiles");
  }

  // Monotone errors, finest level first: a parent never claims less error than a child.
  std::vector<std::size_t> level_base(static_cast<std::size_t>(info.max_level) + 2, 0);
  for (int l = 0; l <= info.max_level; ++l) {
    level_base[static_cast<std::size_t>(l) + 1] = level_base[static_cast<std::size_t>(l)] +
        static_cast<std::size_t>(info.tiles_x(l)) * static_cast<std::size_t>(info.tiles_y(l));
  }
  const auto slot = [&](const TileKey& k) {
    return level_base[static_cast<std::size_t>(k.level)] +
           static_cast<std::size_t>(k.y) * static_cast<std::size_t>(info.tiles_x(k.level)) + static_cast<std::size_t>(k.x);
  };
  for (int l = info.max_level; l > 0; --l) {
    for (std::size_t i = level_base[static_cast<std::size_t>(l)]; i < level_base[static_cast<std::size_t>(l) + 1]; ++i) {
      TerrainTile& parent = tiles[slot({l - 1, tiles[i].key.x / 2, tiles[i].key.y / 2})];
      parent.geometric_error_m = std::max(parent.geometric_error_m, tiles[i].geometric_error_m);
    }
  }

  std::vector<std::vector<std::uint8_t>> stored(tiles.size());
  std::vector<std::uint32_t> raw_sizes(tiles.size());
  std::atomic<bool> compressed_all{true};
  const bool compressed = parallel_for(tiles.size(), threads, "compress", options, [&](std::size_t i) {
    const std::vector<std::uint8_t> raw = encode_tile(tiles[i]);
    raw_sizes[i] = static_cast<std::uint32_t>(raw.size());
    uLongf len = compressBound(static_cast<uLong>(raw.size()));
    stored[i].resize(len);
    if (::compress2(stored[i].data(), &len, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK) {
      compressed_all = false;
    }
    stored[i].resize(len);
  });
  if (!compressed) return cancelled("compress");
  if (!compressed_all) return make_error(ErrorCode::kIo, "prep: deflate failed for " + dem.source);

  result.index.resize(tiles.size());
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    if (i % 64 == 0 && cancel_requested(options)) return cancelled("write");
    if (std::fwrite(stored[i].data(), 1, stored[i].size(), f_) != stored[i].size()) return write_failed();
    layout::IndexEntry& e = result.index[i];
    e.level = static_cast<std::uint8_t>(tiles[i].key.level);
    e.flags = tiles[i].void_count > 0 ? 1 : 0;
    e.region = static_cast<std::uint16_t>(region);
    e.x = static_cast<std::uint32_t>(tiles[i].key.x);
    e.y = static_cast<std::uint32_t>(tiles[i].key.y);
    e.stored_bytes = static_cast<std::uint32_t>(stored[i].size());
    e.offset = offset_;
    e.raw_bytes = raw_sizes[i];
    e.crc32 = crc32_of(stored[i].data(), stored[i].size());
    e.geometric_error_m = tiles[i].geometric_error_m;
    e.min_height_m = tiles[i].min_height_m;
    e.max_height_m = tiles[i].max_height_m;
    offset_ += stored[i].size();
  }
  index_.insert(index_.end(), result.index.begin(), result.index.end());
  regions_.push_back(info);
  result.max_geometric_error_m = tiles.front().geometric_error_m;
  return result;
}

Result<bool> PyramidWriter::finish(std::uint32_t fingerprint, const PrepOptions& options) {
  if (regions_.empty()) return make_error(ErrorCode::kRange, "prep: no region to write");
  const std::uint32_t index_crc = crc32_of(index_.data(), index_.size() * sizeof(layout::IndexEntry));
  std::vector<layout::RegionEntry> table(regions_.size());
  std::string names;
  for (std::size_t i = 0; i < regions_.size(); ++i) {
    const PyramidInfo& r = regions_[i];
    layout::RegionEntry& e = table[i];
    e = layout::RegionEntry{};
    e.max_level = static_cast<std::uint32_t>(r.max_level);
    e.width = static_cast<std::uint32_t>(r.width);
    e.height = static_cast<std::uint32_t>(r.height);
    e.void_count = r.void_count;
    e.lat_north_deg = r.lat_north_deg;
    e.lat_south_deg = r.lat_south_deg;
    e.lon_west_deg = r.lon_west_deg;
    e.lon_east_deg = r.lon_east_deg;
    e.tile_count = static_cast<std::uint32_t>(std::count_if(
        index_.begin(), index_.end(), [&](const layout::IndexEntry& x) { return x.region == i; }));
    e.name_bytes = static_cast<std::uint32_t>(r.sources.size());
    names += r.sources;
  }
  const std::uint32_t table_crc =
      crc32_of(names.data(), names.size(), crc32_of(table.data(), table.size() * sizeof(layout::RegionEntry)));
  bool ok = std::fwrite(index_.data(), sizeof(layout::IndexEntry), index_.size(), f_) == index_.size() &&
            std::fwrite(&index_crc, sizeof index_crc, 1, f_) == 1 &&
            std::fwrite(table.data(), sizeof(layout::RegionEntry), table.size(), f_) == table.size() &&
            std::fwrite(names.data(), 1, names.size(), f_) == names.size() &&
            std::fwrite(&table_crc, sizeof table_crc, 1, f_) == 1;
  const PyramidInfo& first = regions_.front();
  layout::FileHeader header{};
  std::memcpy(header.magic, layout::kFileMagic, sizeof header.magic);
  header.version = kPyramidVersion;
  header.header_bytes = sizeof header;
  header.tile_samples = kTileSamples;
  header.horizon_azimuths = kTileHorizonAzimuths;
  header.max_level = static_cast<std::uint32_t>(first.max_level);
  header.width = static_cast<std::uint32_t>(first.width);
  header.height = static_cast<std::uint32_t>(first.height);
  header.tile_count = static_cast<std::uint32_t>(index_.size());
  header.lat_north_deg = first.lat_north_deg;
  header.lat_south_deg = first.lat_south_deg;
  header.lon_west_deg = first.lon_west_deg;
  header.lon_east_deg = first.lon_east_deg;
  header.index_offset = offset_;
  header.input_fingerprint = fingerprint;
  header.void_count = first.void_count;
  header.region_count = static_cast<std::uint32_t>(regions_.size());
  header.header_crc32 = crc32_of(&header, offsetof(layout::FileHeader, header_crc32));
  ok = ok && std::fseek(f_, 0, SEEK_SET) == 0 && std::fwrite(&header, sizeof header, 1, f_) == 1;
  ok = (std::fclose(f_) == 0) && ok;
  f_ = nullptr;
  std::error_code ec;
  if (ok && cancel_requested(options)) {
    std::filesystem::remove(tmp_, ec);
    return false;
  }
  if (!ok) {
    std::filesystem::remove(tmp_, ec);
    return write_failed();
  }
  std::filesystem::rename(tmp_, output_, ec);
  if (ec) {
    std::filesystem::remove(tmp_, ec);
    return make_error(ErrorCode::kIo, "prep: cannot move the pyramid to " + output_ + ": " + ec.message());
  }
  return true;
}

// Where one input lies, and its lattice: enough to group inputs without holding them.
struct InputExtent {
  std::string path;
  int width = 0, height = 0;
  double lat_north_deg = 0.0, lat_south_deg = 0.0, lon_west_deg = 0.0, lon_east_deg = 0.0;
  double lat_step_deg = 0.0, lon_step_deg = 0.0;
};

// Inputs whose boxes overlap or touch (within half a sample step) are one
// region, transitively (union-find); anything farther apart is another region.
std::vector<std::vector<std::size_t>> group_regions(const std::vector<InputExtent>& in) {
  std::vector<std::size_t> parent(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) parent[i] = i;
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < in.size(); ++i) {
    for (std::size_t j = i + 1; j < in.size(); ++j) {
      const double tol_lat = 0.5 * std::max(in[i].lat_step_deg, in[j].lat_step_deg);
      const double tol_lon = 0.5 * std::max(in[i].lon_step_deg, in[j].lon_step_deg);
      const bool touch = in[i].lon_west_deg <= in[j].lon_east_deg + tol_lon &&
                         in[j].lon_west_deg <= in[i].lon_east_deg + tol_lon &&
                         in[i].lat_south_deg <= in[j].lat_north_deg + tol_lat &&
                         in[j].lat_south_deg <= in[i].lat_north_deg + tol_lat;
      if (touch) parent[root(i)] = root(j);
    }
  }
  std::vector<std::vector<std::size_t>> groups;
  std::vector<int> group_of(in.size(), -1);
  for (std::size_t i = 0; i < in.size(); ++i) {
    const std::size_t r = root(i);
    if (group_of[r] < 0) {
      group_of[r] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[static_cast<std::size_t>(group_of[r])].push_back(i);
  }
  return groups;
}

// A region's estimated peak bytes: the larger of mosaicking (every input grid
// of the region held, plus the mosaic's sums, counts, output and void-fill
// scratch: 20 bytes a sample) and building its tiles (build_stage_bytes).
struct RegionPlan {
  std::vector<std::size_t> inputs;
  int width = 0, height = 0;  // of the region's mosaic
  std::size_t peak_bytes = 0;
  std::string names;
};

RegionPlan plan_region(const std::vector<InputExtent>& extents, const std::vector<std::size_t>& members, int threads) {
  RegionPlan plan;
  plan.inputs = members;
  const InputExtent& first = extents[members.front()];
  double north = first.lat_north_deg, south = first.lat_south_deg, west = first.lon_west_deg, east = first.lon_east_deg;
  std::size_t input_bytes = 0;
  for (const std::size_t i : members) {
    const InputExtent& e = extents[i];
    north = std::max(north, e.lat_north_deg);
    south = std::min(south, e.lat_south_deg);
    west = std::min(west, e.lon_west_deg);
    east = std::max(east, e.lon_east_deg);
    input_bytes += static_cast<std::size_t>(e.width) * static_cast<std::size_t>(e.height) * (sizeof(float) + 1);
    plan.names += (plan.names.empty() ? "" : "+") + std::filesystem::path(e.path).filename().string();
  }
  plan.width = static_cast<int>(std::lround((east - west) / first.lon_step_deg)) + 1;
  plan.height = static_cast<int>(std::lround((north - south) / first.lat_step_deg)) + 1;
  const std::size_t samples = static_cast<std::size_t>(plan.width) * static_cast<std::size_t>(plan.height);
  const std::size_t mosaic = members.size() > 1 ? input_bytes + samples * 20 : input_bytes;
  plan.peak_bytes = std::max(mosaic, build_stage_bytes(plan.width, plan.height, threads));
  return plan;
}

// Appends one region and adds it to the summary. The value: the stage
// options.cancelled stopped it in, or none when the region was appended.
Result<std::optional<const char*>> add_region(PyramidWriter& writer, const DemGrid& dem, const std::string& sources,
                                              const PrepOptions& options, int threads, PrepSummary& summary) {
  auto r = writer.append_region(dem, sources, options, threads);
  if (!r) return r.error();
  summary.implausible_heights += dem.implausible_count;
  if (r->cancelled_stage) return r->cancelled_stage;
  summary.levels = std::max(summary.levels, r->info.max_level + 1);
  summary.void_count += dem.void_count;
  summary.max_geometric_error_m = std::max(summary.max_geometric_error_m, r->max_geometric_error_m);
  summary.region_sources.push_back(r->info.sources);
  return std::optional<const char*>{};
}

// Index, region table, header, rename; then the file's totals into the summary.
// False: options.cancelled stopped it before the rename (nothing written).
Result<bool> finish_pyramid(PyramidWriter& writer, std::uint32_t fingerprint, const std::string& output,
                            const PrepOptions& options, std::chrono::steady_clock::time_point t0,
                            PrepSummary& summary) {
  auto renamed = writer.finish(fingerprint, options);
  if (!renamed || !*renamed) return renamed;
  summary.tiles = writer.tiles();
  std::error_code ec;
  summary.bytes = static_cast<std::size_t>(std::filesystem::file_size(output, ec));
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

std::string gib(std::size_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f GiB", static_cast<double>(bytes) / (1024.0 * 1024.0 * 1024.0));
  return buf;
}

}  // namespace

PyramidCheck verify_pyramid_tiles(const Pyramid& pyramid) {
  PyramidCheck check;
  for (const TileIndexEntry& e : pyramid.index()) {
    ++check.tiles;
    if (auto tile = pyramid.read_tile(e); !tile) {
      if (check.bad_tiles++ == 0) check.first_error = tile.error().message;
    }
  }
  return check;
}

std::size_t default_prep_memory_cap_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return std::size_t{8} << 30;
  return static_cast<std::size_t>(pages) / 4 * 3 * static_cast<std::size_t>(page);
}

Result<PrepSummary> build_pyramid(const DemGrid& dem, const std::string& output, std::uint32_t fingerprint,
                                  const PrepOptions& options) {
  return build_pyramid(std::vector<const DemGrid*>{&dem}, output, fingerprint, options);
}

Result<PrepSummary> build_pyramid(const std::vector<const DemGrid*>& regions, const std::string& output,
                                  std::uint32_t fingerprint, const PrepOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const int threads = thread_count(options);
  PrepSummary summary;
  for (const DemGrid* dem : regions) {
    summary.estimated_peak_bytes =
        std::max(summary.estimated_peak_bytes, build_stage_bytes(dem->width, dem->height, threads));
  }
  if (summary.estimated_peak_bytes > options.memory_cap_bytes) {
    return make_error(ErrorCode::kRange, "prep: building needs an estimated " + gib(summary.estimated_peak_bytes) +
                                             ", over the memory cap of " + gib(options.memory_cap_bytes));
  }
  PyramidWriter writer(output);
  if (auto s = writer.open(); !s) return s.error();
  for (const DemGrid* dem : regions) {
    auto added = add_region(writer, *dem, dem->source, options, threads, summary);
    if (!added) return added.error();
    if (*added) return stopped_building(**added, summary, t0);
  }
  auto renamed = finish_pyramid(writer, fingerprint, output, options, t0, summary);
  if (!renamed) return renamed.error();
  if (!*renamed) return stopped_building("write", summary, t0);
  return summary;
}

Result<PrepSummary> prep_terrain(const std::vector<std::string>& inputs, const std::string& output,
                                 const PrepOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (inputs.empty()) return make_error(ErrorCode::kRange, "prep: no input DEM files");
  for (const std::string& p : inputs) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) return make_error(ErrorCode::kIo, "prep: input " + p + " not found");
  }
  std::size_t input_bytes = 0;
  const std::uint32_t fp = file_fingerprint(inputs, options, input_bytes);
  std::size_t bad_tiles = 0;
  std::string first_bad_tile;
  if (!options.force) {
    auto existing = Pyramid::open(output);
    // Up to date only when every tile still reads back: a damaged file is rebuilt.
    const PyramidCheck check =
        existing && existing->info().input_fingerprint == fp ? verify_pyramid_tiles(*existing) : PyramidCheck{};
    bad_tiles = check.bad_tiles;
    first_bad_tile = check.first_error;
    if (existing && existing->info().input_fingerprint == fp && check.bad_tiles == 0) {
      PrepSummary s;
      s.up_to_date = true;
      s.tiles = existing->index().size();
      for (const PyramidInfo& r : existing->regions()) {
        s.levels = std::max(s.levels, r.max_level + 1);
        s.void_count += r.void_count;
        s.region_sources.push_back(r.sources);
      }
      std::error_code ec;
      s.bytes = static_cast<std::size_t>(std::filesystem::file_size(output, ec));
      s.input_bytes = input_bytes;
      s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return s;
    }
  }
  // A stop while reading: how far it got (nothing written yet).
  const auto stopped_reading = [&] {
    PrepSummary s = cancelled_in("read");
    s.input_bytes = input_bytes;
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s;
  };
  const int threads = thread_count(options);
  // Pass 1: each input's extent (one grid in memory at a time; a single input is kept).
  std::vector<InputExtent> extents;
  std::optional<DemGrid> only;
  for (const std::string& p : inputs) {
    if (cancel_requested(options)) return stopped_reading();
    auto g = read_dem(p, options.read);
    if (!g) return g.error();
    extents.push_back({p, g->width, g->height, g->lat_north_deg, g->lat_south_deg, g->lon_west_deg, g->lon_east_deg,
                       std::abs(g->lat_step_deg()), std::abs(g->lon_step_deg())});
    if (inputs.size() == 1) only = std::move(*g);
  }
  if (cancel_requested(options)) return stopped_reading();
  std::vector<RegionPlan> plans;
  PrepSummary summary;
  summary.bad_tiles = bad_tiles;
  summary.first_bad_tile = first_bad_tile;
  summary.input_bytes = input_bytes;
  for (const auto& members : group_regions(extents)) {
    plans.push_back(plan_region(extents, members, threads));
    summary.estimated_peak_bytes = std::max(summary.estimated_peak_bytes, plans.back().peak_bytes);
  }
  for (const RegionPlan& plan : plans) {
    if (plan.peak_bytes > options.memory_cap_bytes) {
      return make_error(ErrorCode::kRange,
                        "prep: region " + plan.names + " (" + std::to_string(plan.width) + "x" +
                            std::to_string(plan.height) + " samples) would need an estimated " + gib(plan.peak_bytes) +
                            " at peak, over the memory cap of " + gib(options.memory_cap_bytes) +
                            " (--memory-cap-mb); prep fewer adjacent tiles at a time");
    }
  }
  // Pass 2: region by region, mosaic, tiles, append; only one region in memory.
  PyramidWriter writer(output);
  if (auto s = writer.open(); !s) return s.error();
  for (const RegionPlan& plan : plans) {
    if (!only && cancel_requested(options)) return stopped_reading();
    Result<DemGrid> dem = only ? Result<DemGrid>(std::move(*only)) : [&] {
      std::vector<std::string> paths;
      for (const std::size_t i : plan.inputs) paths.push_back(extents[i].path);
      return read_dem_mosaic(paths, options.read);
    }();
    if (!dem) return dem.error();
    auto added = add_region(writer, *dem, plan.names, options, threads, summary);
    if (!added) return added.error();
    if (*added) return stopped_building(**added, summary, t0);
  }
  auto renamed = finish_pyramid(writer, fp, output, options, t0, summary);
  if (!renamed) return renamed.error();
  if (!*renamed) return stopped_building("write", summary, t0);
  return summary;
}

}  // namespace svs::terrain
