#include "passes/terrain_lod_pass.h"
#include "passes/terrain_pass.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>

namespace svs::display {

terrain::LodView make_lod_view(const Camera& camera) {
  terrain::LodView v;
  v.eye_enu = camera.eye_enu();
  v.pixels_per_radian = camera.pixels_per_radian();
  v.view_projection = camera.projection() * camera.view_rotation();
  return v;
}

Result<TerrainLodPass> TerrainLodPass::create(const std::string& fragment) {
  auto program = gl::build_program("terrain_lod.vert", fragment);
  if (!program) return program.error();
  TerrainLodPass pass;
  pass.program_ = std::move(*program);
  const auto u = [&](const char* name) { return gl::uniform(pass.program_, name); };
  pass.u_vp_ = u("u_view_projection");
  pass.u_origin_minus_eye_ = u("u_origin_minus_eye");
  pass.u_ppr_ = u("u_pixels_per_radian");
  pass.u_tau_ = u("u_tau_px");
  pass.u_coarser_ = u("u_coarser_edges");
  pass.u_finer_ = u("u_finer_edges");
  pass.u_morph_ = u("u_morph");
  pass.u_sun_ = u("u_sun_direction");
  pass.u_sun_az_ = u("u_sun_azimuth_rad");
  pass.u_sun_sin_ = u("u_sun_elevation_sin");
  pass.u_ambient_ = u("u_ambient");
  pass.u_haze_ = u("u_haze_colour");
  pass.u_haze_distance_ = u("u_haze_distance_m");
  pass.u_shadows_ = u("u_shadows");
  pass.u_view_forward_ = u("u_view_forward");
  const auto& indices = terrain::chunk_indices();
  pass.indices_ = gl::make_buffer();
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, pass.indices_.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint16_t)),
               indices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  pass.index_count_ = static_cast<GLsizei>(indices.size());
  if (Status s = gl::check("terrain LOD pass setup"); !s) return s.error();
  return pass;
}

namespace {

void set_attributes() {
  using V = terrain::ChunkVertex;
  const auto stride = static_cast<GLsizei>(sizeof(V));
  const auto at = [](std::size_t offset) { return reinterpret_cast<const void*>(offset); };
  const auto floats = [&](GLuint loc, GLint n, std::size_t offset) {
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, stride, at(offset));
  };
  floats(0, 3, offsetof(V, position));
  floats(1, 3, offsetof(V, normal));
  floats(2, 1, offsetof(V, height_m));
  floats(3, 1, offsetof(V, void_flag));
  floats(4, 3, offsetof(V, coarse_position));
  floats(5, 1, offsetof(V, coarse_height_m));
  floats(6, 1, offsetof(V, edge_mask));
  floats(7, 1, offsetof(V, ambient_occlusion));
  glEnableVertexAttribArray(8);  // horizon angles, 8 x u8 normalised: 0..1 = 0..90 deg
  glVertexAttribPointer(8, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, at(offsetof(V, horizons)));
  glEnableVertexAttribArray(9);
  glVertexAttribPointer(9, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, at(offsetof(V, horizons) + 4));
  floats(10, 2, offsetof(V, geo_deg));
}

}  // namespace

