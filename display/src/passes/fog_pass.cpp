#include "passes/fog_pass.h"

#include <cmath>
#include <memory>

#include <glm/gtc/type_ptr.hpp>

namespace svs::display {

Result<std::unique_ptr<PostPass>> FogPass::create() {
  auto program = build_post_program("fog.frag");
  if (!program) return program.error();
  return std::unique_ptr<PostPass>(new FogPass(std::move(*program)));
}

void FogPass::set_uniforms(const FrameContext& frame) {
  const auto& f = frame.settings->fog;
  glUniform1i(loc("u_layers"), kSurfaceLayers | static_cast<int>(layer_bit(Layer::kSky)));
  glUniform1f(loc("u_density_per_m"), static_cast<float>(f.density_per_km / 1000.0));
  glUniform1f(loc("u_falloff_per_m"), static_cast<float>(f.height_falloff_per_km / 1000.0));
  glUniform1f(loc("u_eye_height_m"), static_cast<float>(frame.eye_height_m));
  glUniform3fv(loc("u_fog_colour"), 1, f.colour.data());
}

}  // namespace svs::display
