// svs/terrain/simplify.h — a triangulated irregular network (TIN) of a height
// grid with a bounded world error.
//
// Greedy insertion (Garland & Heckbert 1995, "Fast polygonal approximation of
// terrains and height fields"; the algorithm of mapbox/delatin): start with the
// grid's two corner triangles, repeatedly insert the sample with the largest
// vertical error into a Delaunay triangulation, until no sample deviates more
// than max_error_m from the mesh. Then a decimation pass removes every vertex
// whose removal keeps the bound (checked against every sample), which is how
// the result ends up smaller than greedy insertion alone.
#pragma once

#include <cstdint>
#include <vector>

#include "svs/core/result.h"

namespace svs::terrain {

struct HeightfieldTin {
  std::vector<std::uint32_t> vertices;   // grid sample index (row * width + col) per vertex
  std::vector<std::uint32_t> triangles;  // 3 vertex indices each; counter-clockwise with rows drawn downward (as an image)
  double max_error_m = 0.0;              // largest |sample - mesh| over every sample
  std::size_t triangle_count() const { return triangles.size() / 3; }
};

struct SimplifyOptions {
  double max_error_m = 1.0;
  bool decimate = true;  // vertex-removal pass after greedy insertion
};

// heights: width*height row-major. Error kRange for a grid under 2x2.
Result<HeightfieldTin> simplify_heightfield(const std::vector<float>& heights, int width, int height,
                                            const SimplifyOptions& options);

// Largest |sample - mesh| over all samples (rasterises every triangle).
double tin_max_error(const std::vector<float>& heights, int width, int height, const HeightfieldTin& tin);

}  // namespace svs::terrain
