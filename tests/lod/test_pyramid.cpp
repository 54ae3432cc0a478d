// The pyramid file: round trip, geometric errors, CRC on load, no-op rerun.
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include <gtest/gtest.h>

#include "lod_fixture.h"
#include "svs/terrain/prep.h"
#include "svs/terrain/tile_pager.h"
#include "tiff_writer.h"

namespace svs::terrain {
namespace {

TEST(Pyramid, TilesHoldSourceSamplesAndMonotoneErrors) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto p = test::make_small_pyramid();
  ASSERT_TRUE(p);
  const PyramidInfo& info = p->pyramid->info();
  EXPECT_EQ(info.max_level, 3);
  EXPECT_EQ(p->pyramid->index().size(), 1u + 4u + 16u + 64u);
  for (const TileIndexEntry& e : p->pyramid->index()) {
    auto tile = p->pyramid->read_tile(e);
    ASSERT_TRUE(tile.ok()) << tile.error().message;
    for (int j = 0; j < kTileSamples; j += 8) {
      for (int i = 0; i < kTileSamples; i += 8) {
        EXPECT_FLOAT_EQ(tile->heights_m[static_cast<std::size_t>(j * kTileSamples + i)],
                        p->dem.at(info.sample_col(e.key, i), info.sample_row(e.key, j)));
      }
    }
    if (e.key.level == info.max_level) {
      EXPECT_EQ(e.geometric_error_m, 0.0f);
    }
    if (e.key.level > 0) {
      const TileIndexEntry* parent = p->pyramid->find({e.key.level - 1, e.key.x / 2, e.key.y / 2});
      ASSERT_NE(parent, nullptr);
      EXPECT_GE(parent->geometric_error_m, e.geometric_error_m);
    }
    EXPECT_LE(e.min_height_m, e.max_height_m);
  }
  // The root over 257x257 samples of Kauai at stride 8 misses ridges by tens of metres.
  EXPECT_GT(p->pyramid->find({0, 0, 0})->geometric_error_m, 20.0f);
}

TEST(Pyramid, CorruptTileIsDetectedOnLoad) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto p = test::make_small_pyramid();
  ASSERT_TRUE(p);
  const TileIndexEntry victim = *p->pyramid->find({2, 1, 2});
  {
    std::FILE* f = std::fopen(p->path.c_str(), "r+b");
    ASSERT_NE(f, nullptr);
    std::fseek(f, static_cast<long>(victim.offset + victim.stored_bytes / 2), SEEK_SET);
    const int c = std::fgetc(f);
    std::fseek(f, static_cast<long>(victim.offset + victim.stored_bytes / 2), SEEK_SET);
    std::fputc(c ^ 0x5a, f);
    std::fclose(f);
  }
  auto reopened = Pyramid::open(p->path);  // header and index are intact
  ASSERT_TRUE(reopened.ok()) << reopened.error().message;
  auto bad = reopened->read_tile(*reopened->find({2, 1, 2}));
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kFormat);
  EXPECT_NE(bad.error().message.find("L2/x1/y2"), std::string::npos) << bad.error().message;
  EXPECT_NE(bad.error().message.find("CRC32"), std::string::npos) << bad.error().message;
  EXPECT_TRUE(reopened->read_tile(*reopened->find({2, 0, 0})).ok());
}

// A 65x65 flat grid (two levels: one root, four leaves) with a NaN under the
// north-west leaf and 1e30 under the south-east one, as a buggy or hostile
// writer could store them: the CRCs are valid, the heights are not terrain.
DemGrid flat_grid_with_bad_heights() {
  DemGrid g;
  g.width = g.height = 65;
  g.lat_north_deg = 10.0 + 64.0 / 1200.0;
  g.lat_south_deg = 10.0;
  g.lon_west_deg = 20.0;
  g.lon_east_deg = 20.0 + 64.0 / 1200.0;
  g.source = "flat";
  g.heights_m.assign(65 * 65, 100.0f);
  g.void_mask.assign(65 * 65, 0);
  g.heights_m[10 * 65 + 10] = std::numeric_limits<float>::quiet_NaN();
  g.heights_m[50 * 65 + 50] = 1e30f;
  return g;
}

