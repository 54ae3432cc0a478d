// Geo-referenced grid draped on the terrain (shaders/grid.frag).
#pragma once

#include "passes/post_pass.h"

namespace svs::display {

class GridPass final : public PostPass {
 public:
  static Result<std::unique_ptr<PostPass>> create();
  const char* name() const override { return "grid"; }
  Constants constants(const FrameContext& frame) const override;

 private:
  using PostPass::PostPass;
  void set_uniforms(const FrameContext& frame) override;
};

}  // namespace svs::display
