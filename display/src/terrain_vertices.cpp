#include "terrain_vertices.h"

#include <algorithm>
#include <thread>

#include "svs/terrain/horizon.h"

namespace svs::display {

std::vector<TerrainVertex> build_terrain_vertices(const terrain::GridMesh& mesh, const terrain::LocalFrame& frame,
                                                  const terrain::DemGrid* horizon_dem) {
  std::vector<TerrainVertex> vertices(mesh.positions.size());
  const terrain::Geodetic origin = frame.origin();
  auto fill = [&](std::size_t begin, std::size_t end) {
    const terrain::LocalFrame local(frame);  // GeographicLib objects are not shared across threads
    for (std::size_t i = begin; i < end; ++i) {
      const auto& p = mesh.positions[i];
      const auto& n = mesh.normals[i];
      TerrainVertex& v = vertices[i];
      v = {{p.x, p.y, p.z}, {n.x, n.y, n.z}, mesh.heights_m[i], static_cast<float>(mesh.void_flags[i]), {0, 0}, {}};
      const terrain::Geodetic g = local.to_geodetic(mesh.mesh_origin_enu + glm::dvec3(p));
      v.geo_deg[0] = static_cast<float>(g.lat_deg - origin.lat_deg);
      v.geo_deg[1] = static_cast<float>(g.lon_deg - origin.lon_deg);
      if (horizon_dem != nullptr) {
        const terrain::HorizonSines h = terrain::horizon_at(*horizon_dem, g.lat_deg, g.lon_deg, mesh.heights_m[i]);
        std::copy(h.begin(), h.end(), v.horizon);
      }
    }
  };
  // Horizon search dominates: split over the cores (2 here).
  const std::size_t workers = std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
  const std::size_t chunk = (vertices.size() + workers - 1) / workers;
  std::vector<std::thread> threads;
  for (std::size_t w = 1; w < workers; ++w) {
    const std::size_t b = w * chunk, e = std::min(vertices.size(), b + chunk);
    if (b < e) threads.emplace_back(fill, b, e);
  }
  fill(0, std::min(vertices.size(), chunk));
  for (auto& t : threads) t.join();
  return vertices;
}

}  // namespace svs::display
