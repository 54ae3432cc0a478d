// GeoTIFF reader: the real Mt Fuji tile, and synthetic rasters written by
// tiff_writer.h to pin down registration, sample types and no-data handling.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "svs/terrain/dem_readers.h"
#include "temp_dir.h"
#include "test_data.h"
#include "tiff_writer.h"

namespace svs::terrain {
namespace {

constexpr double kStepDeg = 1.0 / 1200.0;

TEST(GeoTiffReader, ReadsFujiTileRegistrationVoidsAndSummit) {
  SVS_REQUIRE_SHARED_FILE("dem/mt_fuji_90m.tif");
  const std::string path = test::shared_file("dem/mt_fuji_90m.tif");
  Result<DemGrid> dem = read_geotiff(path);
  ASSERT_TRUE(dem.ok()) << dem.error().message;
  EXPECT_EQ(dem->width, 1201);
  EXPECT_EQ(dem->height, 1201);
  // The file is PixelIsArea with its tiepoint at (137.999583, 36.000417): the
  // corner of pixel (0,0)'s area, half a pixel outside the sample. The sample
  // centres therefore span exactly 35..36N, 138..139E (SRTM's 1201 grid).
  EXPECT_NEAR(dem->lat_north_deg, 36.0, 1e-9);
  EXPECT_NEAR(dem->lat_south_deg, 35.0, 1e-9);
  EXPECT_NEAR(dem->lon_west_deg, 138.0, 1e-9);
  EXPECT_NEAR(dem->lon_east_deg, 139.0, 1e-9);
  EXPECT_NEAR(dem->lat_step_deg(), kStepDeg, 1e-12);

  EXPECT_EQ(dem->void_count, 2437u);
  const DemGrid::Extreme top = dem->highest();
  EXPECT_FLOAT_EQ(top.height_m, 3742.0f);
  EXPECT_NEAR(top.lat_deg, 35.3608, kStepDeg + 0.00005);
  EXPECT_NEAR(top.lon_deg, 138.7275, kStepDeg + 0.00005);
  EXPECT_FLOAT_EQ(dem->lowest().height_m, -16.0f);
  EXPECT_EQ(dem->source, path);
}

TEST(GeoTiffReader, ReadDemDispatchesTif) {
  SVS_REQUIRE_SHARED_FILE("dem/mt_fuji_90m.tif");
  Result<DemGrid> dem = read_dem(test::shared_file("dem/mt_fuji_90m.tif"));
  ASSERT_TRUE(dem.ok());
  EXPECT_EQ(dem->void_count, 2437u);
}

test::GeoTiffSpec int16_spec(std::uint32_t w, std::uint32_t h) {
  test::GeoTiffSpec s;
  s.width = w;
  s.height = h;
  std::vector<std::int16_t> v(static_cast<std::size_t>(w) * h);
  for (std::uint32_t r = 0; r < h; ++r)
    for (std::uint32_t c = 0; c < w; ++c) v[r * w + c] = static_cast<std::int16_t>(100 * r + c);
  s.samples = test::to_le_bytes(v);
  return s;
}

TEST(GeoTiffReader, PixelIsAreaTiepointIsHalfAPixelOutsideTheSamples) {
  test::TempDir dir;
  test::GeoTiffSpec s = int16_spec(5, 4);
  s.pixel_scale[0] = 0.5;
  s.pixel_scale[1] = 0.25;
  s.tiepoint[3] = 10.0;  // corner of the raster's area
  s.tiepoint[4] = 50.0;
  s.raster_type = 1;
  const std::string path = dir.file("area.tif");
  test::write_file(path, test::make_geotiff(s));
  Result<DemGrid> dem = read_geotiff(path);
  ASSERT_TRUE(dem.ok()) << dem.error().message;
  EXPECT_DOUBLE_EQ(dem->lon_west_deg, 10.25);
  EXPECT_DOUBLE_EQ(dem->lat_north_deg, 49.875);
  EXPECT_DOUBLE_EQ(dem->lon_east_deg, 10.25 + 4 * 0.5);
  EXPECT_DOUBLE_EQ(dem->lat_south_deg, 49.875 - 3 * 0.25);
  EXPECT_FLOAT_EQ(dem->at(3, 2), 203.0f);
  EXPECT_EQ(dem->void_count, 0u);
}

TEST(GeoTiffReader, PixelIsPointTiepointIsTheFirstSample) {
  test::TempDir dir;
  test::GeoTiffSpec s = int16_spec(5, 4);
  s.raster_type = 2;
  s.tiepoint[3] = 10.0;
  s.tiepoint[4] = 50.0;
  const std::string path = dir.file("point.tif");
  test::write_file(path, test::make_geotiff(s));
  Result<DemGrid> dem = read_geotiff(path);
  ASSERT_TRUE(dem.ok()) << dem.error().message;
  EXPECT_DOUBLE_EQ(dem->lon_west_deg, 10.0);
  EXPECT_DOUBLE_EQ(dem->lat_north_deg, 50.0);
  EXPECT_DOUBLE_EQ(dem->lat_south_deg, 49.25);
}

TEST(GeoTiffReader, TiepointAtAnInteriorPixelIsHonoured) {
  test::TempDir dir;
  test::GeoTiffSpec s = int16_spec(5, 4);
  s.raster_type = 2;
  s.tiepoint[0] = 2;  // pixel (2,1) is at (11, 49)
  s.tiepoint[1] = 1;
  s.tiepoint[3] = 11.0;
  s.tiepoint[4] = 49.0;
  const std::string path = dir.file("interior.tif");
  test::write_file(path, test::make_geotiff(s));
  Result<DemGrid> dem = read_geotiff(path);
  ASSERT_TRUE(dem.ok()) << dem.error().message;
  EXPECT_DOUBLE_EQ(dem->lon_west_deg, 10.5);
  EXPECT_DOUBLE_EQ(dem->lat_north_deg, 49.25);
}

TEST(GeoTiffReader, ReadsTiledRasterWithPaddedEdgeTiles) {
  test::TempDir dir;
  test::GeoTiffSpec s = int16_spec(40, 35);  // 16x16 tiles: 3x3, right and bottom padded
  s.tile_size = 16;
  const std::string path = dir.file("tiled.tif");
  test::write_file(path, test::make_geotiff(s));
  Result<DemGrid> dem = read_geotiff(path);
  ASSERT_TRUE(dem.ok()) << dem.error().message;
  ASSERT_EQ(dem->width, 40);
  ASSERT_EQ(dem->height, 35);
  for (int r = 0; r < 35; ++r)
    for (int c = 0; c < 40; ++c) ASSERT_FLOAT_EQ(dem->at(c, r), static_cast<float>(100 * r + c)) << c << "," << r;
}

TEST(GeoTiffReader, Float32WithGdalNoDataAndNanAreVoids) {
  test::TempDir dir;
  test::GeoTiffSpec s;
  s.width = 6;
  s.height = 5;
  s.bits_per_sample = 32;
  s.sample_format = 3;
  std::vector<float> v(30, 1234.5f);
  v[7] = -9999.0f;  // GDAL_NODATA below
  v[8] = std::numeric_limits<float>::quiet_NaN();
  v[9] = -32768.0f;  // always a void
  s.samples = test::to_le_bytes(v);
  s.gdal_nodata = "-9999";
  const std::string path = dir.file("float.tif");
  test::write_file(path, test::make_geotiff(s));
  Result<DemGrid> dem = read_geotiff(path);
  ASSERT_TRUE(dem.ok()) << dem.error().message;
  EXPECT_EQ(dem->void_count, 3u);
  EXPECT_EQ(dem->void_mask[7], 1);
  EXPECT_EQ(dem->void_mask[8], 1);
  EXPECT_EQ(dem->void_mask[9], 1);
  for (float h : dem->heights_m) EXPECT_FLOAT_EQ(h, 1234.5f);  // filled from a flat field
}

TEST(GeoTiffReader, ReadsUInt16AndInt32Samples) {
  test::TempDir dir;
  {
    test::GeoTiffSpec s;
    s.width = 3;
    s.height = 2;
    s.sample_format = 1;
    s.samples = test::to_le_bytes(std::vector<std::uint16_t>{0, 1, 8000, 3, 4, 65535});
    s.gdal_nodata = "65535";
    const std::string path = dir.file("u16.tif");
    test::write_file(path, test::make_geotiff(s));
    Result<DemGrid> dem = read_geotiff(path);
    ASSERT_TRUE(dem.ok()) << dem.error().message;
    EXPECT_FLOAT_EQ(dem->at(2, 0), 8000.0f);
    EXPECT_EQ(dem->void_count, 1u);
    EXPECT_EQ(dem->implausible_count, 0u);
  }
  {
    test::GeoTiffSpec s;
    s.width = 3;
    s.height = 2;
    s.bits_per_sample = 32;
    s.sample_format = 2;
    s.samples = test::to_le_bytes(std::vector<std::int32_t>{-5, 8848, -32768, 3, 4, 5});
    const std::string path = dir.file("i32.tif");
    test::write_file(path, test::make_geotiff(s));
    Result<DemGrid> dem = read_geotiff(path);
    ASSERT_TRUE(dem.ok()) << dem.error().message;
    EXPECT_FLOAT_EQ(dem->at(1, 0), 8848.0f);
    EXPECT_FLOAT_EQ(dem->at(0, 0), -5.0f);
    EXPECT_EQ(dem->void_count, 1u);
  }
}

TEST(GeoTiffReader, RejectsProjectedRasterAndMissingGeoreference) {
  test::TempDir dir;
  test::GeoTiffSpec projected = int16_spec(4, 4);
  projected.model_type = 1;  // ModelTypeProjected
  const std::string p1 = dir.file("utm.tif");
  test::write_file(p1, test::make_geotiff(projected));
  Result<DemGrid> a = read_geotiff(p1);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().code, ErrorCode::kUnsupported);
  EXPECT_NE(a.error().message.find(p1), std::string::npos);

  test::GeoTiffSpec plain = int16_spec(4, 4);
  plain.write_pixel_scale = false;
  plain.write_tiepoint = false;
  plain.model_type = 0;
  plain.raster_type = 0;
  const std::string p2 = dir.file("plain.tif");
  test::write_file(p2, test::make_geotiff(plain));
  Result<DemGrid> b = read_geotiff(p2);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().code, ErrorCode::kUnsupported);

  test::GeoTiffSpec rgb = int16_spec(4, 4);
  rgb.bits_per_sample = 8;
  rgb.sample_format = 1;
  rgb.samples.resize(16);
  const std::string p3 = dir.file("bytes.tif");
  test::write_file(p3, test::make_geotiff(rgb));
  Result<DemGrid> c = read_geotiff(p3);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().code, ErrorCode::kUnsupported);
}

}  // namespace
}  // namespace svs::terrain
