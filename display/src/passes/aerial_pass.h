// Aerial perspective and the matching sky from the atmosphere LUTs (shaders/aerial.frag).
#pragma once

#include "passes/post_pass.h"

namespace svs::display {

class AerialPass final : public PostPass {
 public:
  static Result<std::unique_ptr<PostPass>> create();
  const char* name() const override { return "aerial"; }

 private:
  using PostPass::PostPass;
  void set_uniforms(const FrameContext& frame) override;
};

}  // namespace svs::display
