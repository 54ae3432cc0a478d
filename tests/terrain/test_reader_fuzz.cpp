// Robustness: thousands of random and mutated files through the readers.
// Deterministic (fixed seeds) so a failure reproduces; the property is only
// "an Error, or a grid that is internally consistent" and "no crash" (the
// sanitizer build turns any memory error into a failure).
#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "svs/terrain/dem_readers.h"
#include "temp_dir.h"
#include "test_data.h"
#include "tiff_writer.h"

namespace svs::terrain {
namespace {

void expect_error_or_consistent(const Result<DemGrid>& r, const std::string& path) {
  if (!r.ok()) {
    EXPECT_NE(r.error().message.find(path), std::string::npos) << r.error().message;
    return;
  }
  const DemGrid& g = *r;
  ASSERT_GE(g.width, 2);
  ASSERT_GE(g.height, 2);
  const std::size_t n = static_cast<std::size_t>(g.width) * g.height;
  ASSERT_EQ(g.heights_m.size(), n);
  ASSERT_EQ(g.void_mask.size(), n);
  ASSERT_LE(g.void_count, n);
  for (float h : g.heights_m) ASSERT_TRUE(std::isfinite(h));
  for (float h : g.heights_m) ASSERT_TRUE(plausible_height_m(h)) << h;  // implausible samples are voids
  EXPECT_LE(g.lat_south_deg, g.lat_north_deg);
  EXPECT_LE(g.lon_west_deg, g.lon_east_deg);
}

std::vector<unsigned char> mutate(std::vector<unsigned char> bytes, std::mt19937& rng) {
  const int kind = static_cast<int>(rng() % 4);
  if (kind == 0 && !bytes.empty()) {  // flip a few bytes
    const int flips = 1 + static_cast<int>(rng() % 8);
    for (int k = 0; k < flips; ++k) bytes[rng() % bytes.size()] = static_cast<unsigned char>(rng());
  } else if (kind == 1 && !bytes.empty()) {  // truncate
    bytes.resize(rng() % bytes.size());
  } else if (kind == 2) {  // insert a run of random bytes
    const std::size_t at = bytes.empty() ? 0 : rng() % bytes.size();
    std::vector<unsigned char> run(1 + rng() % 16);
    for (auto& b : run) b = static_cast<unsigned char>(rng());
    bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(at), run.begin(), run.end());
  } else if (!bytes.empty()) {  // overwrite a 16/32-bit field with an extreme value
    const std::size_t at = rng() % bytes.size();
    const unsigned char extreme = (rng() & 1) ? 0xff : 0x00;
    for (std::size_t k = at; k < std::min(bytes.size(), at + 4); ++k) bytes[k] = extreme;
  }
  return bytes;
}

TEST(ReaderFuzz, HgtReaderSurvivesRandomFiles) {
  test::TempDir dir;
  std::mt19937 rng(0x5eed0001);
  const char* names[] = {"N22W160.hgt", "S89E179.hgt", "n00e000.hgt", "X22W160.hgt", "N22W16.hgt"};
  for (int i = 0; i < 2000; ++i) {
    std::size_t size = rng() % 5000;
    if (i % 200 == 0) size = 1201u * 1201u * 2u;  // a few full-size tiles of noise
    std::vector<unsigned char> bytes(size);
    for (auto& b : bytes) b = static_cast<unsigned char>(rng());
    const std::string path = dir.file(names[rng() % 5]);
    test::write_file(path, bytes);
    const Result<DemGrid> r = read_hgt(path);
    expect_error_or_consistent(r, path);
    if (size == 1201u * 1201u * 2u && path.find("N22W160") != std::string::npos) {
      // Right size and name, but noise: about 85 % of the heights are implausible.
      ASSERT_FALSE(r.ok()) << "a tile of random bytes loaded";
      EXPECT_EQ(r.error().code, ErrorCode::kRange) << r.error().message;
    }
  }
}

std::vector<std::vector<unsigned char>> tiff_seeds() {
  std::vector<std::vector<unsigned char>> seeds;
  {
    test::GeoTiffSpec s;
    s.width = 12;
    s.height = 9;
    std::vector<std::int16_t> v(108);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::int16_t>(i % 7 == 0 ? -32768 : 10 * i);
    s.samples = test::to_le_bytes(v);
    s.rows_per_strip = 4;
    s.gdal_nodata = "-32768";
    seeds.push_back(test::make_geotiff(s));
  }
  {
    test::GeoTiffSpec s;
    s.width = 20;
    s.height = 18;
    s.bits_per_sample = 32;
    s.sample_format = 3;
    s.tile_size = 16;
    s.raster_type = 2;
    s.samples = test::to_le_bytes(std::vector<float>(360, 42.0f));
    seeds.push_back(test::make_geotiff(s));
  }
  {
    test::GeoTiffSpec s;
    s.width = 7;
    s.height = 5;
    s.sample_format = 1;
    s.model_type = 0;
    s.samples = test::to_le_bytes(std::vector<std::uint16_t>(35, 900));
    seeds.push_back(test::make_geotiff(s));
  }
  return seeds;
}

TEST(ReaderFuzz, GeoTiffReaderSurvivesMutatedFiles) {
  test::TempDir dir;
  const auto seeds = tiff_seeds();
  // The last seed has no GeoKeys: read as the user who asks for lat/lon would.
  const DemReadOptions latlon{.assume_latlon = true};
  // The seeds themselves are valid.
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    const std::string path = dir.file("seed" + std::to_string(k) + ".tif");
    test::write_file(path, seeds[k]);
    const Result<DemGrid> r = read_geotiff(path, latlon);
    ASSERT_TRUE(r.ok()) << r.error().message;
  }
  std::mt19937 rng(0x5eed0002);
  int accepted = 0;
  for (int i = 0; i < 3000; ++i) {
    std::vector<unsigned char> bytes = seeds[rng() % seeds.size()];
    const int rounds = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < rounds; ++k) bytes = mutate(std::move(bytes), rng);
    const std::string path = dir.file("m.tif");
    test::write_file(path, bytes);
    const Result<DemGrid> r = read_geotiff(path, latlon);
    expect_error_or_consistent(r, path);
    accepted += r.ok();
  }
  // Mutations that only touch sample values keep the file valid.
  EXPECT_GT(accepted, 100);
  EXPECT_LT(accepted, 3000);
}

TEST(ReaderFuzz, GeoTiffReaderSurvivesMutatedRealDirectory) {
  SVS_REQUIRE_SHARED_FILE("dem/mt_fuji_90m.tif");
  std::ifstream in(test::shared_file("dem/mt_fuji_90m.tif"), std::ios::binary);
  const std::vector<unsigned char> original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(original.size(), 1000u);
  // This file keeps its directory and tag values at the end; mutate there and
  // in the 8-byte header (mutating tile data only changes heights).
  const std::size_t tail = 600;
  test::TempDir dir;
  std::mt19937 rng(0x5eed0003);
  for (int i = 0; i < 40; ++i) {
    std::vector<unsigned char> bytes = original;
    const int flips = 1 + static_cast<int>(rng() % 6);
    for (int k = 0; k < flips; ++k) {
      const std::size_t at = (rng() % 8 == 0) ? rng() % 8 : bytes.size() - 1 - rng() % tail;
      bytes[at] = static_cast<unsigned char>(rng());
    }
    const std::string path = dir.file("fuji.tif");
    test::write_file(path, bytes);
    expect_error_or_consistent(read_geotiff(path), path);
  }
}

}  // namespace
}  // namespace svs::terrain
