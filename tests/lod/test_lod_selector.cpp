// Quadtree LOD: screen-space error budget, level balance, parent fallback,
// crack-free geomorphing — all on the real small Kauai pyramid, no GL.
#include <cmath>
#include <map>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "lod_fixture.h"
#include "svs/terrain/chunk_mesh.h"

namespace svs::terrain {
namespace {

using test::make_view;
using test::TestView;

const auto kAllResident = [](const TileKey&) { return true; };

struct Pose {
  double lat, lon, alt_m, heading, pitch;
};
constexpr Pose kPoses[] = {
    {22.10, -159.55, 1800.0, 150.0, -5.0},  // towards the massif
    {22.20, -159.60, 600.0, 180.0, -10.0},  // low over the north coast
    {22.05, -159.50, 2200.0, 0.0, -30.0},   // over the summit, looking down
    {22.15, -159.40, 3000.0, 270.0, 0.0},   // from the east, level
};

TEST(LodSelector, NeverExceedsPixelErrorBudget) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto p = test::make_small_pyramid();
  ASSERT_TRUE(p);
  for (const double tau : {1.0, 2.0, 8.0}) {
    for (const Pose& pose : kPoses) {
      const TestView v = make_view(*p->frame, pose.lat, pose.lon, pose.alt_m, pose.heading, pose.pitch);
      LodOptions o;
      o.tau_px = tau;
      const LodSelection s = select_lod(p->tree, v.view, o, kAllResident);
      ASSERT_FALSE(s.chunks.empty());
      for (const SelectedChunk& c : s.chunks) {
        const LodNode& n = p->tree.nodes()[static_cast<std::size_t>(c.node)];
        // Projected error recomputed here from the node, not taken from the selector.
        const double d = distance_to_box(v.view.eye_enu, n.box_min, n.box_max);
        const double rho = n.geometric_error_m <= 0.0f ? 0.0 : n.geometric_error_m * v.view.pixels_per_radian / d;
        EXPECT_LE(rho, tau) << c.key.to_string() << " at tau " << tau;
        EXPECT_FALSE(c.limited);
      }
    }
  }
}

TEST(LodSelector, CoarserBudgetDrawsFewerChunks) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto p = test::make_small_pyramid();
  ASSERT_TRUE(p);
  const TestView v = make_view(*p->frame, 22.10, -159.55, 1800.0, 150.0, -5.0);
  LodOptions fine, coarse;
  fine.tau_px = 1.0;
  coarse.tau_px = 16.0;
  const auto a = select_lod(p->tree, v.view, fine, kAllResident);
  const auto b = select_lod(p->tree, v.view, coarse, kAllResident);
  EXPECT_GT(a.chunks.size(), b.chunks.size());
  EXPECT_GT(a.culled, 0u);  // behind the camera
}

// Every drawn chunk's same-level neighbours: at most one level apart, and the
// edge flags say which way.
TEST(LodSelector, NeighboursDifferByAtMostOneLevel) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto p = test::make_small_pyramid();
  ASSERT_TRUE(p);
  for (const Pose& pose : kPoses) {
    const TestView v = make_view(*p->frame, pose.lat, pose.lon, pose.alt_m, pose.heading, pose.pitch);
    LodView no_cull = v.view;
    no_cull.cull = false;  // the whole cut, so every neighbour is known
    const LodSelection s = select_lod(p->tree, no_cull, {}, kAllResident);
    const int maxl = p->pyramid->info().max_level;
    // Paint each drawn chunk's level onto the finest grid of tiles.
    const int n = 1 << maxl;
    std::vector<int> level(static_cast<std::size_t>(n * n), -1);
    for (const SelectedChunk& c : s.chunks) {
      const int span = 1 << (maxl - c.key.level);
      for (int y = c.key.y * span; y < std::min(n, (c.key.y + 1) * span); ++y) {
        for (int x = c.key.x * span; x < std::min(n, (c.key.x + 1) * span); ++x) {
          EXPECT_EQ(level[static_cast<std::size_t>(y * n + x)], -1) << "overlap";
          level[static_cast<std::size_t>(y * n + x)] = c.key.level;
        }
      }
    }
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const int l = level[static_cast<std::size_t>(y * n + x)];
        ASSERT_GE(l, 0) << "hole at finest tile " << x << "," << y;
        if (x + 1 < n) {
          EXPECT_LE(std::abs(l - level[static_cast<std::size_t>(y * n + x + 1)]), 1);
        }
        if (y + 1 < n) {
          EXPECT_LE(std::abs(l - level[static_cast<std::size_t>((y + 1) * n + x)]), 1);
        }
      }
    }
  }
}

