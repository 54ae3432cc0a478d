#include "passes/terrain_pass.h"

#include <cmath>
#include <cstddef>
#include <vector>

#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>

namespace svs::display {
namespace {

// Interleaved vertex: 32 bytes.
struct TerrainVertex {
  float position[3];
  float normal[3];
  float height_m;
  float void_flag;
};

}  // namespace

Result<TerrainPass> TerrainPass::create() {
  auto program = gl::build_program("terrain.vert", "terrain.frag");
  if (!program) return program.error();
  TerrainPass pass;
  pass.program_ = std::move(*program);
  pass.u_vp_ = gl::uniform(pass.program_, "u_view_projection");
  pass.u_origin_minus_eye_ = gl::uniform(pass.program_, "u_origin_minus_eye");
  pass.u_sun_ = gl::uniform(pass.program_, "u_sun_direction");
  pass.u_ambient_ = gl::uniform(pass.program_, "u_ambient");
  pass.u_haze_ = gl::uniform(pass.program_, "u_haze_colour");
  pass.u_haze_distance_ = gl::uniform(pass.program_, "u_haze_distance_m");
  pass.vao_ = gl::make_vertex_array();
  pass.vertices_ = gl::make_buffer();
  pass.indices_ = gl::make_buffer();
  return pass;
}

Status TerrainPass::upload(const terrain::GridMesh& mesh) {
  std::vector<TerrainVertex> vertices(mesh.positions.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const auto& p = mesh.positions[i];
    const auto& n = mesh.normals[i];
    vertices[i] = {{p.x, p.y, p.z}, {n.x, n.y, n.z}, mesh.heights_m[i],
                   static_cast<float>(mesh.void_flags[i])};
  }
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(TerrainVertex)),
               vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  const auto stride = static_cast<GLsizei>(sizeof(TerrainVertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(TerrainVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(TerrainVertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(TerrainVertex, height_m)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(TerrainVertex, void_flag)));
  glBindVertexArray(0);
  index_count_ = static_cast<GLsizei>(mesh.indices.size());
  mesh_origin_enu_ = mesh.mesh_origin_enu;
  return gl::check("terrain upload");
}

std::size_t TerrainPass::draw(const Camera& camera, const Lighting& lighting) const {
  if (index_count_ == 0) return 0;
  const glm::vec3 origin_minus_eye(mesh_origin_enu_ - camera.eye_enu());  // double, then float
  const double az = glm::radians(lighting.sun_azimuth_deg);
  const double el = glm::radians(lighting.sun_elevation_deg);
  const glm::vec3 sun(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el));
  glUseProgram(program_.get());
  glUniformMatrix4fv(u_vp_, 1, GL_FALSE, glm::value_ptr(camera.view_projection_f()));
  glUniform3fv(u_origin_minus_eye_, 1, glm::value_ptr(origin_minus_eye));
  glUniform3fv(u_sun_, 1, glm::value_ptr(sun));
  glUniform1f(u_ambient_, static_cast<float>(lighting.ambient));
  glUniform3fv(u_haze_, 1, glm::value_ptr(lighting.haze_colour));
  glUniform1f(u_haze_distance_, static_cast<float>(lighting.haze_distance_m));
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
