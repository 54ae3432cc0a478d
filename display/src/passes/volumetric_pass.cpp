#include "passes/volumetric_pass.h"

#include <cmath>
#include <memory>

#include <glm/gtc/type_ptr.hpp>

namespace svs::display {

Result<std::unique_ptr<PostPass>> VolumetricPass::create() {
  auto program = build_post_program("volumetric.frag");
  if (!program) return program.error();
  return std::unique_ptr<PostPass>(new VolumetricPass(std::move(*program)));
}

void VolumetricPass::set_uniforms(const FrameContext& frame) {
  const auto& v = frame.settings->volumetric;
  // The sun's screen position: project a point far along the sun direction.
  double x = 0.0, y = 0.0;
  const bool in_front = frame.camera->project(frame.camera->eye_enu() + 1.0e6 * glm::dvec3(frame.sun_direction), x, y);
  glUniform1i(loc("u_sun_in_front"), in_front);
  glUniform2f(loc("u_sun_uv"), static_cast<float>(x / frame.camera->width_px()),
              static_cast<float>(1.0 - y / frame.camera->height_px()));
  glUniform1f(loc("u_strength"), static_cast<float>(v.strength));
  glUniform1i(loc("u_samples"), static_cast<GLint>(v.samples));
  glUniform1f(loc("u_decay"), static_cast<float>(v.decay));
  glUniform3f(loc("u_light_colour"), 1.0f, 0.92f, 0.75f);
}

}  // namespace svs::display
