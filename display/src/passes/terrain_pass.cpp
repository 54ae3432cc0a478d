#include "passes/terrain_pass.h"

#include <cmath>
#include <cstddef>

#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>

#include "svs/core/units.h"

namespace svs::display {

Result<TerrainPass> TerrainPass::create() {
  auto program = gl::build_program("gbuffer_terrain.vert", "gbuffer_terrain.frag");
  if (!program) return program.error();
  TerrainPass pass;
  pass.program_ = std::move(*program);
  pass.vao_ = gl::make_vertex_array();
  pass.vertices_ = gl::make_buffer();
  pass.indices_ = gl::make_buffer();
  return pass;
}

Status TerrainPass::upload(const std::vector<TerrainVertex>& vertices, const std::vector<std::uint32_t>& indices,
                           const glm::dvec3& mesh_origin_enu) {
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(TerrainVertex)), vertices.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
               indices.data(), GL_STATIC_DRAW);
  const auto stride = static_cast<GLsizei>(sizeof(TerrainVertex));
  struct Attribute {
    GLint size;
    std::size_t offset;
  };
  const Attribute attributes[] = {
      {3, offsetof(TerrainVertex, position)}, {3, offsetof(TerrainVertex, normal)},
      {1, offsetof(TerrainVertex, height_m)}, {1, offsetof(TerrainVertex, void_flag)},
      {2, offsetof(TerrainVertex, geo_deg)},  {4, offsetof(TerrainVertex, horizon)},
      {4, offsetof(TerrainVertex, horizon) + 4 * sizeof(float)}};
  for (GLuint i = 0; i < std::size(attributes); ++i) {
    glEnableVertexAttribArray(i);
    glVertexAttribPointer(i, attributes[i].size, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(attributes[i].offset));
  }
  glBindVertexArray(0);
  index_count_ = static_cast<GLsizei>(indices.size());
  mesh_origin_enu_ = mesh_origin_enu;
  return gl::check("terrain upload");
}

std::size_t TerrainPass::draw(const Camera& camera, const RenderSettings& settings, const glm::vec3& sun_direction,
                              double aircraft_height_m) const {
  if (index_count_ == 0) return 0;
  const glm::vec3 origin_minus_eye(mesh_origin_enu_ - camera.eye_enu());  // double, then float
  const auto& c = settings.colouring;
  const auto& s = settings.shading;
  auto loc = [this](const char* name) { return gl::uniform(program_, name); };
  glUseProgram(program_.get());
  glUniformMatrix4fv(loc("u_view_projection"), 1, GL_FALSE, glm::value_ptr(camera.view_projection_f()));
  glUniform3fv(loc("u_origin_minus_eye"), 1, glm::value_ptr(origin_minus_eye));
  glUniform1i(loc("u_scheme"), static_cast<int>(c.scheme));
  glUniform1f(loc("u_aircraft_height_m"), static_cast<float>(aircraft_height_m));
  glUniform1f(loc("u_red_below_m"), static_cast<float>(c.red_below_ft * units::kFeetToMetres));
  glUniform1f(loc("u_yellow_below_m"), static_cast<float>(c.yellow_below_ft * units::kFeetToMetres));
  glUniform3fv(loc("u_view_forward"), 1, glm::value_ptr(glm::vec3(camera.forward_enu())));
  glUniform3fv(loc("u_sun_direction"), 1, glm::value_ptr(sun_direction));
  double azimuth = std::fmod(s.sun_azimuth_deg, 360.0);
  if (azimuth < 0.0) azimuth += 360.0;
  glUniform1f(loc("u_sun_azimuth_rad"), static_cast<float>(glm::radians(azimuth)));
  glUniform1f(loc("u_sun_elevation_sin"), static_cast<float>(std::sin(glm::radians(s.sun_elevation_deg))));
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glBindVertexArray(vao_.get());
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glDisable(GL_CULL_FACE);
  return static_cast<std::size_t>(index_count_) / 3;
}

}  // namespace svs::display
