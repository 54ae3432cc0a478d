// The chunked-LOD pass through real GL (headless EGL, llvmpipe): a frame of
// the small Kauai pyramid is drawn, covers the view below the horizon, and
// has no pinholes along chunk edges (cracks would show the clear colour).
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "gl/gl_objects.h"
#include "lod_fixture.h"
#include "passes/terrain_lod_pass.h"
#include "svs/display/camera.h"
#include "svs/display/capture.h"
#include "svs/display/platform.h"

namespace svs::display {
namespace {

constexpr int kW = 512, kH = 384;

struct Target {
  gl::Framebuffer fbo;
  gl::Renderbuffer colour, depth;
};

Target make_target() {
  Target t;
  t.fbo = gl::make_framebuffer();
  t.colour = gl::make_renderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, t.colour.get());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kW, kH);
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.colour.get());
  t.depth = gl::make_depth_renderbuffer(kW, kH);
  gl::set_depth_convention();  // the pass draws with the renderer's reversed Z
  return t;
}

Image read_back() {
  Image img;
  img.width = kW;
  img.height = kH;
  std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(kW) * kH * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  img.rgba.resize(bottom_up.size());
  const std::size_t row = static_cast<std::size_t>(kW) * 4;
  for (int y = 0; y < kH; ++y) {
    std::copy_n(bottom_up.data() + static_cast<std::size_t>(kH - 1 - y) * row, row,
                img.rgba.data() + static_cast<std::size_t>(y) * row);
  }
  return img;
}

bool is_clear(const Image& img, int x, int y) {
  const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x)) * 4];
  return p[0] == 255 && p[1] == 0 && p[2] == 255;
}

TEST(TerrainLodPass, DrawsTheSelectionWithoutCracks) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto platform = create_headless_platform();
  ASSERT_TRUE(platform.ok()) << platform.error().message;
  auto p = test::make_small_pyramid();
  ASSERT_TRUE(p);
  auto pass = TerrainLodPass::create();
  ASSERT_TRUE(pass.ok()) << pass.error().message;
  Target target = make_target();
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));

  Camera camera(*p->frame, nullptr);
  camera.set_viewport(kW, kH);
  camera.set_pose({22.16, -159.56, 4500.0, 150.0, -12.0, 0.0});
  terrain::TilePager pager(p->pyramid, *p->frame, {});
  TerrainLodDrawParams params;
  params.tau_px = 1.0;
  terrain::LodSelection sel;
  TerrainLodDrawStats stats;
  for (int frame = 0; frame < 8; ++frame) {  // the pager fills the cache over a few frames
    pager.begin_frame();
    sel = terrain::select_lod(p->tree, make_lod_view(camera), {params.tau_px, true},
                              [&](const terrain::TileKey& k) { return pager.acquire(k) != nullptr; });
    pager.request(sel.missing);
    glViewport(0, 0, kW, kH);
    glClearColor(1.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    stats = pass->draw(camera, {}, sel, pager, params);
    pass->release_unused();
    ASSERT_TRUE(gl::check("lod frame").ok());
    pager.wait_idle();
  }
  glFinish();
  EXPECT_TRUE(sel.missing.empty());
  EXPECT_GT(stats.chunks, 4u);
  EXPECT_EQ(stats.not_uploaded, 0u);
  const Image img = read_back();
  const auto out = std::filesystem::path(::testing::TempDir()) / "terrain_lod_pass.png";
  (void)write_image(out.string(), img);
  std::size_t terrain_px = 0, pinholes = 0;
  for (int y = 2; y + 1 < kH; ++y) {
    for (int x = 1; x + 1 < kW; ++x) {
      if (!is_clear(img, x, y)) {
        ++terrain_px;
        continue;
      }
      const bool h = !is_clear(img, x - 1, y) && !is_clear(img, x + 1, y);
      const bool v = !is_clear(img, x, y - 1) && !is_clear(img, x, y + 1);
      // A notch in the skyline is not a crack: horizontal gaps only count
      // with terrain above them as well.
      if (v || (h && !is_clear(img, x, y - 2))) ++pinholes;
    }
  }
  EXPECT_GT(terrain_px, static_cast<std::size_t>(kW * kH / 4)) << out;
  EXPECT_EQ(pinholes, 0u) << "cracks between chunks, see " << out;
}

}  // namespace
}  // namespace svs::display
