// Sky gradient behind the terrain (full-screen triangle, depth untouched).
#pragma once
#include "gl/gl_objects.h"
#include "svs/display/camera.h"
#include "svs/display/renderer.h"

namespace svs::display {

class SkyPass {
 public:
  static Result<SkyPass> create();
  void draw(const Camera& camera, const Lighting& lighting) const;

 private:
  gl::Program program_;
  gl::VertexArray vao_;
  GLint u_inverse_vp_ = -1, u_zenith_ = -1, u_haze_ = -1;
};

}  // namespace svs::display
