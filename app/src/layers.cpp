#include "svs/app/layers.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "svs/app/gallery.h"
#include "svs/sim/track.h"
#include "svs/terrain/procedural.h"
#include "svs/terrain/runways.h"

namespace svs::app {

std::vector<display::TrafficTarget> traffic_from(const datalink::StateSnapshot& snap, double max_age_s) {
  std::vector<display::TrafficTarget> out;
  const datalink::ValueSnapshot& own_pressure = snap[datalink::ValueId::kPressureAltitude];
  const bool own_pressure_ok = own_pressure.quality == datalink::Quality::kValid;
  const bool own_msl_ok = snap.position.usable();
  for (const datalink::TrafficSnapshot& t : snap.traffic) {
    const datalink::Gdl90Traffic& r = t.report;
    if (t.age_s > max_age_s || !r.position_valid() || !r.pressure_altitude_ft) continue;
    display::TrafficTarget target;
    target.address = r.address;
    target.callsign = r.callsign;
    target.lat_deg = r.lat_deg;
    target.lon_deg = r.lon_deg;
    if (own_pressure_ok && own_msl_ok) {
      target.relative_altitude_ft = *r.pressure_altitude_ft - own_pressure.value;
      target.altitude_ft_msl = snap.position.value.altitude_ft_msl + target.relative_altitude_ft;
    } else {
      target.altitude_ft_msl = *r.pressure_altitude_ft;
      target.relative_altitude_ft = own_msl_ok ? *r.pressure_altitude_ft - snap.position.value.altitude_ft_msl : 0.0;
    }
    target.vertical_speed_fpm = r.vertical_speed_fpm;
    if (r.track_type == 1 || r.track_type == 3) target.track_deg = r.track_deg;
    target.alert = r.alert_status != 0;
    target.airborne = r.airborne;
    out.push_back(std::move(target));
  }
  return out;
}

namespace {

// A recorded track (OpenSky CSV or G1000 log) as a trajectory: colour a =
// ground speed, colour b = vertical rate (descent positive), width = how far
// the barometric altitude strays from the geometric one (its outliers).
Result<display::Trajectory> trajectory_from_track(const std::string& path) {
  auto track = sim::read_track(path);
  if (!track) return track.error();
  display::Trajectory t;
  t.colour_a = {"ground speed", "kt", 60.0, 260.0};
  t.colour_b = {"descent rate", "fpm", 0.0, 1500.0};
  t.width = {"baro - geometric altitude", "ft", 0.0, 400.0};
  for (const sim::TrackSample& s : track->samples) {
    const std::optional<double> alt = s.msl_altitude_ft ? s.msl_altitude_ft : (s.geo_altitude_ft ? s.geo_altitude_ft : s.baro_altitude_ft);
    if (!alt) continue;
    display::TrajectoryPoint p;
    p.lat_deg = s.lat_deg;
    p.lon_deg = s.lon_deg;
    p.altitude_m_msl = *alt * terrain::kFeetToMetres;
    if (s.ground_speed_kt) p.colour_a = static_cast<float>(*s.ground_speed_kt);
    if (s.vertical_rate_fpm) p.colour_b = static_cast<float>(-*s.vertical_rate_fpm);
    if (s.baro_altitude_ft && s.geo_altitude_ft) p.width = static_cast<float>(std::abs(*s.baro_altitude_ft - *s.geo_altitude_ft));
    t.points.push_back(p);
  }
  spdlog::info("{}: trajectory of {} points ({} rows, {} rejected, {} altitude outliers replaced)", path,
               t.points.size(), track->stats.rows, track->stats.rejected_rows,
               track->stats.baro_outliers + track->stats.geo_outliers);
  return t;
}

}  // namespace

Status attach_layers(display::Renderer& renderer, const app::Config& cfg) {
  if (!cfg.layers.runways_file.empty()) {
    auto table = terrain::read_runways_csv(cfg.layers.runways_file);
    if (!table) return table.error();
    if (table->rejected > 0) {
      spdlog::warn("{}: {} of {} runway rows unusable, skipped (first: {})", cfg.layers.runways_file, table->rejected,
                   table->rows, table->errors.empty() ? "?" : table->errors.front());
    }
    const display::LandingRunway landing{cfg.layers.landing_airport, cfg.layers.landing_runway};
    if (!landing.empty() && !table->find(landing.airport, landing.ident)) {
      return make_error(ErrorCode::kConfig, "runways.landing: no runway " + landing.ident + " at " + landing.airport +
                                                " in " + cfg.layers.runways_file);
    }
    renderer.set_runways(table->runways, landing);
  }
  if (!cfg.layers.trajectory_file.empty()) {
    auto t = trajectory_from_track(cfg.layers.trajectory_file);
    if (!t) return t.error();
    renderer.set_trajectory(*t);
  }
  return {};
}

Status write_layer_gallery(display::Renderer& renderer, const Scene& scene, const app::Config& cfg,
                           const std::string& out_dir) {
  std::optional<Scene> valley;  // built on first use
  bool terrain_replaced = false;
  for (const auto& e : app::layer_gallery_entries(cfg.render)) {
    const Scene* use = &scene;
    if (e.terrain == app::GalleryTerrain::kProceduralValley) {
      if (!valley) {
        const terrain::ProceduralParams params;
        Scene v;
        v.dem = terrain::make_procedural_terrain(params);
        v.frame = std::make_unique<terrain::LocalFrame>(terrain::Geodetic{params.lat_center_deg, params.lon_center_deg, 0.0});
        terrain::GridMeshOptions options;
        options.center_lat_deg = params.lat_center_deg;
        options.center_lon_deg = params.lon_center_deg;
        options.radius_m = 27000.0;
        options.max_triangles = static_cast<std::size_t>(cfg.terrain.max_triangles);
        auto mesh = terrain::build_grid_mesh(v.dem, *v.frame, options);
        if (!mesh) return mesh.error();
        v.mesh = std::move(*mesh);
        valley.emplace(std::move(v));
      }
      if (Status s = renderer.set_terrain(valley->mesh, *valley->frame, &valley->dem); !s) return s;
      terrain_replaced = true;
      use = &*valley;
    } else {
      if (!scene.dem.contains(e.entry.pose.lat_deg, e.entry.pose.lon_deg)) {
        std::printf("svs gallery: %-40s skipped (made for Kauai: --dem N22W160.hgt)\n", e.entry.name.c_str());
        continue;
      }
      if (terrain_replaced) {
        if (Status s = attach_terrain(renderer, scene, cfg); !s) return s;
        terrain_replaced = false;
      }
    }
    display::Camera camera(*use->frame, use->geoid ? &*use->geoid : nullptr);
    display::CameraOptions options;
    options.horizontal_fov_deg = cfg.view.horizontal_fov_deg;
    camera.set_options(options);
    camera.set_viewport(renderer.width_px(), renderer.height_px());
    camera.set_pose(e.entry.pose);
    renderer.set_trajectory(e.trajectory);
    renderer.set_runways(e.runways, e.landing);
    display::FrameView view;
    view.camera = &camera;
    view.settings = e.entry.settings;
    view.traffic = e.traffic;
    auto stats = renderer.render(view);
    if (!stats) return stats.error();
    renderer.finish();
    auto image = renderer.read_frame();
    if (!image) return image.error();
    const std::string path = (std::filesystem::path(out_dir) / (e.entry.name + ".png")).string();
    if (Status s = display::write_image(path, *image); !s) return s;
    std::printf("svs gallery: %-40s %s\n", path.c_str(), e.entry.description.c_str());
  }
  renderer.set_trajectory({});
  renderer.set_runways({}, {});
  if (terrain_replaced) return attach_terrain(renderer, scene, cfg);
  return {};
}

}  // namespace svs::app
