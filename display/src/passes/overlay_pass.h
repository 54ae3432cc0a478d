// 2D symbology overlay, drawn last without depth: filled shapes (a symbol's
// halo along its edges first), then the halo of every line group, then the line
// groups, then text (glyph quads sampling the symbology's atlas, uploaded as a
// texture when the overlay brings a new one, each glyph over its own dilated
// coverage in the halo colour).
#pragma once
#include <memory>
#include <vector>

#include "gl/gl_objects.h"
#include "svs/symbology/overlay.h"

namespace svs::display {

struct OverlayCounts {
  std::size_t segments = 0;
  std::size_t triangles = 0;
  std::size_t glyphs = 0;
};

class OverlayPass {
 public:
  static Result<OverlayPass> create();
  OverlayCounts draw(const symbology::Overlay& overlay, int width_px, int height_px);

 private:
  void upload_atlas(const std::shared_ptr<const symbology::GlyphAtlas>& atlas);
  void draw_lines(const float* xy, std::size_t segments, const symbology::Rgba& rgba, float width_px);

  gl::Program program_;
  gl::Program text_program_;
  gl::VertexArray vao_, text_vao_;
  gl::Buffer buffer_, text_buffer_;
  gl::Texture atlas_texture_;
  std::shared_ptr<const symbology::GlyphAtlas> atlas_;  // the one in atlas_texture_
  std::vector<float> scratch_;
  GLint u_viewport_ = -1, u_colour_ = -1;
  GLint u_text_viewport_ = -1, u_text_colour_ = -1, u_atlas_ = -1, u_text_halo_ = -1, u_text_halo_px_ = -1;
};

}  // namespace svs::display
