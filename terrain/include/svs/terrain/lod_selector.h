// svs/terrain/lod_selector.h — which pyramid chunks to draw this frame.
//
// Pure: the camera's numbers and the tile index in, a list of chunks out; no
// GL, no file access (residency is asked through a callback). Ulrich's
// screen-space error (Chunked LOD, 2002): a chunk of geometric error delta at
// distance D from the eye projects to rho = delta * K / D pixels, with
// K = viewport_width / (2 tan(hfov / 2)) (Camera::pixels_per_radian). A node
// is refined while rho > tau and all its children are resident; otherwise it
// is drawn, so the parent stays on screen until its children have arrived.
// A balancing pass then makes neighbouring drawn chunks differ by at most one
// level (refining the coarse side when it can, else coarsening the fine side),
// and every drawn chunk gets the edge flags of chunk_mesh.h's stitching.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include <glm/ext/matrix_double4x4.hpp>
#include <glm/ext/vector_double3.hpp>
#include <glm/ext/vector_double4.hpp>

#include "svs/terrain/geodesy.h"
#include "svs/terrain/pyramid.h"

namespace svs::terrain {

struct LodNode {
  TileKey key;
  float geometric_error_m = 0.0f;
  glm::dvec3 box_min{0.0}, box_max{0.0};  // scene ENU, conservative (earth curvature included)
  int parent = -1;
  std::array<int, 4> children{-1, -1, -1, -1};  // NW, NE, SW, SE; -1 where outside the data
};

// The tile index as quadtrees in one scene frame: one per pyramid region,
// each with its own root (select_lod walks them all).
class LodTree {
 public:
  static LodTree build(const Pyramid& pyramid, const LocalFrame& frame, const GeoidModel* geoid);
  // regions[k.region] describes every index entry's grid.
  static LodTree build(const std::vector<PyramidInfo>& regions, const std::vector<TileIndexEntry>& index,
                       const LocalFrame& frame, const GeoidModel* geoid);
  static LodTree build(const PyramidInfo& info, const std::vector<TileIndexEntry>& index, const LocalFrame& frame,
                       const GeoidModel* geoid) {
    return build(std::vector<PyramidInfo>{info}, index, frame, geoid);
  }
  const std::vector<LodNode>& nodes() const { return nodes_; }
  int find(const TileKey& key) const;  // node index or -1
  int root() const { return roots_.empty() ? -1 : roots_.front(); }  // region 0's
  const std::vector<int>& roots() const { return roots_; }           // every region's that has one
  int max_level() const { return max_level_; }                       // over all regions

 private:
  struct RegionTable {
    std::vector<std::vector<int>> by_level;  // dense tables per level
    std::vector<int> tiles_x;
  };
  std::vector<LodNode> nodes_;
  std::vector<RegionTable> regions_;
  std::vector<int> roots_;
  int max_level_ = 0;
};

struct LodView {
  glm::dvec3 eye_enu{0.0};
  double pixels_per_radian = 1000.0;  // K
  // Eye-relative view-projection (Camera::projection() * view_rotation());
  // chunks whose box is outside its frustum are not drawn.
  glm::dmat4 view_projection{1.0};
  bool cull = true;
};

struct LodOptions {
  double tau_px = 1.0;
  bool balance = true;
};

struct SelectedChunk {
  TileKey key;
  int node = -1;
  double distance_m = 0.0;          // eye to the chunk's box
  double projected_error_px = 0.0;  // geometric_error * K / distance
  int coarser_edges = 0;            // ChunkEdge bits: neighbour one level coarser
  int finer_edges = 0;              // neighbour one level finer
  bool limited = false;             // wanted finer but children not resident (or kept coarse for balance)
};

struct LodSelection {
  std::vector<SelectedChunk> chunks;  // to draw
  std::vector<TileKey> missing;       // non-resident tiles the view wants, coarse and near first
  std::size_t nodes_visited = 0;
  std::size_t culled = 0;
};

using Residency = std::function<bool(const TileKey&)>;

// Distance from a point to an axis-aligned box (0 inside).
double distance_to_box(const glm::dvec3& p, const glm::dvec3& lo, const glm::dvec3& hi);

LodSelection select_lod(const LodTree& tree, const LodView& view, const LodOptions& options,
                        const Residency& resident);

// Tiles the view at `view` would want with everything resident (for prefetch).
std::vector<TileKey> wanted_tiles(const LodTree& tree, const LodView& view, const LodOptions& options);

}  // namespace svs::terrain
