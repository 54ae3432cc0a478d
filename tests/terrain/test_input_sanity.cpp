// Input sanity of the DEM readers (issue 17): heights outside the plausible
// range are voids when few and refuse the file when many; a GeoTIFF without
// GeoKeys is refused unless the user asks to take it as lat/lon.
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "svs/terrain/dem_readers.h"
#include "svs/terrain/mosaic.h"
#include "temp_dir.h"
#include "tiff_writer.h"

namespace svs::terrain {
namespace {

constexpr int kSide = 1201;  // SRTM3

std::vector<unsigned char> hgt_bytes(const std::vector<std::int16_t>& heights) {
  std::vector<unsigned char> out(heights.size() * 2);
  for (std::size_t i = 0; i < heights.size(); ++i) {
    const auto v = static_cast<std::uint16_t>(heights[i]);
    out[2 * i] = static_cast<unsigned char>(v >> 8);  // big-endian, as SRTM
    out[2 * i + 1] = static_cast<unsigned char>(v & 0xff);
  }
  return out;
}

TEST(InputSanity, HgtOfRandomBytesIsRefusedNamingTheFileAndTheCount) {
  test::TempDir dir;
  const std::string path = dir.file("N10E010.hgt");
  std::vector<unsigned char> bytes(static_cast<std::size_t>(kSide) * kSide * 2);
  std::mt19937 rng(17);
  for (auto& b : bytes) b = static_cast<unsigned char>(rng());
  test::write_file(path, bytes);
  const Result<DemGrid> dem = read_hgt(path);
  ASSERT_FALSE(dem.ok()) << "random bytes loaded as terrain";
  EXPECT_EQ(dem.error().code, ErrorCode::kRange);
  const std::string& m = dem.error().message;
  EXPECT_NE(m.find(path), std::string::npos) << m;
  EXPECT_NE(m.find("plausible height range -500..9000 m"), std::string::npos) << m;
  // About 85 % of uniform int16 values lie outside -500..9000: the count is in the message.
  const std::size_t at = m.find(" of 1442401 samples");
  ASSERT_NE(at, std::string::npos) << m;
  const std::size_t count = std::stoul(m.substr(m.rfind(' ', at - 1) + 1));
  EXPECT_GT(count, 1442401u * 8 / 10);
  EXPECT_LT(count, 1442401u * 9 / 10);
}

TEST(InputSanity, AFewImplausibleHgtSamplesBecomeCountedFilledVoids) {
  test::TempDir dir;
  const std::string path = dir.file("N10E010.hgt");
  std::vector<std::int16_t> h(static_cast<std::size_t>(kSide) * kSide, 250);
  for (int i = 0; i < 60; ++i) h[static_cast<std::size_t>(1000 + 7 * i)] = 20000;   // walls
  for (int i = 0; i < 40; ++i) h[static_cast<std::size_t>(90000 + 11 * i)] = -9000;  // pits
  for (int i = 0; i < 5; ++i) h[static_cast<std::size_t>(500000 + i)] = -32768;    // real SRTM voids
  test::write_file(path, hgt_bytes(h));
  const Result<DemGrid> dem = read_hgt(path);
  ASSERT_TRUE(dem.ok()) << dem.error().message;
  EXPECT_EQ(dem->implausible_count, 100u);
  EXPECT_EQ(dem->void_count, 105u);  // the implausible ones are voids too, filled like them
  EXPECT_FLOAT_EQ(dem->highest().height_m, 250.0f);
  EXPECT_FLOAT_EQ(dem->lowest().height_m, 250.0f);
  EXPECT_EQ(dem->void_mask[1000], 1);
  EXPECT_EQ(dem->void_mask[90000], 1);
}

TEST(InputSanity, MosaicCountsTheImplausibleSamplesOfItsTiles) {
  test::TempDir dir;
  std::vector<std::int16_t> h(static_cast<std::size_t>(kSide) * kSide, 10);
  h[4000] = 30000;
  test::write_file(dir.file("N10E010.hgt"), hgt_bytes(h));
  h[5000] = 30000;
  test::write_file(dir.file("N10E011.hgt"), hgt_bytes(h));
  const Result<DemGrid> m = read_dem_mosaic({dir.file("N10E010.hgt"), dir.file("N10E011.hgt")});
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->implausible_count, 3u);
}

test::GeoTiffSpec float_spec(std::uint32_t w, std::uint32_t h, float value) {
  test::GeoTiffSpec s;
  s.width = w;
  s.height = h;
  s.bits_per_sample = 32;
  s.sample_format = 3;
  s.samples = test::to_le_bytes(std::vector<float>(static_cast<std::size_t>(w) * h, value));
  return s;
}

TEST(InputSanity, GeoTiffHeightsOf1e30AreVoidsWhenFewAndRefusedWhenMany) {
  test::TempDir dir;
  std::vector<float> v(200 * 200, 1200.0f);
  v[123] = 1e30f;
  v[4567] = -1e30f;
  test::GeoTiffSpec few = float_spec(200, 200, 0.0f);
  few.samples = test::to_le_bytes(v);
  const std::string a = dir.file("few.tif");
  test::write_file(a, test::make_geotiff(few));
  const Result<DemGrid> ok = read_geotiff(a);
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->implausible_count, 2u);
  EXPECT_FLOAT_EQ(ok->highest().height_m, 1200.0f);

  const std::string b = dir.file("walls.tif");
  test::write_file(b, test::make_geotiff(float_spec(20, 20, 1e30f)));
  const Result<DemGrid> bad = read_geotiff(b);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kRange);
  EXPECT_NE(bad.error().message.find(b), std::string::npos) << bad.error().message;
  EXPECT_NE(bad.error().message.find("400 of 400 samples"), std::string::npos) << bad.error().message;
}

TEST(InputSanity, GeoTiffWithoutGeoKeysIsRefusedUnlessAssumedLatLon) {
  test::TempDir dir;
  test::GeoTiffSpec s = float_spec(6, 5, 300.0f);
  s.model_type = 0;   // tiepoint and pixel scale, but no GeoKey saying what CRS they are in
  s.raster_type = 0;
  const std::string path = dir.file("nokeys.tif");
  test::write_file(path, test::make_geotiff(s));
  const Result<DemGrid> refused = read_dem(path);
  ASSERT_FALSE(refused.ok()) << "a raster of unknown CRS was taken as lat/lon";
  EXPECT_EQ(refused.error().code, ErrorCode::kUnsupported);
  EXPECT_NE(refused.error().message.find(path), std::string::npos);
  EXPECT_NE(refused.error().message.find("no GeoKeys"), std::string::npos) << refused.error().message;
  EXPECT_NE(refused.error().message.find("assume_latlon"), std::string::npos) << refused.error().message;

  const Result<DemGrid> assumed = read_dem(path, {.assume_latlon = true});
  ASSERT_TRUE(assumed.ok()) << assumed.error().message;
  EXPECT_EQ(assumed->width, 6);
  EXPECT_DOUBLE_EQ(assumed->lon_west_deg, 10.0 + 0.5 * 0.25);  // PixelIsArea default: centres half a pixel in
  EXPECT_FLOAT_EQ(assumed->highest().height_m, 300.0f);
}

}  // namespace
}  // namespace svs::terrain
