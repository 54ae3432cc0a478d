// 2D symbology overlay: line groups in pixels, drawn last without depth.
#pragma once
#include <vector>

#include "gl/gl_objects.h"
#include "svs/symbology/overlay.h"

namespace svs::display {

class OverlayPass {
 public:
  static Result<OverlayPass> create();
  std::size_t draw(const symbology::Overlay& overlay, int width_px, int height_px);

 private:
  gl::Program program_;
  gl::VertexArray vao_;
  gl::Buffer buffer_;
  std::vector<float> scratch_;
  GLint u_viewport_ = -1, u_colour_ = -1;
};

}  // namespace svs::display
