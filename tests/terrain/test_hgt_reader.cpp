// SRTM .hgt reader against the real Kauai tile (SOURCES.md gives the figures).
#include <algorithm>
#include <cmath>
#include <cstddef>

#include <gtest/gtest.h>

#include "svs/terrain/dem_readers.h"
#include "temp_dir.h"
#include "test_data.h"
#include "tiff_writer.h"

namespace svs::terrain {
namespace {

constexpr double kSrtm3StepDeg = 1.0 / 1200.0;

TEST(HgtReader, ReadsKauaiTileSizeVoidsAndSummit) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  const std::string path = test::shared_file("dem/N22W160.hgt");
  Result<DemGrid> dem = read_hgt(path);
  ASSERT_TRUE(dem.ok()) << dem.error().message;
  EXPECT_EQ(dem->width, 1201);
  EXPECT_EQ(dem->height, 1201);
  EXPECT_DOUBLE_EQ(dem->lat_south_deg, 22.0);
  EXPECT_DOUBLE_EQ(dem->lat_north_deg, 23.0);
  EXPECT_DOUBLE_EQ(dem->lon_west_deg, -160.0);
  EXPECT_DOUBLE_EQ(dem->lon_east_deg, -159.0);
  EXPECT_DOUBLE_EQ(dem->lat_step_deg(), kSrtm3StepDeg);
  EXPECT_EQ(dem->source, path);

  EXPECT_EQ(dem->void_count, 4279u);
  EXPECT_EQ(static_cast<std::size_t>(std::count(dem->void_mask.begin(), dem->void_mask.end(), 1)), 4279u);

  const DemGrid::Extreme top = dem->highest();
  EXPECT_FLOAT_EQ(top.height_m, 1579.0f);
  // SOURCES.md quotes 22.058N 159.498W to three decimals: within one cell plus rounding.
  EXPECT_NEAR(top.lat_deg, 22.058, kSrtm3StepDeg + 0.0005);
  EXPECT_NEAR(top.lon_deg, -159.498, kSrtm3StepDeg + 0.0005);
  EXPECT_DOUBLE_EQ(top.lat_deg, dem->row_lat_deg(top.row));

  // Filled voids are convex combinations of valid neighbours: never below the
  // lowest valid sample (-34) nor above the summit.
  EXPECT_FLOAT_EQ(dem->lowest().height_m, -34.0f);

  // The ocean is 0 m (SOURCES.md: 1,312,291 cells).
  const auto zeros = std::count(dem->heights_m.begin(), dem->heights_m.end(), 0.0f);
  EXPECT_GE(zeros, 1312291 - 4279);
}

TEST(HgtReader, VoidsAreFilledFromTheirNeighbours) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  Result<DemGrid> dem = read_hgt(test::shared_file("dem/N22W160.hgt"));
  ASSERT_TRUE(dem.ok());
  // Each filled void lies between the smallest and largest valid sample of its
  // 8-neighbourhood hull: test the weaker, still meaningful bound that it is not
  // further than 600 m from the mean of its valid 3x3 neighbours, where any exist.
  int checked = 0;
  for (int r = 1; r + 1 < dem->height; ++r) {
    for (int c = 1; c + 1 < dem->width; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * dem->width + c;
      if (!dem->void_mask[i]) continue;
      double sum = 0.0;
      int n = 0;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const std::size_t j = static_cast<std::size_t>(r + dr) * dem->width + (c + dc);
          if (!dem->void_mask[j]) { sum += dem->heights_m[j]; ++n; }
        }
      if (n == 0) continue;
      EXPECT_NEAR(dem->heights_m[i], sum / n, 600.0) << "void at col " << c << " row " << r;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(HgtReader, BilinearSampleMatchesGridAtSamplesAndBetween) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  Result<DemGrid> dem = read_hgt(test::shared_file("dem/N22W160.hgt"));
  ASSERT_TRUE(dem.ok());
  const DemGrid::Extreme top = dem->highest();
  Result<double> at_top = dem->sample(top.lat_deg, top.lon_deg);
  ASSERT_TRUE(at_top.ok());
  EXPECT_NEAR(*at_top, 1579.0, 1e-3);
  const double mid_lat = dem->row_lat_deg(top.row) - 0.5 * dem->lat_step_deg();
  const double mid_lon = dem->col_lon_deg(top.col) + 0.5 * dem->lon_step_deg();
  Result<double> mid = dem->sample(mid_lat, mid_lon);
  ASSERT_TRUE(mid.ok());
  const double expected = 0.25 * (dem->at(top.col, top.row) + dem->at(top.col + 1, top.row) +
                                  dem->at(top.col, top.row + 1) + dem->at(top.col + 1, top.row + 1));
  EXPECT_NEAR(*mid, expected, 1e-3);
  // Corners of the tile are inside; a step beyond is not.
  EXPECT_TRUE(dem->sample(22.0, -159.0).ok());
  EXPECT_TRUE(dem->sample(23.0, -160.0).ok());
  Result<double> outside = dem->sample(21.99, -159.5);
  ASSERT_FALSE(outside.ok());
  EXPECT_EQ(outside.error().code, ErrorCode::kRange);
}

TEST(DemReaders, DispatchesOnExtension) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  Result<DemGrid> dem = read_dem(test::shared_file("dem/N22W160.hgt"));
  ASSERT_TRUE(dem.ok());
  EXPECT_EQ(dem->width, 1201);
  Result<DemGrid> unknown = read_dem("/tmp/some.dem");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().code, ErrorCode::kUnsupported);
  EXPECT_NE(unknown.error().message.find("/tmp/some.dem"), std::string::npos);
}

TEST(HgtReader, ReadsSouthEastCornerNamesAndSrtm1Size) {
  test::TempDir dir;
  const std::string path = dir.file("s05e010.hgt");
  std::vector<unsigned char> bytes(3601u * 3601u * 2u, 0);
  bytes[0] = 0x01;  // first sample (NW corner) = 0x0102 = 258 m, big-endian
  bytes[1] = 0x02;
  bytes[2] = 0x80;  // second sample is a void
  bytes[3] = 0x00;
  test::write_file(path, bytes);
  Result<DemGrid> dem = read_hgt(path);
  ASSERT_TRUE(dem.ok()) << dem.error().message;
  EXPECT_EQ(dem->width, 3601);
  EXPECT_DOUBLE_EQ(dem->lat_south_deg, -5.0);
  EXPECT_DOUBLE_EQ(dem->lat_north_deg, -4.0);
  EXPECT_DOUBLE_EQ(dem->lon_west_deg, 10.0);
  EXPECT_FLOAT_EQ(dem->at(0, 0), 258.0f);
  EXPECT_EQ(dem->void_count, 1u);
  EXPECT_EQ(dem->void_mask[1], 1);
  // Filled from west (258 m, 1 step) and east/south neighbours (0 m).
  EXPECT_GT(dem->at(1, 0), 0.0f);
  EXPECT_LT(dem->at(1, 0), 258.0f);
}

}  // namespace
}  // namespace svs::terrain
