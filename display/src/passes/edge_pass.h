// Silhouettes, ridges/valleys and suggestive contours (shaders/edges.frag).
#pragma once

#include "passes/post_pass.h"

namespace svs::display {

class EdgePass final : public PostPass {
 public:
  static Result<std::unique_ptr<PostPass>> create();
  ForwardRole forward_role() const override { return ForwardRole::kAfter; }
  const char* name() const override { return "edges"; }
  Constants constants(const FrameContext& frame) const override;

 private:
  using PostPass::PostPass;
  void set_uniforms(const FrameContext& frame) override;
};

}  // namespace svs::display
