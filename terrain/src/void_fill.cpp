// void_fill.cpp — fill DEM voids from the nearest valid samples in 8 directions.
//
// For every void, the nearest valid sample is looked up along each of the 8
// grid directions (N, NE, E, SE, S, SW, W, NW) and the found heights are
// averaged with weights 1/distance. With weight power 1 a void run between two
// valid samples on one line is filled by exact linear interpolation, which is
// what a pilot expects across a radar-shadow void on a slope.
//
// Cost: each direction is one pass over the grid that carries the last valid
// sample along every line of that direction (O(n), row-major so it stays in
// cache for 3601x3601 tiles). No per-void search.
//
// Voids that see no valid sample in any of the 8 directions (possible when
// valid data is sparse) are filled by repeating the pass with the filled
// samples counted as valid: after one pass every row holding a valid sample is
// complete, so at most two more passes are ever needed.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdint>
#include <vector>

#include "svs/terrain/dem.h"

namespace svs::terrain {
namespace {

struct Direction {
  int dx;  // +1: towards east (increasing column)
  int dy;  // +1: towards south (increasing row)
};

constexpr Direction kDirections[8] = {{1, 0},  {-1, 0}, {0, 1},  {0, -1},
                                      {1, 1},  {1, -1}, {-1, 1}, {-1, -1}};

struct Carry {
  float height_m = 0.0f;
  int position = -1;  // column (horizontal lines) or row (others) of the last valid sample; -1 none
};

// One pass in one direction: adds weight*height and weight of the nearest known
// sample in direction `d` to every unknown cell.
void accumulate_direction(int width, int height, Direction d, double step_length,
                          const std::vector<std::uint8_t>& known, const std::vector<float>& heights,
                          std::vector<float>& weighted_sum, std::vector<float>& weight_sum,
                          std::vector<Carry>& carry) {
  const auto idx = [width](int c, int r) {
    return static_cast<std::size_t>(r) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(c);
  };
  if (d.dy == 0) {
    // Walk each row against the direction so the carried sample is the
    // nearest one lying in direction d.
    for (int r = 0; r < height; ++r) {
      Carry last;
      for (int k = 0; k < width; ++k) {
        const int c = d.dx > 0 ? width - 1 - k : k;
        const std::size_t i = idx(c, r);
        if (known[i]) {
          last = {heights[i], c};
        } else if (last.position >= 0) {
          const auto w = static_cast<float>(1.0 / (std::abs(c - last.position) * step_length));
          weighted_sum[i] += w * last.height_m;
          weight_sum[i] += w;
        }
      }
    }
    return;
  }
  // Lines with a vertical component cross every row once; c*dy - r*dx is
  // constant along a line, so it names the line's slot in `carry`.
  const int offset = width + height;
  carry.assign(static_cast<std::size_t>(2 * offset + 1), Carry{});
  for (int k = 0; k < height; ++k) {
    const int r = d.dy > 0 ? height - 1 - k : k;
    for (int c = 0; c < width; ++c) {
      const std::size_t i = idx(c, r);
      Carry& last = carry[static_cast<std::size_t>(c * d.dy - r * d.dx + offset)];
      if (known[i]) {
        last = {heights[i], r};
      } else if (last.position >= 0) {
        const auto w = static_cast<float>(1.0 / (std::abs(r - last.position) * step_length));
        weighted_sum[i] += w * last.height_m;
        weight_sum[i] += w;
      }
    }
  }
}

}  // namespace

void fill_voids(DemGrid& grid) {
  if (grid.width <= 0 || grid.height <= 0) {
    grid.void_count = 0;
    return;
  }
  const std::size_t n = static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
  assert(grid.heights_m.size() == n);
  grid.heights_m.resize(n, 0.0f);
  if (grid.void_mask.size() != n) grid.void_mask.resize(n, 0);

  std::vector<std::uint8_t> known(n);
  std::size_t unknown = 0;
  for (std::size_t i = 0; i < n; ++i) {
    known[i] = grid.void_mask[i] ? 0 : 1;
    if (!known[i]) {
      ++unknown;
      grid.heights_m[i] = 0.0f;  // never read as a value; also the all-void result
    }
  }
  grid.void_count = unknown;
  if (unknown == 0 || unknown == n) return;  // nothing to do, or nothing to fill from (0 m)

  // Step lengths on the ground, so diagonal and east-west neighbours weigh by
  // true distance (a degree of longitude shrinks with cos(latitude)). Degenerate
  // bounds (synthetic grids) fall back to unit steps.
  const double mid_lat_rad = 0.5 * (grid.lat_north_deg + grid.lat_south_deg) * std::numbers::pi / 180.0;
  double ew = grid.width > 1 ? std::abs(grid.lon_step_deg()) * std::cos(mid_lat_rad) : 0.0;
  double ns = grid.height > 1 ? std::abs(grid.lat_step_deg()) : 0.0;
  if (!(std::isfinite(ew) && ew > 0.0 && std::isfinite(ns) && ns > 0.0)) ew = ns = 1.0;
  // Only their ratio matters to the weights, which are float: scaled so the
  // shorter step is 1, a bogus header's 1e-300-degree spacing cannot make
  // them infinite (and the fill NaN).
  const double shorter = std::min(ew, ns);
  ew /= shorter;
  ns /= shorter;
  if (!(std::isfinite(ew) && std::isfinite(ns) && std::max(ew, ns) < 1e6)) ew = ns = 1.0;

  std::vector<float> weighted_sum(n, 0.0f);
  std::vector<float> weight_sum(n, 0.0f);
  std::vector<Carry> carry;
  while (unknown > 0) {
    for (const Direction d : kDirections) {
      const double step = std::hypot(d.dx * ew, d.dy * ns);
      accumulate_direction(grid.width, grid.height, d, step, known, grid.heights_m, weighted_sum,
                           weight_sum, carry);
    }
    std::size_t still_unknown = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (known[i]) continue;
      if (weight_sum[i] > 0.0f) {
        grid.heights_m[i] = weighted_sum[i] / weight_sum[i];
        known[i] = 1;
      } else {
        ++still_unknown;
      }
      weighted_sum[i] = 0.0f;
      weight_sum[i] = 0.0f;
    }
    assert(still_unknown < unknown && "a pass with valid data always fills something");
    if (still_unknown >= unknown) break;
    unknown = still_unknown;
  }
}

}  // namespace svs::terrain
