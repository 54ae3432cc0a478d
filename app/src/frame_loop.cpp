#include "svs/app/frame_loop.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include <glm/trigonometric.hpp>
#include <spdlog/spdlog.h>

#include "svs/app/layers.h"
#include "svs/app/nexrad_weather.h"
#include "svs/core/units.h"
#include "svs/display/declutter_layers.h"
#include "svs/symbology/pfd.h"

namespace svs::app {

symbology::PfdState pose_pfd_state(const display::AircraftPose& pose) {
  symbology::PfdState s;
  s.pitch_deg = symbology::valid(pose.pitch_deg);
  s.roll_deg = symbology::valid(pose.roll_deg);
  s.heading_deg = symbology::valid(pose.heading_deg);
  s.altitude_ft = symbology::valid(pose.altitude_ft_msl);
  s.position = symbology::Validity::kValid;
  return s;
}

symbology::Overlay pfd_overlay(const display::Camera& camera, const symbology::PfdState& state,
                               const symbology::Font& font) {
  const symbology::PfdView view{camera.width_px(), camera.height_px(), camera.pixels_per_radian()};
  return symbology::make_pfd_overlay(state, view, font);
}

Result<sim::WeatherProducts> load_weather(const Config& cfg, bool static_uat) {
  if (!cfg.uat_file.empty()) {
    if (!cfg.weather_file.empty()) return make_error(ErrorCode::kConfig, "weather: give file or uat_file, not both");
    if (!static_uat) return sim::WeatherProducts{};
    auto cap = read_uat_capture(cfg.uat_file);
    if (!cap) return cap.error();
    if (cap->bad_lines > 0) spdlog::warn("{}: {} malformed lines, the first {}", cfg.uat_file, cap->bad_lines, cap->first_error);
    const NexradWeather w = nexrad_weather(cap->blocks, {.centre = std::array<double, 2>{cfg.camera.lat_deg, cfg.camera.lon_deg}});
    spdlog::info("{}: {} NEXRAD blocks from {} uplinks, {} within {:.0f} km of the camera", cfg.uat_file, cap->blocks.size(),
                 cap->uplinks, w.blocks_used, NexradGridOptions{}.radius_km);
    return sim::WeatherProducts{w.grid, w.hazards};
  }
  if (cfg.weather_file.empty()) return sim::WeatherProducts{};
  return sim::read_weather_file(cfg.weather_file);
}

FrameLoop::FrameLoop(Scene& scene, const Config& cfg, display::Renderer& renderer, const symbology::Font& font,
                     display::Camera& camera, FrameLoopOptions options)
    : scene_(scene),
      cfg_(cfg),
      renderer_(renderer),
      font_(font),
      camera_(camera),
      options_(std::move(options)),
      policy_(cfg.degrade, 1.0 / cfg.run.rate_hz, cfg.render, cfg.terrain.tau_px, scene.uses_pyramid()),
      health_(cfg.run.health),
      mesh_centre_(camera.eye_enu()) {
  assert(cfg.run.rate_hz > 0.0);
  state_ = display_state_from(cfg.symbology);
}

display::FrameView FrameLoop::view(const symbology::Overlay* overlay, bool draw_terrain, bool profile,
                                   symbology::Declutter level) const {
  display::FrameView v;
  v.camera = &camera_;
  v.settings = display::decluttered(policy_.settings(), level);
  v.settings.profile_passes = profile;
  v.overlay = overlay;
  v.draw_terrain = draw_terrain;
  v.lod_tau_px = policy_.tau_px();
  v.scene_scale = policy_.scene_scale();
  v.traffic = traffic_;
  v.weather_grid = weather_.grid;
  v.hazards = weather_.hazards;
  return v;
}

Status FrameLoop::warm_up(bool with_overlay, bool profiled_too) {
  const symbology::Overlay overlay =
      with_overlay ? pfd_overlay(camera_, pose_pfd_state(camera_.pose()), font_) : symbology::Overlay{};
  for (bool profiled : {false, true}) {
    if (profiled && !profiled_too) break;
    auto warm = renderer_.render(view(with_overlay ? &overlay : nullptr, true, profiled, state_.declutter));
    if (!warm) return warm.error();
    tile_failures_ += warm->tile_failures;  // the pager may report them here already
    renderer_.finish();
  }
  return {};
}

// Keeps the aircraft inside the inner half of the meshed window (grid terrain;
// a pyramid's LOD follows the eye by itself). Where the DEM does not reach the
// aircraft is state, not an error: the last mesh stays, TERRAIN UNAVAILABLE is
// shown, and the window is re-meshed as soon as the aircraft is back over the DEM
// (tried again each time it has moved a quarter window since the last try).
void FrameLoop::keep_mesh_around_eye() {
  const glm::dvec3 eye = camera_.eye_enu();
  if (scene_.uses_pyramid()) {
    // The LOD follows the eye by itself; with the DEM known, the aircraft is
    // "outside the terrain" where the grid path would find nothing to mesh:
    // no DEM within radius_m of it.
    const display::AircraftPose& p = camera_.pose();
    const terrain::DemGrid& dem = scene_.dem;
    const bool far_off = dem.width > 1 && !terrain::dem_within(dem, p.lat_deg, p.lon_deg, cfg_.terrain.radius_m);
    if (far_off != state_.outside_terrain) {
      spdlog::warn("{}: {}", options_.log_name,
                   far_off ? "terrain unavailable here: no DEM within radius_m of the aircraft" : "terrain available again");
    }
    state_.outside_terrain = far_off;
    if (far_off) ++frames_outside_terrain_;
    return;
  }
  if (glm::length(glm::dvec2(eye - mesh_centre_)) <= cfg_.terrain.radius_m / 2.0) {
    state_.outside_terrain = false;
    failed_remesh_at_.reset();  // back inside: a later excursion to the same place tries (and annunciates) again
    return;
  }
  if (failed_remesh_at_ && glm::length(glm::dvec2(eye - *failed_remesh_at_)) <= cfg_.terrain.radius_m / 4.0) {
    state_.outside_terrain = true;  // TERRAIN UNAVAILABLE stays up while the aircraft stays here
    ++frames_outside_terrain_;
    return;  // still where the last try found nothing
  }
  Status s = remesh(scene_, cfg_, camera_.pose().lat_deg, camera_.pose().lon_deg);
  if (s) s = renderer_.set_terrain(scene_.mesh, *scene_.frame, &scene_.dem);
  if (!s) {
    if (!state_.outside_terrain) spdlog::warn("{}: terrain unavailable here: {}", options_.log_name, s.error().message);
    state_.outside_terrain = true;
    failed_remesh_at_ = eye;
    ++frames_outside_terrain_;
    return;
  }
  if (state_.outside_terrain) spdlog::warn("{}: terrain available again, re-meshed around the aircraft", options_.log_name);
  state_.outside_terrain = false;
  failed_remesh_at_.reset();
  mesh_centre_ = eye;
  ++remeshes_;
}

EyePlacement place_eye_over_terrain(const terrain::DemGrid& dem, const display::AircraftPose& pose) {
  EyePlacement p{pose, false};
  if (auto ground = dem.sample(pose.lat_deg, pose.lon_deg)) {  // none off the DEM, or for a pyramid
    p.below_terrain = pose.altitude_ft_msl * units::kFeetToMetres < *ground - FrameLoop::kBelowTerrainFaultM;
    if (!p.below_terrain) {
      p.eye.altitude_ft_msl =
          std::max(pose.altitude_ft_msl, (*ground + FrameLoop::kEyeAboveTerrainM) * units::kMetresToFeet);
    }
  }
  return p;
}

void FrameLoop::place_eye(const display::AircraftPose& pose) {
  const EyePlacement placed = place_eye_over_terrain(scene_.dem, pose);
  const bool below = placed.below_terrain;
  if (below != state_.below_terrain) {
    spdlog::warn("{}: {}", options_.log_name,
                 below ? "aircraft below the terrain database: terrain removed (position or altitude fault)"
                       : "aircraft above the terrain again: terrain restored");
  }
  state_.below_terrain = below;
  if (below) ++frames_below_terrain_;
  camera_.set_pose(placed.eye);
}

Result<FrameOutcome> FrameLoop::step(const datalink::StateSnapshot& snap, const FrameOptions& frame) {
  FrameOutcome out;
  out.inputs = frame_inputs(snap, state_, cfg_.datalink.heading_alignment_deg);
  const FrameInputs& in = out.inputs;
  // The unusual-attitude declutter from this frame's attitude (shown from this
  // frame: add_display_state runs again below).
  state_.unusual_attitude = unusual_attitude_.update(in.pfd.pitch_deg.good() && in.pfd.roll_deg.good(),
                                                     in.pfd.pitch_deg.value, in.pfd.roll_deg.value);
  if (options_.layers) {
    traffic_ = in.traffic;
    // The datalink's weather replaces the configured file's once it has some.
    if (in.weather_grid || in.hazards) {
      weather_ = {in.weather_grid, in.hazards};
    } else if (in.nexrad && in.pose) {
      // FIS-B: the mosaic around the aircraft, again when new blocks came or it moved a quarter of the grid.
      const double moved_km = nexrad_centre_ ? std::hypot((in.pose->lat_deg - (*nexrad_centre_)[0]) * units::metres_per_deg_lat(in.pose->lat_deg),
                                                          (in.pose->lon_deg - (*nexrad_centre_)[1]) * units::metres_per_deg_lon(in.pose->lat_deg)) / 1000.0
                                             : 0.0;
      const NexradGridOptions grid_options{.centre = std::array<double, 2>{in.pose->lat_deg, in.pose->lon_deg}};
      if (in.nexrad != nexrad_mosaic_ || moved_km > grid_options.radius_km / 4.0) {
        const NexradWeather w = nexrad_weather(*in.nexrad, grid_options);
        weather_ = {w.grid, w.hazards};
        nexrad_mosaic_ = in.nexrad;
        nexrad_centre_ = grid_options.centre;
      }
    }
  }
  if (in.pose) place_eye(*in.pose);
  keep_mesh_around_eye();
  add_display_state(out.inputs.pfd, state_);  // again: leaving or regaining the terrain shows from this frame
  // One rule for every cause (symbology::svs_available: attitude, heading,
  // position, below the terrain) plus the SVS switch; without the terrain the
  // overlay draws the blue-over-brown attitude background.
  out.terrain_drawn = in.pose.has_value() && frame.svs_enabled && symbology::svs_available(in.pfd);
  out.inputs.pfd.terrain_removed = !out.terrain_drawn;
  const symbology::Overlay overlay = pfd_overlay(camera_, in.pfd, font_);
  out.inputs_done = Clock::now();
  auto stats = renderer_.render(view(&overlay, out.terrain_drawn, frame.profile, in.pfd.declutter));
  if (!stats) return stats.error();
  out.submitted = Clock::now();
  renderer_.finish();
  out.finished = Clock::now();
  out.stats = std::move(*stats);
  tile_failures_ += out.stats.tile_failures;
  if (!frame.profile) scale_.add(out.stats.scene_scale);
  return out;
}

bool FrameLoop::record_deadline(bool deadline_met, const display::FrameRecord* record, bool profiled) {
  const bool was = health_.caution();
  if (record != nullptr) health_.record_skipped(record->skipped_before);
  state_.display_degraded = health_.record(deadline_met);
  if (options_.log_health && was != health_.caution()) {
    spdlog::warn("{} {}: DISPLAY caution {}", options_.log_name, record ? record->index : 0,
                 health_.caution() ? "raised" : "cleared");
  }
  if (record == nullptr || profiled || !options_.degrade) return false;
  if (!policy_.record(record->index, record->start_s, record->frame_ms)) return false;
  const display::DegradeEvent& e = policy_.events().back();
  spdlog::warn("{} {} at {:.2f} s ({:.1f} ms): degrade {}, level {}", options_.log_name, e.frame, e.t_s, e.frame_ms,
               e.action, e.level);
  return true;
}

Status FrameLoop::read_coverage(std::uint64_t frame_index) {
  auto measured = renderer_.read_terrain_coverage();
  if (!measured) return measured.error();
  if (options_.log_health && measured->gap && !state_.coverage.gap) {
    spdlog::warn("{} {}: terrain database gap in view", options_.log_name, frame_index);
  }
  state_.coverage = std::move(*measured);
  return {};
}

void FrameLoop::set_base(const display::RenderSettings& settings, double tau_px) { policy_.set_base(settings, tau_px); }

}  // namespace svs::app
