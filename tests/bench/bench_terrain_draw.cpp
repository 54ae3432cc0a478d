// How many terrain triangles llvmpipe draws within a 30 Hz frame: renders the
// Kauai view at 1024x768 (headless EGL) with the grid mesh at several triangle
// budgets and reports the frame time (render + glFinish) and triangles/s.
// Run: ./build/release/tests/bench/bench_terrain_draw --benchmark_repetitions=5
//        --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "svs/display/camera.h"
#include "svs/display/platform.h"
#include "svs/display/renderer.h"
#include "svs/symbology/attitude.h"
#include "svs/terrain/dem_readers.h"
#include "svs/terrain/grid_mesh.h"
#include "svs/terrain/procedural.h"

namespace {

struct World {
  std::unique_ptr<svs::display::Platform> platform;
  std::unique_ptr<svs::display::Renderer> renderer;
  svs::terrain::DemGrid dem;
  std::unique_ptr<svs::terrain::LocalFrame> frame;
  svs::display::AircraftPose pose{22.10, -159.60, 6000.0, 90.0, -5.0, 0.0};
};

World& world() {
  static World w = [] {
    World x;
    auto p = svs::display::create_headless_platform();
    if (!p) {
      std::fprintf(stderr, "%s\n", p.error().message.c_str());
      std::exit(1);
    }
    x.platform = std::move(*p);
    auto r = svs::display::Renderer::create(*x.platform, 1024, 768);
    if (!r) {
      std::fprintf(stderr, "%s\n", r.error().message.c_str());
      std::exit(1);
    }
    x.renderer = std::move(*r);
    const std::string hgt = std::string(SVS_SHARED_DATA_DIR) + "/dem/N22W160.hgt";
    if (std::filesystem::exists(hgt)) {
      x.dem = std::move(*svs::terrain::read_hgt(hgt));
    } else {  // without shared data: the demo terrain, same pose offsets
      std::fprintf(stderr, "shared data absent: benchmarking the procedural terrain\n");
      x.dem = svs::terrain::make_procedural_terrain({});
      x.pose = {46.42, 7.87, 11500.0, 60.0, -4.0, 0.0};
    }
    x.frame = std::make_unique<svs::terrain::LocalFrame>(svs::terrain::Geodetic{x.pose.lat_deg, x.pose.lon_deg, 0.0});
    return x;
  }();
  return w;
}

void BM_TerrainFrame(benchmark::State& state) {
  World& w = world();
  svs::terrain::GridMeshOptions options;
  options.center_lat_deg = w.pose.lat_deg;
  options.center_lon_deg = w.pose.lon_deg;
  options.radius_m = 40000.0;
  options.max_triangles = static_cast<std::size_t>(state.range(0));
  auto mesh = svs::terrain::build_grid_mesh(w.dem, *w.frame, options);
  if (!mesh || !w.renderer->set_terrain(*mesh, *w.frame, &w.dem)) {
    state.SkipWithError("mesh build/upload failed");
    return;
  }
  svs::display::Camera camera(*w.frame, nullptr);
  camera.set_viewport(1024, 768);
  camera.set_pose(w.pose);
  svs::symbology::AttitudeView view;
  view.pitch_deg = w.pose.pitch_deg;
  view.pixels_per_radian = camera.pixels_per_radian();
  const auto overlay = svs::symbology::make_attitude_overlay(view);
  (void)w.renderer->render({.camera = &camera, .overlay = &overlay});  // warm-up
  w.renderer->finish();
  for (auto _ : state) {
    auto stats = w.renderer->render({.camera = &camera, .overlay = &overlay});
    w.renderer->finish();
    benchmark::DoNotOptimize(stats);
  }
  state.counters["triangles"] = static_cast<double>(mesh->triangle_count());
  state.counters["stride"] = mesh->stride;
  state.counters["tri_per_s"] = benchmark::Counter(static_cast<double>(mesh->triangle_count()),
                                                   benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_TerrainFrame)->Arg(25000)->Arg(50000)->Arg(100000)->Arg(200000)->Arg(400000)->Arg(800000)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

BENCHMARK_MAIN();
