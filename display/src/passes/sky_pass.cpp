#include "passes/sky_pass.h"

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

namespace svs::display {

Result<SkyPass> SkyPass::create() {
  auto program = gl::build_program("sky.vert", "sky.frag");
  if (!program) return program.error();
  SkyPass pass;
  pass.program_ = std::move(*program);
  pass.vao_ = gl::make_vertex_array();
  pass.u_inverse_vp_ = gl::uniform(pass.program_, "u_inverse_view_projection");
  pass.u_zenith_ = gl::uniform(pass.program_, "u_zenith_colour");
  pass.u_haze_ = gl::uniform(pass.program_, "u_haze_colour");
  return pass;
}

void SkyPass::draw(const Camera& camera, const Lighting& lighting) const {
  const glm::mat4 inverse_vp(glm::inverse(camera.projection() * camera.view_rotation()));
  glUseProgram(program_.get());
  glUniformMatrix4fv(u_inverse_vp_, 1, GL_FALSE, glm::value_ptr(inverse_vp));
  glUniform3fv(u_zenith_, 1, glm::value_ptr(lighting.zenith_colour));
  glUniform3fv(u_haze_, 1, glm::value_ptr(lighting.haze_colour));
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glBindVertexArray(vao_.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
}

}  // namespace svs::display
