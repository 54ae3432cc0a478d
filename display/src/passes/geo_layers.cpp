#include "passes/geo_layers.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <spdlog/spdlog.h>

#include "passes/layer_draw.h"
#include "passes/overlay_pass.h"
#include "svs/core/clock.h"
#include "svs/symbology/text.h"

namespace svs::display {
namespace {

// What the placed geometry was computed for: the camera's scene frame and geoid.
struct Placement {
  double lat = 0.0, lon = 0.0, h = 0.0;
  const terrain::GeoidModel* geoid = nullptr;
  bool operator==(const Placement&) const = default;
};

Placement placement_of(const Camera& c) {
  const terrain::Geodetic& o = c.scene().origin();
  return {o.lat_deg, o.lon_deg, o.height_m, c.geoid()};
}

// Ground layers (runways, centreline) lie on a terrain mesh that is only as
// exact as its DEM: they count as visible unless clearly behind the terrain.
LayerDrawState ground_state(GhostStyle ghost, double ghost_opacity) {
  LayerDrawState st;
  st.tolerance_m = 60.0f;
  st.tolerance_rel = 0.06f;
  st.ghost = ghost == GhostStyle::kOff ? GhostStyle::kOff : GhostStyle::kTranslucent;
  st.ghost_opacity = static_cast<float>(ghost_opacity);
  return st;
}

}  // namespace

struct GeoLayers::Impl {
  Trajectory trajectory;
  std::vector<terrain::Runway> runways;
  LandingRunway landing;
  std::vector<TrafficTarget> traffic;
  std::optional<layers::HeightField> heights;
  TimePoint trajectory_set_at = Clock::now();

  // Placed geometry and what it was built from.
  std::optional<Placement> placed_for;
  bool path_dirty = true, runways_dirty = true;
  std::optional<TrajectorySettings> trajectory_built;
  std::optional<RunwaySettings> runways_built;
  layers::Path path;
  LayerMesh tube, boxes, runway_surfaces;
  std::vector<layers::RibbonSegment> halo, runway_lines, runway_extended, distance_lines;
  bool distance_lines_grounded = false;  // every line ends at a known terrain height
  std::vector<layers::AirportMark> airports;

  std::optional<LayerDraw> gl;
  std::optional<OverlayPass> overlay_pass;
  std::optional<symbology::Font> font;
  int font_px = 0;
  bool font_failed = false;
  LayerCounts counts;

