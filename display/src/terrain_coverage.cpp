#include "svs/display/terrain_coverage.h"

namespace svs::display {

namespace {

struct Summary {
  double fraction = 0.0;
  bool flagged = false;
  double x_px = 0.0, y_px = 0.0;
};

// Share of the frame, and whether (and where) kGapMinCells cells are at least kGapCellShare.
Summary summarise(const std::vector<float>& share, int width_px, int height_px) {
  Summary out;
  constexpr int kCells = TerrainCoverage::kColumns * TerrainCoverage::kRows;
  if (share.size() != static_cast<std::size_t>(kCells)) return out;
  const double cell_w = static_cast<double>(width_px) / TerrainCoverage::kColumns;
  const double cell_h = static_cast<double>(height_px) / TerrainCoverage::kRows;
  double total = 0.0, weight = 0.0, sx = 0.0, sy = 0.0;
  int cells = 0;
  for (int row = 0; row < TerrainCoverage::kRows; ++row) {
    for (int col = 0; col < TerrainCoverage::kColumns; ++col) {
      const double v = share[static_cast<std::size_t>(row * TerrainCoverage::kColumns + col)];
      total += v;
      if (v < TerrainCoverage::kGapCellShare) continue;
      ++cells;
      weight += v;
      sx += v * (col + 0.5) * cell_w;
      sy += v * (row + 0.5) * cell_h;
    }
  }
  out.fraction = total / kCells;
  out.flagged = cells >= TerrainCoverage::kGapMinCells;
  if (out.flagged) {
    out.x_px = sx / weight;
    out.y_px = sy / weight;
  }
  return out;
}

}  // namespace

TerrainCoverage summarise_terrain_coverage(std::vector<float> void_share, int width_px, int height_px,
                                           std::vector<float> beyond_share) {
  TerrainCoverage c;
  const Summary voids = summarise(void_share, width_px, height_px);
  const Summary beyond = summarise(beyond_share, width_px, height_px);
  c.void_share = std::move(void_share);
  c.void_fraction = voids.fraction;
  c.gap = voids.flagged;
  c.gap_x_px = voids.x_px;
  c.gap_y_px = voids.y_px;
  c.beyond_share = std::move(beyond_share);
  c.beyond_fraction = beyond.fraction;
  c.partial = beyond.flagged;
  c.partial_x_px = beyond.x_px;
  c.partial_y_px = beyond.y_px;
  return c;
}

}  // namespace svs::display
