// G-buffer pass for the terrain: colour scheme, normal, eye-relative position,
// horizon-map terms (shaders/gbuffer_terrain.vert|frag).
#pragma once
#include <glm/ext/vector_double3.hpp>

#include "gl/gl_objects.h"
#include "svs/display/camera.h"
#include "svs/display/render_settings.h"
#include "terrain_vertices.h"

namespace svs::display {

class TerrainPass {
 public:
  static Result<TerrainPass> create();
  Status upload(const std::vector<TerrainVertex>& vertices, const std::vector<std::uint32_t>& indices,
                const glm::dvec3& mesh_origin_enu);
  // Draws into the bound G-buffer; returns triangles drawn.
  std::size_t draw(const Camera& camera, const RenderSettings& settings, const glm::vec3& sun_direction,
                   double aircraft_height_m) const;

 private:
  gl::Program program_;
  gl::VertexArray vao_;
  gl::Buffer vertices_;
  gl::Buffer indices_;
  GLsizei index_count_ = 0;
  glm::dvec3 mesh_origin_enu_{0.0};
};

}  // namespace svs::display
