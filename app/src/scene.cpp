#include "svs/app/scene.h"

#include <spdlog/spdlog.h>

#include "svs/app/prep.h"
#include "svs/core/clock.h"
#include "svs/terrain/dem_readers.h"
#include "svs/terrain/procedural.h"

namespace svs::app {

Status remesh(Scene& scene, const app::Config& cfg, double lat_deg, double lon_deg) {
  const TimePoint t0 = Clock::now();
  terrain::GridMeshOptions options;
  options.center_lat_deg = lat_deg;
  options.center_lon_deg = lon_deg;
  options.radius_m = cfg.terrain.radius_m;
  options.max_triangles = static_cast<std::size_t>(cfg.terrain.max_triangles);
  options.geoid = scene.geoid ? &*scene.geoid : nullptr;
  auto mesh = terrain::build_grid_mesh(scene.dem, *scene.frame, options);
  if (!mesh) return mesh.error();
  scene.mesh = std::move(*mesh);
  scene.mesh_build_ms = seconds_between(t0, Clock::now()) * 1000.0;
  return {};
}

Status attach_terrain(display::Renderer& renderer, const Scene& scene, const app::Config& cfg) {
  if (scene.uses_pyramid()) {
    display::LodSettings lod;
    lod.tau_px = cfg.terrain.tau_px;
    lod.cache_bytes = static_cast<std::size_t>(cfg.terrain.cache_mb) << 20;
    lod.complete_frames = cfg.terrain.complete_frames;
    return renderer.set_terrain_pyramid(scene.pyramid, *scene.frame, scene.geoid ? &*scene.geoid : nullptr, lod);
  }
  return renderer.set_terrain(scene.mesh, *scene.frame, &scene.dem);
}

Result<Scene> load_scene(const app::Config& cfg) {
  Scene scene;
  const TimePoint t0 = Clock::now();
  if (cfg.terrain.dem.empty() && !cfg.terrain.pyramid.empty()) {
    scene.dem.source = cfg.terrain.pyramid;  // the renderer pages the pyramid itself; no ground heights
  } else if (cfg.terrain.dem.empty()) {
    terrain::ProceduralParams params;
    params.seed = static_cast<std::uint32_t>(cfg.terrain.procedural_seed);
    params.lat_center_deg = cfg.camera.lat_deg;
    params.lon_center_deg = cfg.camera.lon_deg;
    scene.dem = terrain::make_procedural_terrain(params);
  } else {
    auto dem = terrain::read_dem(cfg.terrain.dem, {.assume_latlon = cfg.terrain.assume_latlon});
    if (!dem) return dem.error();
    scene.dem = std::move(*dem);
    if (scene.dem.implausible_count > 0) {
      spdlog::warn("{}: {} heights outside the plausible range {:.0f}..{:.0f} m taken as voids", cfg.terrain.dem,
                   scene.dem.implausible_count, terrain::kMinPlausibleHeightM, terrain::kMaxPlausibleHeightM);
    }
    if (scene.dem.void_count > 0) {
      spdlog::info("{}: {} void cells filled by interpolation", cfg.terrain.dem, scene.dem.void_count);
    }
  }
  scene.dem_load_ms = seconds_between(t0, Clock::now()) * 1000.0;
  if (!cfg.terrain.geoid.empty()) {
    auto geoid = terrain::GeoidModel::load(cfg.terrain.geoid);
    if (!geoid) return geoid.error();
    scene.geoid.emplace(std::move(*geoid));
  } else {
    spdlog::info("no geoid configured: MSL heights are used as ellipsoidal heights (offset by the "
                 "local undulation, consistent for terrain and camera)");
  }
  scene.frame = std::make_unique<terrain::LocalFrame>(
      terrain::Geodetic{cfg.camera.lat_deg, cfg.camera.lon_deg, 0.0});
  if (!cfg.terrain.pyramid.empty()) {
    scene.pyramid = cfg.terrain.pyramid;
  } else if (!cfg.terrain.dem.empty() && cfg.terrain.mesh == TerrainMesh::kLod) {
    auto pyramid = dem_pyramid(cfg.terrain);
    if (!pyramid) return pyramid.error();
    scene.pyramid = std::move(*pyramid);
  } else {
    if (Status s = remesh(scene, cfg, cfg.camera.lat_deg, cfg.camera.lon_deg); !s) return s.error();
  }
  return scene;
}

display::Camera make_camera(const Scene& scene, const app::Config& cfg) {
  display::Camera camera(*scene.frame, scene.geoid ? &*scene.geoid : nullptr);
  display::CameraOptions options;
  options.horizontal_fov_deg = cfg.view.horizontal_fov_deg;
  camera.set_options(options);
  camera.set_viewport(static_cast<int>(cfg.view.width_px), static_cast<int>(cfg.view.height_px));
  camera.set_pose(cfg.camera);
  return camera;
}

}  // namespace svs::app
