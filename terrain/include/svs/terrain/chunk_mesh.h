// svs/terrain/chunk_mesh.h — a pyramid tile as a GPU-ready chunk, and the
// geomorph both the vertex shader (shaders/terrain_lod.vert) and the tests use.
//
// Every chunk is a 33x33 regular grid with SW-NE diagonals at every level, so
// a level's triangulation is an exact refinement of its parent's. Each vertex
// carries two positions: its own ("fine") and where the parent's surface is at
// the same sample ("coarse": the midpoint of the two parent vertices its edge
// or diagonal joins). Drawing mix(fine, coarse, k) slides between the levels.
//
// The morph factor k is per vertex and depends only on the vertex's data and
// its distance to the eye (CDLOD's idea, driven by Ulrich's screen-space
// metric instead of fixed ranges): a vertex whose morph displacement e would
// project to less than tau/4 pixels sits on the coarse surface, one above tau/2
// on its own, smoothly in between (so morphing adds at most tau/2 on screen). Vertices shared by two chunks of one level
// have identical data, so they land on the same point: no cracks. Across a
// level change (the selector keeps it to one level) the finer chunk's edge is
// forced fully coarse and the coarser chunk's edge fully fine, so both edges
// are the same polyline.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/ext/vector_double3.hpp>
#include <glm/vec3.hpp>

#include "svs/terrain/geodesy.h"
#include "svs/terrain/pyramid.h"

namespace svs::terrain {

enum ChunkEdge : int { kEdgeWest = 1, kEdgeEast = 2, kEdgeNorth = 4, kEdgeSouth = 8 };

// 72 bytes, the vertex buffer layout of terrain_lod.vert (locations 0..10).
struct ChunkVertex {
  float position[3];         // fine, ENU metres relative to the chunk origin
  float normal[3];           // unit, scene ENU
  float height_m;            // orthometric, for colour
  float void_flag;           // 1: interpolated over a source void
  float coarse_position[3];  // morph target (parent surface), relative to the chunk origin
  float coarse_height_m;
  float edge_mask;           // ChunkEdge bits of the chunk edges the vertex lies on
  float ambient_occlusion;   // 0 (occluded) .. 1 (open sky)
  std::uint8_t horizons[kTileHorizonAzimuths];  // elevation angle, 0..255 = 0..90 deg; N, NE, E, ... clockwise
  float geo_deg[2];          // latitude, longitude minus the scene origin's (grid lines, G-buffer)
};
static_assert(sizeof(ChunkVertex) == 72);

struct ChunkMesh {
  TileKey key;
  glm::dvec3 origin_enu{0.0};  // scene ENU of the chunk's centre at height 0
  std::vector<ChunkVertex> vertices;  // kTileSamples^2, row-major north -> south
  float geometric_error_m = 0.0f;
  std::size_t bytes() const { return sizeof(ChunkMesh) + vertices.size() * sizeof(ChunkVertex); }
};

// geoid may be null (heights then used as ellipsoidal, like grid_mesh).
ChunkMesh build_chunk_mesh(const TerrainTile& tile, const PyramidInfo& info, const LocalFrame& frame,
                           const GeoidModel* geoid);

// The shared index buffer of every chunk: 32*32*2 triangles, counter-clockwise
// seen from above (+z), uint16.
const std::vector<std::uint16_t>& chunk_indices();

struct MorphParams {
  double pixels_per_radian = 1000.0;  // Camera::pixels_per_radian()
  double tau_px = 1.0;
  int coarser_edges = 0;  // edges whose neighbour is one level coarser: forced k = 1
  int finer_edges = 0;    // edges whose neighbour is one level finer: forced k = 0
  bool morph = true;      // false: draw fine positions only
};

// k in [0, 1] for one vertex; eye_relative_fine = origin - eye + position.
float morph_factor(const ChunkVertex& v, const glm::vec3& eye_relative_fine, const MorphParams& p);

// Where the vertex is drawn, scene ENU (the same arithmetic as the shader).
glm::dvec3 morphed_position_enu(const ChunkMesh& mesh, const ChunkVertex& v, const glm::dvec3& eye_enu,
                                const MorphParams& p);

}  // namespace svs::terrain
