#include "passes/layer_draw.h"

#include <algorithm>
#include <cstddef>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace svs::display {
namespace {
constexpr int kRibbonFloats = 16;  // position 3, tangent 3, colour 4, width 4, side/along 2
constexpr GLint kGBufferUnit = 0;
}  // namespace

void LayerMesh::upload(const layers::Mesh& mesh) {
  if (vao_.get() == 0) {
    vao_ = gl::make_vertex_array();
    vertices_ = gl::make_buffer();
    indices_ = gl::make_buffer();
    glBindVertexArray(vao_.get());
    glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.get());
    const auto stride = static_cast<GLsizei>(sizeof(layers::MeshVertex));
    const std::size_t offsets[] = {offsetof(layers::MeshVertex, position), offsetof(layers::MeshVertex, normal),
                                   offsetof(layers::MeshVertex, radial), offsetof(layers::MeshVertex, colour)};
    const GLint sizes[] = {3, 3, 3, 4};
    for (GLuint i = 0; i < 4; ++i) {
      glEnableVertexAttribArray(i);
      glVertexAttribPointer(i, sizes[i], GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsets[i]));  // NOLINT
    }
  }
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(layers::MeshVertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  count_ = static_cast<GLsizei>(mesh.indices.size());
  origin_ = mesh.origin;
}

Result<LayerDraw> LayerDraw::create() {
  auto mesh = gl::build_program("trajectory_mesh.vert", "trajectory_mesh.frag");
  if (!mesh) return mesh.error();
  auto ribbon = gl::build_program("trajectory_ribbon.vert", "trajectory_ribbon.frag");
  if (!ribbon) return ribbon.error();
  LayerDraw d;
  d.mesh_program_ = std::move(*mesh);
  d.ribbon_program_ = std::move(*ribbon);
  d.ribbon_vao_ = gl::make_vertex_array();
  d.ribbon_vertices_ = gl::make_buffer();
  d.ribbon_indices_ = gl::make_buffer();
  glBindVertexArray(d.ribbon_vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, d.ribbon_vertices_.get());
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, d.ribbon_indices_.get());
  const GLint sizes[] = {3, 3, 4, 4, 2};
  std::size_t offset = 0;
  for (GLuint i = 0; i < 5; ++i) {
    glEnableVertexAttribArray(i);
    glVertexAttribPointer(i, sizes[i], GL_FLOAT, GL_FALSE, kRibbonFloats * sizeof(float),
                          reinterpret_cast<const void*>(offset * sizeof(float)));  // NOLINT: GL's offset-as-pointer
    offset += static_cast<std::size_t>(sizes[i]);
  }
  glBindVertexArray(0);
  if (Status s = gl::check("layer programs"); !s) return s.error();
  return d;
}

void LayerDraw::begin(const FrameContext& frame) {
  frame_ = &frame;
  glActiveTexture(GL_TEXTURE0 + kGBufferUnit);
  glBindTexture(GL_TEXTURE_2D, frame.linear_depth);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(gl::kDepthNearerOrEqual);
  glDisable(GL_CULL_FACE);
}

void LayerDraw::end() {
  glDepthMask(GL_TRUE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
  frame_ = nullptr;
}

void LayerDraw::common_uniforms(const gl::Program& p, const LayerDrawState& state) const {
  const Camera& camera = *frame_->camera;
  glUniformMatrix4fv(gl::uniform(p, "u_view_projection"), 1, GL_FALSE, glm::value_ptr(camera.view_projection_f()));
  glUniform3fv(gl::uniform(p, "u_view_forward"), 1, glm::value_ptr(glm::vec3(camera.forward_enu())));
  glUniform1i(gl::uniform(p, "u_position"), kGBufferUnit);
  glUniform1f(gl::uniform(p, "u_tolerance_m"), state.tolerance_m);
  glUniform1f(gl::uniform(p, "u_tolerance_rel"), state.tolerance_rel);
  glUniform1i(gl::uniform(p, "u_ghost"), static_cast<int>(state.ghost));
  glUniform1f(gl::uniform(p, "u_ghost_opacity"), state.ghost_opacity);
  glUniform2fv(gl::uniform(p, "u_near_fade_m"), 1, glm::value_ptr(state.near_fade_m));
  glDepthMask(state.depth_write ? GL_TRUE : GL_FALSE);
}

std::size_t LayerDraw::mesh(const LayerMesh& mesh, const LayerDrawState& state) {
  if (mesh.empty() || frame_ == nullptr) return 0;
  const gl::Program& p = mesh_program_;
  glUseProgram(p.get());
  common_uniforms(p, state);
  const glm::vec3 origin_minus_eye(mesh.origin() - frame_->camera->eye_enu());  // double, then float
  glUniform3fv(gl::uniform(p, "u_origin_minus_eye"), 1, glm::value_ptr(origin_minus_eye));
  glUniform3fv(gl::uniform(p, "u_sun_direction"), 1, glm::value_ptr(frame_->sun_direction));
  glUniform1f(gl::uniform(p, "u_range_m"), state.range_m);
  glUniform1i(gl::uniform(p, "u_two_sided"), state.two_sided ? 1 : 0);
  glUniform1i(gl::uniform(p, "u_lit"), state.lit ? 1 : 0);
  if (state.cull_back) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);  // the tube's outer wall faces out
  }
  glBindVertexArray(mesh.vao());
  glDrawElements(GL_TRIANGLES, mesh.count(), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glDisable(GL_CULL_FACE);
  return mesh.triangles();
}