TEST(Pyramid, TileWithValidCrcButNanOrHugeHeightsIsBadAndCountedByThePager) {
  test::TempDir dir;
  const std::string path = dir.file("bad.svsp");
  PrepOptions options;
  options.threads = 1;
  ASSERT_TRUE(build_pyramid(flat_grid_with_bad_heights(), path, 1u, options).ok());
  auto opened = Pyramid::open(path);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  auto pyramid = std::make_shared<Pyramid>(std::move(*opened));
  ASSERT_EQ(pyramid->info().max_level, 1);
  const auto read = [&](TileKey k) { return pyramid->read_tile(*pyramid->find(k)); };
  const auto nan_tile = read({1, 0, 0});
  ASSERT_FALSE(nan_tile.ok()) << "a NaN height was handed on as terrain";
  EXPECT_EQ(nan_tile.error().code, ErrorCode::kFormat);
  EXPECT_NE(nan_tile.error().message.find("L1/x0/y0: 1 of 1089 heights are not finite or outside -500..9000 m"),
            std::string::npos)
      << nan_tile.error().message;
  EXPECT_FALSE(read({1, 1, 1}).ok());  // 1e30
  EXPECT_FALSE(read({0, 0, 0}).ok());  // the root samples both at stride 2
  EXPECT_TRUE(read({1, 1, 0}).ok());
  EXPECT_TRUE(read({1, 0, 1}).ok());
  const PyramidCheck check = verify_pyramid_tiles(*pyramid);
  EXPECT_EQ(check.tiles, 5u);
  EXPECT_EQ(check.bad_tiles, 3u);

  // The pager reports each bad tile once and counts it: no silent hole.
  const LocalFrame frame(Geodetic{10.02, 20.02, 0.0});
  TilePager pager(pyramid, frame, {});
  pager.begin_frame();
  pager.request({{1, 0, 0}, {1, 1, 0}, {1, 1, 1}});
  pager.wait_idle();
  const auto failures = pager.take_failures();
  ASSERT_EQ(failures.size(), 2u);
  EXPECT_EQ(pager.stats().failures, 2u);
  EXPECT_TRUE(pager.failed({1, 0, 0}));
  EXPECT_TRUE(pager.failed({1, 1, 1}));
  EXPECT_FALSE(pager.failed({1, 1, 0}));
  for (const TileFailure& f : failures) EXPECT_NE(f.message.find("heights are not finite"), std::string::npos) << f.message;
}

TEST(Pyramid, RejectsForeignAndTruncatedFiles) {
  test::TempDir dir;
  {
    std::FILE* f = std::fopen(dir.file("x.svsp").c_str(), "wb");
    std::fputs("definitely not a pyramid, but long enough to hold a header of 128 bytes......"
               "................................................................", f);
    std::fclose(f);
  }
  auto p = Pyramid::open(dir.file("x.svsp"));
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().code, ErrorCode::kFormat);
  auto missing = Pyramid::open(dir.file("none.svsp"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kIo);
}

// A small real-data input for prep: a 129x129 piece of the Kauai tile written
// as a point-registered int16 GeoTIFF.
std::string write_kauai_piece(const test::TempDir& dir) {
  auto full = read_hgt(test::shared_file("dem/N22W160.hgt"));
  EXPECT_TRUE(full.ok());
  if (!full) return {};
  const DemGrid piece = test::kauai_window(*full, 500, 1000, 129);
  std::vector<std::int16_t> samples;
  for (const float h : piece.heights_m) samples.push_back(static_cast<std::int16_t>(std::lround(h)));
  test::GeoTiffSpec spec;
  spec.width = spec.height = 129;
  spec.samples = test::to_le_bytes(samples);
  spec.rows_per_strip = 16;
  spec.pixel_scale[0] = spec.pixel_scale[1] = 1.0 / 1200.0;
  spec.tiepoint[3] = piece.lon_west_deg;
  spec.tiepoint[4] = piece.lat_north_deg;
  spec.raster_type = 2;
  const std::string in = dir.file("piece.tif");
  test::write_file(in, test::make_geotiff(spec));
  return in;
}

