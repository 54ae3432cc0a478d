// Cost of each weather layer at 1024x768 on this machine, and how many wind
// arrows fit the 30 Hz budget. The Kauai scene at the weather gallery's view
// (11000 ft, pitch -14) with the gallery's weather (real KLOT N0Q placed over
// Kauai, real GFS winds; tests/display/weather_fixture.h), every pass timed
// with glFinish around it (RenderSettings::profile_passes), medians over the
// frames. Arrows: the "weather 3D" time (selection on the CPU + drawing) for
// growing budgets, fitted as a + b·N, then solved for what is left of
// 33.3 ms. Run: ./build/release/tests/bench/bench_weather [frames]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "svs/core/clock.h"
#include "svs/display/camera.h"
#include "svs/display/frame_clock.h"
#include "svs/display/platform.h"
#include "svs/display/renderer.h"
#include "svs/sim/weather_import.h"
#include "svs/symbology/text.h"
#include "svs/terrain/dem_readers.h"
#include "svs/terrain/grid_mesh.h"

using namespace svs;

namespace {

constexpr double kBudgetMs = 1000.0 / 30.0;

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown CPU";
}

struct Timing {
  std::map<std::string, double> pass_p50;  // per pass
  double frame_p50 = 0.0;                  // whole frame, no per-pass glFinish
  std::size_t glyphs = 0, cells = 0;
};

// The weather each measured frame shows (FrameView's).
std::shared_ptr<const datalink::WeatherGrid> g_grid;
std::shared_ptr<const datalink::HazardSet> g_hazards;

Timing measure(display::Renderer& r, const display::Camera& camera, display::RenderSettings s, int frames) {
  Timing t;
  std::map<std::string, std::vector<double>> per;
  s.profile_passes = true;
  for (int i = 0; i < frames + 2; ++i) {
    auto stats = r.render({.camera = &camera, .settings = s, .weather_grid = g_grid, .hazards = g_hazards});
    if (!stats) {
      std::fprintf(stderr, "%s\n", stats.error().message.c_str());
      std::exit(1);
    }
    t.glyphs = stats->weather_glyphs;
    t.cells = stats->weather_cells;
    if (i < 2) continue;  // warm-up: shader variants, first uploads
    for (const auto& [name, ms] : stats->pass_ms) per[name].push_back(ms);
  }
  for (auto& [name, v] : per) t.pass_p50[name] = display::percentile(v, 50.0);
  s.profile_passes = false;
  std::vector<double> total;
  for (int i = 0; i < frames + 2; ++i) {
    const TimePoint t0 = Clock::now();
    (void)r.render({.camera = &camera, .settings = s, .weather_grid = g_grid, .hazards = g_hazards});
    r.finish();
    if (i >= 2) total.push_back(seconds_between(t0, Clock::now()) * 1000.0);
  }
  t.frame_p50 = display::percentile(total, 50.0);
  return t;
}

