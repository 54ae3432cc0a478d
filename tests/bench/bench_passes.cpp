// Cost of every render pass at 1024x768 on this machine: the Kauai view with
// every method on (shading + AO + shadows, all edges, grid, aerial perspective,
// fog, DOF, volumetric light), each pass on its own timed with glFinish around
// it and by GL timer queries (RenderSettings::profile_passes), then whole
// frames without profiling: every method on and the full/lean profiles, fused
// and one pass at a time, interleaved. Medians over the frames (docs/performance.md).
// Run: ./build/release/tests/bench/bench_passes [frames]
#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "svs/core/clock.h"
#include "svs/display/camera.h"
#include "svs/display/degrade.h"
#include "svs/display/frame_clock.h"
#include "svs/display/platform.h"
#include "svs/display/renderer.h"
#include "svs/symbology/attitude.h"
#include "svs/terrain/dem_readers.h"
#include "svs/terrain/grid_mesh.h"
#include "svs/terrain/procedural.h"

using namespace svs;

namespace {
// CPU time of the whole process, every llvmpipe thread included.
double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1000.0 + static_cast<double>(t.tv_nsec) / 1.0e6;
}
}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(5, std::atoi(argv[1])) : 60;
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
  display::AircraftPose pose{22.10, -159.60, 6000.0, 90.0, -5.0, 0.0};
  terrain::DemGrid dem;
  const std::string hgt = std::string(SVS_SHARED_DATA_DIR) + "/dem/N22W160.hgt";
  if (std::filesystem::exists(hgt)) {
    dem = std::move(*terrain::read_hgt(hgt));
  } else {
    std::printf("shared data absent: the procedural terrain instead of Kauai\n");
    dem = terrain::make_procedural_terrain({});
    pose = {46.42, 7.87, 12000.0, 60.0, -4.0, 0.0};
  }
  const terrain::LocalFrame frame(terrain::Geodetic{pose.lat_deg, pose.lon_deg, 0.0});
  terrain::GridMeshOptions options;
  options.center_lat_deg = pose.lat_deg;
  options.center_lon_deg = pose.lon_deg;
  auto mesh = terrain::build_grid_mesh(dem, frame, options);
  if (!mesh || !(*renderer)->set_terrain(*mesh, frame, &dem)) return 1;

  display::RenderSettings settings;
  settings.edges.suggestive_contours = true;
  settings.fog.enabled = true;
  settings.dof.enabled = true;
  settings.volumetric.enabled = true;
  settings.shading.sun_azimuth_deg = 100.0;  // ahead, so volumetric light does its full work
  settings.shading.sun_elevation_deg = 12.0;
  display::Camera camera(frame, nullptr);
  camera.set_viewport(1024, 768);
  camera.set_pose(pose);
  symbology::AttitudeView view;
  view.pitch_deg = pose.pitch_deg;
  view.pixels_per_radian = camera.pixels_per_radian();
  const auto overlay = symbology::make_attitude_overlay(view);

  std::map<std::string, std::vector<double>> per_pass;
  std::map<std::string, std::vector<double>> per_pass_gpu;  // GL_EXT_disjoint_timer_query, where the driver has it
  std::vector<std::string> order;
  settings.profile_passes = true;
  settings.fuse_passes = false;  // the table shows each pass on its own
  for (int i = 0; i < frames + 2; ++i) {
    auto stats = (*renderer)->render({.camera = &camera, .settings = settings, .overlay = &overlay});
    if (!stats) return 1;
    if (i < 2) continue;  // warm-up
    for (const auto& [name, ms] : stats->pass_ms) {
      if (per_pass[name].empty()) order.push_back(name);
      per_pass[name].push_back(ms);
    }
    for (const auto& [name, ms] : stats->pass_gpu_ms) per_pass_gpu[name].push_back(ms);
  }
  // Whole frames without per-pass glFinish: every method on, and the two
  // built-in profiles, each fused and one pass at a time, interleaved frame by
  // frame so a change in the machine's load falls on all of them alike.
  struct Variant {
    std::string name;
    display::RenderSettings settings;
    std::vector<double> ms;
    std::vector<double> cpu_ms;  // process CPU time (all llvmpipe threads): stable under a loaded machine
    double first_ms = 0.0;       // the first frame: includes compiling a fused variant
  };
  std::vector<Variant> variants;
  settings.profile_passes = false;
  for (const std::string profile : {"all-on", "full", "lean"}) {
    display::RenderSettings base = settings;
    if (profile != "all-on") base = display::render_profile(profile, settings)->settings;
    for (const bool fuse : {false, true}) {
      base.fuse_passes = fuse;
      variants.push_back({profile + (fuse ? " fused" : " unfused"), base, {}, {}});
    }
  }
  for (int i = 0; i < frames + 2; ++i) {
    for (Variant& v : variants) {
      const TimePoint t0 = Clock::now();
      const double c0 = process_cpu_ms();
      auto stats = (*renderer)->render({.camera = &camera, .settings = v.settings, .overlay = &overlay});
      if (!stats) return 1;
      (*renderer)->finish();
      if (i == 0) v.first_ms = seconds_between(t0, Clock::now()) * 1000.0;
      if (i >= 2) v.ms.push_back(seconds_between(t0, Clock::now()) * 1000.0);
      if (i >= 2) v.cpu_ms.push_back(process_cpu_ms() - c0);
    }
  }
  std::printf("render passes at 1024x768, %zu terrain triangles, median of %d frames (%s)\n",
              mesh->triangle_count(), frames, (*platform)->gl_description().c_str());
  std::printf("%-40s %10s %10s %14s\n", "pass (every method on, one at a time)", "p50 ms", "p90 ms", "timer query p50");
  double sum = 0.0;
  for (const auto& name : order) {
    const double p50 = display::percentile(per_pass[name], 50.0);
    sum += p50;
    const auto gpu = per_pass_gpu.find(name);
    std::printf("%-40s %10.2f %10.2f %14.2f\n", name.c_str(), p50, display::percentile(per_pass[name], 90.0),
                gpu == per_pass_gpu.end() ? 0.0 : display::percentile(gpu->second, 50.0));
  }
  std::printf("%-40s %10.2f\n", "sum of passes", sum);
  std::printf("\nwhole frame (no per-pass glFinish; budget 33.33 ms at 30 Hz, 16.67 ms at 60 Hz)\n");
  std::printf("%-40s %10s %10s %12s %14s\n", "", "p50 ms", "p90 ms", "CPU p50 ms", "first frame ms");
  for (const Variant& v : variants) {
    std::printf("%-40s %10.2f %10.2f %12.2f %14.2f\n", v.name.c_str(), display::percentile(v.ms, 50.0),
                display::percentile(v.ms, 90.0), display::percentile(v.cpu_ms, 50.0), v.first_ms);
  }
  std::printf("first frame: a fused variant's first use compiles its shader (the one-off cost of a new combination)\n");
  return 0;
}
