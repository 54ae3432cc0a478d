#include "svs/display/renderer.h"

#include <algorithm>
#include <optional>

#include "gl/gl_objects.h"
#include "passes/overlay_pass.h"
#include "passes/sky_pass.h"
#include "passes/terrain_pass.h"

namespace svs::display {

struct Renderer::Impl {
  Platform* platform = nullptr;
  int width = 0;
  int height = 0;
  gl::Framebuffer fbo;
  gl::Renderbuffer colour;
  gl::Renderbuffer depth;
  std::optional<SkyPass> sky;
  std::optional<TerrainPass> terrain;
  std::optional<OverlayPass> overlay;
  Lighting lighting;
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(Platform& platform, int width_px, int height_px) {
  auto impl = std::make_unique<Impl>();
  impl->platform = &platform;
  impl->width = width_px;
  impl->height = height_px;

  // Offscreen target: RGBA8 + 24-bit depth. Every frame renders here; a window
  // gets a blit, a capture a readback, so both paths show identical pixels.
  impl->fbo = gl::make_framebuffer();
  impl->colour = gl::make_renderbuffer();
  impl->depth = gl::make_renderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, impl->colour.get());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_px, height_px);
  glBindRenderbuffer(GL_RENDERBUFFER, impl->depth.get());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width_px, height_px);
  glBindFramebuffer(GL_FRAMEBUFFER, impl->fbo.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, impl->colour.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, impl->depth.get());
  const GLenum fb_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (fb_status != GL_FRAMEBUFFER_COMPLETE) {
    return make_error(ErrorCode::kPlatform, "offscreen framebuffer incomplete (" +
                                                std::to_string(width_px) + "x" +
                                                std::to_string(height_px) + ")");
  }
  auto sky = SkyPass::create();
  if (!sky) return sky.error();
  impl->sky.emplace(std::move(*sky));
  auto terrain_pass = TerrainPass::create();
  if (!terrain_pass) return terrain_pass.error();
  impl->terrain.emplace(std::move(*terrain_pass));
  auto overlay = OverlayPass::create();
  if (!overlay) return overlay.error();
  impl->overlay.emplace(std::move(*overlay));
  if (Status s = gl::check("renderer setup"); !s) return s.error();
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

int Renderer::width_px() const { return impl_->width; }
int Renderer::height_px() const { return impl_->height; }

Status Renderer::set_terrain(const terrain::GridMesh& mesh) { return impl_->terrain->upload(mesh); }
void Renderer::set_lighting(const Lighting& lighting) { impl_->lighting = lighting; }

Result<RenderStats> Renderer::render(const Camera& camera, const symbology::Overlay* overlay,
                                     bool draw_terrain) {
  RenderStats stats;
  glBindFramebuffer(GL_FRAMEBUFFER, impl_->fbo.get());
  glViewport(0, 0, impl_->width, impl_->height);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (draw_terrain) {
    impl_->sky->draw(camera, impl_->lighting);
    stats.triangles = impl_->terrain->draw(camera, impl_->lighting);
  }
  if (overlay != nullptr) {
    stats.overlay_segments = impl_->overlay->draw(*overlay, impl_->width, impl_->height);
  }
  if (Status s = gl::check("frame"); !s) return s.error();
  return stats;
}

void Renderer::finish() { glFinish(); }

Status Renderer::present() {
  if (!impl_->platform->has_window()) return {};
  glBindFramebuffer(GL_READ_FRAMEBUFFER, impl_->fbo.get());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, impl_->width, impl_->height, 0, 0, impl_->width, impl_->height,
                    GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, impl_->fbo.get());
  if (Status s = gl::check("present blit"); !s) return s;
  return impl_->platform->present();
}

Result<Image> Renderer::read_frame() {
  Image image;
  image.width = impl_->width;
  image.height = impl_->height;
  const std::size_t row = static_cast<std::size_t>(impl_->width) * 4;
  std::vector<std::uint8_t> bottom_up(row * static_cast<std::size_t>(impl_->height));
  glBindFramebuffer(GL_FRAMEBUFFER, impl_->fbo.get());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, impl_->width, impl_->height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  if (Status s = gl::check("read frame"); !s) return s.error();
  image.rgba.resize(bottom_up.size());
  for (int y = 0; y < impl_->height; ++y) {  // GL rows are bottom-up
    std::copy_n(bottom_up.data() + static_cast<std::size_t>(impl_->height - 1 - y) * row, row,
                image.rgba.data() + static_cast<std::size_t>(y) * row);
  }
  return image;
}

}  // namespace svs::display
