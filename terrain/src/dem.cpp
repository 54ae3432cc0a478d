// dem.cpp — queries on a grid-registered DEM (see dem.h for the registration).
#include "svs/terrain/dem.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace svs::terrain {

Status check_height_range(DemGrid& grid, const std::string& what) {
  const std::size_t cells = grid.heights_m.size();
  if (grid.void_mask.size() != cells) grid.void_mask.assign(cells, 0);
  std::size_t implausible = 0;
  for (std::size_t i = 0; i < cells; ++i) {
    if (grid.void_mask[i] == 0 && !plausible_height_m(grid.heights_m[i])) {
      grid.void_mask[i] = 1;
      ++implausible;
    }
  }
  grid.implausible_count = implausible;
  if (cells > 0 && static_cast<double>(implausible) > kMaxImplausibleFraction * static_cast<double>(cells)) {
    char why[256];
    std::snprintf(why, sizeof why,
                  ": %zu of %zu samples (%.1f %%) are outside the plausible height range %.0f..%.0f m (more than "
                  "%.0f %% is refused): not a DEM, damaged, or the wrong byte order",
                  implausible, cells, 100.0 * static_cast<double>(implausible) / static_cast<double>(cells),
                  kMinPlausibleHeightM, kMaxPlausibleHeightM, 100.0 * kMaxImplausibleFraction);
    return make_error(ErrorCode::kRange, what + why);
  }
  return {};
}

bool DemGrid::contains(double lat_deg, double lon_deg) const {
  return width >= 2 && height >= 2 && lat_deg >= lat_south_deg && lat_deg <= lat_north_deg &&
         lon_deg >= lon_west_deg && lon_deg <= lon_east_deg;
}

Result<double> DemGrid::sample(double lat_deg, double lon_deg) const {
  if (!contains(lat_deg, lon_deg) ||
      heights_m.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    return make_error(ErrorCode::kRange, "DEM " + source + ": position " + std::to_string(lat_deg) +
                                             ", " + std::to_string(lon_deg) + " is outside the grid");
  }
  const double col_f = std::clamp((lon_deg - lon_west_deg) / lon_step_deg(), 0.0, width - 1.0);
  const double row_f = std::clamp((lat_north_deg - lat_deg) / lat_step_deg(), 0.0, height - 1.0);
  // The last cell is addressed from its left/top corner so that col0+1 stays inside.
  const int col0 = std::min(static_cast<int>(col_f), width - 2);
  const int row0 = std::min(static_cast<int>(row_f), height - 2);
  const double fx = col_f - col0;
  const double fy = row_f - row0;
  const double top = at(col0, row0) * (1.0 - fx) + at(col0 + 1, row0) * fx;
  const double bottom = at(col0, row0 + 1) * (1.0 - fx) + at(col0 + 1, row0 + 1) * fx;
  return top * (1.0 - fy) + bottom * fy;
}

namespace {

template <typename Better>
DemGrid::Extreme find_extreme(const DemGrid& grid, Better better) {
  DemGrid::Extreme best{0.0f, -1, -1, 0.0, 0.0};
  const std::size_t n = std::min(grid.heights_m.size(),
                                 static_cast<std::size_t>(std::max(grid.width, 0)) *
                                     static_cast<std::size_t>(std::max(grid.height, 0)));
  std::size_t best_index = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (best_index == n || better(grid.heights_m[i], grid.heights_m[best_index])) best_index = i;
  }
  if (best_index == n) return best;  // empty grid: col/row -1
  best.height_m = grid.heights_m[best_index];
  best.col = static_cast<int>(best_index % static_cast<std::size_t>(grid.width));
  best.row = static_cast<int>(best_index / static_cast<std::size_t>(grid.width));
  best.lat_deg = grid.row_lat_deg(best.row);
  best.lon_deg = grid.col_lon_deg(best.col);
  return best;
}

}  // namespace

DemGrid::Extreme DemGrid::highest() const {
  return find_extreme(*this, [](float a, float b) { return a > b; });
}

DemGrid::Extreme DemGrid::lowest() const {
  return find_extreme(*this, [](float a, float b) { return a < b; });
}

}  // namespace svs::terrain
