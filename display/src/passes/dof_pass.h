// Depth of field around a focus distance (shaders/dof.frag).
#pragma once

#include "passes/post_pass.h"

namespace svs::display {

// The blur is gathered at half resolution from the previous colour, then
// blended per pixel by its circle of confusion.
class DofPass final : public PostPass {
 public:
  static Result<std::unique_ptr<PostPass>> create();
  void run(const FrameContext& frame, GLuint input_colour) override;
  const char* name() const override { return "dof"; }
  bool pointwise() const override { return false; }  // reads the colour around the pixel

 private:
  DofPass(gl::Program apply, gl::Program blur) : PostPass(std::move(apply)), blur_(std::move(blur)) {}
  void set_uniforms(const FrameContext& frame) override;
  gl::Program blur_;
  GLuint blur_texture_ = 0;
};

}  // namespace svs::display
