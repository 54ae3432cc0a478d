// The svs program's scene: terrain source, geoid and mesh around the camera.
#pragma once

#include <memory>
#include <optional>

#include "svs/display/camera.h"
#include "svs/app/config.h"
#include "svs/display/renderer.h"
#include "svs/terrain/dem.h"
#include "svs/terrain/geodesy.h"
#include "svs/terrain/grid_mesh.h"

namespace svs::app {

struct Scene {
  // The DEM when one is configured (also under a pyramid: the ground for the
  // below-terrain check and the simulator); the procedural grid without one.
  terrain::DemGrid dem;
  std::string pyramid;  // drawn as chunked LOD when set: terrain.pyramid, or the DEM's cached pyramid
  std::optional<terrain::GeoidModel> geoid;
  std::unique_ptr<terrain::LocalFrame> frame;  // scene origin: camera start, height 0
  terrain::GridMesh mesh;
  double mesh_build_ms = 0.0;
  double dem_load_ms = 0.0;
  bool uses_pyramid() const { return !pyramid.empty(); }
};

// Hands the scene's terrain to the renderer: the pyramid's chunked LOD, or the grid mesh.
Status attach_terrain(display::Renderer& renderer, const Scene& scene, const app::Config& cfg);

// Loads the DEM (or makes the procedural terrain) and the geoid when
// configured; then either finds the pyramid to draw (terrain.pyramid, or the
// DEM's from the cache, built on first use: terrain.mesh = lod) or meshes the
// window around the camera (the procedural terrain, terrain.mesh = grid).
// Errors name the file.
Result<Scene> load_scene(const app::Config& cfg);

// A camera in the scene's frame with the configured FOV, viewport and pose.
display::Camera make_camera(const Scene& scene, const app::Config& cfg);

// Re-meshes around a new centre (same frame, DEM and geoid).
Status remesh(Scene& scene, const app::Config& cfg, double lat_deg, double lon_deg);

}  // namespace svs::app
