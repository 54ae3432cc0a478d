// Exponential height fog (shaders/fog.frag).
#pragma once

#include "passes/post_pass.h"

namespace svs::display {

class FogPass final : public PostPass {
 public:
  static Result<std::unique_ptr<PostPass>> create();
  const char* name() const override { return "fog"; }

 private:
  using PostPass::PostPass;
  void set_uniforms(const FrameContext& frame) override;
};

}  // namespace svs::display