TEST(LodSelector, DrawsParentUntilChildrenAreResident) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto p = test::make_small_pyramid();
  ASSERT_TRUE(p);
  const TestView v = make_view(*p->frame, 22.10, -159.55, 1800.0, 150.0, -5.0);
  const auto only_coarse = [](const TileKey& k) { return k.level <= 1; };
  const LodSelection s = select_lod(p->tree, v.view, {}, only_coarse);
  ASSERT_FALSE(s.chunks.empty());
  bool any_limited = false;
  for (const SelectedChunk& c : s.chunks) {
    EXPECT_LE(c.key.level, 1);
    any_limited = any_limited || c.limited;
  }
  EXPECT_TRUE(any_limited);
  ASSERT_FALSE(s.missing.empty());
  EXPECT_EQ(s.missing.front().level, 2);  // what the pager should fetch next
  const LodSelection none = select_lod(p->tree, v.view, {}, [](const TileKey&) { return false; });
  EXPECT_TRUE(none.chunks.empty());
  ASSERT_EQ(none.missing.size(), 1u);
  EXPECT_EQ(none.missing.front().level, 0);
}

// ---- geomorphing ----

std::map<std::uint64_t, ChunkMesh> meshes_for(const test::SmallPyramid& p, const LodSelection& s) {
  std::map<std::uint64_t, ChunkMesh> out;
  for (const SelectedChunk& c : s.chunks) {
    auto tile = p.pyramid->read_tile(*p.pyramid->find(c.key));
    EXPECT_TRUE(tile.ok());
    out.emplace(c.key.packed(), build_chunk_mesh(*tile, p.pyramid->info(), *p.frame, nullptr));
  }
  return out;
}

// Drawn position of vertex (i, j) of a chunk.
glm::dvec3 drawn(const ChunkMesh& m, const SelectedChunk& c, int i, int j, const LodView& view, double tau) {
  MorphParams mp;
  mp.pixels_per_radian = view.pixels_per_radian;
  mp.tau_px = tau;
  mp.coarser_edges = c.coarser_edges;
  mp.finer_edges = c.finer_edges;
  return morphed_position_enu(m, m.vertices[static_cast<std::size_t>(j * kTileSamples + i)], view.eye_enu, mp);
}

double point_to_segment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double t = std::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-12), 0.0, 1.0);
  return glm::length(p - (a + t * ab));
}

