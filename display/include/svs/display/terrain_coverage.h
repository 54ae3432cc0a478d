// svs/display/terrain_coverage.h — where the terrain on screen has no data.
//
// DEM voids (SRTM's -32768, cells a mosaic does not cover) are filled for
// display (terrain/src/void_fill.cpp) but keep their void flag: in the mesh
// (GridMesh::void_flags, ChunkVertex::void_flag) and per pixel in the G-buffer
// material (b channel, shaders/common/gbuffer.glsl). The renderer reduces that
// flag to a coarse grid of cells each frame (passes/terrain_coverage_pass);
// this summary decides whether the view shows a database gap, and where, so
// the symbology can say TERRAIN UNAVAILABLE there instead of the interpolated
// (often sea-level) surface passing for terrain.
//
// Where no terrain was drawn at all -- beyond the meshed window or the
// pyramid's resident tiles, outside every DEM -- the sea surface is drawn to
// the true horizon (shaders/common/sea.glsl) and flagged "beyond": the view is
// partial (TERRAIN PARTIAL where it is), since land there would not be shown.
#pragma once

#include <optional>
#include <vector>

namespace svs::display {

struct TerrainCoverage {
  static constexpr int kColumns = 32;
  static constexpr int kRows = 24;
  // The view shows a gap when at least kGapMinCells cells are each at least
  // kGapCellShare void (two 32x32-pixel cells at 1024x768). Smaller voids are
  // the few filled SRTM radar-shadow cells of steep terrain (the Kauai tile has
  // 4279), interpolated from data on every side: counted, not annunciated.
  static constexpr double kGapCellShare = 0.5;
  static constexpr int kGapMinCells = 2;

  std::vector<float> void_share;  // kColumns * kRows, row 0 at the top: share of the cell's pixels on void terrain
  double void_fraction = 0.0;     // of the whole frame
  bool gap = false;               // kGapMinCells or more cells at least kGapCellShare void
  double gap_x_px = 0.0, gap_y_px = 0.0;  // void-weighted centre of the gap cells (when gap)

  // The same for the sea drawn beyond the terrain the display has.
  std::vector<float> beyond_share;
  double beyond_fraction = 0.0;
  bool partial = false;           // kGapMinCells or more cells at least kGapCellShare beyond
  double partial_x_px = 0.0, partial_y_px = 0.0;
};

// From per-cell void and beyond shares (row 0 at the top; beyond may be
// empty: none) and the frame size.
TerrainCoverage summarise_terrain_coverage(std::vector<float> void_share, int width_px, int height_px,
                                           std::vector<float> beyond_share = {});

}  // namespace svs::display
