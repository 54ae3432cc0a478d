// svs/terrain/dem.h — a digital elevation model on a regular lat/lon grid.
//
// All readers produce a DemGrid. Heights are orthometric metres (above the
// geoid) as SRTM publishes them. Samples are grid-registered: sample (0,0) is
// exactly at (lat_north_deg, lon_west_deg), sample (width-1, height-1) at
// (lat_south_deg, lon_east_deg); rows run north to south.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "svs/core/result.h"

namespace svs::terrain {

struct DemGrid {
  int width = 0;   // samples per row (west -> east)
  int height = 0;  // rows (north -> south)
  double lat_north_deg = 0.0;
  double lat_south_deg = 0.0;
  double lon_west_deg = 0.0;
  double lon_east_deg = 0.0;
  std::vector<float> heights_m;     // width*height, row-major, voids already filled
  std::vector<std::uint8_t> void_mask;  // 1 where the source had no data (filled here), else 0
  std::size_t void_count = 0;       // number of source voids (filled for display)
  std::size_t implausible_count = 0;  // samples outside the plausible height range, made voids (in void_count)
  std::string source;               // file name or "procedural:<seed>"

  float at(int col, int row) const { return heights_m[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(col)]; }
  double lat_step_deg() const { return (lat_north_deg - lat_south_deg) / (height - 1); }
  double lon_step_deg() const { return (lon_east_deg - lon_west_deg) / (width - 1); }
  double row_lat_deg(int row) const { return lat_north_deg - row * lat_step_deg(); }
  double col_lon_deg(int col) const { return lon_west_deg + col * lon_step_deg(); }
  bool contains(double lat_deg, double lon_deg) const;

  // Bilinear height at a position; Error kRange outside the grid.
  Result<double> sample(double lat_deg, double lon_deg) const;

  // Highest sample and where it is.
  struct Extreme { float height_m; int col; int row; double lat_deg; double lon_deg; };
  Extreme highest() const;
  Extreme lowest() const;
};

// Earth's terrain spans about -430 m (Dead Sea shore) to 8849 m (Everest): a
// height outside [kMinPlausibleHeightM, kMaxPlausibleHeightM] (or not finite)
// is not terrain but a damaged sample, a wrong byte order or not a DEM at all.
inline constexpr double kMinPlausibleHeightM = -500.0;
inline constexpr double kMaxPlausibleHeightM = 9000.0;
// A file with more implausible samples than this fraction is refused.
inline constexpr double kMaxImplausibleFraction = 0.01;
inline bool plausible_height_m(double h) { return h >= kMinPlausibleHeightM && h <= kMaxPlausibleHeightM; }

// The readers' range check, before fill_voids: every non-void sample outside
// the plausible range becomes a void, counted in implausible_count; more than
// kMaxImplausibleFraction of all samples is Error kRange naming `what` (the
// file) and the count.
Status check_height_range(DemGrid& grid, const std::string& what);

// Fills voids (void_mask==1) by interpolation from the nearest valid samples
// in the 8 grid directions (inverse-distance weighted); sets void_count.
// A grid with no valid sample at all is filled with 0.
void fill_voids(DemGrid& grid);

}  // namespace svs::terrain
