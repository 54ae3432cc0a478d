#include "app/commands.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "app/scene.h"
#include "svs/datalink/discretes.h"
#include "svs/datalink/state_store.h"
#include "svs/display/camera.h"
#include "svs/display/frame_clock.h"
#include "svs/display/gallery.h"
#include "svs/display/renderer.h"
#include "svs/sim/scripted_flight.h"
#include "svs/symbology/attitude.h"

namespace svs::app {
namespace {

struct Session {
  std::unique_ptr<display::Platform> platform;
  std::unique_ptr<display::Renderer> renderer;
};

Result<Session> open_session(const display::Config& cfg, bool window) {
  const int w = static_cast<int>(cfg.view.width_px), h = static_cast<int>(cfg.view.height_px);
  auto platform = window ? display::create_x11_window_platform(w, h, "SVS")
                         : display::create_headless_platform();
  if (!platform) return platform.error();
  spdlog::info("{}: {}", display::to_string((*platform)->kind()), (*platform)->gl_description());
  auto renderer = display::Renderer::create(**platform, w, h);
  if (!renderer) return renderer.error();
  (*renderer)->set_settings(cfg.render);
  return Session{std::move(*platform), std::move(*renderer)};
}

display::Camera make_camera(const Scene& scene, const display::Config& cfg) {
  display::Camera camera(*scene.frame, scene.geoid ? &*scene.geoid : nullptr);
  display::CameraOptions options;
  options.horizontal_fov_deg = cfg.view.horizontal_fov_deg;
  camera.set_options(options);
  camera.set_viewport(static_cast<int>(cfg.view.width_px), static_cast<int>(cfg.view.height_px));
  camera.set_pose(cfg.camera);
  return camera;
}

symbology::Overlay attitude_overlay(const display::Camera& camera, bool valid) {
  symbology::AttitudeView view;
  view.pitch_deg = camera.pose().pitch_deg;
  view.roll_deg = camera.pose().roll_deg;
  view.pixels_per_radian = camera.pixels_per_radian();
  view.width_px = camera.width_px();
  view.height_px = camera.height_px();
  view.attitude_valid = valid;
  return symbology::make_attitude_overlay(view);
}

// One complete frame for tools: a chunked-LOD terrain pages in asynchronously,
// so render until nothing the view wants is missing.
Result<display::RenderStats> render_complete(display::Renderer& renderer, const display::Camera& camera,
                                             const symbology::Overlay* overlay) {
  auto stats = renderer.render(camera, overlay);
  for (int round = 0; stats && stats->chunks_missing > 0 && round < 32; ++round) {
    renderer.wait_for_paging();
    stats = renderer.render(camera, overlay);
  }
  return stats;
}

int fail(const Error& e) {
  std::fprintf(stderr, "svs: error: %s\n", e.message.c_str());
  return 1;
}

// Scene + headless session with the terrain attached: what render and gallery share.
struct Tool {
  Scene scene;
  Session session;
};

Result<Tool> open_tool(const display::Config& cfg) {
  auto scene = load_scene(cfg);
  if (!scene) return scene.error();
  auto session = open_session(cfg, /*window=*/false);
  if (!session) return session.error();
  if (Status s = attach_terrain(*session->renderer, *scene, cfg); !s) return s.error();
  return Tool{std::move(*scene), std::move(*session)};
}

// Renders one complete frame and writes it to path.
Result<display::RenderStats> capture(display::Renderer& renderer, const display::Camera& camera,
                                     const std::string& path) {
  const symbology::Overlay overlay = attitude_overlay(camera, true);
  auto stats = render_complete(renderer, camera, &overlay);
  if (!stats) return stats.error();
  renderer.finish();
  auto image = renderer.read_frame();
  if (!image) return image.error();
  if (Status s = display::write_image(path, *image); !s) return s.error();
  return stats;
}

}  // namespace

int command_render(const display::Config& cfg) {
  auto tool = open_tool(cfg);
  if (!tool) return fail(tool.error());
  const display::Camera camera = make_camera(tool->scene, cfg);
  auto stats = capture(*tool->session.renderer, camera, cfg.render_output);
  if (!stats) return fail(stats.error());
  std::printf("svs render: %s (%lldx%lld, %zu triangles, stride %d, DEM %s)\n", cfg.render_output.c_str(),
              static_cast<long long>(cfg.view.width_px), static_cast<long long>(cfg.view.height_px),
              stats->triangles, tool->scene.mesh.stride, tool->scene.dem.source.c_str());
  return 0;
}

int command_gallery(const display::Config& cfg, const std::string& out_dir) {
  auto tool = open_tool(cfg);
  if (!tool) return fail(tool.error());
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return fail(make_error(ErrorCode::kIo, "cannot create " + out_dir + ": " + ec.message()));
  for (const auto& entry : display::gallery_entries(cfg.camera, cfg.render)) {
    display::Config entry_cfg = cfg;
    entry_cfg.camera = entry.pose;
    tool->session.renderer->set_settings(entry.settings);
    const std::string path = (std::filesystem::path(out_dir) / (entry.name + ".png")).string();
    auto stats = capture(*tool->session.renderer, make_camera(tool->scene, entry_cfg), path);
    if (!stats) return fail(stats.error());
    std::printf("svs gallery: %-40s %s\n", path.c_str(), entry.description.c_str());
  }
  return 0;
}

int command_run(const display::Config& cfg) {
  auto scene = load_scene(cfg);
  if (!scene) return fail(scene.error());
  auto session = open_session(cfg, cfg.run.window);
  if (!session) return fail(session.error());
  auto& renderer = *session->renderer;
  if (Status s = attach_terrain(renderer, *scene, cfg); !s) return fail(s.error());
  std::printf("svs run: %s, mesh %zu triangles (stride %d) built in %.1f ms, %lld frames at %.0f Hz, %s\n",
              scene->dem.source.c_str(), scene->mesh.triangle_count(), scene->mesh.stride,
              scene->mesh_build_ms, static_cast<long long>(cfg.run.frames), cfg.run.rate_hz,
              cfg.run.window ? "X11 window" : "headless");

  std::error_code ec;
  std::filesystem::create_directories(cfg.run.output_dir, ec);
  if (ec) return fail(make_error(ErrorCode::kIo, "cannot create " + cfg.run.output_dir + ": " + ec.message()));

  // GPIO discretes: a failure to open them is reported and the display runs without.
  std::unique_ptr<datalink::Discretes> discretes;
  std::size_t discrete_errors = 0;
  if (cfg.discretes.enabled) {
    datalink::DiscretesConfig dc;
    dc.chip = cfg.discretes.chip;
    dc.heartbeat_line = cfg.discretes.heartbeat_line;
    dc.fault_line = cfg.discretes.fault_line;
    dc.svs_enable_line = cfg.discretes.svs_enable_line;
    dc.declutter_line = cfg.discretes.declutter_line;
    dc.day_night_line = cfg.discretes.day_night_line;
    dc.debounce_s = cfg.discretes.debounce_s;
    dc.active_low = cfg.discretes.active_low;
    auto opened = datalink::Discretes::open(dc);
    if (opened) {
      discretes = std::move(*opened);
    } else {
      ++discrete_errors;
      std::fprintf(stderr, "svs: warning: GPIO discretes unavailable: %s\n", opened.error().message.c_str());
    }
  }
  bool svs_enabled = true;

  display::Camera camera = make_camera(*scene, cfg);
  sim::ScriptedFlightParams flight_params;
  flight_params.start = {cfg.camera.lat_deg, cfg.camera.lon_deg, cfg.camera.altitude_ft_msl};
  flight_params.start_heading_deg = cfg.camera.heading_deg;
  flight_params.start_pitch_deg = cfg.camera.pitch_deg;
  sim::ScriptedFlight flight(flight_params);
  datalink::StateStore store;
  display::FrameClock clock(cfg.run.rate_hz);
  glm::dvec3 mesh_centre = camera.eye_enu();
  std::size_t remeshes = 0;

  // One warm-up frame outside the clock: Mesa compiles shader variants and
  // allocates tiles on first use, which is start-up cost, not frame cost.
  {
    const symbology::Overlay overlay = attitude_overlay(camera, true);
    auto warm = renderer.render(camera, &overlay);
    if (!warm) return fail(warm.error());
    renderer.finish();
  }

  for (std::int64_t k = 0; k < cfg.run.frames; ++k) {
    const TimePoint start = clock.begin_frame();
    // The simulator stands in for the datalink here: it publishes into the
    // store, and the frame reads a snapshot, as decoded messages will.
    const double t_s = static_cast<double>(k) / cfg.run.rate_hz;
    if (cfg.run.scripted_flight) {
      const sim::FlightState state = flight.at(t_s);
      store.publish_position(state.position, start, Clock::now());
      store.publish_attitude(state.attitude, start, Clock::now());
      store.publish_ground_speed(state.ground_speed_kt, start, Clock::now());
    } else {
      store.publish_position({cfg.camera.lat_deg, cfg.camera.lon_deg, cfg.camera.altitude_ft_msl}, start, Clock::now());
      store.publish_attitude({cfg.camera.heading_deg, cfg.camera.pitch_deg, cfg.camera.roll_deg}, start, Clock::now());
    }
    const datalink::OwnshipSnapshot snap = store.snapshot(Clock::now());
    if (discretes) {
      auto inputs = discretes->poll(Clock::now());
      if (inputs && inputs->svs_enable) svs_enabled = *inputs->svs_enable;
      if (!inputs) ++discrete_errors;
    }
    const bool pose_valid = snap.position.usable() && snap.attitude.usable();
    if (pose_valid) {
      camera.set_pose({snap.position.value.lat_deg, snap.position.value.lon_deg,
                       snap.position.value.altitude_ft_msl, snap.attitude.value.heading_deg,
                       snap.attitude.value.pitch_deg, snap.attitude.value.roll_deg});
    }
    const symbology::Overlay overlay = attitude_overlay(camera, snap.attitude.usable());
    auto stats = renderer.render(camera, &overlay, pose_valid && svs_enabled);
    if (!stats) return fail(stats.error());
    renderer.finish();
    const display::FrameRecord& record = clock.end_frame();
    if (!record.deadline_met) {
      spdlog::warn("frame {} missed its deadline: {:.2f} ms > {:.2f} ms", record.index, record.frame_ms,
                   1000.0 / cfg.run.rate_hz);
    }
    if (Status s = renderer.present(); !s) return fail(s.error());
    if (discretes) {
      // Heartbeat per presented frame; the fault line follows a degraded frame.
      if (!discretes->frame_presented()) ++discrete_errors;
      if (!discretes->set_fault(!record.deadline_met || !pose_valid)) ++discrete_errors;
    }
    if (cfg.run.capture_every > 0 && k % cfg.run.capture_every == 0) {
      auto image = renderer.read_frame();
      if (!image) return fail(image.error());
      char name[64];
      std::snprintf(name, sizeof name, "frame_%05lld.png", static_cast<long long>(k));
      const std::string path = (std::filesystem::path(cfg.run.output_dir) / name).string();
      if (Status s = display::write_image(path, *image); !s) return fail(s.error());
    }
    if (!session->platform->poll_events()) break;  // window closed
    // Keep the aircraft inside the inner half of the meshed window.
    if (!scene->uses_pyramid(cfg) && glm::length(glm::dvec2(camera.eye_enu() - mesh_centre)) > cfg.terrain.radius_m / 2.0) {
      if (Status s = remesh(*scene, cfg, camera.pose().lat_deg, camera.pose().lon_deg); !s) return fail(s.error());
      if (Status s = renderer.set_terrain(scene->mesh, *scene->frame, &scene->dem); !s) return fail(s.error());
      mesh_centre = camera.eye_enu();
      ++remeshes;
    }
  }

  const display::FrameSummary summary = clock.summary();
  std::printf("svs run: %s\n", display::format_summary(summary).c_str());
  char numbers[256];
  std::snprintf(numbers, sizeof numbers,
                "\"width_px\": %lld, \"height_px\": %lld, \"triangles\": %zu, \"stride\": %d, \"remeshes\": %zu, "
                "\"discrete_errors\": %zu",
                static_cast<long long>(cfg.view.width_px), static_cast<long long>(cfg.view.height_px),
                scene->mesh.triangle_count(), scene->mesh.stride, remeshes, discrete_errors);
  const std::string context = "{\"platform\": " + display::json_string(display::to_string(session->platform->kind())) +
                              ", \"gl\": " + display::json_string(session->platform->gl_description()) + ", " +
                              numbers + ", \"dem\": " + display::json_string(scene->dem.source) + "}";
  const std::string json_path = (std::filesystem::path(cfg.run.output_dir) / cfg.run.timing_json).string();
  if (Status s = display::write_timing_json(json_path, summary, clock.records(), context); !s) return fail(s.error());
  std::printf("svs run: timing written to %s\n", json_path.c_str());
  return 0;
}

}  // namespace svs::app
