// grid_mesh.cpp — regular-grid mesh of a DEM window (see grid_mesh.h).
//
// Every vertex goes through LocalFrame::to_enu in double precision: earth
// curvature (~80 m of drop at 32 km) and the convergence of meridians are in
// the positions, not approximated by a flat grid. Only the final offset from
// mesh_origin_enu becomes float.
//
// Heights: DEM samples are orthometric (EGM96 for SRTM). With a geoid the
// vertex height is ellipsoidal (H + N) as LocalFrame expects; without one the
// orthometric height is used as if it were ellipsoidal, an error of |N|
// (up to ~100 m, ~10-50 m in most places) that the caller is expected to
// annunciate (DESIGN.md: "say so when not").
#include "svs/terrain/grid_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "svs/core/units.h"

namespace svs::terrain {
namespace {

// Vertices along one axis covering `span` sample steps with a stride: the
// last vertex is clamped onto the window edge, so the mesh always covers the
// whole window (its last step may be shorter).
std::size_t vertex_count(int span, int stride) {
  return static_cast<std::size_t>((span + stride - 1) / stride) + 1;
}

std::size_t triangles_for(int col_span, int row_span, int stride) {
  return 2 * (vertex_count(col_span, stride) - 1) * (vertex_count(row_span, stride) - 1);
}

}  // namespace

bool dem_within(const DemGrid& dem, double lat_deg, double lon_deg, double radius_m) {
  const double half_lat_deg = radius_m / units::metres_per_deg_lat(lat_deg);
  const double half_lon_deg = radius_m / units::metres_per_deg_lon(lat_deg);
  return !(lat_deg - half_lat_deg > dem.lat_north_deg || lat_deg + half_lat_deg < dem.lat_south_deg ||
           lon_deg + half_lon_deg < dem.lon_west_deg || lon_deg - half_lon_deg > dem.lon_east_deg);
}

Result<GridMesh> build_grid_mesh(const DemGrid& dem, const LocalFrame& frame,
                                 const GridMeshOptions& options) {
  const auto fail = [&](const std::string& why) {
    return make_error(ErrorCode::kRange, "grid mesh of " + dem.source + ": " + why);
  };
  if (dem.width < 2 || dem.height < 2 ||
      dem.heights_m.size() != static_cast<std::size_t>(dem.width) * static_cast<std::size_t>(dem.height)) {
    return fail("DEM is empty or inconsistent");
  }
  if (!(options.radius_m > 0.0) || !std::isfinite(options.radius_m) ||
      !std::isfinite(options.center_lat_deg) || !std::isfinite(options.center_lon_deg) ||
      std::abs(options.center_lat_deg) >= 90.0) {
    return fail("bad centre or radius");
  }
  if (options.max_triangles < 2) return fail("triangle budget below 2");

  // ---- window in sample indices, widened outward to whole samples, clipped ----
  const double half_lat_deg = options.radius_m / units::metres_per_deg_lat(options.center_lat_deg);
  const double half_lon_deg = options.radius_m / units::metres_per_deg_lon(options.center_lat_deg);
  const double lat_top = options.center_lat_deg + half_lat_deg;
  const double lat_bottom = options.center_lat_deg - half_lat_deg;
  const double lon_left = options.center_lon_deg - half_lon_deg;
  const double lon_right = options.center_lon_deg + half_lon_deg;
  if (!dem_within(dem, options.center_lat_deg, options.center_lon_deg, options.radius_m)) {
    return fail("window around " + std::to_string(options.center_lat_deg) + ", " +
                std::to_string(options.center_lon_deg) + " does not overlap the DEM");
  }
  const double lat_step = dem.lat_step_deg();
  const double lon_step = dem.lon_step_deg();
  const auto clamp_index = [](double v, int last) {
    return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(last)));
  };
  const int row_first = clamp_index(std::floor((dem.lat_north_deg - lat_top) / lat_step), dem.height - 1);
  const int row_last = clamp_index(std::ceil((dem.lat_north_deg - lat_bottom) / lat_step), dem.height - 1);
  const int col_first = clamp_index(std::floor((lon_left - dem.lon_west_deg) / lon_step), dem.width - 1);
  const int col_last = clamp_index(std::ceil((lon_right - dem.lon_west_deg) / lon_step), dem.width - 1);
  const int col_span = col_last - col_first;
  const int row_span = row_last - row_first;
  if (col_span < 1 || row_span < 1) return fail("window overlaps the DEM by less than one cell");

  // ---- smallest whole stride within the budget ----
  int stride = 1;
  const int max_stride = std::max(col_span, row_span);
  while (stride < max_stride && triangles_for(col_span, row_span, stride) > options.max_triangles) {
    ++stride;
  }
  if (triangles_for(col_span, row_span, stride) > options.max_triangles) {
    return fail("cannot meet a budget of " + std::to_string(options.max_triangles) + " triangles");
  }

  GridMesh mesh;
  mesh.stride = stride;
  const std::size_t cols = vertex_count(col_span, stride);
  const std::size_t rows = vertex_count(row_span, stride);
  if (cols * rows > std::numeric_limits<std::uint32_t>::max()) return fail("too many vertices");
  mesh.cols = static_cast<int>(cols);
  mesh.rows = static_cast<int>(rows);
  const auto sample_col = [&](std::size_t k) { return std::min(col_first + static_cast<int>(k) * stride, col_last); };
  const auto sample_row = [&](std::size_t k) { return std::min(row_first + static_cast<int>(k) * stride, row_last); };

  // The origin is the window's centre on the ellipsoid: positions then stay
  // within +-radius in float (mm precision at 40 km).
  const double centre_lat = 0.5 * (dem.row_lat_deg(row_first) + dem.row_lat_deg(row_last));
  const double centre_lon = 0.5 * (dem.col_lon_deg(col_first) + dem.col_lon_deg(col_last));
  mesh.mesh_origin_enu = frame.to_enu(Geodetic{centre_lat, centre_lon, 0.0});

  const std::size_t vertex_total = cols * rows;
  std::vector<glm::dvec3> enu(vertex_total);
  mesh.heights_m.resize(vertex_total);
  mesh.void_flags.resize(vertex_total);
  const bool has_mask = dem.void_mask.size() == dem.heights_m.size();
  for (std::size_t kr = 0; kr < rows; ++kr) {
    const int row = sample_row(kr);
    const double lat = dem.row_lat_deg(row);
    for (std::size_t kc = 0; kc < cols; ++kc) {
      const int col = sample_col(kc);
      const double lon = dem.col_lon_deg(col);
      const std::size_t v = kr * cols + kc;
      const std::size_t s = static_cast<std::size_t>(row) * static_cast<std::size_t>(dem.width) +
                            static_cast<std::size_t>(col);
      const float orthometric_m = dem.heights_m[s];
      double ellipsoidal_m = orthometric_m;
      if (options.geoid) {
        const double n = options.geoid->undulation_m(lat, lon);
        if (std::isfinite(n)) ellipsoidal_m += n;
      }
      enu[v] = frame.to_enu(Geodetic{lat, lon, ellipsoidal_m});
      mesh.heights_m[v] = orthometric_m;
      mesh.void_flags[v] = has_mask ? dem.void_mask[s] : 0;
    }
  }

  // ---- positions and normals ----
  mesh.positions.resize(vertex_total);
  mesh.normals.resize(vertex_total);
  for (std::size_t kr = 0; kr < rows; ++kr) {
    // Rows run north to south: "north" neighbour is the previous row.
    const std::size_t north = kr > 0 ? kr - 1 : kr;
    const std::size_t south = kr + 1 < rows ? kr + 1 : kr;
    for (std::size_t kc = 0; kc < cols; ++kc) {
      const std::size_t west = kc > 0 ? kc - 1 : kc;
      const std::size_t east = kc + 1 < cols ? kc + 1 : kc;
      const std::size_t v = kr * cols + kc;
      const glm::dvec3 d_east = enu[kr * cols + east] - enu[kr * cols + west];
      const glm::dvec3 d_north = enu[north * cols + kc] - enu[south * cols + kc];
      glm::dvec3 n = glm::cross(d_east, d_north);  // east x north = up
      const double len = glm::length(n);
      n = len > 0.0 ? n / len : glm::dvec3(0.0, 0.0, 1.0);
      mesh.normals[v] = glm::vec3(n);
      mesh.positions[v] = glm::vec3(enu[v] - mesh.mesh_origin_enu);
    }
  }

  // ---- indices: two triangles per cell, counter-clockwise seen from +z ----
  mesh.indices.reserve(6 * (cols - 1) * (rows - 1));
  for (std::size_t kr = 0; kr + 1 < rows; ++kr) {
    for (std::size_t kc = 0; kc + 1 < cols; ++kc) {
      const auto nw = static_cast<std::uint32_t>(kr * cols + kc);
      const auto ne = nw + 1;
      const auto sw = static_cast<std::uint32_t>((kr + 1) * cols + kc);
      const auto se = sw + 1;
      // East = +x, north = +y: SW -> SE -> NE and SW -> NE -> NW turn left.
      mesh.indices.insert(mesh.indices.end(), {sw, se, ne, sw, ne, nw});
    }
  }
  return mesh;
}

}  // namespace svs::terrain