std::size_t LayerDraw::ribbons(const std::vector<layers::RibbonSegment>& segments, const LayerDrawState& state) {
  if (segments.empty() || frame_ == nullptr) return 0;
  const Camera& camera = *frame_->camera;
  const glm::dvec3 eye = camera.eye_enu();
  const glm::dvec3 forward = camera.forward_enu();
  const double clip = 1.5 * camera.options().near_m;
  scratch_.clear();
  scratch_indices_.clear();
  for (const auto& seg : segments) {
    glm::dvec3 a = seg.a - eye, b = seg.b - eye;
    double along_a = seg.along_a, along_b = seg.along_b;
    const double da = glm::dot(a, forward), db = glm::dot(b, forward);
    if (da < clip && db < clip) continue;
    if (da < clip || db < clip) {  // clip the part behind the near plane
      const double t = (clip - da) / (db - da);
      const glm::dvec3 q = a + (b - a) * t;
      const double along_q = along_a + (along_b - along_a) * t;
      if (da < clip) {
        a = q;
        along_a = along_q;
      } else {
        b = q;
        along_b = along_q;
      }
    }
    const glm::dvec3 d = b - a;
    if (glm::dot(d, d) < 1e-8) continue;
    const glm::vec3 tangent(glm::normalize(d));
    const auto base = static_cast<std::uint32_t>(scratch_.size() / kRibbonFloats);
    for (int end = 0; end < 2; ++end) {
      const glm::vec3 p(end == 0 ? a : b);
      const auto along = static_cast<float>(end == 0 ? along_a : along_b);
      for (float side : {-1.0f, 1.0f}) {
        scratch_.insert(scratch_.end(), {p.x, p.y, p.z, tangent.x, tangent.y, tangent.z, seg.colour.r, seg.colour.g,
                                         seg.colour.b, seg.colour.a, seg.world_half_m, seg.near_px, seg.far_px,
                                         seg.far_m, side, along});
      }
    }
    scratch_indices_.insert(scratch_indices_.end(), {base, base + 1, base + 2, base + 2, base + 1, base + 3});
  }
  if (scratch_indices_.empty()) return 0;
  const gl::Program& p = ribbon_program_;
  glUseProgram(p.get());
  common_uniforms(p, state);
  glUniform2f(gl::uniform(p, "u_viewport_px"), static_cast<float>(camera.width_px()),
              static_cast<float>(camera.height_px()));
  glUniform1f(gl::uniform(p, "u_pixels_per_radian"), static_cast<float>(camera.pixels_per_radian()));
  glUniform1i(gl::uniform(p, "u_profile"), state.halo_profile ? 1 : 0);
  glUniform2fv(gl::uniform(p, "u_dash_m"), 1, glm::value_ptr(state.dash_m));
  glBindVertexArray(ribbon_vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, ribbon_vertices_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scratch_.size() * sizeof(float)), scratch_.data(),
               GL_STREAM_DRAW);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(scratch_indices_.size() * sizeof(std::uint32_t)),
               scratch_indices_.data(), GL_STREAM_DRAW);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(scratch_indices_.size()), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  return scratch_indices_.size() / 3;
}

}  // namespace svs::display
