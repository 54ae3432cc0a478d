// Grid mesh of the Kauai tile: budget, stride, winding, normals, positions.
#include <cmath>
#include <limits>
#include <memory>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "svs/terrain/dem_readers.h"
#include "svs/terrain/grid_mesh.h"
#include "svs/terrain/procedural.h"
#include "test_data.h"

namespace svs::terrain {
namespace {

constexpr double kSummitLat = 22.058;
constexpr double kSummitLon = -159.498;

class KauaiMesh : public ::testing::Test {
 protected:
  void SetUp() override {
    SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
    if (!dem_) {
      Result<DemGrid> r = read_hgt(test::shared_file("dem/N22W160.hgt"));
      ASSERT_TRUE(r.ok()) << r.error().message;
      dem_ = std::make_unique<DemGrid>(std::move(r).value());
    }
  }
  static const DemGrid& dem() { return *dem_; }
  static inline std::unique_ptr<DemGrid> dem_;
};

std::size_t triangles_at(int col_span, int row_span, int stride) {
  const auto verts = [](int span, int s) { return static_cast<std::size_t>((span + s - 1) / s) + 1; };
  return 2 * (verts(col_span, stride) - 1) * (verts(row_span, stride) - 1);
}

TEST_F(KauaiMesh, RespectsTriangleBudgetWithTheSmallestStride) {
  const LocalFrame frame(Geodetic{kSummitLat, kSummitLon, 0.0});
  GridMeshOptions o;
  o.center_lat_deg = kSummitLat;
  o.center_lon_deg = kSummitLon;
  o.radius_m = 40000.0;
  o.max_triangles = std::numeric_limits<std::size_t>::max();
  Result<GridMesh> full = build_grid_mesh(dem(), frame, o);
  ASSERT_TRUE(full.ok()) << full.error().message;
  EXPECT_EQ(full->stride, 1);
  const int col_span = full->cols - 1;
  const int row_span = full->rows - 1;
  // 40 km each way: ~0.39 deg of longitude, clipped to the tile in latitude.
  EXPECT_NEAR(col_span, 2 * 40000.0 / (103260.0 / 1200.0), 3);
  EXPECT_NEAR(row_span, (kSummitLat + 40000.0 / 110760.0 - 22.0) * 1200.0, 3);

  for (const std::size_t budget : {std::size_t{400000}, std::size_t{100000}, std::size_t{5000}}) {
    o.max_triangles = budget;
    Result<GridMesh> mesh = build_grid_mesh(dem(), frame, o);
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    const int s = mesh->stride;
    EXPECT_LE(mesh->triangle_count(), budget);
    EXPECT_EQ(mesh->triangle_count(), triangles_at(col_span, row_span, s));
    EXPECT_EQ(mesh->triangle_count(), 2u * (mesh->cols - 1) * (mesh->rows - 1));
    if (s > 1) {
      EXPECT_GT(triangles_at(col_span, row_span, s - 1), budget) << "stride " << s << " not minimal";
    }
    EXPECT_EQ(mesh->positions.size(), static_cast<std::size_t>(mesh->cols) * mesh->rows);
    EXPECT_EQ(mesh->normals.size(), mesh->positions.size());
    EXPECT_EQ(mesh->heights_m.size(), mesh->positions.size());
    EXPECT_EQ(mesh->void_flags.size(), mesh->positions.size());
    for (std::uint32_t i : mesh->indices) ASSERT_LT(i, mesh->positions.size());
  }
  o.max_triangles = 400000;
  EXPECT_EQ(build_grid_mesh(dem(), frame, o)->stride, 2);  // 937k at stride 1, 234k at 2
}

TEST_F(KauaiMesh, TrianglesWindCounterClockwiseSeenFromAboveAndNormalsAreUnit) {
  const LocalFrame frame(Geodetic{kSummitLat, kSummitLon, 0.0});
  GridMeshOptions o;
  o.center_lat_deg = kSummitLat;
  o.center_lon_deg = kSummitLon;
  Result<GridMesh> mesh = build_grid_mesh(dem(), frame, o);
  ASSERT_TRUE(mesh.ok());
  std::size_t up = 0;
  for (std::size_t t = 0; t < mesh->triangle_count(); ++t) {
    const glm::vec3 a = mesh->positions[mesh->indices[3 * t]];
    const glm::vec3 b = mesh->positions[mesh->indices[3 * t + 1]];
    const glm::vec3 c = mesh->positions[mesh->indices[3 * t + 2]];
    up += glm::cross(b - a, c - a).z > 0.0f;
  }
  EXPECT_EQ(up, mesh->triangle_count());
  for (const glm::vec3& n : mesh->normals) {
    ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
    ASSERT_GT(n.z, 0.0f);
  }
  // Over the flat ocean far from the origin, the normal is the local vertical,
  // tilted from the origin's +z by the angle between the two verticals.
  std::size_t ocean = mesh->positions.size();
  float farthest = 0.0f;
  for (std::size_t v = 0; v < mesh->positions.size(); ++v) {
    const glm::dvec3 from_frame_origin = mesh->mesh_origin_enu + glm::dvec3(mesh->positions[v]);
    const auto d = static_cast<float>(std::hypot(from_frame_origin.x, from_frame_origin.y));
    if (mesh->heights_m[v] == 0.0f && d > farthest) { farthest = d; ocean = v; }
  }
  ASSERT_LT(ocean, mesh->positions.size());
  const double tilt_rad = std::asin(std::hypot(mesh->normals[ocean].x, mesh->normals[ocean].y));
  EXPECT_NEAR(tilt_rad * 6360000.0, farthest, 0.01 * farthest);
}

TEST_F(KauaiMesh, SummitVertexSitsAtItsEnuPosition) {
  const DemGrid::Extreme top = dem().highest();
  const LocalFrame frame(Geodetic{22.0, -159.5, 0.0});
  GridMeshOptions o;
  o.center_lat_deg = top.lat_deg;
  o.center_lon_deg = top.lon_deg;
  o.radius_m = 2000.0;
  Result<GridMesh> mesh = build_grid_mesh(dem(), frame, o);
  ASSERT_TRUE(mesh.ok());
  ASSERT_EQ(mesh->stride, 1);
  std::size_t best = 0;
  for (std::size_t v = 0; v < mesh->heights_m.size(); ++v)
    if (mesh->heights_m[v] > mesh->heights_m[best]) best = v;
  EXPECT_FLOAT_EQ(mesh->heights_m[best], 1579.0f);
  const glm::dvec3 expected = frame.to_enu(Geodetic{top.lat_deg, top.lon_deg, 1579.0});
  const glm::dvec3 got = mesh->mesh_origin_enu + glm::dvec3(mesh->positions[best]);
  EXPECT_LT(glm::length(got - expected), 0.01);
  // The origin is the window centre on the ellipsoid, so it is close to the summit's foot.
  const glm::dvec3 foot = frame.to_enu(Geodetic{top.lat_deg, top.lon_deg, 0.0});
  EXPECT_LT(glm::length(mesh->mesh_origin_enu - foot), 200.0);
}

TEST_F(KauaiMesh, GeoidRaisesVerticesByTheUndulation) {
  SVS_REQUIRE_SHARED_FILE("geoid/egm84-30.pgm");
  Result<GeoidModel> geoid = GeoidModel::load(test::shared_file("geoid/egm84-30.pgm"));
  ASSERT_TRUE(geoid.ok());
  const DemGrid::Extreme top = dem().highest();
  const LocalFrame frame(Geodetic{top.lat_deg, top.lon_deg, 0.0});
  GridMeshOptions o;
  o.center_lat_deg = top.lat_deg;
  o.center_lon_deg = top.lon_deg;
  o.radius_m = 1000.0;
  Result<GridMesh> plain = build_grid_mesh(dem(), frame, o);
  o.geoid = &*geoid;
  Result<GridMesh> lifted = build_grid_mesh(dem(), frame, o);
  ASSERT_TRUE(plain.ok() && lifted.ok());
  ASSERT_EQ(plain->positions.size(), lifted->positions.size());
  const double n = geoid->undulation_m(top.lat_deg, top.lon_deg);
  const double dz = lifted->positions[0].z - plain->positions[0].z;
  EXPECT_NEAR(dz, n, 0.05);
  EXPECT_EQ(plain->heights_m, lifted->heights_m);  // heights stay orthometric
}

TEST_F(KauaiMesh, WindowMissingTheDemIsRangeError) {
  const LocalFrame frame(Geodetic{0.0, 0.0, 0.0});
  GridMeshOptions o;
  o.center_lat_deg = 21.0;  // Lihue's tile, not this one
  o.center_lon_deg = -159.4;
  o.radius_m = 30000.0;
  Result<GridMesh> mesh = build_grid_mesh(dem(), frame, o);
  ASSERT_FALSE(mesh.ok());
  EXPECT_EQ(mesh.error().code, ErrorCode::kRange);
  o.center_lat_deg = 22.5;
  o.max_triangles = 1;
  EXPECT_FALSE(build_grid_mesh(dem(), frame, o).ok());
}

TEST_F(KauaiMesh, WindowAtTileCornerIsClipped) {
  const LocalFrame frame(Geodetic{23.0, -159.0, 0.0});
  GridMeshOptions o;
  o.center_lat_deg = 23.0;
  o.center_lon_deg = -159.0;
  o.radius_m = 5000.0;
  Result<GridMesh> mesh = build_grid_mesh(dem(), frame, o);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_NEAR(mesh->cols, 5000.0 / (102480.0 / 1200.0) + 1, 2);
  EXPECT_NEAR(mesh->rows, 5000.0 / (110790.0 / 1200.0) + 1, 2);
}

TEST(GridMesh, MeshesTheProceduralTerrain) {
  const DemGrid g = make_procedural_terrain(ProceduralParams{});
  const LocalFrame frame(Geodetic{46.5, 8.0, 0.0});
  GridMeshOptions o;
  o.center_lat_deg = 46.5;
  o.center_lon_deg = 8.0;
  o.radius_m = 100000.0;  // larger than the terrain: the whole grid
  o.max_triangles = 600000;
  Result<GridMesh> mesh = build_grid_mesh(g, frame, o);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_EQ(mesh->stride, 1);
  EXPECT_EQ(mesh->cols, 513);
  EXPECT_EQ(mesh->rows, 513);
}

}  // namespace
}  // namespace svs::terrain
