// svs/terrain/grid_mesh.h — a regular-grid triangle mesh of a DEM around a point.
//
// The walking-skeleton mesh: the DEM window within radius_m of a centre,
// decimated by a whole stride so the triangle count stays under a budget.
// Positions are local ENU (metres) relative to mesh_origin_enu, in float, so
// the renderer can draw relative to the eye: the double-precision
// mesh_origin_enu minus the eye position goes to the GPU as a float offset.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/ext/vector_double3.hpp>

#include "svs/terrain/dem.h"
#include "svs/terrain/geodesy.h"

namespace svs::terrain {

struct GridMeshOptions {
  double center_lat_deg = 0.0;
  double center_lon_deg = 0.0;
  double radius_m = 40000.0;        // half side of the square window
  std::size_t max_triangles = 400000;
  const GeoidModel* geoid = nullptr;  // orthometric -> ellipsoidal when set
};

struct GridMesh {
  glm::dvec3 mesh_origin_enu{0.0};       // in the LocalFrame given to build
  std::vector<glm::vec3> positions;      // ENU metres relative to mesh_origin_enu
  std::vector<glm::vec3> normals;        // unit, ENU
  std::vector<float> heights_m;          // orthometric height per vertex (for colouring)
  std::vector<std::uint8_t> void_flags;  // 1 where the source was a void
  std::vector<std::uint32_t> indices;    // triangle list
  int stride = 1;                        // DEM samples per mesh step
  int cols = 0, rows = 0;                // vertices per row / rows
  std::size_t triangle_count() const { return indices.size() / 3; }
};

// Error kRange when the window does not overlap the DEM.
// Whether any of the DEM lies within radius_m (a square window) of the point:
// the grid mesh's window test, also the LOD path's "terrain available here".
bool dem_within(const DemGrid& dem, double lat_deg, double lon_deg, double radius_m);

Result<GridMesh> build_grid_mesh(const DemGrid& dem, const LocalFrame& frame,
                                 const GridMeshOptions& options);

}  // namespace svs::terrain
