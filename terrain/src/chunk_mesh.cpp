// chunk_mesh.cpp — tile -> chunk vertices in the scene frame (see chunk_mesh.h).
#include "svs/terrain/chunk_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/ext/vector_double2.hpp>
#include <glm/geometric.hpp>

namespace svs::terrain {
namespace {

constexpr int N = kTileSamples;

void enu_axes_ecef(double lat_deg, double lon_deg, glm::dvec3& e, glm::dvec3& n, glm::dvec3& u) {
  const double phi = lat_deg * std::numbers::pi / 180.0, lambda = lon_deg * std::numbers::pi / 180.0;
  e = {-std::sin(lambda), std::cos(lambda), 0.0};
  n = {-std::sin(phi) * std::cos(lambda), -std::sin(phi) * std::sin(lambda), std::cos(phi)};
  u = {std::cos(phi) * std::cos(lambda), std::cos(phi) * std::sin(lambda), std::sin(phi)};
}

}  // namespace

ChunkMesh build_chunk_mesh(const TerrainTile& tile, const PyramidInfo& info, const LocalFrame& frame,
                           const GeoidModel* geoid) {
  ChunkMesh mesh;
  mesh.key = tile.key;
  mesh.geometric_error_m = tile.geometric_error_m;
  const double lat_c = info.row_lat_deg((info.sample_row(tile.key, 0) + info.sample_row(tile.key, N - 1)) / 2);
  const double lon_c = info.col_lon_deg((info.sample_col(tile.key, 0) + info.sample_col(tile.key, N - 1)) / 2);
  mesh.origin_enu = frame.to_enu(Geodetic{lat_c, lon_c, 0.0});

  std::vector<glm::dvec3> enu(static_cast<std::size_t>(N) * N);
  std::vector<glm::dvec2> geo(enu.size());
  for (int j = 0; j < N; ++j) {
    const double lat = info.row_lat_deg(info.sample_row(tile.key, j));
    for (int i = 0; i < N; ++i) {
      const double lon = info.col_lon_deg(info.sample_col(tile.key, i));
      const std::size_t k = static_cast<std::size_t>(j) * N + static_cast<std::size_t>(i);
      double h = tile.heights_m[k];
      if (geoid) {
        const double und = geoid->undulation_m(lat, lon);
        if (std::isfinite(und)) h += und;
      }
      enu[k] = frame.to_enu(Geodetic{lat, lon, h});
      geo[k] = {lat - frame.origin().lat_deg, lon - frame.origin().lon_deg};
    }
  }
  // Local ENU at the chunk centre -> scene ENU, for the normals.
  glm::dvec3 ea, na, ua, es, ns, us;
  enu_axes_ecef(lat_c, lon_c, ea, na, ua);
  enu_axes_ecef(frame.origin().lat_deg, frame.origin().lon_deg, es, ns, us);
  const auto to_scene = [&](const glm::dvec3& v) {
    const glm::dvec3 ecef = v.x * ea + v.y * na + v.z * ua;
    return glm::dvec3(glm::dot(ecef, es), glm::dot(ecef, ns), glm::dot(ecef, us));
  };
  const bool root = tile.key.level == 0;
  const auto at = [&](int i, int j) { return enu[static_cast<std::size_t>(j) * N + static_cast<std::size_t>(i)]; };
  const auto h_at = [&](int i, int j) { return static_cast<double>(tile.heights_m[static_cast<std::size_t>(j) * N + static_cast<std::size_t>(i)]); };
  mesh.vertices.resize(enu.size());
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i < N; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * N + static_cast<std::size_t>(i);
      ChunkVertex& v = mesh.vertices[k];
      const bool odd_i = (i & 1) != 0, odd_j = (j & 1) != 0;
      glm::dvec3 coarse = enu[k];
      double coarse_h = tile.heights_m[k];
      if (!root && odd_i && !odd_j) {
        coarse = 0.5 * (at(i - 1, j) + at(i + 1, j));
        coarse_h = 0.5 * (h_at(i - 1, j) + h_at(i + 1, j));
      } else if (!root && !odd_i && odd_j) {
        coarse = 0.5 * (at(i, j - 1) + at(i, j + 1));
        coarse_h = 0.5 * (h_at(i, j - 1) + h_at(i, j + 1));
      } else if (!root && odd_i && odd_j) {  // centre of a parent cell: on its SW-NE diagonal
        coarse = 0.5 * (at(i - 1, j + 1) + at(i + 1, j - 1));
        coarse_h = 0.5 * (h_at(i - 1, j + 1) + h_at(i + 1, j - 1));
      }
      const glm::vec3 p(enu[k] - mesh.origin_enu);
      const glm::vec3 cp(coarse - mesh.origin_enu);
      const double ne = tile.normals_en[2 * k] / 127.0, nn = tile.normals_en[2 * k + 1] / 127.0;
      const glm::dvec3 n_local(ne, nn, std::sqrt(std::max(0.0, 1.0 - ne * ne - nn * nn)));
      const glm::vec3 n(glm::normalize(to_scene(n_local)));
      v.position[0] = p.x, v.position[1] = p.y, v.position[2] = p.z;
      v.normal[0] = n.x, v.normal[1] = n.y, v.normal[2] = n.z;
      v.height_m = tile.heights_m[k];
      v.void_flag = tile.void_flags[k] ? 1.0f : 0.0f;
      v.coarse_position[0] = cp.x, v.coarse_position[1] = cp.y, v.coarse_position[2] = cp.z;
      v.coarse_height_m = static_cast<float>(coarse_h);
      int edges = 0;
      if (i == 0) edges |= kEdgeWest;
      if (i == N - 1) edges |= kEdgeEast;
      if (j == 0) edges |= kEdgeNorth;
      if (j == N - 1) edges |= kEdgeSouth;
      v.edge_mask = static_cast<float>(edges);
      v.ambient_occlusion = tile.ambient_occlusion[k] / 255.0f;
      for (int a = 0; a < kTileHorizonAzimuths; ++a) v.horizons[a] = tile.horizons[k * kTileHorizonAzimuths + static_cast<std::size_t>(a)];
      v.geo_deg[0] = static_cast<float>(geo[k].x);
      v.geo_deg[1] = static_cast<float>(geo[k].y);
    }
  }
  return mesh;
}

