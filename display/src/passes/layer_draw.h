// GL side of the geo-spatial layers: the two programs (world-space triangles,
// pixel-width ribbons), static mesh buffers, and per-draw state (terrain depth
// tolerance, ghosting, fades, dashes). Forward-rendered into the bound output
// framebuffer with alpha blending; the G-buffer position target is the
// terrain depth (shaders/common/layer_depth.glsl).
#pragma once

#include <vector>

#include <glm/vec2.hpp>

#include "gl/gl_objects.h"
#include "layers/layer_geometry.h"
#include "passes/post_pass.h"

namespace svs::display {

struct LayerDrawState {
  float tolerance_m = 2.0f;
  float tolerance_rel = 0.002f;
  GhostStyle ghost = GhostStyle::kOff;
  float ghost_opacity = 0.4f;
  glm::vec2 near_fade_m{0.0f};
  bool depth_write = false;
  // Meshes.
  float range_m = 0.0f;
  bool two_sided = false;
  bool lit = true;
  bool cull_back = false;  // closed meshes seen from inside: the inner wall is not drawn
  // Ribbons.
  bool halo_profile = false;
  glm::vec2 dash_m{0.0f};  // (on, period)
};

class LayerMesh {
 public:
  void upload(const layers::Mesh& mesh);
  bool empty() const { return count_ == 0; }
  std::size_t triangles() const { return static_cast<std::size_t>(count_) / 3; }
  GLuint vao() const { return vao_.get(); }
  GLsizei count() const { return count_; }
  const glm::dvec3& origin() const { return origin_; }

 private:
  gl::VertexArray vao_;
  gl::Buffer vertices_, indices_;
  GLsizei count_ = 0;
  glm::dvec3 origin_{0.0};
};

class LayerDraw {
 public:
  static Result<LayerDraw> create();
  // Common state for this frame's layer draws (blending, the G-buffer's depth).
  void begin(const FrameContext& frame);
  std::size_t mesh(const LayerMesh& mesh, const LayerDrawState& state);
  // Clips the segments at the near plane, uploads them eye-relative, draws.
  std::size_t ribbons(const std::vector<layers::RibbonSegment>& segments, const LayerDrawState& state);
  void end();

 private:
  void common_uniforms(const gl::Program& program, const LayerDrawState& state) const;

  gl::Program mesh_program_, ribbon_program_;
  gl::VertexArray ribbon_vao_;
  gl::Buffer ribbon_vertices_, ribbon_indices_;
  std::vector<float> scratch_;
  std::vector<std::uint32_t> scratch_indices_;
  const FrameContext* frame_ = nullptr;
};

}  // namespace svs::display
