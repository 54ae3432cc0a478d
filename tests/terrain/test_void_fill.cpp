// Void filling: 8-direction nearest-valid inverse-distance interpolation.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "svs/terrain/dem.h"

namespace svs::terrain {
namespace {

DemGrid plane_grid(int w, int h) {
  DemGrid g;
  g.width = w;
  g.height = h;
  g.lat_north_deg = 1.0;
  g.lat_south_deg = 0.0;
  g.lon_west_deg = 0.0;
  g.lon_east_deg = 1.0;
  g.heights_m.resize(static_cast<std::size_t>(w) * h);
  g.void_mask.assign(g.heights_m.size(), 0);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) g.heights_m[static_cast<std::size_t>(r) * w + c] = static_cast<float>(10 * c + 5 * r + 100);
  return g;
}

void punch(DemGrid& g, int c0, int r0, int cols, int rows) {
  for (int r = r0; r < r0 + rows; ++r)
    for (int c = c0; c < c0 + cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * g.width + c;
      g.void_mask[i] = 1;
      g.heights_m[i] = -32768.0f;
    }
}

TEST(VoidFill, InteriorHolesInAPlaneAreFilledExactly) {
  // Along each line, 1/d weighting of the two nearest valid samples is linear
  // interpolation; so a plane is reproduced exactly inside any interior hole.
  DemGrid g = plane_grid(50, 40);
  const DemGrid truth = g;
  punch(g, 10, 10, 6, 5);
  punch(g, 30, 20, 1, 1);
  punch(g, 25, 5, 12, 1);
  fill_voids(g);
  EXPECT_EQ(g.void_count, 30u + 1u + 12u);
  for (std::size_t i = 0; i < g.heights_m.size(); ++i) {
    EXPECT_NEAR(g.heights_m[i], truth.heights_m[i], 1e-2) << "cell " << i;
  }
  EXPECT_EQ(g.void_mask[static_cast<std::size_t>(10) * 50 + 10], 1);  // mask keeps the record
}

TEST(VoidFill, HoleOnTheEdgeGetsPlausibleValues) {
  DemGrid g = plane_grid(30, 30);
  punch(g, 0, 0, 4, 4);  // corner: only east, south and south-east see data
  fill_voids(g);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      const float h = g.at(c, r);
      EXPECT_GE(h, 100.0f);          // within the range of the data around it
      EXPECT_LE(h, 100.0f + 10 * 5 + 5 * 5);
    }
}

TEST(VoidFill, AbsurdlySmallSpacingStillGivesFiniteFills) {
  // A bogus GeoTIFF header can claim 1e-300-degree samples: the weights must not overflow.
  DemGrid g = plane_grid(6, 5);
  g.lat_south_deg = 1.0 - 1e-300;
  g.lon_east_deg = 1e-290;
  punch(g, 2, 1, 2, 2);
  fill_voids(g);
  EXPECT_EQ(g.void_count, 4u);
  for (float h : g.heights_m) {
    EXPECT_TRUE(std::isfinite(h));
    EXPECT_GE(h, 100.0f);
    EXPECT_LE(h, 170.0f);
  }
}

TEST(VoidFill, AllVoidGridIsZero) {
  DemGrid g = plane_grid(7, 5);
  punch(g, 0, 0, 7, 5);
  fill_voids(g);
  EXPECT_EQ(g.void_count, 35u);
  for (float h : g.heights_m) EXPECT_EQ(h, 0.0f);
}

TEST(VoidFill, NoVoidsLeavesGridUnchanged) {
  DemGrid g = plane_grid(9, 9);
  const DemGrid before = g;
  fill_voids(g);
  EXPECT_EQ(g.void_count, 0u);
  EXPECT_EQ(g.heights_m, before.heights_m);
}

TEST(VoidFill, SingleValidSampleFloodsTheWholeGrid) {
  // Cells with no valid sample on any of their 8 lines are reached on a later pass.
  DemGrid g = plane_grid(20, 15);
  punch(g, 0, 0, 20, 15);
  g.void_mask[static_cast<std::size_t>(3) * 20 + 4] = 0;
  g.heights_m[static_cast<std::size_t>(3) * 20 + 4] = 321.0f;
  fill_voids(g);
  EXPECT_EQ(g.void_count, 299u);
  for (float h : g.heights_m) EXPECT_FLOAT_EQ(h, 321.0f);
}

TEST(VoidFill, FillsAnSrtm1SizedGridInLinearTime) {
  // 3601x3601 with a 400x400 hole and 1% scattered voids.
  DemGrid g;
  g.width = g.height = 3601;
  g.lat_north_deg = 47.0;
  g.lat_south_deg = 46.0;
  g.lon_west_deg = 8.0;
  g.lon_east_deg = 9.0;
  const std::size_t n = 3601u * 3601u;
  g.heights_m.assign(n, 500.0f);
  g.void_mask.assign(n, 0);
  std::mt19937 rng(7);
  for (std::size_t k = 0; k < n / 100; ++k) g.void_mask[rng() % n] = 1;
  punch(g, 1000, 1000, 400, 400);
  const auto start = std::chrono::steady_clock::now();
  fill_voids(g);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GT(g.void_count, 160000u);
  for (float h : g.heights_m) ASSERT_NEAR(h, 500.0f, 1e-2);
  // Generous: ~0.3 s optimised; sanitizer builds are several times slower.
  EXPECT_LT(seconds, 30.0);
  std::cout << "fill_voids 3601x3601: " << seconds << " s\n";
}

}  // namespace
}  // namespace svs::terrain
