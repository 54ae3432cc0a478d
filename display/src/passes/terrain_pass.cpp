#include "passes/terrain_pass.h"

#include <cmath>
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include <glm/gtc/type_ptr.hpp>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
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
  // Triangles bucketed by the block their first vertex lies in (kBlocks x
  // kBlocks over the mesh's extent), each block with its own copy of its
  // vertices: llvmpipe shades the whole index range of a draw, so a block's
  // indices must not span the rows of the whole mesh.
  constexpr int kBlocks = 16;
  glm::vec2 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const TerrainVertex& v : vertices) {
    lo = glm::min(lo, glm::vec2(v.position[0], v.position[1]));
    hi = glm::max(hi, glm::vec2(v.position[0], v.position[1]));
  }
  const glm::vec2 cell = glm::max((hi - lo) / static_cast<float>(kBlocks), glm::vec2(1e-3f));
  std::vector<std::vector<std::uint32_t>> buckets(kBlocks * kBlocks);
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const TerrainVertex& v = vertices[indices[t]];
    const int bx = std::clamp(static_cast<int>((v.position[0] - lo.x) / cell.x), 0, kBlocks - 1);
    const int by = std::clamp(static_cast<int>((v.position[1] - lo.y) / cell.y), 0, kBlocks - 1);
    auto& b = buckets[static_cast<std::size_t>(by * kBlocks + bx)];
    b.insert(b.end(), indices.begin() + static_cast<std::ptrdiff_t>(t), indices.begin() + static_cast<std::ptrdiff_t>(t) + 3);
  }
  std::vector<TerrainVertex> block_vertices;
  block_vertices.reserve(vertices.size() + vertices.size() / 4);
  std::vector<std::uint32_t> ordered;
  ordered.reserve(indices.size());
  std::vector<std::uint32_t> remap(vertices.size(), std::numeric_limits<std::uint32_t>::max());
  std::vector<std::uint32_t> touched;
  blocks_.clear();
  for (const auto& b : buckets) {
    if (b.empty()) continue;
    Block block;
    block.first = static_cast<GLsizei>(ordered.size());
    block.count = static_cast<GLsizei>(b.size());
    block.lo = glm::vec3(std::numeric_limits<float>::max());
    block.hi = glm::vec3(std::numeric_limits<float>::lowest());
    for (std::uint32_t i : b) {
      if (remap[i] == std::numeric_limits<std::uint32_t>::max()) {
        remap[i] = static_cast<std::uint32_t>(block_vertices.size());
        block_vertices.push_back(vertices[i]);
        touched.push_back(i);
        const glm::vec3 p(vertices[i].position[0], vertices[i].position[1], vertices[i].position[2]);
        block.lo = glm::min(block.lo, p);
        block.hi = glm::max(block.hi, p);
      }
      ordered.push_back(remap[i]);
    }
    for (std::uint32_t i : touched) remap[i] = std::numeric_limits<std::uint32_t>::max();
    touched.clear();
    blocks_.push_back(block);
  }
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(block_vertices.size() * sizeof(TerrainVertex)),
               block_vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(ordered.size() * sizeof(std::uint32_t)),
               ordered.data(), GL_STATIC_DRAW);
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
                              double aircraft_height_m, GLuint program,
                              const std::function<void(GLuint program)>& hook) const {
  if (index_count_ == 0) return 0;
  if (program == 0) program = program_.get();
  const glm::vec3 origin_minus_eye(mesh_origin_enu_ - camera.eye_enu());  // double, then float
  const auto& c = settings.colouring;
  const auto& s = settings.shading;
  auto loc = [program](const char* name) { return glGetUniformLocation(program, name); };
  glUseProgram(program);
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
  const std::array<float, 8> weights = sun_sector_weights(glm::radians(azimuth));
  glUniform4fv(loc("u_sun_weights_0"), 1, weights.data());
  glUniform4fv(loc("u_sun_weights_1"), 1, weights.data() + 4);
  glUniform1f(loc("u_sun_elevation_sin"), static_cast<float>(std::sin(glm::radians(s.sun_elevation_deg))));
  if (hook) hook(program);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(gl::kDepthNearer);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glBindVertexArray(vao_.get());
  // Blocks in the view frustum (a box is out when all its corners are beyond one clip plane), near first.
  const glm::dmat4 vp = camera.projection() * camera.view_rotation();
  const glm::dvec3 shift = mesh_origin_enu_ - camera.eye_enu();
  std::vector<std::pair<double, const Block*>> visible;
  visible.reserve(blocks_.size());
  for (const Block& b : blocks_) {
    int outside[6] = {0, 0, 0, 0, 0, 0};
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 p = shift + glm::dvec3((corner & 1) ? b.hi.x : b.lo.x, (corner & 2) ? b.hi.y : b.lo.y,
                                              (corner & 4) ? b.hi.z : b.lo.z);
      const glm::dvec4 q = vp * glm::dvec4(p, 1.0);
      outside[0] += q.x < -q.w;
      outside[1] += q.x > q.w;
      outside[2] += q.y < -q.w;
      outside[3] += q.y > q.w;
      outside[4] += q.z < -q.w;
      outside[5] += q.z > q.w;
    }
    if (std::find(std::begin(outside), std::end(outside), 8) != std::end(outside)) continue;
    const glm::dvec3 centre = shift + 0.5 * glm::dvec3(b.lo + b.hi);
    visible.emplace_back(glm::dot(centre, centre), &b);
  }
  std::sort(visible.begin(), visible.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::size_t drawn = 0;
  for (const auto& [d2, b] : visible) {
    glDrawElements(GL_TRIANGLES, b->count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(static_cast<std::size_t>(b->first) * sizeof(std::uint32_t)));  // NOLINT: GL's offset-as-pointer
    drawn += static_cast<std::size_t>(b->count) / 3;
  }
  glBindVertexArray(0);
  glDisable(GL_CULL_FACE);
  return drawn;
}

}  // namespace svs::display