const std::vector<std::uint16_t>& chunk_indices() {
  static const std::vector<std::uint16_t> indices = [] {
    std::vector<std::uint16_t> out;
    out.reserve(static_cast<std::size_t>(kTileCells) * kTileCells * 6);
    for (int j = 0; j + 1 < N; ++j) {
      for (int i = 0; i + 1 < N; ++i) {
        const auto nw = static_cast<std::uint16_t>(j * N + i);
        const auto ne = static_cast<std::uint16_t>(nw + 1);
        const auto sw = static_cast<std::uint16_t>((j + 1) * N + i);
        const auto se = static_cast<std::uint16_t>(sw + 1);
        // Rows run north to south; SW -> SE -> NE and SW -> NE -> NW turn left seen from +z.
        out.insert(out.end(), {sw, se, ne, sw, ne, nw});
      }
    }
    return out;
  }();
  return indices;
}

float morph_factor(const ChunkVertex& v, const glm::vec3& eye_relative_fine, const MorphParams& p) {
  if (!p.morph) return 0.0f;
  const int edges = static_cast<int>(v.edge_mask);
  if ((edges & p.coarser_edges) != 0) return 1.0f;
  if ((edges & p.finer_edges) != 0) return 0.0f;
  const glm::vec3 delta(v.coarse_position[0] - v.position[0], v.coarse_position[1] - v.position[1],
                        v.coarse_position[2] - v.position[2]);
  const float d = std::max(glm::length(eye_relative_fine), 1.0f);
  const float projected_px = glm::length(delta) * static_cast<float>(p.pixels_per_radian) / d;
  const float lo = 0.25f * static_cast<float>(p.tau_px), hi = 0.5f * static_cast<float>(p.tau_px);
  const float t = std::clamp((projected_px - lo) / (hi - lo), 0.0f, 1.0f);
  return 1.0f - t * t * (3.0f - 2.0f * t);  // 1 - smoothstep(lo, hi, projected)
}

glm::dvec3 morphed_position_enu(const ChunkMesh& mesh, const ChunkVertex& v, const glm::dvec3& eye_enu,
                                const MorphParams& p) {
  const glm::vec3 origin_minus_eye(mesh.origin_enu - eye_enu);
  const glm::vec3 fine(v.position[0], v.position[1], v.position[2]);
  const glm::vec3 coarse(v.coarse_position[0], v.coarse_position[1], v.coarse_position[2]);
  const float k = morph_factor(v, fine + origin_minus_eye, p);
  const glm::vec3 rel = glm::mix(fine, coarse, k) + origin_minus_eye;
  return eye_enu + glm::dvec3(rel);
}

}  // namespace svs::terrain
