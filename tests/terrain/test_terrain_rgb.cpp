// Mapbox terrain-RGB decoding against the figures in shared/data/SOURCES.md.
#include <gtest/gtest.h>

#include "svs/terrain/terrain_rgb.h"
#include "test_data.h"

namespace svs::terrain {
namespace {

TEST(TerrainRgb, DecodesFujiTileHeights) {
  SVS_REQUIRE_SHARED_FILE("dem/fuji_terrain_rgb.png");
  auto dem = read_terrain_rgb(test::shared_file("dem/fuji_terrain_rgb.png"));
  ASSERT_TRUE(dem.ok()) << dem.error().message;
  EXPECT_EQ(dem->width, 512);
  EXPECT_EQ(dem->height, 512);
  const auto top = dem->highest();
  EXPECT_NEAR(top.height_m, 3751.0, 0.05);
  EXPECT_EQ(top.col, 308);
  EXPECT_EQ(top.row, 178);
  EXPECT_NEAR(dem->lowest().height_m, 13.7, 0.05);
}

TEST(TerrainRgb, BackfillsToOddGridLikeMartini) {
  SVS_REQUIRE_SHARED_FILE("dem/fuji_terrain_rgb.png");
  TerrainRgbOptions o;
  o.backfill_to_odd = true;
  auto dem = read_terrain_rgb(test::shared_file("dem/fuji_terrain_rgb.png"), o);
  ASSERT_TRUE(dem.ok());
  EXPECT_EQ(dem->width, 513);
  EXPECT_FLOAT_EQ(dem->at(512, 100), dem->at(511, 100));
  EXPECT_FLOAT_EQ(dem->at(100, 512), dem->at(100, 511));
}

TEST(TerrainRgb, MissingFileIsAnIoError) {
  auto dem = read_terrain_rgb("/nonexistent/x.png");
  ASSERT_FALSE(dem.ok());
  EXPECT_EQ(dem.error().code, ErrorCode::kIo);
}

}  // namespace
}  // namespace svs::terrain