// prep_terrain on the Kauai piece, two threads, into a scratch directory.
class Prep : public ::testing::Test {
 protected:
  void SetUp() override {
    SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
    in = write_kauai_piece(dir);
    options.threads = 2;
  }
  test::TempDir dir;
  std::string in, out = dir.file("piece.svsp");
  PrepOptions options;
};

TEST_F(Prep, RerunOnUnchangedInputIsANoOp) {
  auto first = prep_terrain({in}, out, options);
  ASSERT_TRUE(first.ok()) << first.error().message;
  EXPECT_FALSE(first->up_to_date);
  EXPECT_EQ(first->tiles, 1u + 4u + 16u);
  const auto mtime = std::filesystem::last_write_time(out);
  auto second = prep_terrain({in}, out, options);
  ASSERT_TRUE(second.ok()) << second.error().message;
  EXPECT_TRUE(second->up_to_date);
  EXPECT_EQ(second->tiles, first->tiles);
  EXPECT_EQ(std::filesystem::last_write_time(out), mtime);
  options.horizon_max_distance_m = 4000.0;  // other parameters: rebuilt
  auto third = prep_terrain({in}, out, options);
  ASSERT_TRUE(third.ok());
  EXPECT_FALSE(third->up_to_date);
}

TEST_F(Prep, UpToDateCheckReadsEveryTileAndRebuildsABadPyramid) {
  ASSERT_TRUE(prep_terrain({in}, out, options).ok());
  {
    auto p = Pyramid::open(out);
    ASSERT_TRUE(p.ok());
    const TileIndexEntry victim = *p->find({2, 3, 1});
    std::FILE* f = std::fopen(out.c_str(), "r+b");
    ASSERT_NE(f, nullptr);
    std::fseek(f, static_cast<long>(victim.offset + 5), SEEK_SET);
    std::fputc(0xA5, f);
    std::fclose(f);
  }
  auto rerun = prep_terrain({in}, out, options);  // same inputs, same fingerprint: only the tiles tell
  ASSERT_TRUE(rerun.ok()) << rerun.error().message;
  EXPECT_FALSE(rerun->up_to_date) << "a pyramid with a corrupt tile was called up to date";
  EXPECT_EQ(rerun->bad_tiles, 1u);
  EXPECT_NE(rerun->first_bad_tile.find("L2/x3/y1"), std::string::npos) << rerun->first_bad_tile;
  auto rebuilt = Pyramid::open(out);
  ASSERT_TRUE(rebuilt.ok());
  EXPECT_EQ(verify_pyramid_tiles(*rebuilt).bad_tiles, 0u);
  auto again = prep_terrain({in}, out, options);
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(again->up_to_date);
  EXPECT_EQ(again->bad_tiles, 0u);
}

TEST_F(Prep, CancelEndsTheRunAndRemovesItsTemporaryFile) {
  // The predicate is polled once per work item: twice around the read, once
  // per row of the 129-row horizon map, per tile (21) and per compressed
  // tile (21), then before the write and after it.
  const std::pair<int, const char*> cases[] = {{0, "read"},      {40, "horizons"}, {140, "tiles"},
                                               {160, "compress"}, {173, "write"},   {174, "write"}};
  for (const auto& [polls_before_cancel, stage] : cases) {
    std::atomic<int> polls{0};
    options.cancelled = [&] { return polls.fetch_add(1) >= polls_before_cancel; };
    auto r = prep_terrain({in}, out, options);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_TRUE(r->cancelled) << polls_before_cancel;
    EXPECT_EQ(r->stage, stage) << polls_before_cancel;
    EXPECT_FALSE(std::filesystem::exists(out)) << "cancelled in " << r->stage;
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(out).parent_path())) {
      EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
    }
  }
}

}  // namespace
}  // namespace svs::terrain
