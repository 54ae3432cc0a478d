// Reduces the G-buffer's void flag (material.b on terrain) to a
// TerrainCoverage grid: one RGBA8 texel per cell of a small target, read back
// after the frame has finished (no stall inside the frame).
#pragma once

#include "gbuffer.h"
#include "gl/gl_objects.h"
#include "svs/display/terrain_coverage.h"

namespace svs::display {

class TerrainCoveragePass {
 public:
  static Result<TerrainCoveragePass> create();
  // Runs over the G-buffer just drawn; leaves the previous framebuffer unbound.
  void run(const GBuffer& gbuffer);
  // The forward frame: the void flag is bit 2 of the colour target's layer byte.
  void run_packed(GLuint colour_texture, int width_px, int height_px);
  // Nothing in view has data-gap status when the terrain was not drawn.
  void clear() { measured_ = false; }
  // The last run's cells (call after Renderer::finish to avoid waiting).
  Result<TerrainCoverage> read(int width_px, int height_px);

 private:
  gl::Program program_;
  gl::VertexArray vao_;
  gl::Texture target_;
  gl::Framebuffer fbo_;
  void draw(GLuint texture, bool packed, int width_px, int height_px);
  GLint u_material_ = -1, u_size_ = -1, u_packed_ = -1;
  bool measured_ = false;
};

}  // namespace svs::display
