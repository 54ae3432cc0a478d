// Cost of every geo-spatial layer at 1024x768 on this machine: each layer
// gallery entry (docs/rendering.md) at its own view over its own terrain
// (Kauai's SRTM tile or the procedural valley, 200k-triangle grid mesh as
// `svs run` uses), timed two ways:
//   layers ms — the layer draw alone (glFinish before and after; RenderStats::pass_ms "layers"),
//   frame ms  — the whole frame without profiling, with and without the layer.
// Prints medians (and p90) over the frames. Run: ./build/lod-rel/tests/bench/bench_layers [frames]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "svs/core/clock.h"
#include "svs/display/camera.h"
#include "svs/display/frame_clock.h"
#include "svs/app/gallery.h"
#include "svs/display/platform.h"
#include "svs/display/renderer.h"
#include "svs/terrain/dem_readers.h"
#include "svs/terrain/grid_mesh.h"
#include "svs/terrain/procedural.h"

using namespace svs;

namespace {

struct Scene {
  terrain::DemGrid dem;
  std::unique_ptr<terrain::LocalFrame> frame;
  terrain::GridMesh mesh;
};

Result<Scene> make_scene(terrain::DemGrid dem, double lat, double lon, double radius_m) {
  Scene s;
  s.dem = std::move(dem);
  s.frame = std::make_unique<terrain::LocalFrame>(terrain::Geodetic{lat, lon, 0.0});
  terrain::GridMeshOptions o;
  o.center_lat_deg = lat;
  o.center_lon_deg = lon;
  o.radius_m = radius_m;
  o.max_triangles = 200000;
  auto mesh = terrain::build_grid_mesh(s.dem, *s.frame, o);
  if (!mesh) return mesh.error();
  s.mesh = std::move(*mesh);
  return s;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown CPU";
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(5, std::atoi(argv[1])) : 30;
  const std::string hgt = std::string(SVS_SHARED_DATA_DIR) + "/dem/N22W160.hgt";
  if (!std::filesystem::exists(hgt)) {
    std::fprintf(stderr, "needs the Kauai tile %s\n", hgt.c_str());
    return 1;
  }
  auto platform = display::create_headless_platform();
  if (!platform) {
    std::fprintf(stderr, "%s\n", platform.error().message.c_str());
    return 1;
  }
  auto renderer = display::Renderer::create(**platform, 1024, 768);
  if (!renderer) {
    std::fprintf(stderr, "%s\n", renderer.error().message.c_str());
    return 1;
  }
  display::Renderer& r = **renderer;
  auto kauai = make_scene(*terrain::read_hgt(hgt), 22.10, -159.50, 40000.0);
  const terrain::ProceduralParams params;
  auto valley = make_scene(terrain::make_procedural_terrain(params), params.lat_center_deg, params.lon_center_deg, 27000.0);
  if (!kauai || !valley) return 1;

  std::printf("geo-spatial layers at 1024x768, median (p90) of %d frames; %s; %s\n", frames, cpu_model().c_str(),
              (*platform)->gl_description().c_str());
  std::printf("%-30s %9s %8s %16s %16s %16s\n", "entry", "triangles", "points", "layers ms", "frame ms (off)",
              "frame ms (on)");
  const app::GalleryTerrain none = static_cast<app::GalleryTerrain>(-1);
  app::GalleryTerrain current = none;
  for (const auto& e : app::layer_gallery_entries(display::RenderSettings{})) {
    const Scene& scene = e.terrain == app::GalleryTerrain::kKauai ? *kauai : *valley;
    if (current != e.terrain) {
      if (!r.set_terrain(scene.mesh, *scene.frame, &scene.dem)) return 1;
      current = e.terrain;
    }
    display::Camera camera(*scene.frame, nullptr);
    camera.set_viewport(1024, 768);
    camera.set_pose(e.entry.pose);
    auto run = [&](bool layers, bool profile, std::vector<double>& frame_ms, std::vector<double>& layer_ms,
                   std::size_t& triangles) {
      display::RenderSettings s = e.entry.settings;
      s.profile_passes = profile;
      r.set_trajectory(layers ? e.trajectory : display::Trajectory{});
      r.set_runways(layers ? e.runways : std::vector<terrain::Runway>{}, e.landing);
      const display::FrameView view{.camera = &camera, .settings = s,
                                    .traffic = layers ? e.traffic : std::vector<display::TrafficTarget>{}};
      for (int i = 0; i < frames + 2; ++i) {
        const TimePoint t0 = Clock::now();
        auto stats = r.render(view);
        r.finish();
        if (!stats) return false;
        if (i < 2) continue;  // warm-up: shader variants, first upload
        frame_ms.push_back(seconds_between(t0, Clock::now()) * 1000.0);
        triangles = stats->layer_triangles;
        for (const auto& [name, ms] : stats->pass_ms) {
          if (name == "layers") layer_ms.push_back(ms);
        }
      }
      return true;
    };
    std::vector<double> off_ms, on_ms, layer_ms, unused;
    std::size_t triangles = 0, unused_triangles = 0;
    if (!run(true, true, unused, layer_ms, triangles) || !run(false, false, off_ms, unused, unused_triangles) ||
        !run(true, false, on_ms, unused, unused_triangles)) {
      return 1;
    }
    std::size_t points = 0;
    for (const auto& p : e.trajectory.points) points += std::isfinite(p.lat_deg) ? 1 : 0;
    auto cell = [](const std::vector<double>& v) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%6.2f (%6.2f)", display::percentile(v, 50.0), display::percentile(v, 90.0));
      return std::string(buf);
    };
    std::printf("%-30s %9zu %8zu %16s %16s %16s\n", e.entry.name.c_str(), triangles, points, cell(layer_ms).c_str(),
                cell(off_ms).c_str(), cell(on_ms).c_str());
  }
  std::printf("triangles: layer triangles drawn (tube/boxes/runway quads + ribbon quads); points: trajectory points\n"
              "handed to the renderer (it simplifies them first). Budget at 30 Hz: 33.33 ms per frame.\n");
  return 0;
}