double pass(const Timing& t, const char* name) {
  auto it = t.pass_p50.find(name);
  return it == t.pass_p50.end() ? 0.0 : it->second;
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(5, std::atoi(argv[1])) : 20;
  const std::string data = SVS_SHARED_DATA_DIR;
  const std::string hgt = data + "/dem/N22W160.hgt";
  sim::WeatherImportOptions o;
  o.nexrad_path = data + "/weather/KLOT_N0Q_20210815_0710.nids";
  o.grib_path = data + "/weather/gfs.t12z.pgrbf120.2p5deg.grib2";
  if (!std::filesystem::exists(hgt) || !std::filesystem::exists(o.nexrad_path)) {
    std::fprintf(stderr, "bench_weather needs ../shared/data (Kauai DEM, KLOT N0Q, GFS)\n");
    return 1;
  }
  o.grid.place_at = std::array<double, 2>{22.514, -158.959};
  o.grid.centre = std::array<double, 2>{22.10, -159.406};
  o.grid.radius_km = 45.0;
  o.grid.cell_deg = 0.01;
  o.grid.layer_base_ft = {0, 2000, 4000, 6000, 8000, 10000, 14000, 18000, 24000, 30000, 36000};
  auto weather = sim::import_weather(o);
  if (!weather) {
    std::fprintf(stderr, "%s\n", weather.error().message.c_str());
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
  const display::AircraftPose pose{22.10, -159.60, 11000.0, 90.0, -14.0, 0.0};
  auto dem = terrain::read_hgt(hgt);
  if (!dem) return 1;
  const terrain::LocalFrame frame(terrain::Geodetic{pose.lat_deg, pose.lon_deg, 0.0});
  terrain::GridMeshOptions mesh_options;
  mesh_options.center_lat_deg = pose.lat_deg;
  mesh_options.center_lon_deg = pose.lon_deg;
  auto mesh = terrain::build_grid_mesh(*dem, frame, mesh_options);
  if (!mesh || !r.set_terrain(*mesh, frame, &*dem)) return 1;
  auto font = symbology::Font::load(symbology::kDefaultFontPath, 18);
  if (font) r.set_legend_font(*font);
  display::Camera camera(frame, nullptr);
  camera.set_viewport(1024, 768);
  camera.set_pose(pose);

  std::printf("weather layers at 1024x768, %zu terrain triangles, %ux%ux%zu weather cells, %zu storm cells\n",
              mesh->triangle_count(), weather->grid->nx, weather->grid->ny, weather->grid->layer_base_ft.size(),
              weather->hazards->cells.size());
  std::printf("machine: %s, %u hardware threads; GL: %s; median of %d frames\n", cpu_model().c_str(),
              std::thread::hardware_concurrency(), (*platform)->gl_description().c_str(), frames);

  // 1. Each layer added to the default display (shading + AO + shadows, edges, grid, aerial).
  display::RenderSettings base;
  base.weather.intrinsic = false;
  base.weather.cells = false;
  base.weather.wind_glyphs = false;
  base.weather.legend = false;
  g_grid = nullptr;
  g_hazards = nullptr;
  const Timing none = measure(r, camera, base, frames);
  g_grid = weather->grid;
  g_hazards = weather->hazards;
  struct Step {
    const char* name;
    void (*apply)(display::WeatherSettings&);
  };
  const Step steps[] = {
      {"+ intrinsic (weather pass)", [](display::WeatherSettings& w) { w.intrinsic = true; }},
      {"+ hazard highlighting", [](display::WeatherSettings& w) { w.highlight = true; }},
      {"+ storm cells", [](display::WeatherSettings& w) { w.cells = true; }},
      {"+ wind arrows (1500 max)", [](display::WeatherSettings& w) { w.wind_glyphs = true; }},
      {"+ lens", [](display::WeatherSettings& w) { w.lens = true; }},
      {"+ legend", [](display::WeatherSettings& w) { w.legend = true; }},
  };
  std::printf("\n%-30s %9s %11s %12s %9s %8s\n", "layers", "weather", "weather 3D", "lens+legend", "frame", "arrows");
  std::printf("%-30s %9s %11s %12s %9.2f %8s\n", "default display, no weather", "-", "-", "-", none.frame_p50, "-");
  display::RenderSettings s = base;
  for (const Step& step : steps) {
    step.apply(s.weather);
    const Timing t = measure(r, camera, s, frames);
    std::printf("%-30s %9.2f %11.2f %12.2f %9.2f %8zu\n", step.name, pass(t, "weather"), pass(t, "weather 3D"),
                pass(t, "lens+legend"), t.frame_p50, t.glyphs);
  }

  // 2. Arrows only (on the minimal display: shading + the weather pass), growing budgets.
  display::RenderSettings arrows = base;
  arrows.order = {"shading", "weather"};
  arrows.weather.intrinsic = true;
  arrows.weather.wind_glyphs = true;
  arrows.weather.glyph_spacing_m = 700.0;  // every column a candidate, so the budget binds
  arrows.weather.max_glyphs = 0;
  const Timing minimal = measure(r, camera, arrows, frames);
  std::printf("\nminimal display (shading + weather pass, no arrows): frame %.2f ms\n", minimal.frame_p50);
  std::printf("%10s %10s %14s %12s\n", "budget", "drawn", "weather 3D ms", "frame ms");
  std::vector<std::pair<double, double>> points;  // (arrows drawn, ms)
  for (std::int64_t n : {250, 1000, 2000, 4000, 8000, 16000}) {
    arrows.weather.max_glyphs = n;
    const Timing t = measure(r, camera, arrows, frames);
    const double ms = pass(t, "weather 3D");
    points.emplace_back(static_cast<double>(t.glyphs), ms);
    std::printf("%10lld %10zu %14.2f %12.2f\n", static_cast<long long>(n), t.glyphs, ms, t.frame_p50);
  }
  // Least squares ms = a + b·N.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& [x, y] : points) sx += x, sy += y, sxx += x * x, sxy += x * y;
  const double n = static_cast<double>(points.size());
  const double b = (n * sxy - sx * sy) / std::max(1e-12, n * sxx - sx * sx), a = (sy - b * sx) / n;
  auto fits = [&](double left_ms) { return left_ms <= a ? 0.0 : (left_ms - a) / b; };
  std::printf("\narrows: %.3f ms + %.2f us per arrow (11 triangles each)\n", a, b * 1000.0);
  std::printf("arrows that fit 33.3 ms on their own:                       %8.0f\n", fits(kBudgetMs));
  std::printf("arrows that fit the 30 Hz budget after the minimal display:  %8.0f (%.2f ms left)\n",
              fits(kBudgetMs - minimal.frame_p50), kBudgetMs - minimal.frame_p50);
  std::printf("arrows that fit the 30 Hz budget after the default display:  %8.0f (%.2f ms left)\n",
              fits(kBudgetMs - none.frame_p50), kBudgetMs - none.frame_p50);
  return 0;
}
