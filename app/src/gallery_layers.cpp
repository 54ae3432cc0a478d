// The geo-spatial layer entries of the gallery (svs/app/gallery.h):
// trajectory tube, halo, ghosting, attribute colour and width, distance
// lines, pathway boxes, runway with signs and traffic.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "svs/app/gallery.h"
#include "svs/terrain/geodesy.h"
#include "svs/terrain/procedural.h"
#include "svs/core/units.h"

namespace svs::app {

// Moved from display/ with the program: the renderer's vocabulary unqualified.
using namespace svs::display;  // NOLINT(google-build-using-namespace)
namespace {

// The base look of the layer entries: shaded terrain with AO, shadows and
// aerial perspective, no lines, so only the layer under discussion stands out.
RenderSettings layer_base(const RenderSettings& base) {
  RenderSettings s = methods_off(base, /*ao_and_shadows=*/true);
  s.aerial.enabled = true;
  s.trajectory = TrajectorySettings{};
  s.trajectory.enabled = true;
  s.trajectory.halo = false;
  s.trajectory.ghost = GhostStyle::kOff;
  s.runways = RunwaySettings{};
  s.traffic = TrafficSettings{};
  return s;
}

// Smooth 0 → 1 → 0 bump of width w around c.
double bump(double x, double c, double w) {
  const double u = (x - c) / w;
  return std::abs(u) >= 1.0 ? 0.0 : 0.5 + 0.5 * std::cos(std::numbers::pi * u);
}

// A path across Kauai's Waialeale massif: north along the Alakai plateau west
// of the summit ridge (1500 → 1350 m), a right turn, then east through the
// gap in the ridge at 22.116N (the Wailua headwaters, ~650 m) and down
// towards the east coast (to 700 m). Seen from the east the plateau leg lies
// behind the ridge (up to 1537 m); the east leg comes towards the viewer.
// Points every 50 m, as the simulator samples its paths. Attributes
// (synthetic): wind speed 8 → 34 kt (channel a), crosswind 2 → 18 kt
// (channel b), a deviation near 0.05 with four single-sample outliers (width).
Trajectory kauai_path() {
  const terrain::LocalFrame frame(terrain::Geodetic{22.08, -159.50, 0.0});
  Trajectory t;
  t.colour_a = {"wind speed", "kt", 0.0, 40.0};
  t.colour_b = {"crosswind", "kt", 0.0, 20.0};
  t.width = {"altitude disagreement", "", 0.0, 1.0};
  const glm::dvec3 start{-5700.0, -5500.0, 1500.0};
  const double leg_a = 8000.0, radius = 1500.0, leg_b = 16200.0;
  const double arc = radius * std::numbers::pi / 2.0;
  const double total = leg_a + arc + leg_b;
  const double outliers[] = {4000.0, 13000.0, 15500.0, 17500.0};
  for (double s = 0.0; s <= total + 1e-6; s += 50.0) {
    glm::dvec3 p;
    if (s <= leg_a) {
      p = start + glm::dvec3(0.0, s, -150.0 * s / leg_a);
    } else if (s <= leg_a + arc) {
      const double a = (s - leg_a) / radius;  // radians turned to the right
      p = start + glm::dvec3(radius * (1.0 - std::cos(a)), leg_a + radius * std::sin(a), -150.0);
    } else {
      const double d = s - leg_a - arc;
      p = start + glm::dvec3(radius + d, leg_a + radius, -150.0 - 650.0 * d / leg_b);
    }
    const terrain::Geodetic g = frame.to_geodetic(p);
    TrajectoryPoint tp;
    tp.lat_deg = g.lat_deg;
    tp.lon_deg = g.lon_deg;
    tp.altitude_m_msl = g.height_m;
    const double u = s / total;
    tp.colour_a = static_cast<float>(8.0 + 26.0 * (0.5 - 0.5 * std::cos(std::numbers::pi * u)) + 6.0 * bump(s, 12000.0, 2500.0));
    tp.colour_b = static_cast<float>(2.0 + 16.0 * u * u);
    double w = 0.05 + 0.03 * std::sin(s / 700.0);
    for (double o : outliers) {
      if (std::abs(s - o) < 1.0) w = o == 15500.0 || o == 4000.0 ? 1.0 : 0.7;
    }
    tp.width = static_cast<float>(w);
    t.points.push_back(tp);
  }
  return t;
}

std::string runway_number(double heading_deg) {
  long n = std::lround(heading_deg / 10.0) % 36;
  if (n == 0) n = 36;
  char buf[8];
  std::snprintf(buf, sizeof buf, "%02ld", n);
  return buf;
}

// The simulator's default runway: SVS1 on the procedural valley's floor
// (terrain::procedural_runway_site, 2200 m x 45 m, landing away from the lake).
struct ValleyRunway {
  terrain::Runway runway;
  LandingRunway landing;
  glm::dvec3 threshold_enu{0.0};
  double heading_deg = 0.0;
  double elevation_m = 0.0;
  terrain::Geodetic threshold;
};

ValleyRunway valley_runway(const terrain::LocalFrame& frame) {
  const terrain::ProceduralParams params;
  const terrain::ProceduralRunwaySite site = terrain::procedural_runway_site(params);
  const double h = site.heading_true_deg * units::kDeg;
  const glm::dvec3 dir{std::sin(h), std::cos(h), 0.0};
  const glm::dvec3 centre = frame.to_enu({site.lat_deg, site.lon_deg, site.elevation_m});
  const double half = 1100.0, climb = 0.014 * half;  // the floor climbs ~14 m per km away from the lake
  ValleyRunway v;
  const terrain::Geodetic le = frame.to_geodetic(centre - dir * half);
  const terrain::Geodetic he = frame.to_geodetic(centre + dir * half);
  v.runway.airport = "SVS1";
  v.runway.length_ft = 2 * half / terrain::kFeetToMetres;
  v.runway.width_ft = 45.0 / terrain::kFeetToMetres;
  v.runway.surface = "ASP";
  v.runway.le = {runway_number(site.heading_true_deg), le.lat_deg, le.lon_deg,
                 (site.elevation_m - climb) / terrain::kFeetToMetres, site.heading_true_deg, 0.0};
  v.runway.he = {runway_number(site.heading_true_deg + 180.0), he.lat_deg, he.lon_deg,
                 (site.elevation_m + climb) / terrain::kFeetToMetres, std::fmod(site.heading_true_deg + 180.0, 360.0), 0.0};
  v.landing = {"SVS1", v.runway.le.ident};
  v.threshold_enu = frame.to_enu({le.lat_deg, le.lon_deg, site.elevation_m - climb});
  v.heading_deg = site.heading_true_deg;
  v.elevation_m = site.elevation_m - climb;
  v.threshold = {le.lat_deg, le.lon_deg, site.elevation_m - climb};
  return v;
}

}  // namespace

std::vector<LayerGalleryEntry> layer_gallery_entries(const RenderSettings& base_settings) {
  std::vector<LayerGalleryEntry> g;
  const RenderSettings base = layer_base(base_settings);
  const Trajectory path = kauai_path();
  const AircraftPose overview{22.125, -159.36, 5500.0, 255.0, -8.0, 0.0};  // north-east of the path, looking back along it
  const AircraftPose wall{22.085, -159.46, 2400.0, 275.0, 4.0, 0.0};  // low, facing Waialeale's eastern wall
  const AircraftPose close{22.105, -159.44, 4000.0, 300.0, -10.0, 0.0};  // above the east leg
  auto add = [&](std::string name, std::string description, RenderSettings s, AircraftPose pose) {
    LayerGalleryEntry e;
    e.entry = {std::move(name), std::move(description), std::move(s), pose};
    e.trajectory = path;
    g.push_back(std::move(e));
  };

  RenderSettings tube = base;
  add("trajectory_tube", "the approach path as a hexagonal tube (radius 30 m); hidden parts dropped", tube, overview);
  RenderSettings halo = tube;
  halo.trajectory.halo = true;
  add("trajectory_tube_halo", "+ halo: a soft band whose screen width grows with distance (1 px each side near, 9 px at 20 km)",
      halo, overview);
  RenderSettings ghost = tube;  // without the halo, so the ghost itself shows
  ghost.trajectory.ghost = GhostStyle::kTranslucent;
  ghost.trajectory.ghost_opacity = 0.5;
  add("trajectory_ghosting", "ghosting: the plateau leg behind Waialeale's eastern wall drawn through it, translucent",
      ghost, wall);
  RenderSettings outline = ghost;
  outline.trajectory.ghost = GhostStyle::kOutline;
  add("trajectory_ghosting_outline", "ghosting as an outline: only the hidden tube's silhouette band", outline, wall);
  RenderSettings colour = tube;
  colour.trajectory.colour_by_attributes = true;
  colour.trajectory.ghost = GhostStyle::kTranslucent;
  add("trajectory_two_scale_colour",
      "two colour scales at once: wind speed 0–40 kt yellow → red on the upper faces, crosswind 0–20 kt light → dark blue "
      "on the lower faces", colour, close);
  RenderSettings width = tube;
  width.trajectory.width_by_attribute = true;
  width.trajectory.ghost = GhostStyle::kTranslucent;
  add("trajectory_width_outliers", "width encoding: the radius follows a value; single-sample outliers show as abrupt bulges",
      width, AircraftPose{22.10, -159.43, 4200.0, 290.0, -10.0, 0.0});
  RenderSettings lines = tube;
  lines.trajectory.distance_lines = true;
  lines.trajectory.ghost = GhostStyle::kTranslucent;
  add("trajectory_distance_lines", "distance lines: vertical lines from the tube down to the terrain every 0.5 NM", lines,
      AircraftPose{22.09, -159.445, 4200.0, 330.0, -12.0, 0.0});

  // The procedural valley: the simulator's default runway and a 3° glide path to it.
  const terrain::ProceduralParams params;
  const terrain::LocalFrame valley_frame(terrain::Geodetic{params.lat_center_deg, params.lon_center_deg, 0.0});
  const ValleyRunway v = valley_runway(valley_frame);
  const double hdg = v.heading_deg * units::kDeg;
  const glm::dvec3 outward{-std::sin(hdg), -std::cos(hdg), 0.0};
  Trajectory glide;
  for (double d = 5.0 * units::kMetresPerNm; d >= 0.0; d -= 50.0) {
    const glm::dvec3 p = v.threshold_enu + outward * d + glm::dvec3(0.0, 0.0, 15.0 + d * std::tan(3.0 * units::kDeg));
    const terrain::Geodetic geo = valley_frame.to_geodetic(p);
    glide.points.push_back({geo.lat_deg, geo.lon_deg, geo.height_m});
  }
  auto pose_on_final = [&](double nm, double above_path_m, double pitch_deg) {
    const glm::dvec3 p = v.threshold_enu + outward * (nm * units::kMetresPerNm) +
                         glm::dvec3(0.0, 0.0, 15.0 + nm * units::kMetresPerNm * std::tan(3.0 * units::kDeg) + above_path_m);
    const terrain::Geodetic geo = valley_frame.to_geodetic(p);
    return AircraftPose{geo.lat_deg, geo.lon_deg, geo.height_m / terrain::kFeetToMetres, v.heading_deg, pitch_deg, 0.0};
  };
  LayerGalleryEntry boxes;
  RenderSettings box_settings = base;
  box_settings.trajectory.style = TrajectoryStyle::kBoxes;
  box_settings.trajectory.ghost = GhostStyle::kTranslucent;
  boxes.entry = {"trajectory_boxes", "Garmin-style pathway boxes every 0.3 NM down a 3° glide path to the valley runway",
                 box_settings, pose_on_final(4.6, 25.0, -3.0)};
  boxes.terrain = GalleryTerrain::kProceduralValley;
  boxes.trajectory = glide;
  boxes.runways = {v.runway};
  boxes.landing = v.landing;
  g.push_back(std::move(boxes));

  // Traffic relative to an ownship pose: nm along the approach from the threshold, metres right of it.
  const glm::dvec3 right{std::cos(hdg), -std::sin(hdg), 0.0};
  auto traffic_at = [&](const AircraftPose& own, double nm_from_threshold, double right_m, double rel_ft,
                        std::optional<double> vs_fpm, bool alert, std::uint32_t address) {
    const glm::dvec3 p = v.threshold_enu + outward * (nm_from_threshold * units::kMetresPerNm) + right * right_m;
    const terrain::Geodetic geo = valley_frame.to_geodetic(glm::dvec3(p.x, p.y, 0.0));
    TrafficTarget t;
    t.address = address;
    t.lat_deg = geo.lat_deg;
    t.lon_deg = geo.lon_deg;
    t.altitude_ft_msl = own.altitude_ft_msl + rel_ft;
    t.relative_altitude_ft = rel_ft;
    t.vertical_speed_fpm = vs_fpm;
    t.alert = alert;
    return t;
  };

  RenderSettings rw = base;
  rw.trajectory.enabled = false;
  LayerGalleryEntry runway;
  runway.entry = {"runway", "the landing runway conformal on the valley floor 0.6 NM out: highlighted outline, centreline, "
                            "extended centreline with a tick every NM; traffic on the parallel downwind, 400 ft above, descending",
                  rw, pose_on_final(0.6, 30.0, -7.0)};
  runway.terrain = GalleryTerrain::kProceduralValley;
  runway.runways = {v.runway};
  runway.landing = v.landing;
  runway.traffic = {traffic_at(runway.entry.pose, -0.6, -700.0, 400.0, -700.0, false, 0xA1B2C3)};
  g.push_back(std::move(runway));

  // 6 NM out, above the valley: the airport sign with its identifier, traffic
  // proximate (filled), farther (hollow) and alerting (amber), each with its relative altitude.
  LayerGalleryEntry sign;
  AircraftPose far = pose_on_final(6.0, 0.0, -6.0);
  far.altitude_ft_msl = 7500.0;  // clear of the terrain where the valley bends
  sign.entry = {"airport_sign", "6 NM out: the airport sign with identifier (sign from 15 NM, identifier from 8 NM, none inside "
                                "4.5 NM); traffic: proximate (filled), other (hollow), alert (amber), relative altitude in 100 ft",
                rw, far};
  sign.terrain = GalleryTerrain::kProceduralValley;
  sign.runways = {v.runway};
  sign.landing = v.landing;
  sign.traffic = {traffic_at(far, 4.0, 900.0, 500.0, -900.0, false, 0xA1B2C3),
                  traffic_at(far, 1.0, -1500.0, -1500.0, std::nullopt, false, 0xC0FFEE),
                  traffic_at(far, 4.5, -700.0, -300.0, 1200.0, true, 0xBADA55)};
  g.push_back(std::move(sign));
  return g;
}

}  // namespace svs::app
