// Shaded terrain: Lambert + hypsometric colour, drawn relative to the eye.
#pragma once
#include <glm/ext/vector_double3.hpp>

#include "gl/gl_objects.h"
#include "svs/display/camera.h"
#include "svs/display/renderer.h"
#include "svs/terrain/grid_mesh.h"

namespace svs::display {

class TerrainPass {
 public:
  static Result<TerrainPass> create();
  Status upload(const terrain::GridMesh& mesh);
  std::size_t draw(const Camera& camera, const Lighting& lighting) const;  // triangles drawn

 private:
  gl::Program program_;
  gl::VertexArray vao_;
  gl::Buffer vertices_;
  gl::Buffer indices_;
  GLsizei index_count_ = 0;
  glm::dvec3 mesh_origin_enu_{0.0};
  GLint u_vp_ = -1, u_origin_minus_eye_ = -1, u_sun_ = -1, u_ambient_ = -1, u_haze_ = -1,
        u_haze_distance_ = -1;
};

}  // namespace svs::display
