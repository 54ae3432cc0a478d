#include "svs/app/commands.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include <spdlog/spdlog.h>

#include "svs/app/layers.h"
#include "svs/app/frame_inputs.h"
#include "svs/app/live_datalink.h"
#include "svs/app/scenario_display.h"
#include "svs/app/scene.h"
#include "svs/app/session.h"
#include "svs/app/frame_loop.h"
#include "svs/app/stop_signal.h"
#include "svs/app/uat_replay.h"
#include "svs/datalink/snapshot_json.h"
#include "svs/datalink/discretes.h"
#include "svs/datalink/state_store.h"
#include "svs/display/camera.h"
#include "svs/display/declutter_layers.h"
#include "svs/display/degrade.h"
#include "svs/display/frame_clock.h"
#include "svs/app/interactive.h"
#include "svs/app/gallery.h"
#include "svs/display/renderer.h"
#include "svs/sim/scripted_flight.h"
#include "svs/symbology/pfd.h"
#include "svs/symbology/text.h"

#include "svs/core/units.h"

namespace svs::app {
namespace {

// One complete frame for tools: a chunked-LOD terrain pages in asynchronously,
// so render until nothing the view wants is missing. tile_failures counts
// every round's (the pager reports each failed tile once).
Result<display::RenderStats> render_complete(display::Renderer& renderer, const display::FrameView& view) {
  auto stats = renderer.render(view);
  std::size_t failures = stats ? stats->tile_failures : 0;
  for (int round = 0; stats && stats->chunks_missing > 0 && round < 32; ++round) {
    renderer.wait_for_paging();
    stats = renderer.render(view);
    if (stats) failures += stats->tile_failures;
  }
  if (stats) stats->tile_failures = failures;
  return stats;
}

int fail(const Error& e) {
  std::fprintf(stderr, "svs: error: %s\n", e.message.c_str());
  return 1;
}

// A tool's frame drawn without terrain tiles that failed to load (corrupt,
// CRC, unreadable) is no picture of the terrain: a one-line error, exit 1.
// The image is still written, to show what was missing.
int fail_on_tile_failures(const Scene& scene, const display::RenderStats& stats, const std::string& image) {
  if (stats.tile_failures == 0) return 0;
  return fail(make_error(ErrorCode::kFormat, std::to_string(stats.tile_failures) + " terrain tile" +
                                                 (stats.tile_failures == 1 ? "" : "s") + " of pyramid " +
                                                 scene.pyramid + " failed to load (corrupt or unreadable; "
                                                 "rerun svs prep --force); " + image + " is drawn without them"));
}

// The display view with the configured layers: what render and gallery share.
Result<std::unique_ptr<DisplayView>> open_tool(const app::Config& cfg) {
  app::Config complete = cfg;
  complete.terrain.complete_frames = true;  // a tool's frame waits for every tile it wants
  auto tool = open_display_view(complete);
  if (!tool) return tool.error();
  if (Status s = attach_layers(*(*tool)->session.renderer, cfg); !s) return s.error();
  return tool;
}

// Renders one complete frame and writes it to path; font null = no symbology.
// A terrain gap found in the frame is annunciated by rendering it once more.
Result<display::RenderStats> capture(display::Renderer& renderer, display::FrameView view,
                                     const symbology::Font* font, const SymbologyConfig& symbology,
                                     const std::string& path, bool below_terrain = false) {
  const display::Camera& camera = *view.camera;
  symbology::PfdState state = pose_pfd_state(camera.pose());
  DisplayState display_state = display_state_from(symbology);
  // One frame, no history: the unusual-attitude rule's entry thresholds alone.
  display_state.unusual_attitude = symbology::UnusualAttitudeDeclutter{}.update(true, state.pitch_deg.value, state.roll_deg.value);
  display_state.below_terrain = below_terrain;
  view.draw_terrain = view.draw_terrain && !below_terrain;
  add_display_state(state, display_state);
  state.terrain_removed = !view.draw_terrain;
  // The level's 3D layers go as in svs run and svs replay; a frame without
  // symbology (the gallery's method images) has no declutter.
  if (font != nullptr) view.settings = display::decluttered(view.settings, state.declutter);
  symbology::Overlay overlay = font != nullptr ? pfd_overlay(camera, state, *font) : symbology::Overlay{};
  view.overlay = &overlay;
  auto stats = render_complete(renderer, view);
  if (!stats) return stats.error();
  renderer.finish();
  if (auto coverage = renderer.read_terrain_coverage(); font != nullptr && coverage && (coverage->gap || coverage->partial)) {
    display_state.coverage = *coverage;
    add_display_state(state, display_state);
    overlay = pfd_overlay(camera, state, *font);
    const std::size_t failures = stats->tile_failures;
    stats = renderer.render(view);
    if (!stats) return stats.error();
    stats->tile_failures += failures;
    renderer.finish();
  }
  auto image = renderer.read_frame();
  if (!image) return image.error();
  if (Status s = display::write_image(path, *image); !s) return s.error();
  return stats;
}


// A tool's frame: the camera with the given settings and weather.
display::FrameView tool_view(const display::Camera& camera, const display::RenderSettings& settings,
                             const sim::WeatherProducts& weather = {}) {
  display::FrameView view;
  view.camera = &camera;
  view.settings = settings;
  view.weather_grid = weather.grid;
  view.hazards = weather.hazards;
  return view;
}

}  // namespace

int command_render(const app::Config& cfg) {
  auto opened = open_tool(cfg);
  if (!opened) return fail(opened.error());
  DisplayView& tool = **opened;
  auto weather = load_weather(cfg);
  if (!weather) return fail(weather.error());
  display::Camera camera = make_camera(tool.scene, cfg);
  const EyePlacement placed = place_eye_over_terrain(tool.scene.dem, camera.pose());  // as svs run places it
  camera.set_pose(placed.eye);
  if (placed.below_terrain) std::fprintf(stderr, "svs render: the pose is below the terrain: terrain removed\n");
  display::FrameView view = tool_view(camera, cfg.render, *weather);
  view.scene_scale = cfg.degrade.scale_max;  // no policy runs here: the fixed scale, as in svs replay
  auto stats = capture(*tool.session.renderer, view, &tool.font, cfg.symbology, cfg.render_output,
                       placed.below_terrain);
  if (!stats) return fail(stats.error());
  if (const int rc = fail_on_tile_failures(tool.scene, *stats, cfg.render_output); rc != 0) return rc;
  const std::string terrain = tool.scene.uses_pyramid()
                                  ? std::to_string(stats->chunks) + " LOD chunks of " + tool.scene.pyramid
                                  : "grid mesh at stride " + std::to_string(tool.scene.mesh.stride) + ", DEM " +
                                        tool.scene.dem.source;
  std::printf("svs render: %s (%lldx%lld, %zu triangles, %s)\n", cfg.render_output.c_str(),
              static_cast<long long>(cfg.view.width_px), static_cast<long long>(cfg.view.height_px),
              stats->triangles, terrain.c_str());
  return 0;
}

int command_gallery(const app::Config& cfg, const std::string& out_dir) {
  auto opened = open_tool(cfg);
  if (!opened) return fail(opened.error());
  DisplayView& tool = **opened;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return fail(make_error(ErrorCode::kIo, "cannot create " + out_dir + ": " + ec.message()));
  // Only the weather entries (last) show weather.
  for (const auto& entry : app::gallery_entries(cfg.camera, cfg.render)) {
    app::Config entry_cfg = cfg;
    entry_cfg.camera = entry.pose;
    const std::string path = (std::filesystem::path(out_dir) / (entry.name + ".png")).string();
    // The gallery shows the terrain methods alone, without symbology over them.
    const display::Camera camera = make_camera(tool.scene, entry_cfg);
    auto stats = capture(*tool.session.renderer, tool_view(camera, entry.settings), nullptr, cfg.symbology, path);
    if (!stats) return fail(stats.error());
    if (const int rc = fail_on_tile_failures(tool.scene, *stats, path); rc != 0) return rc;
    std::printf("svs gallery: %-40s %s\n", path.c_str(), entry.description.c_str());
  }
  // The geo-spatial layer entries bring their own layers (and the valley terrain).
  if (Status s = write_layer_gallery(*tool.session.renderer, tool.scene, cfg, out_dir); !s) return fail(s.error());
  // The weather entries need weather data (docs/rendering.md "Weather").
  if (cfg.weather_file.empty()) {
    std::printf("svs gallery: weather entries skipped (no --weather FILE)\n");
    return 0;
  }
  auto weather = load_weather(cfg);
  if (!weather) return fail(weather.error());
  for (const auto& entry : app::weather_gallery_entries(cfg.camera, cfg.render)) {
    app::Config entry_cfg = cfg;
    entry_cfg.camera = entry.pose;
    const std::string path = (std::filesystem::path(out_dir) / (entry.name + ".png")).string();
    const display::Camera camera = make_camera(tool.scene, entry_cfg);
    auto stats = capture(*tool.session.renderer, tool_view(camera, entry.settings, *weather), nullptr, cfg.symbology, path);
    if (!stats) return fail(stats.error());
    if (const int rc = fail_on_tile_failures(tool.scene, *stats, path); rc != 0) return rc;
    std::printf("svs gallery: %-40s %s\n", path.c_str(), entry.description.c_str());
  }
  return 0;
}

int command_run(const app::Config& given) {
  install_stop_handlers();  // first: a signal during start-up still ends the run with its summary
  app::Config cfg = given;  // KMS: the mode's size becomes the view's
  auto scene = load_scene(cfg);
  if (!scene) return fail(scene.error());
  auto session = open_display_session(cfg);
  if (!session) return fail(session.error());
  auto font = load_symbology_font(cfg);
  if (!font) return fail(font.error());
  auto& renderer = *session->renderer;
  if (Status s = attach_terrain(renderer, *scene, cfg); !s) return fail(s.error());
  if (Status s = attach_layers(renderer, cfg); !s) return fail(s.error());
  auto weather = load_weather(cfg, /*static_uat=*/false);  // --uat: a live source below
  if (!weather) return fail(weather.error());
  renderer.set_legend_font(*font);
  std::printf("svs run: %s, mesh %zu triangles (stride %d) built in %.1f ms, %lld frames at %.0f Hz, %s\n",
              scene->dem.source.c_str(), scene->mesh.triangle_count(), scene->mesh.stride,
              scene->mesh_build_ms, static_cast<long long>(cfg.run.frames), cfg.run.rate_hz,
              display::to_string(session->platform->kind()));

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
  // What the window's keys change (render settings, FOV, declutter); the file
  // watcher reloads the same from the --config file (docs/symbology.md "Window").
  app::Config live = cfg;
  app::InteractiveState interactive;
  std::optional<app::ConfigWatcher> watcher;
  if (!cfg.source_path.empty() && cfg.run.watch_config) watcher.emplace(cfg.source_path);

  display::Camera camera = make_camera(*scene, cfg);
  sim::ScriptedFlightParams flight_params;
  flight_params.start = {cfg.camera.lat_deg, cfg.camera.lon_deg, cfg.camera.altitude_ft_msl};
  flight_params.start_heading_deg = cfg.camera.heading_deg;
  flight_params.start_pitch_deg = cfg.camera.pitch_deg;
  sim::ScriptedFlight flight(flight_params);
  // The tour re-flies the scripted flight's path (two minutes of it, then back to the start).
  std::vector<app::Tour::Waypoint> tour_path;
  {
    sim::ScriptedFlight path(flight_params);
    for (double t = 0.0; t <= 120.0; t += 4.0) {
      const sim::FlightState st = path.at(t);
      tour_path.push_back({st.position.lat_deg, st.position.lon_deg, st.position.altitude_ft_msl});
    }
  }
  const app::Tour tour(std::move(tour_path), flight_params.ground_speed_kt);
  double tour_t_s = 0.0;
  // The frame step ([degrade] sheds work when frames run long; a key or a reload changes its base).
  FrameLoop loop(*scene, cfg, renderer, *font, camera, {.layers = true, .degrade = true, .log_health = true, .log_name = "frame"});
  loop.set_weather(*weather);
  auto apply_live = [&] {
    loop.set_base(live.render, cfg.terrain.tau_px);
    display::CameraOptions options = camera.options();
    options.horizontal_fov_deg = live.view.horizontal_fov_deg;
    camera.set_options(options);
  };
  datalink::StateStore store(cfg.datalink.freshness);
  // [datalink]: decoded messages go into the store on the datalink's own threads.
  std::unique_ptr<datalink::Datalink> link;
  if (cfg.datalink.enabled()) {
    auto started = start_live_datalink(cfg, store);
    if (!started) return fail(started.error());
    link = std::move(*started);
  }
  // --uat: the capture's uplinks arrive over the run, as from a FIS-B receiver.
  std::unique_ptr<UatReplay> uat;
  if (!cfg.uat_file.empty()) {
    auto opened = UatReplay::open(cfg.uat_file, cfg.uat_rate_hz, store);
    if (!opened) return fail(opened.error());
    uat = std::move(*opened);
    const UatReplay::Progress& p = uat->progress();
    std::printf("svs run: replaying %s as a FIS-B receiver: %llu uplinks over %.1f s (%s)\n", cfg.uat_file.c_str(),
                static_cast<unsigned long long>(p.uplinks), p.duration_s,
                p.timed ? "the capture's reception times" : "no times in the capture: uat_rate_hz");
  }
  display::FrameClock clock(cfg.run.rate_hz);

  // One warm-up frame outside the clock: Mesa compiles shader variants and
  // allocates tiles on first use, which is start-up cost, not frame cost.
  if (Status s = loop.warm_up(/*with_overlay=*/true); !s) return fail(s.error());

  std::optional<datalink::Position> previous_fix;
  double previous_fix_t_s = 0.0;
  const TimePoint run_start = Clock::now();
  for (std::int64_t k = 0; k < cfg.run.frames && stop_requested() == 0; ++k) {
    const TimePoint start = clock.begin_frame();
    // The simulator stands in for the datalink here: it publishes into the
    // store, and the frame reads a snapshot, as decoded messages will.
    const double t_s = static_cast<double>(k) / cfg.run.rate_hz;
    if (interactive.source != app::CameraSource::kDatalink) {
      // Free camera or tour: no datalink drives the view; the pose is published
      // into the store so the symbology shows what the camera does.
      const double dt_s = 1.0 / cfg.run.rate_hz;
      const display::AircraftPose p = interactive.source == app::CameraSource::kFree
                                          ? interactive.free_camera.step(dt_s)
                                          : tour.at(tour_t_s += dt_s);
      store.publish_position({p.lat_deg, p.lon_deg, p.altitude_ft_msl}, start, Clock::now());
      store.publish_attitude({p.heading_deg, p.pitch_deg, p.roll_deg}, start, Clock::now());
    } else if (link) {
      // [datalink]: the receive threads publish what arrives; the frame only reads.
    } else if (cfg.run.scripted_flight) {
      const sim::FlightState state = flight.at(t_s);
      store.publish_position(state.position, start, Clock::now());
      store.publish_attitude(state.attitude, start, Clock::now());
      store.publish_ground_speed(state.ground_speed_kt, start, Clock::now());
      // Track and vertical speed as a GPS receiver derives them: from successive fixes.
      if (previous_fix && t_s > previous_fix_t_s) {
        const double dt_s = t_s - previous_fix_t_s;
        const double north_m = (state.position.lat_deg - previous_fix->lat_deg) * units::metres_per_deg_lat(state.position.lat_deg);
        const double east_m = (state.position.lon_deg - previous_fix->lon_deg) * units::metres_per_deg_lon(state.position.lat_deg);
        const std::array<datalink::Sample, 2> derived{
            datalink::Sample(datalink::ValueId::kTrack,
                             std::fmod(std::atan2(east_m, north_m) * 180.0 / 3.14159265358979323846 + 360.0, 360.0),
                             datalink::Quality::kValid, start),
            datalink::Sample(datalink::ValueId::kVerticalSpeed,
                             (state.position.altitude_ft_msl - previous_fix->altitude_ft_msl) / dt_s * 60.0,
                             datalink::Quality::kValid, start)};
        store.publish(0, derived, Clock::now());
      }
      previous_fix = state.position;
      previous_fix_t_s = t_s;
    } else {
      store.publish_position({cfg.camera.lat_deg, cfg.camera.lon_deg, cfg.camera.altitude_ft_msl}, start, Clock::now());
      store.publish_attitude({cfg.camera.heading_deg, cfg.camera.pitch_deg, cfg.camera.roll_deg}, start, Clock::now());
    }
    if (uat) uat->feed(seconds_between(run_start, start), Clock::now());  // in real time, as a receiver
    const datalink::OwnshipSnapshot snap = store.snapshot(Clock::now());
    if (discretes) {
      auto inputs = discretes->poll(Clock::now());
      if (inputs && inputs->svs_enable) svs_enabled = *inputs->svs_enable;
      if (inputs) {
        for (std::uint32_t i = 0; i < inputs->declutter_steps; ++i) {
          live.symbology.declutter = symbology::next(live.symbology.declutter);
        }
      }
      if (!inputs) ++discrete_errors;
    }
    loop.display_state().declutter = live.symbology.declutter;
    auto frame = loop.step(snap, {.svs_enabled = svs_enabled});
    if (!frame) return fail(frame.error());
    const bool pose_valid = frame->inputs.pose.has_value();
    const display::FrameRecord& record = clock.end_frame();
    if (!record.deadline_met) {
      spdlog::warn("frame {} missed its deadline: {:.2f} ms > {:.2f} ms", record.index, record.frame_ms,
                   1000.0 / cfg.run.rate_hz);
    }
    loop.record_deadline(record.deadline_met, &record);
    if (Status s = loop.read_coverage(record.index); !s) return fail(s.error());
    if (Status s = renderer.present(); !s) return fail(s.error());
    if (const auto flip = session->platform->last_flip_time()) clock.record_flip(*flip);
    if (discretes) {
      // Heartbeat per presented frame; the fault line follows a degraded frame.
      if (!discretes->frame_presented()) ++discrete_errors;
      if (!discretes->set_fault(!record.deadline_met || loop.health().caution() || !pose_valid)) ++discrete_errors;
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
    bool quit = false;
    for (const display::InputEvent& event : session->platform->take_input()) {
      const app::InteractiveEffects fx = app::handle_input(event, live, interactive);
      if (!fx.message.empty()) std::printf("svs run: %s\n", fx.message.c_str());
      if (fx.render_settings || fx.view) apply_live();
      if (fx.camera_source && interactive.source == app::CameraSource::kFree) {
        interactive.free_camera.set_pose(camera.pose());
      }
      if (fx.camera_source && interactive.source == app::CameraSource::kTour) tour_t_s = 0.0;
      if (fx.save) {
        const std::string path = app::save_path(live);
        if (Status s = app::save_config(live, path); !s) {
          std::fprintf(stderr, "svs: warning: %s\n", s.error().message.c_str());
        }
        if (watcher && watcher->path() == path) watcher->mark_current();  // our own write is no change
      }
      if (fx.reload && watcher) watcher->mark_current();
      if (fx.reload) {
        if (Status s = app::reload_config(live.source_path, live); !s) {
          std::fprintf(stderr, "svs: warning: config not reloaded: %s\n", s.error().message.c_str());
        } else {
          apply_live();
        }
      }
      quit |= fx.quit;
    }
    if (quit) break;
    // The --config file changed on disk: its live keys apply (every half second).
    if (watcher && k % std::max<std::int64_t>(1, static_cast<std::int64_t>(cfg.run.rate_hz / 2.0)) == 0 && watcher->changed()) {
      if (Status s = app::reload_config(watcher->path(), live); !s) {
        std::fprintf(stderr, "svs: warning: config not reloaded: %s\n", s.error().message.c_str());
      } else {
        std::printf("svs run: reloaded %s\n", watcher->path().c_str());
        apply_live();
      }
    }
  }

  const display::FrameSummary summary = clock.summary();
  std::printf("svs run: %s\n", display::format_summary(summary).c_str());
  const datalink::StateSnapshot final_state = store.snapshot(Clock::now());
  if (uat) {
    const UatReplay::Progress& p = uat->progress();
    const datalink::SourceCounters& c = final_state.sources[uat->source()].counters;
    std::printf("svs run: %s: %llu of %llu uplinks received, %llu messages, %llu errors, %zu NEXRAD blocks held\n",
                cfg.uat_file.c_str(), static_cast<unsigned long long>(p.fed_uplinks), static_cast<unsigned long long>(p.uplinks),
                static_cast<unsigned long long>(c.messages), static_cast<unsigned long long>(c.decode_errors),
                final_state.nexrad ? final_state.nexrad->size() : std::size_t{0});
  }
  if (loop.frames_outside_terrain() > 0) {
    std::printf("svs run: %llu frames outside the terrain database (TERRAIN UNAVAILABLE)\n",
                static_cast<unsigned long long>(loop.frames_outside_terrain()));
  }
  if (loop.tile_failures() > 0) {
    std::printf("svs run: %llu terrain tiles failed to load (logged; TERRAIN PARTIAL where they are missing)\n",
                static_cast<unsigned long long>(loop.tile_failures()));
  }
  if (loop.frames_below_terrain() > 0) {
    std::printf("svs run: %llu frames with the aircraft below the terrain (terrain removed, BELOW TERRAIN)\n",
                static_cast<unsigned long long>(loop.frames_below_terrain()));
  }
  char numbers[640];
  std::snprintf(numbers, sizeof numbers,
                "\"width_px\": %lld, \"height_px\": %lld, \"triangles\": %zu, \"stride\": %d, \"remeshes\": %zu, "
                "\"frames_outside_terrain\": %llu, \"frames_below_terrain\": %llu, \"tile_failures\": %llu, "
                "\"discrete_errors\": %zu, "
                "\"display_cautions\": %llu, "
                "\"scene_scale\": {\"mean\": %.4f, \"min\": %.4f, \"changes\": %llu}",
                static_cast<long long>(cfg.view.width_px), static_cast<long long>(cfg.view.height_px),
                scene->mesh.triangle_count(), scene->mesh.stride, loop.remeshes(),
                static_cast<unsigned long long>(loop.frames_outside_terrain()),
                static_cast<unsigned long long>(loop.frames_below_terrain()),
                static_cast<unsigned long long>(loop.tile_failures()), discrete_errors,
                static_cast<unsigned long long>(loop.health().cautions_raised()), loop.scene_scale().mean(),
                loop.scene_scale().min, static_cast<unsigned long long>(loop.degrade().scale_changes()));
  std::string events = "[";
  for (const display::DegradeEvent& e : loop.degrade().events()) {
    char event[256];
    std::snprintf(event, sizeof event, "%s{\"frame\": %llu, \"t\": %.3f, \"action\": %s, \"level\": %d, \"frame_ms\": %.3f}",
                  events.size() > 1 ? ", " : "", static_cast<unsigned long long>(e.frame), e.t_s,
                  display::json_string(e.action).c_str(), e.level, e.frame_ms);
    events += event;
  }
  events += "]";
  const std::string context = "{\"platform\": " + display::json_string(display::to_string(session->platform->kind())) +
                              ", \"gl\": " + display::json_string(session->platform->gl_description()) + ", " +
                              numbers + ", \"dem\": " + display::json_string(scene->dem.source) +
                              ", \"degrade\": {\"enabled\": " + (cfg.degrade.enabled ? "true" : "false") +
                              ", \"final_level\": " + std::to_string(loop.degrade().level()) + ", \"events\": " + events +
                              "}, \"datalink\": " +
                              datalink::snapshot_to_json(final_state, summary.wall_s,
                                                         link ? link->stats() : std::vector<datalink::ChannelStats>{}) +
                              "}";
  const std::string json_path = (std::filesystem::path(cfg.run.output_dir) / cfg.run.timing_json).string();
  if (Status s = display::write_timing_json(json_path, summary, clock.records(), context); !s) return fail(s.error());
  std::printf("svs run: timing written to %s\n", json_path.c_str());
  if (stop_requested() != 0) {
    std::printf("svs run: stopped by %s after %llu frames\n", stop_signal_name(),
                static_cast<unsigned long long>(summary.frames));
    return stopped_exit_status();
  }
  return 0;
}

}  // namespace svs::app
