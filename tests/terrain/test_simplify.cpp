// TIN simplification: bounded world error, full coverage, fewer triangles
// than delatin's reference at the same bound.
#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "svs/terrain/simplify.h"
#include "svs/terrain/terrain_rgb.h"
#include "test_data.h"

namespace svs::terrain {
namespace {

double covered_area(const HeightfieldTin& tin, int width) {
  double area = 0.0;
  const auto w = static_cast<std::uint32_t>(width);
  for (std::size_t t = 0; t < tin.triangles.size(); t += 3) {
    const auto p = [&](int k) {
      const std::uint32_t s = tin.vertices[tin.triangles[t + static_cast<std::size_t>(k)]];
      return std::pair<double, double>(s % w, s / w);
    };
    const auto [ax, ay] = p(0);
    const auto [bx, by] = p(1);
    const auto [cx, cy] = p(2);
    area += 0.5 * std::abs((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
  }
  return area;
}

TEST(Simplify, FujiMeshStaysWithinBoundAndBeatsDelatinCount) {
  SVS_REQUIRE_SHARED_FILE("dem/fuji_terrain_rgb.png");
  TerrainRgbOptions o;
  o.backfill_to_odd = true;
  auto dem = read_terrain_rgb(test::shared_file("dem/fuji_terrain_rgb.png"), o);
  ASSERT_TRUE(dem.ok());
  SimplifyOptions so;
  so.max_error_m = 10.0;
  auto tin = simplify_heightfield(dem->heights_m, dem->width, dem->height, so);
  ASSERT_TRUE(tin.ok()) << tin.error().message;
  EXPECT_LE(tin->max_error_m, 10.0);
  EXPECT_LE(tin_max_error(dem->heights_m, dem->width, dem->height, *tin), 10.0);
  EXPECT_DOUBLE_EQ(covered_area(*tin, dem->width), 512.0 * 512.0);  // no holes, no overlaps
  EXPECT_LT(tin->triangle_count(), 53771u);  // delatin at 10 m (issue 3)
}

TEST(Simplify, FlatGridIsTwoTriangles) {
  std::vector<float> h(17 * 9, 100.0f);
  auto tin = simplify_heightfield(h, 17, 9, {});
  ASSERT_TRUE(tin.ok());
  EXPECT_EQ(tin->triangle_count(), 2u);
  EXPECT_EQ(tin->vertices.size(), 4u);
}

TEST(Simplify, ZeroErrorReproducesEverySample) {
  std::vector<float> h(9 * 9);
  for (std::size_t i = 0; i < h.size(); ++i) h[i] = static_cast<float>((i * 7919) % 13);
  SimplifyOptions so;
  so.max_error_m = 0.0;
  auto tin = simplify_heightfield(h, 9, 9, so);
  ASSERT_TRUE(tin.ok());
  EXPECT_EQ(tin->max_error_m, 0.0);
  EXPECT_DOUBLE_EQ(covered_area(*tin, 9), 64.0);
}

TEST(Simplify, RejectsDegenerateGrid) {
  auto tin = simplify_heightfield({1.0f}, 1, 1, {});
  ASSERT_FALSE(tin.ok());
  EXPECT_EQ(tin.error().code, ErrorCode::kRange);
}

}  // namespace
}  // namespace svs::terrain
