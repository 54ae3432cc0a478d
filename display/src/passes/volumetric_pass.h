// Light shafts and shadows in the air (shaders/volumetric.frag).
#pragma once

#include "passes/post_pass.h"

namespace svs::display {

// The shafts are integrated at half resolution in prepare(); the pass itself
// applies them per pixel (pointwise: it fuses with the passes before it).
class VolumetricPass final : public PostPass {
 public:
  static Result<std::unique_ptr<PostPass>> create();
  ForwardRole forward_role() const override { return ForwardRole::kDeferredOnly; }
  const char* name() const override { return "volumetric"; }
  bool prepare(const FrameContext& frame) override;

 private:
  VolumetricPass(gl::Program apply, gl::Program shafts) : PostPass(std::move(apply)), shafts_(std::move(shafts)) {}
  void set_uniforms(const FrameContext& frame) override;
  gl::Program shafts_;
  bool sun_in_front_ = false;
  float sun_u_ = 0.0f, sun_v_ = 0.0f;
  GLuint shafts_texture_ = 0;
};

}  // namespace svs::display
