// DEM mosaics: adjacent tiles on one lattice, shared edges kept once, no seam.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "svs/terrain/dem_readers.h"
#include "svs/terrain/mosaic.h"
#include "temp_dir.h"
#include "test_data.h"

namespace svs::terrain {
namespace {

void write_hgt(const std::string& path, const DemGrid& g) {
  std::vector<unsigned char> raw(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height) * 2);
  for (std::size_t i = 0; i < g.heights_m.size(); ++i) {
    const auto v = static_cast<std::int16_t>(g.void_mask[i] ? -32768 : std::lround(g.heights_m[i]));
    raw[2 * i] = static_cast<unsigned char>(static_cast<std::uint16_t>(v) >> 8);
    raw[2 * i + 1] = static_cast<unsigned char>(static_cast<std::uint16_t>(v) & 0xff);
  }
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fwrite(raw.data(), 1, raw.size(), f);
  std::fclose(f);
}

TEST(Mosaic, TwoAdjacentHgtTilesHaveNoSeam) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto west = read_hgt(test::shared_file("dem/N22W160.hgt"));
  ASSERT_TRUE(west.ok()) << west.error().message;
  // Its east neighbour N22W159: the real tile mirrored east-west, so the two
  // share their edge column exactly as real SRTM neighbours do.
  DemGrid east = *west;
  for (int r = 0; r < east.height; ++r) {
    for (int c = 0; c < east.width; ++c) {
      const std::size_t d = static_cast<std::size_t>(r) * 1201 + static_cast<std::size_t>(c);
      const std::size_t s = static_cast<std::size_t>(r) * 1201 + static_cast<std::size_t>(1200 - c);
      east.heights_m[d] = west->heights_m[s];
      east.void_mask[d] = 0;
    }
  }
  test::TempDir dir;
  write_hgt(dir.file("N22W159.hgt"), east);
  auto mosaic = read_dem_mosaic({test::shared_file("dem/N22W160.hgt"), dir.file("N22W159.hgt")});
  ASSERT_TRUE(mosaic.ok()) << mosaic.error().message;
  EXPECT_EQ(mosaic->width, 2401);  // the shared column once
  EXPECT_EQ(mosaic->height, 1201);
  EXPECT_DOUBLE_EQ(mosaic->lon_west_deg, -160.0);
  EXPECT_DOUBLE_EQ(mosaic->lon_east_deg, -158.0);
  // Heights continuous across the edge: the steps at column 1200 are no
  // larger than the source tile's own steps near its edge, and every sample
  // matches its source tile.
  double worst_edge_step = 0.0, worst_inner_step = 0.0;
  for (int r = 0; r < 1201; ++r) {
    EXPECT_NEAR(mosaic->at(1200, r), west->at(1200, r), 0.5);  // the east copy went through int16
    EXPECT_NEAR(mosaic->at(1700, r), east.at(500, r), 0.5);
    EXPECT_FLOAT_EQ(mosaic->at(300, r), west->at(300, r));
    worst_edge_step = std::max({worst_edge_step, static_cast<double>(std::abs(mosaic->at(1201, r) - mosaic->at(1200, r))),
                                static_cast<double>(std::abs(mosaic->at(1200, r) - mosaic->at(1199, r)))});
    for (int c = 1190; c < 1200; ++c) {  // the source tile's own steps near its edge
      worst_inner_step = std::max(worst_inner_step, static_cast<double>(std::abs(west->at(c + 1, r) - west->at(c, r))));
    }
  }
  EXPECT_LE(worst_edge_step, worst_inner_step + 1e-3);
  // Sampling straddling the seam is continuous: bilinear heights just west and
  // just east of the edge meridian converge.
  for (const double lat : {22.05, 22.1, 22.2, 22.5}) {
    const double step = 1.0 / 1200.0;
    const double a = *mosaic->sample(lat, -159.0 - 1e-6 * step);
    const double b = *mosaic->sample(lat, -159.0 + 1e-6 * step);
    EXPECT_NEAR(a, b, 0.01) << lat;
  }
}

TEST(Mosaic, SplitGridReassemblesExactly) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto full = read_hgt(test::shared_file("dem/N22W160.hgt"));
  ASSERT_TRUE(full.ok());
  const auto cut = [&](int c0, int c1) {
    DemGrid g;
    g.width = c1 - c0 + 1;
    g.height = full->height;
    g.lat_north_deg = full->lat_north_deg;
    g.lat_south_deg = full->lat_south_deg;
    g.lon_west_deg = full->col_lon_deg(c0);
    g.lon_east_deg = full->col_lon_deg(c1);
    g.source = "cut";
    for (int r = 0; r < g.height; ++r) {
      for (int c = c0; c <= c1; ++c) {
        g.heights_m.push_back(full->at(c, r));
        g.void_mask.push_back(full->void_mask[static_cast<std::size_t>(r) * 1201 + static_cast<std::size_t>(c)]);
      }
    }
    return g;
  };
  auto mosaic = mosaic_dems({cut(600, 1200), cut(0, 600)});
  ASSERT_TRUE(mosaic.ok()) << mosaic.error().message;
  ASSERT_EQ(mosaic->width, 1201);
  double worst = 0.0;
  for (std::size_t i = 0; i < full->heights_m.size(); ++i) {
    worst = std::max(worst, static_cast<double>(std::abs(mosaic->heights_m[i] - full->heights_m[i])));
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_EQ(mosaic->void_count, full->void_count);
}

TEST(Mosaic, RejectsDifferentSpacing) {
  DemGrid a, b;
  a.width = a.height = 3;
  a.lat_north_deg = 1, a.lat_south_deg = 0, a.lon_west_deg = 0, a.lon_east_deg = 1;
  a.heights_m.assign(9, 0.0f);
  b = a;
  b.width = b.height = 5;
  b.heights_m.assign(25, 0.0f);
  auto m = mosaic_dems({a, b});
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().code, ErrorCode::kUnsupported);
}

}  // namespace
}  // namespace svs::terrain
