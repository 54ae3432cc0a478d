#include "passes/aerial_pass.h"

#include <cmath>
#include <memory>

#include <glm/gtc/type_ptr.hpp>

namespace svs::display {

Result<std::unique_ptr<PostPass>> AerialPass::create() {
  auto program = build_post_program("aerial.frag");
  if (!program) return program.error();
  return std::unique_ptr<PostPass>(new AerialPass(std::move(*program)));
}

void AerialPass::set_uniforms(const FrameContext& frame) {
  const auto& a = frame.settings->aerial;
  glUniform1i(loc("u_layers"), kSurfaceLayers | static_cast<int>(layer_bit(Layer::kSky)));
  bind_texture(6, frame.atmosphere_inscatter, "u_inscatter");
  bind_texture(7, frame.atmosphere_transmittance, "u_transmittance");
  bind_texture(8, frame.atmosphere_sky, "u_sky");
  glUniform3fv(loc("u_sun_direction"), 1, glm::value_ptr(frame.sun_direction));
  glUniform1f(loc("u_sun_intensity"), static_cast<float>(a.sun_intensity));
  glUniform1f(loc("u_exposure"), static_cast<float>(a.exposure));
  glUniform1f(loc("u_max_distance_m"), static_cast<float>(frame.atmosphere_max_distance_m));
  glUniform1f(loc("u_mie_g"), static_cast<float>(frame.atmosphere_mie_g));
}

}  // namespace svs::display