  void update_geometry(const Camera& camera, const RenderSettings& s);
  // Whether the eye is inside the tube (or within a radius of its wall).
  bool eye_inside_tube(const glm::dvec3& eye, const TrajectorySettings& t) const {
    for (std::size_t i = 1; i < path.points.size(); ++i) {
      const layers::PathPoint& a = path.points[i - 1];
      const layers::PathPoint& b = path.points[i];
      const glm::dvec3 ab = b.enu - a.enu;
      const double len2 = glm::dot(ab, ab);
      const double k = len2 > 0.0 ? std::clamp(glm::dot(eye - a.enu, ab) / len2, 0.0, 1.0) : 0.0;
      const double r = t.tube_radius_m * std::max(layers::width_factor(a.w, t), layers::width_factor(b.w, t));
      if (glm::length(eye - (a.enu + k * ab)) < 2.0 * r) return true;
    }
    return false;
  }
  void update_distance_lines(const Camera& camera, const TrajectorySettings& s);
  const symbology::Font* label_font(int height_px);
  std::size_t draw_symbols(const Camera& camera, const RenderSettings& s);
};

void GeoLayers::Impl::update_geometry(const Camera& camera, const RenderSettings& s) {
  const Placement now = placement_of(camera);
  if (placed_for != now) {
    path_dirty = runways_dirty = true;
    placed_for = now;
  }
  const layers::ToEnu to_enu = [&camera](double lat, double lon, double alt_m) { return camera.to_enu(lat, lon, alt_m); };
  if (path_dirty) {
    path = layers::simplify_path(layers::place_path(trajectory, to_enu));
    trajectory_built.reset();
    path_dirty = false;
  }
  if (trajectory_built != s.trajectory) {
    tube.upload(s.trajectory.style == TrajectoryStyle::kTube ? layers::build_tube(path, s.trajectory) : layers::Mesh{});
    boxes.upload(s.trajectory.style == TrajectoryStyle::kBoxes ? layers::build_boxes(path, s.trajectory) : layers::Mesh{});
    halo = layers::build_halo(path, s.trajectory);
    trajectory_built = s.trajectory;
  }
  if (runways_dirty || runways_built != s.runways) {
    layers::RunwayGeometry g = layers::build_runways(runways, landing, s.runways, to_enu);
    runway_surfaces.upload(g.surfaces);
    runway_lines = std::move(g.lines);
    runway_extended = std::move(g.extended);
    airports = layers::airport_marks(runways, to_enu);
    runways_built = s.runways;
    runways_dirty = false;
  }
}

// Vertical lines from the bottom of the tube to the terrain every spacing
// along the path (moving along it at distance_line_speed_mps).
void GeoLayers::Impl::update_distance_lines(const Camera& camera, const TrajectorySettings& s) {
  distance_lines.clear();
  distance_lines_grounded = true;
  if (!s.distance_lines || path.points.size() < 2) return;
  const double t_s = seconds_between(trajectory_set_at, Clock::now());
  const double phase = s.distance_line_speed_mps > 0.0 ? s.distance_line_speed_mps * t_s : 0.0;
  const double half_w = 0.5 * s.distance_line_width_px;
  for (double station : layers::distance_line_stations(path.length_m(), s.distance_line_spacing_m, phase)) {
    const layers::PathPoint p = path.at(station);
    const double r = s.style == TrajectoryStyle::kTube ? s.tube_radius_m * layers::width_factor(p.w, s)
                                                       : 0.5 * s.box_height_m * layers::width_factor(p.w, s);
    layers::RibbonSegment seg;
    seg.a = p.enu - glm::dvec3(0.0, 0.0, r);
    const terrain::Geodetic g = camera.scene().to_geodetic(p.enu);
    std::optional<double> ground = heights ? heights->height_m(g.lat_deg, g.lon_deg) : std::nullopt;
    // Unknown ground: far down, and the terrain depth test ends the line where it enters the surface.
    seg.b = ground ? camera.to_enu(g.lat_deg, g.lon_deg, *ground) : glm::dvec3(p.enu.x, p.enu.y, -500.0);
    if (seg.b.z >= seg.a.z) continue;  // the path is below the ground here
    seg.colour = {s.distance_line_colour[0], s.distance_line_colour[1], s.distance_line_colour[2],
                  static_cast<float>(s.distance_line_opacity)};
    seg.near_px = seg.far_px = static_cast<float>(half_w);
    seg.far_m = 1.0f;
    seg.along_b = static_cast<float>(seg.a.z - seg.b.z);
    distance_lines_grounded = distance_lines_grounded && ground.has_value();
    distance_lines.push_back(seg);
  }
}

const symbology::Font* GeoLayers::Impl::label_font(int height_px) {
  const int px = std::max(9, static_cast<int>(std::lround(15.0 * height_px / 768.0)));
  if (font && font_px == px) return &*font;
  if (font_failed) return nullptr;
  auto loaded = symbology::Font::load(symbology::kDefaultFontPath, px);
  if (!loaded) {
    spdlog::warn("layer labels off (airport identifiers, relative altitudes): {}", loaded.error().message);
    font_failed = true;
    return nullptr;
  }
  font.emplace(std::move(*loaded));
  font_px = px;
  return &*font;
}

std::size_t GeoLayers::Impl::draw_symbols(const Camera& camera, const RenderSettings& s) {
  const bool want_signs = s.runways.enabled && s.runways.signs && !airports.empty();
  const bool want_traffic = s.traffic.enabled && !traffic.empty();
  if (!want_signs && !want_traffic) return 0;
  const int w = camera.width_px(), h = camera.height_px();
  const float scale = static_cast<float>(h) / 768.0f;
  const symbology::Font* font_ptr = label_font(h);
  symbology::Overlay overlay;
  if (font_ptr != nullptr) overlay.atlas = font_ptr->atlas();
  const glm::dvec3 eye = camera.eye_enu();
  auto on_screen = [&](const glm::dvec3& enu, double& x, double& y) {
    const double margin = 60.0 * scale;
    return camera.project(enu, x, y) && x > -margin && x < w + margin && y > -margin && y < h + margin;
  };
  std::size_t symbols = 0;
  if (want_signs) {
    for (const auto& a : airports) {
      const double nm = glm::length(glm::dvec2(a.enu - eye)) / layers::kMetresPerNm;
      const layers::SignStage stage = layers::airport_sign_stage(nm, s.runways);
      double x = 0, y = 0;
      if (stage == layers::SignStage::kNone || !on_screen(a.enu, x, y)) continue;
      layers::add_airport_sign(overlay, font_ptr, static_cast<float>(x), static_cast<float>(y), scale, stage, a.ident);
      ++symbols;
    }
  }
  if (want_traffic) {
    for (const auto& t : traffic) {
      const glm::dvec3 enu = camera.to_enu(t.lat_deg, t.lon_deg, t.altitude_ft_msl * terrain::kFeetToMetres);
      const double nm = glm::length(glm::dvec2(enu - eye)) / layers::kMetresPerNm;
      const layers::TrafficKind kind = layers::traffic_kind(t, nm, s.traffic);
      double x = 0, y = 0;
      if (kind == layers::TrafficKind::kNone || !on_screen(enu, x, y)) continue;
      layers::add_traffic_symbol(overlay, s.traffic.labels ? font_ptr : nullptr, static_cast<float>(x), static_cast<float>(y),
                                 static_cast<float>(s.traffic.symbol_px) * scale, kind, t, s.traffic);
      ++symbols;
    }
  }
  if (symbols > 0) {
    if (!overlay_pass) {
      auto pass = OverlayPass::create();
      if (!pass) {
        spdlog::error("layer symbols: {}", pass.error().message);
        return 0;
      }
      overlay_pass.emplace(std::move(*pass));
    }
    overlay_pass->draw(overlay, w, h);
  }
  return symbols;
}

GeoLayers::GeoLayers(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GeoLayers::~GeoLayers() = default;

Result<std::unique_ptr<GeoLayers>> GeoLayers::create() {
  auto impl = std::make_unique<Impl>();
  auto gl = LayerDraw::create();
  if (!gl) return gl.error();
  impl->gl.emplace(std::move(*gl));
  return std::unique_ptr<GeoLayers>(new GeoLayers(std::move(impl)));
}

void GeoLayers::set_trajectory(const Trajectory& path) {
  impl_->trajectory = path;
  impl_->path_dirty = true;
  impl_->trajectory_set_at = Clock::now();
}

void GeoLayers::set_runways(const std::vector<terrain::Runway>& runways, const LandingRunway& landing) {
  impl_->runways = runways;
  impl_->landing = landing;
  impl_->runways_dirty = true;
}

void GeoLayers::set_traffic(const std::vector<TrafficTarget>& traffic) { impl_->traffic = traffic; }

void GeoLayers::set_terrain_heights(std::optional<layers::HeightField> heights) {
  impl_->heights = std::move(heights);
}

const LayerCounts& GeoLayers::last_counts() const { return impl_->counts; }

std::size_t GeoLayers::draw(const FrameContext& frame) {
  Impl& m = *impl_;
  m.counts = {};
  const Camera& camera = *frame.camera;
  const RenderSettings& s = *frame.settings;
  const bool want_path = s.trajectory.enabled && !m.trajectory.empty();
  const bool want_runways = s.runways.enabled && !m.runways.empty();
  if (!want_path && !want_runways && !(s.traffic.enabled && !m.traffic.empty())) return 0;
  m.update_geometry(camera, s);
  LayerDraw& gl = *m.gl;
  gl.begin(frame);
  std::size_t tris = 0;
  if (want_runways) {
    LayerDrawState st = ground_state(s.trajectory.ghost, s.trajectory.ghost_opacity);
    st.two_sided = true;
    st.lit = false;
    tris += gl.mesh(m.runway_surfaces, st);
    tris += gl.ribbons(m.runway_lines, st);
    st.dash_m = {300.0f, 500.0f};
    tris += gl.ribbons(m.runway_extended, st);
  }
  if (want_path) {
    const TrajectorySettings& t = s.trajectory;
    LayerDrawState st;
    st.ghost = t.ghost;
    st.ghost_opacity = static_cast<float>(t.ghost_opacity);
    st.near_fade_m = {static_cast<float>(0.3 * t.near_fade_m), static_cast<float>(t.near_fade_m)};
    st.depth_write = true;
    if (t.style == TrajectoryStyle::kTube) {
      // Flying inside the tube its inner wall, faded near the eye, filled most
      // of the screen ahead (llvmpipe: ~10 ms for ~170 triangles) as a smear
      // behind the flight path marker: from inside, only the outer wall of the
      // tube's farther turns is drawn.
      st.cull_back = m.eye_inside_tube(camera.eye_enu(), t);
      tris += gl.mesh(m.tube, st);
    } else {
      st.two_sided = true;
      st.range_m = static_cast<float>(t.box_range_m);
      tris += gl.mesh(m.boxes, st);
    }
    m.update_distance_lines(camera, t);
    if (!m.distance_lines.empty()) {
      // Lines ending at a known ground height may be ghosted behind ridges;
      // lines cut by the depth test alone may not (their buried part would show).
      LayerDrawState line = st;
      line.depth_write = false;
      line.two_sided = false;
      line.range_m = 0.0f;
      line.near_fade_m = {0.0f, 0.0f};
      if (!m.distance_lines_grounded) line.ghost = GhostStyle::kOff;
      tris += gl.ribbons(m.distance_lines, line);
    }
    if (t.halo) {
      LayerDrawState halo = st;
      halo.depth_write = false;
      halo.halo_profile = true;
      halo.ghost = t.ghost == GhostStyle::kOff ? GhostStyle::kOff : GhostStyle::kTranslucent;
      tris += gl.ribbons(m.halo, halo);
    }
  }
  gl.end();
  m.counts.triangles = tris;
  m.counts.path_points = m.path.points.size();
  m.counts.symbols = m.draw_symbols(camera, s);
  return tris;
}

}  // namespace svs::display