TEST(Geomorph, SharedEdgeVerticesCoincideAfterMorphing) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto p = test::make_small_pyramid();
  ASSERT_TRUE(p);
  constexpr int N = kTileSamples;
  std::size_t same_level_pairs = 0, cross_level_pairs = 0, morphing_vertices = 0;
  for (const Pose& pose : kPoses) {
    for (const double tau : {1.0, 4.0}) {
      TestView v = make_view(*p->frame, pose.lat, pose.lon, pose.alt_m, pose.heading, pose.pitch);
      v.view.cull = false;
      LodOptions o;
      o.tau_px = tau;
      const LodSelection s = select_lod(p->tree, v.view, o, kAllResident);
      const auto meshes = meshes_for(*p, s);
      std::map<std::uint64_t, const SelectedChunk*> by_key;
      for (const SelectedChunk& c : s.chunks) by_key[c.key.packed()] = &c;
      for (const SelectedChunk& a : s.chunks) {
        const ChunkMesh& ma = meshes.at(a.key.packed());
        for (int j = 0; j < N; ++j) {
          for (int i = 0; i < N; ++i) {
            MorphParams mp;
            mp.pixels_per_radian = v.view.pixels_per_radian;
            mp.tau_px = tau;
            const ChunkVertex& vx = ma.vertices[static_cast<std::size_t>(j * N + i)];
            const float k = morph_factor(vx, glm::vec3(glm::dvec3(vx.position[0], vx.position[1], vx.position[2]) +
                                                       (ma.origin_enu - v.view.eye_enu)), mp);
            if (k > 0.0f && k < 1.0f) ++morphing_vertices;
          }
        }
        // East neighbour at the same level, or the coarser chunk covering it.
        const TileKey east{a.key.level, a.key.x + 1, a.key.y};
        if (auto it = by_key.find(east.packed()); it != by_key.end()) {
          const ChunkMesh& mb = meshes.at(east.packed());
          for (int j = 0; j < N; ++j) {
            const glm::dvec3 pa = drawn(ma, a, N - 1, j, v.view, tau);
            const glm::dvec3 pb = drawn(mb, *it->second, 0, j, v.view, tau);
            EXPECT_LT(glm::length(pa - pb), 0.01) << a.key.to_string() << " row " << j;
          }
          ++same_level_pairs;
        } else if (a.key.level > 0) {
          const TileKey coarse{a.key.level - 1, (a.key.x + 1) / 2, a.key.y / 2};
          auto jt = by_key.find(coarse.packed());
          if (jt == by_key.end() || (a.key.x + 1) % 2 != 0) continue;
          const ChunkMesh& mb = meshes.at(coarse.packed());
          const int row_offset = (a.key.y % 2) * (N - 1) / 2;
          for (int j = 0; j < N; ++j) {
            const glm::dvec3 pa = drawn(ma, a, N - 1, j, v.view, tau);
            const int jb = row_offset + j / 2;
            const glm::dvec3 b0 = drawn(mb, *jt->second, 0, jb, v.view, tau);
            const glm::dvec3 b1 = drawn(mb, *jt->second, 0, std::min(N - 1, jb + 1), v.view, tau);
            EXPECT_LT(point_to_segment(pa, b0, b1), 0.01) << a.key.to_string() << " vs " << coarse.to_string();
          }
          ++cross_level_pairs;
        }
      }
    }
  }
  EXPECT_GT(same_level_pairs, 10u);
  EXPECT_GT(cross_level_pairs, 2u);
  EXPECT_GT(morphing_vertices, 0u);  // the views do exercise partial morphs
}

TEST(Geomorph, FullyCoarseChunkLiesOnItsParentSurface) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto p = test::make_small_pyramid();
  ASSERT_TRUE(p);
  const PyramidInfo& info = p->pyramid->info();
  const TileKey child{2, 1, 2}, parent{1, 0, 1};
  auto ct = p->pyramid->read_tile(*p->pyramid->find(child));
  auto pt = p->pyramid->read_tile(*p->pyramid->find(parent));
  ASSERT_TRUE(ct.ok() && pt.ok());
  const ChunkMesh cm = build_chunk_mesh(*ct, info, *p->frame, nullptr);
  const ChunkMesh pm = build_chunk_mesh(*pt, info, *p->frame, nullptr);
  // Child (x=1,y=2) is the NE quadrant of parent (0,1): child sample (i, j)
  // sits at parent sample (16 + i/2, j/2) when both are even.
  for (int j = 0; j < kTileSamples; j += 2) {
    for (int i = 0; i < kTileSamples; i += 2) {
      const ChunkVertex& c = cm.vertices[static_cast<std::size_t>(j * kTileSamples + i)];
      const ChunkVertex& q = pm.vertices[static_cast<std::size_t>((j / 2) * kTileSamples + 16 + i / 2)];
      const glm::dvec3 a = cm.origin_enu + glm::dvec3(c.coarse_position[0], c.coarse_position[1], c.coarse_position[2]);
      const glm::dvec3 b = pm.origin_enu + glm::dvec3(q.position[0], q.position[1], q.position[2]);
      EXPECT_LT(glm::length(a - b), 0.01);
    }
  }
}

}  // namespace
}  // namespace svs::terrain
