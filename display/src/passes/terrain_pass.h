// G-buffer pass for the terrain: colour scheme, normal, eye-relative position,
// horizon-map terms (shaders/gbuffer_terrain.vert|frag).
#pragma once
#include <array>
#include <cmath>
#include <functional>

#include <glm/ext/vector_double3.hpp>

#include "gl/gl_objects.h"
#include "svs/display/camera.h"
#include "svs/display/render_settings.h"
#include "terrain_vertices.h"

namespace svs::display {

// Weights of the horizon map's 8 azimuths (N, NE, ..., NW) that give the
// horizon in the sun's azimuth: the two neighbouring ones, linearly.
inline std::array<float, 8> sun_sector_weights(double azimuth_rad) {
  constexpr double kSector = 6.283185307179586 / 8.0;
  double sector = std::fmod(azimuth_rad / kSector, 8.0);
  if (sector < 0.0) sector += 8.0;
  const int i0 = static_cast<int>(std::floor(sector)) & 7;
  const auto f = static_cast<float>(sector - std::floor(sector));
  std::array<float, 8> w{};
  w[static_cast<std::size_t>(i0)] = 1.0f - f;
  w[static_cast<std::size_t>((i0 + 1) & 7)] += f;
  return w;
}

class TerrainPass {
 public:
  static Result<TerrainPass> create();
  Status upload(const std::vector<TerrainVertex>& vertices, const std::vector<std::uint32_t>& indices,
                const glm::dvec3& mesh_origin_enu);
  // Draws into the bound framebuffer with the G-buffer program, or with
  // another fragment stage over gbuffer_terrain.vert (the forward frame's);
  // hook sets that program's own uniforms. Returns triangles drawn.
  std::size_t draw(const Camera& camera, const RenderSettings& settings, const glm::vec3& sun_direction,
                   double aircraft_height_m, GLuint program = 0,
                   const std::function<void(GLuint program)>& hook = {}) const;

 private:
  // The mesh in square blocks of triangles, each a contiguous index range with
  // its bounding box: blocks outside the view frustum are not drawn (the
  // vertex stage runs on the CPU under llvmpipe, and most of a window around
  // the eye is behind or beside it), the rest near to far (early depth test).
  struct Block {
    GLsizei first = 0, count = 0;  // indices
    glm::vec3 lo{0.0f}, hi{0.0f};  // mesh-origin-relative
  };
  std::vector<Block> blocks_;
  gl::Program program_;
  gl::VertexArray vao_;
  gl::Buffer vertices_;
  gl::Buffer indices_;
  GLsizei index_count_ = 0;
  glm::dvec3 mesh_origin_enu_{0.0};
};

}  // namespace svs::display