TerrainLodDrawStats TerrainLodPass::draw(const Camera& camera, const TerrainLodLighting& lighting,
                                         const terrain::LodSelection& selection, terrain::TilePager& pager,
                                         const TerrainLodDrawParams& params, const UniformHook& hook,
                                         GLuint program) {
  TerrainLodDrawStats stats;
  const double az = glm::radians(lighting.sun_azimuth_deg);
  const double el = glm::radians(lighting.sun_elevation_deg);
  const glm::vec3 sun(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el));
  // Another fragment stage (the forward frame's) has its own uniform locations.
  const bool own = program == 0 || program == program_.get();
  if (own) program = program_.get();
  const auto u = [&](const char* name, GLint cached) { return own ? cached : glGetUniformLocation(program, name); };
  const GLint u_vp = u("u_view_projection", u_vp_), u_ppr = u("u_pixels_per_radian", u_ppr_),
              u_tau = u("u_tau_px", u_tau_), u_morph = u("u_morph", u_morph_), u_sun = u("u_sun_direction", u_sun_),
              u_sun_az = u("u_sun_azimuth_rad", u_sun_az_), u_sun_sin = u("u_sun_elevation_sin", u_sun_sin_),
              u_ambient = u("u_ambient", u_ambient_), u_haze = u("u_haze_colour", u_haze_),
              u_haze_distance = u("u_haze_distance_m", u_haze_distance_), u_shadows = u("u_shadows", u_shadows_),
              u_view_forward = u("u_view_forward", u_view_forward_),
              u_origin_minus_eye = u("u_origin_minus_eye", u_origin_minus_eye_),
              u_coarser = u("u_coarser_edges", u_coarser_), u_finer = u("u_finer_edges", u_finer_);
  glUseProgram(program);
  glUniformMatrix4fv(u_vp, 1, GL_FALSE, glm::value_ptr(camera.view_projection_f()));
  glUniform1f(u_ppr, static_cast<float>(camera.pixels_per_radian()));
  glUniform1f(u_tau, static_cast<float>(params.tau_px));
  glUniform1i(u_morph, params.morph ? 1 : 0);
  glUniform3fv(u_sun, 1, glm::value_ptr(sun));
  glUniform1f(u_sun_az, static_cast<float>(az));
  const std::array<float, 8> weights = sun_sector_weights(az);
  glUniform4fv(glGetUniformLocation(program, "u_sun_weights_0"), 1, weights.data());
  glUniform4fv(glGetUniformLocation(program, "u_sun_weights_1"), 1, weights.data() + 4);
  glUniform1f(u_sun_sin, static_cast<float>(std::sin(el)));
  glUniform1f(u_ambient, static_cast<float>(lighting.ambient));
  glUniform3fv(u_haze, 1, glm::value_ptr(lighting.haze_colour));
  glUniform1f(u_haze_distance, static_cast<float>(lighting.haze_distance_m));
  glUniform1i(u_shadows, params.shadows ? 1 : 0);
  glUniform3fv(u_view_forward, 1, glm::value_ptr(glm::vec3(camera.forward_enu())));
  if (hook) hook(program);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(gl::kDepthNearer);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  // Near to far: the early depth test then skips most hidden fragments.
  std::vector<const terrain::SelectedChunk*> order;
  order.reserve(selection.chunks.size());
  for (const terrain::SelectedChunk& c : selection.chunks) order.push_back(&c);
  std::stable_sort(order.begin(), order.end(),
                   [](const auto* a, const auto* b) { return a->distance_m < b->distance_m; });
  for (const terrain::SelectedChunk* chunk : order) {
    const terrain::SelectedChunk& c = *chunk;
    std::shared_ptr<const terrain::ChunkMesh> mesh = pager.acquire(c.key);
    if (!mesh) continue;
    auto it = gpu_.find(c.key);
    if (it == gpu_.end() || it->second.mesh.lock() != mesh) {
      if (stats.uploads >= params.max_uploads) {
        ++stats.not_uploaded;
        continue;
      }
      GpuChunk g;
      g.mesh = mesh;
      g.vao = gl::make_vertex_array();
      g.vertices = gl::make_buffer();
      glBindVertexArray(g.vao.get());
      glBindBuffer(GL_ARRAY_BUFFER, g.vertices.get());
      g.bytes = mesh->vertices.size() * sizeof(terrain::ChunkVertex);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.bytes), mesh->vertices.data(), GL_STATIC_DRAW);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.get());
      set_attributes();
      glBindVertexArray(0);
      it = gpu_.insert_or_assign(c.key, std::move(g)).first;
      ++stats.uploads;
    }
    const glm::vec3 origin_minus_eye(mesh->origin_enu - camera.eye_enu());  // double, then float
    glUniform3fv(u_origin_minus_eye, 1, glm::value_ptr(origin_minus_eye));
    glUniform1i(u_coarser, c.coarser_edges);
    glUniform1i(u_finer, c.finer_edges);
    glBindVertexArray(it->second.vao.get());
    glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_SHORT, nullptr);
    ++stats.chunks;
    stats.triangles += static_cast<std::size_t>(index_count_) / 3;
  }
  glBindVertexArray(0);
  glDisable(GL_CULL_FACE);
  for (const auto& [key, g] : gpu_) stats.gpu_bytes += g.bytes;
  return stats;
}

void TerrainLodPass::release_unused() {
  for (auto it = gpu_.begin(); it != gpu_.end();) {
    it = it->second.mesh.expired() ? gpu_.erase(it) : std::next(it);
  }
}

}  // namespace svs::display
