// The pyramid file: round trip, geometric errors, CRC on load, no-op rerun.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "lod_fixture.h"
#include "svs/terrain/prep.h"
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

TEST(Prep, RerunOnUnchangedInputIsANoOp) {
  // A small real-data input: a 129x129 piece of the Kauai tile written as a
  // point-registered int16 GeoTIFF.
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto full = read_hgt(test::shared_file("dem/N22W160.hgt"));
  ASSERT_TRUE(full.ok());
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
  test::TempDir dir;
  const std::string in = dir.file("piece.tif"), out = dir.file("piece.svsp");
  test::write_file(in, test::make_geotiff(spec));
  PrepOptions options;
  options.threads = 2;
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

}  // namespace
}  // namespace svs::terrain
