// The two terrains of the layer gallery entries (Kauai's SRTM tile and the
// procedural valley) meshed once, and rendering of one entry with or without
// its layers. Used by the trajectory GL tests and the layer benchmark.
#pragma once

#include <memory>
#include <optional>

#include "render_fixture.h"
#include "svs/app/gallery.h"
#include "svs/display/platform.h"
#include "svs/terrain/procedural.h"

namespace svs::test {

struct ValleyScene {
  terrain::DemGrid dem;
  std::unique_ptr<terrain::LocalFrame> frame;
  terrain::GridMesh mesh;
};

inline Result<ValleyScene> load_valley(std::size_t max_triangles) {
  const terrain::ProceduralParams params;
  ValleyScene scene;
  scene.dem = terrain::make_procedural_terrain(params);
  scene.frame = std::make_unique<terrain::LocalFrame>(terrain::Geodetic{params.lat_center_deg, params.lon_center_deg, 0.0});
  terrain::GridMeshOptions options;
  options.center_lat_deg = params.lat_center_deg;
  options.center_lon_deg = params.lon_center_deg;
  options.radius_m = 27000.0;
  options.max_triangles = max_triangles;
  auto mesh = terrain::build_grid_mesh(scene.dem, *scene.frame, options);
  if (!mesh) return mesh.error();
  scene.mesh = std::move(*mesh);
  return scene;
}

class LayerScenes {
 public:
  // Null when headless EGL or the Kauai tile is missing.
  static std::unique_ptr<LayerScenes> open(int width_px, int height_px, std::size_t max_triangles) {
    auto platform = display::create_headless_platform();
    if (!platform) return nullptr;
    auto renderer = display::Renderer::create(**platform, width_px, height_px);
    auto kauai = load_kauai(max_triangles);
    auto valley = load_valley(max_triangles);
    if (!renderer || !kauai || !valley) return nullptr;
    auto s = std::unique_ptr<LayerScenes>(new LayerScenes);
    s->platform_ = std::move(*platform);
    s->renderer_ = std::move(*renderer);
    s->kauai_ = std::move(*kauai);
    s->valley_ = std::move(*valley);
    return s;
  }

  display::Renderer& renderer() { return *renderer_; }
  const terrain::LocalFrame& frame(app::GalleryTerrain t) const {
    return t == app::GalleryTerrain::kKauai ? *kauai_.frame : *valley_.frame;
  }

  const terrain::DemGrid& dem(app::GalleryTerrain t) const {
    return t == app::GalleryTerrain::kKauai ? kauai_.dem : valley_.dem;
  }

  void use_terrain(app::GalleryTerrain t) {
    if (current_ == t) return;
    if (t == app::GalleryTerrain::kKauai) {
      (void)renderer_->set_terrain(kauai_.mesh, *kauai_.frame, &kauai_.dem);
    } else {
      (void)renderer_->set_terrain(valley_.mesh, *valley_.frame, &valley_.dem);
    }
    current_ = t;
  }

  display::Camera camera(const app::LayerGalleryEntry& e) const {
    display::Camera c(frame(e.terrain), nullptr);
    c.set_viewport(renderer_->width_px(), renderer_->height_px());
    c.set_pose(e.entry.pose);
    return c;
  }

  // Sets (or clears) the entry's layers and renders its view without symbology.
  Result<display::Image> render(const app::LayerGalleryEntry& e, bool layers = true, bool draw_terrain = true,
                                display::RenderStats* stats_out = nullptr) {
    use_terrain(e.terrain);
    display::Renderer& r = *renderer_;
    r.set_trajectory(layers ? e.trajectory : display::Trajectory{});
    r.set_runways(layers ? e.runways : std::vector<terrain::Runway>{}, e.landing);
    const display::Camera c = camera(e);
    auto stats = r.render({.camera = &c, .settings = e.entry.settings, .draw_terrain = draw_terrain,
                           .traffic = layers ? e.traffic : std::vector<display::TrafficTarget>{}});
    if (!stats) return stats.error();
    if (stats_out != nullptr) *stats_out = *stats;
    r.finish();
    return r.read_frame();
  }

 private:
  LayerScenes() = default;
  std::unique_ptr<display::Platform> platform_;
  std::unique_ptr<display::Renderer> renderer_;
  KauaiScene kauai_;
  ValleyScene valley_;
  std::optional<app::GalleryTerrain> current_;
};

inline app::LayerGalleryEntry layer_entry(const std::string& name) {
  for (auto& e : app::layer_gallery_entries(display::RenderSettings{})) {
    if (e.entry.name == name) return e;
  }
  return {};
}

}  // namespace svs::test
