// Benchmark (b): the chunked-LOD terrain along a scripted flight over Kauai
// (N22W160.hgt preprocessed on the fly), 1024x768 headless EGL (llvmpipe):
// triangles per frame and frame time (select + draw + glFinish) at tau = 1
// and 2 px, against the full-resolution grid of the same view (every visible
// chunk at the finest level, same pass, same culling). The flight is flown
// once to fill the cache (pager waited for), then timed from the cache.
// Prints medians (and p95) over the frames; argv[1] = frames (default 150).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "gl/gl_objects.h"
#include "passes/terrain_lod_pass.h"
#include "svs/display/camera.h"
#include "svs/display/capture.h"
#include "svs/display/platform.h"
#include "svs/terrain/lod_selector.h"
#include "svs/terrain/prep.h"
#include "svs/terrain/pyramid.h"
#include "svs/terrain/tile_pager.h"

namespace {

using namespace svs;

constexpr int kW = 1024, kH = 768;

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

// 10 s at 30 Hz: east along the north shore towards the massif at 6000 ft,
// a gentle S-turn, slight descent; the README's Kauai view at t = 0.
display::AircraftPose pose_at(int frame, int frames) {
  const double t = 10.0 * frame / frames;
  const double speed_mps = 82.0;  // 160 kt
  const double heading = 90.0 + 20.0 * std::sin(t * 0.6);
  const double east_m = speed_mps * t, north_m = 150.0 * std::sin(t * 0.6);
  const double lat = 22.10 + north_m / 110750.0, lon = -159.60 + east_m / 103300.0;
  return {lat, lon, 6000.0 - 40.0 * t, heading, -5.0, 10.0 * std::cos(t * 0.6)};
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(10, std::atoi(argv[1])) : 150;
  const std::string hgt = std::string(SVS_SHARED_DATA_DIR) + "/dem/N22W160.hgt";
  const auto dir = std::filesystem::temp_directory_path() / ("svs-bench-lod-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string pyr_path = (dir / "kauai.svsp").string();
  auto prep = terrain::prep_terrain({hgt}, pyr_path, {});
  if (!prep) {
    std::fprintf(stderr, "bench_lod_flight: %s\n", prep.error().message.c_str());
    return 1;
  }
  auto opened = terrain::Pyramid::open(pyr_path);
  if (!opened) return 1;
  auto pyramid = std::make_shared<terrain::Pyramid>(std::move(*opened));
  auto platform = display::create_headless_platform();
  if (!platform) {
    std::fprintf(stderr, "bench_lod_flight: %s\n", platform.error().message.c_str());
    return 1;
  }
  display::gl::Framebuffer fbo = display::gl::make_framebuffer();
  display::gl::Renderbuffer colour = display::gl::make_renderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, colour.get());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kW, kH);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour.get());
  display::gl::Renderbuffer depth = display::gl::make_depth_renderbuffer(kW, kH);
  display::gl::set_depth_convention();  // the pass draws with the renderer's reversed Z
  auto pass = display::TerrainLodPass::create();
  if (!pass) {
    std::fprintf(stderr, "bench_lod_flight: %s\n", pass.error().message.c_str());
    return 1;
  }
  const terrain::LocalFrame frame(terrain::Geodetic{22.10, -159.60, 0.0});
  const terrain::LodTree tree = terrain::LodTree::build(*pyramid, frame, nullptr);
  terrain::TilePagerOptions po;
  po.cache_budget_bytes = std::size_t{1} << 30;
  terrain::TilePager pager(pyramid, frame, po);
  display::Camera camera(frame, nullptr);
  camera.set_viewport(kW, kH);

  struct Row {
    const char* name;
    double tau;
    std::vector<double> tris, ms, select_ms;
  };
  std::vector<Row> rows = {{"tau = 1 px", 1.0, {}, {}, {}}, {"tau = 2 px", 2.0, {}, {}, {}},
                           {"full-resolution grid (same view)", 0.0, {}, {}, {}}};
  for (Row& row : rows) {
    display::TerrainLodDrawParams params;
    params.tau_px = std::max(row.tau, 1.0);
    params.max_uploads = 100000;
    for (int pass_no = 0; pass_no < 2; ++pass_no) {  // 0: fill the cache, 1: timed
      for (int f = 0; f < frames; ++f) {
        camera.set_pose(pose_at(f, frames));
        const auto t0 = std::chrono::steady_clock::now();
        pager.begin_frame();
        terrain::LodOptions lo;
        lo.tau_px = row.tau;
        const terrain::LodSelection sel = terrain::select_lod(
            tree, display::make_lod_view(camera), lo,
            [&](const terrain::TileKey& k) { return pager.acquire(k) != nullptr; });
        const auto t1 = std::chrono::steady_clock::now();
        pager.request(sel.missing);
        glViewport(0, 0, kW, kH);
        glClearColor(0.6f, 0.7f, 0.85f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        const auto stats = pass->draw(camera, {}, sel, pager, params);
        glFinish();
        const auto t2 = std::chrono::steady_clock::now();
        if (pass_no == 0) {
          pager.wait_idle();
          if (std::getenv("SVS_BENCH_DEBUG") && f % 20 == 0) {
            const auto st = pager.stats();
            std::fprintf(stderr, "frame %d: %zu chunks, %zu missing, %zu culled, resident %zu, failures %zu\n", f,
                         sel.chunks.size(), sel.missing.size(), sel.culled, st.resident_tiles, st.failures);
            for (const auto& c : sel.chunks) std::fprintf(stderr, "  %s d=%.0f rho=%.1f lim=%d\n", c.key.to_string().c_str(), c.distance_m, c.projected_error_px, c.limited);
          }
          continue;
        }
        if (!sel.missing.empty()) std::fprintf(stderr, "warning: frame %d of %s not fully resident\n", f, row.name);
        row.tris.push_back(static_cast<double>(stats.triangles));
        row.ms.push_back(std::chrono::duration<double, std::milli>(t2 - t0).count());
        row.select_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        if (f == 0 && argc > 2) {  // argv[2]: a directory for the first frame of each row
          display::Image img;
          img.width = kW;
          img.height = kH;
          std::vector<std::uint8_t> up(static_cast<std::size_t>(kW) * kH * 4);
          glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, up.data());
          img.rgba.resize(up.size());
          for (int y = 0; y < kH; ++y) {
            std::copy_n(up.data() + static_cast<std::size_t>(kH - 1 - y) * kW * 4, kW * 4,
                        img.rgba.data() + static_cast<std::size_t>(y) * kW * 4);
          }
          (void)display::write_image(std::string(argv[2]) + "/lod_tau" + std::to_string(static_cast<int>(row.tau)) + ".png", img);
        }
      }
    }
  }
  std::printf("Kauai scripted flight, %d frames at 1024x768, %s\n\n", frames, (*platform)->gl_description().c_str());
  std::printf("| terrain | triangles/frame (median) | frame ms (median) | frame ms (p95) | of which select ms (median) |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    std::printf("| %s | %.0f | %.1f | %.1f | %.2f |\n", r.name, percentile(r.tris, 0.5), percentile(r.ms, 0.5),
                percentile(r.ms, 0.95), percentile(r.select_ms, 0.5));
  }
  std::filesystem::remove_all(dir);
  return 0;
}
