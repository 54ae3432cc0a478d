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
#include <system_error>
#include <thread>

#include <zlib.h>

#include "pyramid_layout.h"
#include "svs/terrain/mosaic.h"
#include "svs/terrain/pyramid.h"

namespace svs::terrain {
namespace {

constexpr double kEarthRadiusM = 6371008.8;
constexpr std::size_t kSamples = static_cast<std::size_t>(kTileSamples) * kTileSamples;

double metres_per_deg_lat(double lat_rad) {
  return 111132.954 - 559.822 * std::cos(2.0 * lat_rad) + 1.175 * std::cos(4.0 * lat_rad);
}
double metres_per_deg_lon(double lat_rad) {
  return std::max(1.0, 111412.84 * std::cos(lat_rad) - 93.5 * std::cos(3.0 * lat_rad));
}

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

Result<PrepSummary> build_pyramid(const DemGrid& dem, const std::string& output, std::uint32_t fingerprint,
                                  const PrepOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (dem.width < 2 || dem.height < 2 ||
      dem.heights_m.size() != static_cast<std::size_t>(dem.width) * static_cast<std::size_t>(dem.height)) {
    return make_error(ErrorCode::kRange, "prep: DEM " + dem.source + " is empty or inconsistent");
  }
  const int threads = thread_count(options);
  PyramidInfo info;
  info.width = dem.width;
  info.height = dem.height;
  info.lat_north_deg = dem.lat_north_deg;
  info.lat_south_deg = dem.lat_south_deg;
  info.lon_west_deg = dem.lon_west_deg;
  info.lon_east_deg = dem.lon_east_deg;
  info.input_fingerprint = fingerprint;
  info.void_count = static_cast<std::uint32_t>(dem.void_count);
  const int cells = std::max(dem.width, dem.height) - 1;
  while ((kTileCells << info.max_level) < cells) ++info.max_level;

  Mosaic m{dem, {}, 0.0};
  const double mid_lat = 0.5 * (dem.lat_north_deg + dem.lat_south_deg) * std::numbers::pi / 180.0;
  m.metres_per_row = std::abs(dem.lat_step_deg()) * metres_per_deg_lat(mid_lat);
  m.metres_per_col.resize(static_cast<std::size_t>(dem.height));
  for (int r = 0; r < dem.height; ++r) {
    m.metres_per_col[static_cast<std::size_t>(r)] =
        std::abs(dem.lon_step_deg()) * metres_per_deg_lon(dem.row_lat_deg(r) * std::numbers::pi / 180.0);
  }
  const std::vector<std::uint8_t> horizons = horizon_map(m, options, threads);
  if (horizons.empty()) return cancelled_in("horizons");

  std::vector<TileKey> keys;
  for (int l = 0; l <= info.max_level; ++l) {
    for (int y = 0; y < info.tiles_y(l); ++y) {
      for (int x = 0; x < info.tiles_x(l); ++x) keys.push_back({l, x, y});
    }
  }
  std::vector<TerrainTile> tiles(keys.size());
  if (!parallel_for(keys.size(), threads, "tiles", options,
                    [&](std::size_t i) { tiles[i] = make_tile(m, info, horizons, keys[i]); })) {
    return cancelled_in("tiles");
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
  const bool compressed = parallel_for(tiles.size(), threads, "compress", options, [&](std::size_t i) {
    const std::vector<std::uint8_t> raw = encode_tile(tiles[i]);
    raw_sizes[i] = static_cast<std::uint32_t>(raw.size());
    uLongf len = compressBound(static_cast<uLong>(raw.size()));
    stored[i].resize(len);
    ::compress2(stored[i].data(), &len, raw.data(), static_cast<uLong>(raw.size()), 6);
    stored[i].resize(len);
  });
  if (!compressed) return cancelled_in("compress");

  // ---- write: temp file, then rename ----
  const std::string tmp = output + ".tmp-" + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) return make_error(ErrorCode::kIo, "prep: cannot write " + tmp);
  layout::FileHeader header{};
  bool ok = std::fwrite(&header, sizeof header, 1, f) == 1;
  std::vector<layout::IndexEntry> index(tiles.size());
  std::uint64_t offset = sizeof header;
  bool cancelled = false;
  for (std::size_t i = 0; i < tiles.size() && ok; ++i) {
    if (i % 64 == 0 && cancel_requested(options)) {
      cancelled = true;
      break;
    }
    ok = std::fwrite(stored[i].data(), 1, stored[i].size(), f) == stored[i].size();
    layout::IndexEntry& e = index[i];
    e.level = static_cast<std::uint8_t>(tiles[i].key.level);
    e.flags = tiles[i].void_count > 0 ? 1 : 0;
    e.x = static_cast<std::uint32_t>(tiles[i].key.x);
    e.y = static_cast<std::uint32_t>(tiles[i].key.y);
    e.stored_bytes = static_cast<std::uint32_t>(stored[i].size());
    e.offset = offset;
    e.raw_bytes = raw_sizes[i];
    e.crc32 = crc32_of(stored[i].data(), stored[i].size());
    e.geometric_error_m = tiles[i].geometric_error_m;
    e.min_height_m = tiles[i].min_height_m;
    e.max_height_m = tiles[i].max_height_m;
    offset += stored[i].size();
  }
  const std::uint32_t index_crc = crc32_of(index.data(), index.size() * sizeof(layout::IndexEntry));
  ok = ok && std::fwrite(index.data(), sizeof(layout::IndexEntry), index.size(), f) == index.size() &&
       std::fwrite(&index_crc, sizeof index_crc, 1, f) == 1;
  std::memcpy(header.magic, layout::kFileMagic, sizeof header.magic);
  header.version = kPyramidVersion;
  header.header_bytes = sizeof header;
  header.tile_samples = kTileSamples;
  header.horizon_azimuths = kTileHorizonAzimuths;
  header.max_level = static_cast<std::uint32_t>(info.max_level);
  header.width = static_cast<std::uint32_t>(info.width);
  header.height = static_cast<std::uint32_t>(info.height);
  header.tile_count = static_cast<std::uint32_t>(tiles.size());
  header.lat_north_deg = info.lat_north_deg;
  header.lat_south_deg = info.lat_south_deg;
  header.lon_west_deg = info.lon_west_deg;
  header.lon_east_deg = info.lon_east_deg;
  header.index_offset = offset;
  header.input_fingerprint = fingerprint;
  header.void_count = info.void_count;
  header.header_crc32 = crc32_of(&header, offsetof(layout::FileHeader, header_crc32));
  ok = ok && std::fseek(f, 0, SEEK_SET) == 0 && std::fwrite(&header, sizeof header, 1, f) == 1;
  ok = (std::fclose(f) == 0) && ok;
  std::error_code ec;
  if (cancelled || (ok && cancel_requested(options))) {
    std::filesystem::remove(tmp, ec);
    return cancelled_in("write");
  }
  if (!ok) {
    std::filesystem::remove(tmp, ec);
    return make_error(ErrorCode::kIo, "prep: write to " + tmp + " failed (disk full?)");
  }
  std::filesystem::rename(tmp, output, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return make_error(ErrorCode::kIo, "prep: cannot move the pyramid to " + output);
  }
  PrepSummary summary;
  summary.tiles = tiles.size();
  summary.levels = info.max_level + 1;
  summary.bytes = static_cast<std::size_t>(std::filesystem::file_size(output, ec));
  summary.void_count = dem.void_count;
  summary.max_geometric_error_m = tiles.front().geometric_error_m;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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
      s.levels = existing->info().max_level + 1;
      std::error_code ec;
      s.bytes = static_cast<std::size_t>(std::filesystem::file_size(output, ec));
      s.input_bytes = input_bytes;
      s.void_count = existing->info().void_count;
      s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return s;
    }
  }
  const auto stopped_reading = [&] {
    PrepSummary s = cancelled_in("read");
    s.input_bytes = input_bytes;
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s;
  };
  if (cancel_requested(options)) return stopped_reading();
  auto dem = read_dem_mosaic(inputs, options.read);
  if (!dem) return dem.error();
  if (cancel_requested(options)) return stopped_reading();
  auto summary = build_pyramid(*dem, output, fp, options);
  if (!summary) return summary;
  summary->bad_tiles = bad_tiles;
  summary->first_bad_tile = first_bad_tile;
  summary->implausible_heights = dem->implausible_count;
  summary->input_bytes = input_bytes;
  summary->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace svs::terrain
