// svs prep of DEMs that do not touch (issue 15): the SRTM tile of Kauai and the
// GeoTIFF of Fuji, 8,000 km apart, become two regions of one pyramid, built
// one after the other within a memory estimate (never a mosaic spanning both),
// and the LOD finds resident tiles of each region around a pose over it.
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "lod_fixture.h"
#include "svs/terrain/tile_pager.h"

namespace svs::terrain {
namespace {

constexpr const char* kKauai = "dem/N22W160.hgt";
constexpr const char* kFuji = "dem/mt_fuji_90m.tif";

std::size_t peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;  // Linux: kilobytes
}

struct TwoRegions {
  test::TempDir dir;
  std::string path;
  PrepSummary summary;
  std::size_t peak_rss_bytes = 0;
};

std::unique_ptr<TwoRegions> prep_two_regions() {
  auto out = std::make_unique<TwoRegions>();
  out->path = out->dir.file("kauai_fuji.svsp");
  PrepOptions options;
  options.threads = 2;
  auto summary = prep_terrain({test::shared_file(kKauai), test::shared_file(kFuji)}, out->path, options);
  EXPECT_TRUE(summary.ok()) << (summary ? "" : summary.error().message);
  if (!summary) return nullptr;
  out->summary = *summary;
  out->peak_rss_bytes = peak_rss_bytes();
  return out;
}

TEST(PrepRegions, FarApartDemsBecomeRegionsWithinTheMemoryEstimate) {
  SVS_REQUIRE_SHARED_FILE(kKauai);
  SVS_REQUIRE_SHARED_FILE(kFuji);
  const auto built = prep_two_regions();
  ASSERT_TRUE(built);
  const PrepSummary& s = built->summary;
  ASSERT_EQ(s.region_sources.size(), 2u);
  EXPECT_EQ(s.region_sources[0], "N22W160.hgt");
  EXPECT_EQ(s.region_sources[1], "mt_fuji_90m.tif");
  // One mosaic over both boxes (22–36°N, 160°W–139°E) would be ~5.6e9 samples; each region is ~1.4e6.
  EXPECT_GT(s.estimated_peak_bytes, 0u);
  EXPECT_LT(s.estimated_peak_bytes, std::size_t{512} << 20);
  // The estimate is an upper bound on what prep used (plus the test process's own few tens of MB).
  // Not under AddressSanitizer: its shadow memory and quarantine multiply the RSS
  // (645 MiB for the same prep in the debug-asan preset); the release preset checks it.
#if defined(__SANITIZE_ADDRESS__)
  std::printf("under AddressSanitizer: the peak-RSS bound is checked by the release preset only\n");
#else
  EXPECT_LT(built->peak_rss_bytes, s.estimated_peak_bytes + (std::size_t{128} << 20));
#endif
  std::printf("prep of %s + %s: peak RSS %.1f MiB, estimated peak %.1f MiB, %zu tiles, %zu bytes\n", kKauai, kFuji,
              static_cast<double>(built->peak_rss_bytes) / 1048576.0,
              static_cast<double>(s.estimated_peak_bytes) / 1048576.0, s.tiles, s.bytes);

  auto pyramid = Pyramid::open(built->path);
  ASSERT_TRUE(pyramid.ok()) << pyramid.error().message;
  ASSERT_EQ(pyramid->regions().size(), 2u);
  const PyramidInfo& kauai = pyramid->region(0);
  const PyramidInfo& fuji = pyramid->region(1);
  EXPECT_EQ(kauai.sources, "N22W160.hgt");
  EXPECT_NEAR(kauai.lat_north_deg, 23.0, 1e-6);
  EXPECT_NEAR(kauai.lon_west_deg, -160.0, 1e-6);
  EXPECT_EQ(kauai.width, 1201);
  EXPECT_EQ(fuji.sources, "mt_fuji_90m.tif");
  EXPECT_GT(fuji.lat_south_deg, 34.9);
  EXPECT_LT(fuji.lat_north_deg, 36.1);
  EXPECT_GT(fuji.lon_west_deg, 137.9);
  // Every tile of each region reads back, and each region's tallest tile is its mountain.
  float top[2] = {-1e9f, -1e9f};
  std::size_t tiles[2] = {0, 0};
  for (const TileIndexEntry& e : pyramid->index()) {
    ASSERT_TRUE(e.key.region == 0 || e.key.region == 1) << e.key.to_string();
    const auto r = static_cast<std::size_t>(e.key.region);
    ++tiles[r];
    top[r] = std::max(top[r], e.max_height_m);
    auto tile = pyramid->read_tile(e);
    ASSERT_TRUE(tile.ok()) << tile.error().message;
    EXPECT_EQ(tile->key, e.key);
  }
  EXPECT_EQ(tiles[0] + tiles[1], s.tiles);
  EXPECT_EQ(tiles[0], 1944u);  // as a pyramid of the Kauai tile alone
  EXPECT_GT(tiles[1], 0u);
  EXPECT_NEAR(top[0], 1579.0f, 1.0f);  // SOURCES.md: Kauai's highest sample
  EXPECT_NEAR(top[1], 3742.0f, 1.0f);  // and Fuji's
}

TEST(PrepRegions, LodFindsResidentTilesOfEachRegionAroundAPoseOverIt) {
  SVS_REQUIRE_SHARED_FILE(kKauai);
  SVS_REQUIRE_SHARED_FILE(kFuji);
  const auto built = prep_two_regions();
  ASSERT_TRUE(built);
  auto opened = Pyramid::open(built->path);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  const auto pyramid = std::make_shared<const Pyramid>(std::move(*opened));
  struct Site {
    int region;
    double lat, lon, alt_m, heading_deg, summit_m;
  };
  // About 10 km from each summit, 2 km above it, heading towards it.
  const Site sites[] = {{0, 22.15, -159.50, 3500.0, 180.0, 1579.0}, {1, 35.25, 138.73, 5500.0, 0.0, 3742.0}};
  for (const Site& site : sites) {
    SCOPED_TRACE("region " + std::to_string(site.region));
    const LocalFrame frame(Geodetic{site.lat, site.lon, 0.0});
    const LodTree tree = LodTree::build(*pyramid, frame, nullptr);
    ASSERT_EQ(tree.roots().size(), 2u);
    TilePager pager(pyramid, frame, {});
    const LodView view = test::view_at(frame, site.lat, site.lon, site.alt_m, site.heading_deg);
    LodSelection s;
    for (int round = 0; round < 40; ++round) {
      pager.begin_frame();
      s = select_lod(tree, view, {}, [&](const TileKey& k) { return pager.acquire(k) != nullptr; });
      // Only the other region's root may still be asked for: it is never in view.
      std::size_t here = 0;
      for (const TileKey& k : s.missing) here += k.region == site.region ? 1 : 0;
      if (here == 0 && round > 0) break;
      pager.request(s.missing);
      pager.wait_idle();
    }
    EXPECT_EQ(pager.failed_tiles(), 0u);
    ASSERT_FALSE(s.chunks.empty());
    float highest = -1e9f;
    std::size_t full_resolution = 0;
    for (const SelectedChunk& c : s.chunks) {
      EXPECT_EQ(c.key.region, site.region) << "drew " << c.key.to_string() << " from the other side of the earth";
      const auto mesh = pager.acquire(c.key);
      ASSERT_NE(mesh, nullptr) << "selected but not resident: " << c.key.to_string();
      const TileIndexEntry* e = pyramid->find(c.key);
      ASSERT_NE(e, nullptr);
      highest = std::max(highest, e->max_height_m);
      full_resolution += c.key.level == pyramid->region(site.region).max_level ? 1 : 0;
    }
    EXPECT_NEAR(highest, site.summit_m, 1.0) << "the summit in front of the camera is drawn";
    EXPECT_GT(full_resolution, 0u) << "the LOD refined down to full resolution near the camera";
  }
}

TEST(PrepRegions, RegionOverTheMemoryCapIsRefusedBeforeAllocating) {
  SVS_REQUIRE_SHARED_FILE(kKauai);
  SVS_REQUIRE_SHARED_FILE(kFuji);
  test::TempDir dir;
  const std::string path = dir.file("capped.svsp");
  PrepOptions options;
  options.threads = 2;
  options.memory_cap_bytes = std::size_t{16} << 20;
  auto summary = prep_terrain({test::shared_file(kKauai), test::shared_file(kFuji)}, path, options);
  ASSERT_FALSE(summary.ok());
  EXPECT_EQ(summary.error().code, ErrorCode::kRange);
  const std::string& m = summary.error().message;
  EXPECT_NE(m.find("N22W160.hgt"), std::string::npos) << m;
  EXPECT_NE(m.find("1201x1201 samples"), std::string::npos) << m;
  EXPECT_NE(m.find("over the memory cap of 0.02 GiB"), std::string::npos) << m;
  EXPECT_FALSE(std::filesystem::exists(path));
}

// Inputs that touch stay one mosaic, one region: the Kauai tile and the same
// samples again as the tile north of it (N23W160, a copy in the scratch folder).
TEST(PrepRegions, TouchingTilesStayOneRegion) {
  SVS_REQUIRE_SHARED_FILE(kKauai);
  test::TempDir dir;
  const std::string north = dir.file("N23W160.hgt");
  std::filesystem::copy_file(test::shared_file(kKauai), north);
  PrepOptions options;
  options.threads = 2;
  const std::string path = dir.file("two_tiles.svsp");
  auto summary = prep_terrain({test::shared_file(kKauai), north}, path, options);
  ASSERT_TRUE(summary.ok()) << summary.error().message;
  ASSERT_EQ(summary->region_sources.size(), 1u);
  EXPECT_EQ(summary->region_sources[0], "N22W160.hgt+N23W160.hgt");
  auto pyramid = Pyramid::open(path);
  ASSERT_TRUE(pyramid.ok()) << pyramid.error().message;
  ASSERT_EQ(pyramid->regions().size(), 1u);
  EXPECT_EQ(pyramid->info().width, 1201);
  EXPECT_EQ(pyramid->info().height, 2401);  // the shared row kept once
  EXPECT_NEAR(pyramid->info().lat_north_deg, 24.0, 1e-6);
  EXPECT_NEAR(pyramid->info().lat_south_deg, 22.0, 1e-6);
}

// A single-region version 2 file with its header turned into version 1's (the
// region table behind the index is then ignored) opens as the same pyramid.
TEST(PrepRegions, VersionOneFilesStillOpen) {
  SVS_REQUIRE_SHARED_FILE(kKauai);
  auto small = test::make_small_pyramid();
  ASSERT_TRUE(small);
  std::FILE* f = std::fopen(small->path.c_str(), "r+b");
  ASSERT_NE(f, nullptr);
  unsigned char header[128];
  ASSERT_EQ(std::fread(header, 1, sizeof header, f), sizeof header);
  const std::uint32_t v1 = 1, no_regions = 0;
  std::memcpy(header + 8, &v1, 4);           // version
  std::memcpy(header + 88, &no_regions, 4);  // region_count: reserved in version 1
  const std::uint32_t crc = crc32_of(header, 124);
  std::memcpy(header + 124, &crc, 4);
  ASSERT_EQ(std::fseek(f, 0, SEEK_SET), 0);
  ASSERT_EQ(std::fwrite(header, 1, sizeof header, f), sizeof header);
  ASSERT_EQ(std::fclose(f), 0);
  auto v1_file = Pyramid::open(small->path);
  ASSERT_TRUE(v1_file.ok()) << v1_file.error().message;
  ASSERT_EQ(v1_file->regions().size(), 1u);
  EXPECT_EQ(v1_file->info().width, small->pyramid->info().width);
  EXPECT_EQ(v1_file->info().max_level, small->pyramid->info().max_level);
  EXPECT_EQ(v1_file->info().sources, "");  // version 1 has no names
  ASSERT_EQ(v1_file->index().size(), small->pyramid->index().size());
  for (const TileIndexEntry& e : v1_file->index()) {
    auto tile = v1_file->read_tile(e);
    ASSERT_TRUE(tile.ok()) << tile.error().message;
  }
}

}  // namespace
}  // namespace svs::terrain
