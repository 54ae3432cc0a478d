#include "passes/dof_pass.h"

#include <cmath>
#include <memory>

#include <glm/gtc/type_ptr.hpp>

namespace svs::display {

Result<std::unique_ptr<PostPass>> DofPass::create() {
  auto program = build_post_program("dof.frag");
  if (!program) return program.error();
  return std::unique_ptr<PostPass>(new DofPass(std::move(*program)));
}

void DofPass::set_uniforms(const FrameContext& frame) {
  const auto& d = frame.settings->dof;
  glUniform1f(loc("u_focus_m"), static_cast<float>(d.focus_distance_m));
  glUniform1f(loc("u_range_m"), static_cast<float>(d.focus_range_m));
  glUniform1f(loc("u_max_blur_px"), static_cast<float>(d.max_blur_px));
}

}  // namespace svs::display
