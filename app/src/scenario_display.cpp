#include "svs/app/scenario_display.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <tuple>

#include "svs/display/airports.h"
#include "svs/display/capture.h"
#include "svs/display/trajectory.h"
#include "svs/core/units.h"

namespace svs::app {

Result<std::unique_ptr<DisplayView>> open_display_view(const app::Config& cfg) {
  auto scene = load_scene(cfg);
  if (!scene) return scene.error();
  auto session = open_session(cfg, /*window=*/false);
  if (!session) return session.error();
  auto font = load_symbology_font(cfg);
  if (!font) return font.error();
  auto view = std::make_unique<DisplayView>(DisplayView{std::move(*scene), std::move(*session), std::move(*font)});
  if (Status s = attach_terrain(*view->session.renderer, view->scene, cfg); !s) return s.error();
  view->session.renderer->set_legend_font(view->font);
  return view;
}

app::Config scenario_display_config(const sim::Scenario& sc, app::Config cfg, bool size_from_scenario,
                                        double rate_hz) {
  if (size_from_scenario) {
    cfg.view.width_px = sc.width_px;
    cfg.view.height_px = sc.height_px;
  }
  cfg.run.rate_hz = rate_hz;
  if (sc.terrain.procedural()) {
    cfg.terrain.dem.clear();
    cfg.terrain.pyramid.clear();  // the procedural grid is generated, not paged
    cfg.terrain.procedural_seed = sc.terrain.procedural_seed;
    // The procedural grid is centred on the scene origin, which is where the sim expects it.
    cfg.camera.lat_deg = sc.terrain.procedural_lat_deg;
    cfg.camera.lon_deg = sc.terrain.procedural_lon_deg;
  } else {
    cfg.terrain.dem = sc.terrain.dem;  // drawn as terrain.mesh says (by default its cached pyramid)
    cfg.terrain.pyramid.clear();
    cfg.camera.lat_deg = sc.runway.lat_deg;
    cfg.camera.lon_deg = sc.runway.lon_deg;
  }
  return cfg;
}

display::AircraftPose sim_pose(const sim::Simulator& sim) {
  const auto& st = sim.state();
  return {st.position.lat_deg, st.position.lon_deg, st.position.altitude_ft_msl, st.heading_deg, st.pitch_deg, st.roll_deg};
}

terrain::Runway runway_of(const sim::Scenario& sc) {
  terrain::Runway r;
  r.airport = sc.runway.airport.empty() ? "SIM" : sc.runway.airport;
  r.length_ft = sc.runway.length_m / units::kFeetToMetres;
  r.width_ft = sc.runway.width_m / units::kFeetToMetres;
  r.le.ident = sc.runway.ident.empty() ? "RWY" : sc.runway.ident;
  r.le.lat_deg = sc.runway.lat_deg;
  r.le.lon_deg = sc.runway.lon_deg;
  r.le.elevation_ft = sc.runway.elevation_ft;
  r.le.heading_true_deg = sc.runway.heading_true_deg;
  r.he.ident = r.le.ident + "-far";
  std::tie(r.he.lat_deg, r.he.lon_deg) = sim::offset_from_threshold(sc.runway, -sc.runway.length_m, 0.0);
  r.he.elevation_ft = sc.runway.elevation_ft;
  r.he.heading_true_deg = std::fmod(sc.runway.heading_true_deg + 180.0, 360.0);
  return r;
}

void attach_scenario_layers(display::Renderer& renderer, const sim::Simulator& sim, const sim::Scenario& sc) {
  display::Trajectory path;
  const auto geo = sim.path().geodetic();
  for (std::size_t i = 0; i < geo.size(); i += 4) path.points.push_back({geo[i].lat_deg, geo[i].lon_deg, geo[i].height_m});
  if (!geo.empty() && (geo.size() - 1) % 4 != 0) path.points.push_back({geo.back().lat_deg, geo.back().lon_deg, geo.back().height_m});
  renderer.set_trajectory(path);
  const terrain::Runway rw = runway_of(sc);
  renderer.set_runways({rw}, display::LandingRunway{rw.airport, rw.le.ident});
}

Result<std::unique_ptr<sim::Simulator>> scenario_simulator(const sim::Scenario& sc, const terrain::DemGrid& dem) {
  const terrain::DemGrid* grid = &dem;
  return sim::Simulator::create(sc, [grid](double lat, double lon) -> std::optional<double> {
    auto h = grid->sample(lat, lon);
    return h ? std::optional<double>(*h) : std::nullopt;
  });
}

std::vector<datalink::Protocol> scenario_protocols(const sim::Scenario& sc) {
  std::vector<datalink::Protocol> protocols;
  for (const sim::StreamSpec& s : sc.datalink.streams) {
    if (std::find(protocols.begin(), protocols.end(), s.protocol) == protocols.end()) protocols.push_back(s.protocol);
  }
  return protocols;
}

std::string channel_name(datalink::Protocol p, const std::string& where) {
  return std::string(datalink::to_string(p)) + ":" + where;
}

std::string json_number(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3f", std::isfinite(v) ? v : 0.0);
  return buf;
}

Status write_text_file(const std::string& path, const std::string& text) {
  return display::write_file_atomically(path, text.data(), text.size());
}

}  // namespace svs::app
