// mosaic.cpp — DEM grids on one lattice (see mosaic.h).
#include "svs/terrain/mosaic.h"

#include <algorithm>
#include <cmath>

#include "svs/terrain/dem_readers.h"

namespace svs::terrain {

Result<DemGrid> mosaic_dems(const std::vector<DemGrid>& grids) {
  if (grids.empty()) return make_error(ErrorCode::kRange, "mosaic: no input grids");
  if (grids.size() == 1) return grids.front();
  const DemGrid& first = grids.front();
  const double lat_step = first.lat_step_deg();
  const double lon_step = first.lon_step_deg();
  DemGrid out;
  out.lat_north_deg = first.lat_north_deg;
  out.lat_south_deg = first.lat_south_deg;
  out.lon_west_deg = first.lon_west_deg;
  out.lon_east_deg = first.lon_east_deg;
  for (const DemGrid& g : grids) {
    if (g.width < 2 || g.height < 2 ||
        g.heights_m.size() != static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height)) {
      return make_error(ErrorCode::kRange, "mosaic: grid " + g.source + " is empty or inconsistent");
    }
    if (std::abs(g.lat_step_deg() - lat_step) > 1e-6 * lat_step ||
        std::abs(g.lon_step_deg() - lon_step) > 1e-6 * lon_step) {
      return make_error(ErrorCode::kUnsupported,
                        "mosaic: " + g.source + " has a different sample spacing than " + first.source +
                            " (resample first)");
    }
    const double col_offset = (g.lon_west_deg - first.lon_west_deg) / lon_step;
    const double row_offset = (first.lat_north_deg - g.lat_north_deg) / lat_step;
    if (std::abs(col_offset - std::round(col_offset)) > 1e-3 ||
        std::abs(row_offset - std::round(row_offset)) > 1e-3) {
      return make_error(ErrorCode::kUnsupported,
                        "mosaic: " + g.source + " is not on the lattice of " + first.source);
    }
    out.lat_north_deg = std::max(out.lat_north_deg, g.lat_north_deg);
    out.lat_south_deg = std::min(out.lat_south_deg, g.lat_south_deg);
    out.lon_west_deg = std::min(out.lon_west_deg, g.lon_west_deg);
    out.lon_east_deg = std::max(out.lon_east_deg, g.lon_east_deg);
  }
  out.width = static_cast<int>(std::lround((out.lon_east_deg - out.lon_west_deg) / lon_step)) + 1;
  out.height = static_cast<int>(std::lround((out.lat_north_deg - out.lat_south_deg) / lat_step)) + 1;
  // Recompute the edges from whole steps so every input sample lands exactly.
  out.lon_east_deg = out.lon_west_deg + (out.width - 1) * lon_step;
  out.lat_south_deg = out.lat_north_deg - (out.height - 1) * lat_step;
  const std::size_t n = static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height);
  std::vector<float> sum(n, 0.0f);
  std::vector<std::uint8_t> valid_count(n, 0);
  std::vector<std::uint8_t> covered(n, 0);
  for (const DemGrid& g : grids) {
    const int c0 = static_cast<int>(std::lround((g.lon_west_deg - out.lon_west_deg) / lon_step));
    const int r0 = static_cast<int>(std::lround((out.lat_north_deg - g.lat_north_deg) / lat_step));
    const bool has_mask = g.void_mask.size() == g.heights_m.size();
    for (int r = 0; r < g.height; ++r) {
      for (int c = 0; c < g.width; ++c) {
        const std::size_t src = static_cast<std::size_t>(r) * static_cast<std::size_t>(g.width) +
                                static_cast<std::size_t>(c);
        const std::size_t dst = static_cast<std::size_t>(r + r0) * static_cast<std::size_t>(out.width) +
                                static_cast<std::size_t>(c + c0);
        covered[dst] = 1;
        if (has_mask && g.void_mask[src]) continue;
        // Shared edge samples: equal in SRTM; averaged in case a source differs.
        sum[dst] += g.heights_m[src];
        if (valid_count[dst] < 255) ++valid_count[dst];
      }
    }
  }
  out.heights_m.resize(n);
  out.void_mask.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (valid_count[i] > 0) {
      out.heights_m[i] = sum[i] / valid_count[i];
    } else {
      out.void_mask[i] = 1;
    }
  }
  for (const DemGrid& g : grids) out.implausible_count += g.implausible_count;
  out.source = "mosaic:";
  for (std::size_t i = 0; i < grids.size(); ++i) out.source += (i ? "+" : "") + grids[i].source;
  fill_voids(out);
  (void)covered;
  return out;
}

Result<DemGrid> read_dem_mosaic(const std::vector<std::string>& paths, const DemReadOptions& options) {
  std::vector<DemGrid> grids;
  grids.reserve(paths.size());
  for (const std::string& p : paths) {
    auto g = read_dem(p, options);
    if (!g) return g.error();
    grids.push_back(std::move(*g));
  }
  if (grids.size() == 1) return std::move(grids.front());
  return mosaic_dems(grids);
}

}  // namespace svs::terrain
