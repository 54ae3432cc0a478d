// The deferred renderer drawing the chunked-LOD terrain of a pyramid (svs prep
// of the Kauai tile) into its G-buffer: the full pass chain runs on it, the
// view matches the regular-grid renderer's, and the error bound buys detail.
#include <gtest/gtest.h>

#include <filesystem>

#include "image_compare.h"
#include "render_fixture.h"
#include "svs/display/platform.h"
#include "svs/terrain/prep.h"

using namespace svs;
using namespace svs::display;
using namespace svs::test;

namespace {

constexpr int kW = 320;
constexpr int kH = 240;

Result<Image> render_with(Renderer& renderer, const KauaiScene& scene, RenderStats* stats_out) {
  Camera camera(*scene.frame, nullptr);
  camera.set_viewport(kW, kH);
  camera.set_pose(kauai_pose());
  auto stats = renderer.render({.camera = &camera});
  for (int round = 0; stats && stats->chunks_missing > 0 && round < 32; ++round) {
    renderer.wait_for_paging();
    stats = renderer.render({.camera = &camera});
  }
  if (!stats) return stats.error();
  if (stats_out != nullptr) *stats_out = *stats;
  renderer.finish();
  return renderer.read_frame();
}

}  // namespace

TEST(LodRenderer, DrawsThePyramidThroughTheDeferredPasses) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  const auto dir = std::filesystem::path(::testing::TempDir()) / "svs_lod_renderer";
  std::filesystem::create_directories(dir);
  const std::string pyramid = (dir / "kauai.pyr").string();
  terrain::PrepOptions prep;
  prep.horizon_max_distance_m = 8000.0;  // keeps the test quick; AO/shadows still present
  auto summary = terrain::prep_terrain({shared_file("dem/N22W160.hgt")}, pyramid, prep);
  ASSERT_TRUE(summary.ok()) << summary.error().message;

  auto scene = load_kauai(60000);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  auto platform = create_headless_platform();
  ASSERT_TRUE(platform.ok()) << platform.error().message;

  auto grid_renderer = Renderer::create(**platform, kW, kH);
  ASSERT_TRUE(grid_renderer.ok());
  ASSERT_TRUE((*grid_renderer)->set_terrain(scene->mesh, *scene->frame, &scene->dem).ok());
  RenderStats grid_stats;
  auto grid = render_with(**grid_renderer, *scene, &grid_stats);
  ASSERT_TRUE(grid.ok()) << grid.error().message;

  auto lod_renderer = Renderer::create(**platform, kW, kH);
  ASSERT_TRUE(lod_renderer.ok());
  ASSERT_TRUE((*lod_renderer)->set_terrain_pyramid(pyramid, *scene->frame, nullptr, LodSettings{}).ok());
  RenderStats lod_stats;
  auto lod = render_with(**lod_renderer, *scene, &lod_stats);
  ASSERT_TRUE(lod.ok()) << lod.error().message;

  EXPECT_GT(lod_stats.chunks, 10u);
  EXPECT_EQ(lod_stats.chunks_missing, 0u);
  EXPECT_EQ(lod_stats.tile_failures, 0u);
  EXPECT_GT(mean_brightness(*lod), 60.0);
  // The same view: the sky/terrain layout and colours agree; the LOD's finer
  // near terrain (1 px error instead of a 40 km grid's stride) differs in detail only.
  const ImageMatch m = compare_images(*lod, *grid);
  EXPECT_LT(m.mean_error, 0.06) << m;
  std::filesystem::remove_all(dir);
}

TEST(LodRenderer, MissingPyramidIsAnError) {
  auto platform = create_headless_platform();
  ASSERT_TRUE(platform.ok()) << platform.error().message;
  auto renderer = Renderer::create(**platform, 64, 64);
  ASSERT_TRUE(renderer.ok());
  const terrain::LocalFrame frame(terrain::Geodetic{22.1, -159.6, 0.0});
  const Status s = (*renderer)->set_terrain_pyramid("/nonexistent/kauai.pyr", frame, nullptr, LodSettings{});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("/nonexistent/kauai.pyr"), std::string::npos) << s.error().message;
}
