// A Kauai scene for GL tests: the real SRTM tile, meshed around the camera,
// drawn by the real renderer on whatever Platform the test opened.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>

#include "svs/display/camera.h"
#include "svs/display/platform.h"
#include "svs/display/renderer.h"
#include "svs/symbology/attitude.h"
#include "svs/terrain/dem_readers.h"
#include "svs/terrain/grid_mesh.h"
#include "test_data.h"

namespace svs::test {

// The view of the README and the issue: 22.10N 159.60W, 6000 ft, heading 90, pitch -5.
inline display::AircraftPose kauai_pose() { return {22.10, -159.60, 6000.0, 90.0, -5.0, 0.0}; }

struct KauaiScene {
  terrain::DemGrid dem;
  std::unique_ptr<terrain::LocalFrame> frame;
  terrain::GridMesh mesh;
};

// edit, when given, changes the DEM before it is meshed (e.g. a test's data gap).
inline Result<KauaiScene> load_kauai(std::size_t max_triangles = 200000,
                                     const std::function<void(terrain::DemGrid&)>& edit = {}) {
  auto dem = terrain::read_hgt(shared_file("dem/N22W160.hgt"));
  if (!dem) return dem.error();
  KauaiScene scene;
  scene.dem = std::move(*dem);
  if (edit) edit(scene.dem);
  const auto pose = kauai_pose();
  scene.frame = std::make_unique<terrain::LocalFrame>(terrain::Geodetic{pose.lat_deg, pose.lon_deg, 0.0});
  terrain::GridMeshOptions options;
  options.center_lat_deg = pose.lat_deg;
  options.center_lon_deg = pose.lon_deg;
  options.radius_m = 40000.0;
  options.max_triangles = max_triangles;
  auto mesh = terrain::build_grid_mesh(scene.dem, *scene.frame, options);
  if (!mesh) return mesh.error();
  scene.mesh = std::move(*mesh);
  return scene;
}

// A headless renderer with the Kauai scene attached, for a test suite's
// set-up; null when EGL or the DEM is missing (SetUp then skips or fails).
struct KauaiWorld {
  std::unique_ptr<display::Platform> platform;
  std::unique_ptr<display::Renderer> renderer;
  KauaiScene scene;
};
inline std::unique_ptr<KauaiWorld> open_kauai_world(int width_px, int height_px, std::size_t max_triangles) {
  if (!std::filesystem::exists(shared_file("dem/N22W160.hgt"))) return nullptr;
  auto platform = display::create_headless_platform();
  if (!platform) return nullptr;
  auto renderer = display::Renderer::create(**platform, width_px, height_px);
  auto scene = load_kauai(max_triangles);
  if (!renderer || !scene) return nullptr;
  auto world = std::make_unique<KauaiWorld>(KauaiWorld{std::move(*platform), std::move(*renderer), std::move(*scene)});
  if (!world->renderer->set_terrain(world->scene.mesh, *world->scene.frame, &world->scene.dem)) return nullptr;
  return world;
}

// Renders one frame of the scene at a pose; leaves it in the renderer.
inline Result<display::Image> render_kauai(display::Renderer& renderer, const KauaiScene& scene,
                                           const display::AircraftPose& pose) {
  if (Status s = renderer.set_terrain(scene.mesh, *scene.frame, &scene.dem); !s) return s.error();
  display::Camera camera(*scene.frame, nullptr);
  camera.set_viewport(renderer.width_px(), renderer.height_px());
  camera.set_pose(pose);
  symbology::AttitudeView view;
  view.pitch_deg = pose.pitch_deg;
  view.roll_deg = pose.roll_deg;
  view.pixels_per_radian = camera.pixels_per_radian();
  view.width_px = renderer.width_px();
  view.height_px = renderer.height_px();
  const symbology::Overlay overlay = symbology::make_attitude_overlay(view);
  auto stats = renderer.render({.camera = &camera, .overlay = &overlay});
  if (!stats) return stats.error();
  renderer.finish();
  return renderer.read_frame();
}

}  // namespace svs::test
