// Geometry of the geo-spatial layers and the rules of their symbols, as numbers:
// path placement and simplification, tube and pathway boxes, halo widths,
// distance-line stations, terrain heights from the grid mesh, runways and the
// extended centreline, airport sign stages, traffic kinds and labels.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "svs/app/layers.h"
#include "layers/layer_geometry.h"
#include "svs/core/clock.h"
#include "svs/datalink/gdl90.h"
#include "svs/datalink/ingest.h"
#include "svs/app/gallery.h"
#include "svs/terrain/grid_mesh.h"

using namespace svs;
using namespace svs::display;
using namespace svs::app;

namespace {

// A flat-earth stand-in for Camera::to_enu: 1e-5 degree = 1 m, altitude as z.
glm::dvec3 flat(double lat, double lon, double alt) { return {lon * 1e5, lat * 1e5, alt}; }

Trajectory straight(int n, double step_m, double alt_m = 1000.0) {
  Trajectory t;
  for (int i = 0; i < n; ++i) t.points.push_back({0.0, i * step_m * 1e-5, alt_m});
  return t;
}

}  // namespace

TEST(TrajectoryPath, PlacementDropsRepeatsAndNormalisesAttributes) {
  Trajectory t;
  t.colour_a = {"wind", "kt", 10.0, 30.0};
  t.points = {{0.0, 0.0, 100.0, 10.0f, kNoAttribute, 0.5f},
              {0.0, 0.0, 100.0, 20.0f, kNoAttribute, 0.5f},  // same place: dropped
              {0.0, 0.001, 100.0, 40.0f, kNoAttribute, 0.5f}};
  const layers::Path p = layers::place_path(t, flat);
  ASSERT_EQ(p.points.size(), 2u);
  EXPECT_FLOAT_EQ(p.points[0].a, 0.0f);
  EXPECT_FLOAT_EQ(p.points[1].a, 1.0f);  // clamped to the scale
  EXPECT_TRUE(std::isnan(p.points[1].b));
  EXPECT_NEAR(p.length_m(), 100.0, 1e-6);
  EXPECT_NEAR(p.at(50.0).enu.x, 50.0, 1e-6);
  EXPECT_FLOAT_EQ(p.at(25.0).a, 0.25f);
}

TEST(TrajectoryPath, SimplificationKeepsTurnsAndOutliersDropsStraightRuns) {
  Trajectory t = straight(201, 25.0);  // 5 km straight, 25 m samples
  const layers::Path plain = layers::simplify_path(layers::place_path(t, flat));
  EXPECT_EQ(plain.points.size(), 2u);
  EXPECT_NEAR(plain.length_m(), 5000.0, 1e-6);
  // An outlier in the width channel stays, with its neighbours (an abrupt change).
  for (auto& p : t.points) p.width = 0.05f;
  t.points[100].width = 1.0f;
  const layers::Path outlier = layers::simplify_path(layers::place_path(t, flat));
  ASSERT_EQ(outlier.points.size(), 5u);
  EXPECT_FLOAT_EQ(outlier.points[2].w, 1.0f);
  EXPECT_NEAR(outlier.points[2].s_m, 2500.0, 1e-6);
  // A 90° turn of radius 1 km stays within 2 m of the original samples.
  Trajectory arc;
  for (int i = 0; i <= 100; ++i) {
    const double a = std::numbers::pi / 2 * i / 100.0;
    arc.points.push_back({1000.0 * std::sin(a) * 1e-5, 1000.0 * (1 - std::cos(a)) * 1e-5, 500.0});
  }
  const layers::Path full = layers::place_path(arc, flat);
  const layers::Path simple = layers::simplify_path(full);
  EXPECT_LT(simple.points.size(), 30u);
  EXPECT_GT(simple.points.size(), 5u);
  for (const auto& p : full.points) {
    double best = 1e9;
    for (std::size_t i = 0; i + 1 < simple.points.size(); ++i) {
      const glm::dvec3 a = simple.points[i].enu, b = simple.points[i + 1].enu;
      const double u = std::clamp(glm::dot(p.enu - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
      best = std::min(best, glm::length(p.enu - (a + (b - a) * u)));
    }
    EXPECT_LE(best, 2.0 + 1e-9);
  }
}

TEST(TrajectoryTube, HexagonRingsFlatFacesTwoColourScalesOnTheTwoHalves) {
  Trajectory t = straight(3, 500.0);
  for (auto& p : t.points) {
    p.colour_a = 40.0f;  // top of scale a: red
    p.colour_b = 0.0f;   // bottom of scale b: light blue
  }
  TrajectorySettings s;
  s.colour_by_attributes = true;
  const layers::Path path = layers::place_path(t, flat);
  const layers::Mesh m = layers::build_tube(path, s);
  EXPECT_EQ(m.triangles(), 2u * 6u * 2u);  // 2 per side per segment
  ASSERT_EQ(m.vertices.size(), 3u * 12u);
  std::size_t upper = 0, lower = 0;
  for (const auto& v : m.vertices) {
    const glm::dvec3 world = m.origin + glm::dvec3(v.position);
    // Every corner lies on the radius around the axis (the path runs along +x at z = 1000).
    EXPECT_NEAR(std::hypot(world.y, world.z - 1000.0), s.tube_radius_m, 1e-3);
    if (v.normal.z > 0.01f) {
      ++upper;
      EXPECT_NEAR(v.colour.r, s.colour_a_high[0], 1e-6);
      EXPECT_NEAR(v.colour.b, s.colour_a_high[2], 1e-6);
    } else if (v.normal.z < -0.01f) {
      ++lower;
      EXPECT_NEAR(v.colour.b, s.colour_b_low[2], 1e-6);
      EXPECT_NEAR(v.colour.r, s.colour_b_low[0], 1e-6);
    }
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5);
  }
  EXPECT_EQ(upper, 3u * 3u * 2u);  // 3 upper faces, 2 vertices each, 3 rings
  EXPECT_EQ(lower, 3u * 3u * 2u);
  // Faces wind counter-clockwise seen from outside.
  for (std::size_t i = 0; i < m.indices.size(); i += 3) {
    const auto& a = m.vertices[m.indices[i]];
    const auto& b = m.vertices[m.indices[i + 1]];
    const auto& c = m.vertices[m.indices[i + 2]];
    EXPECT_GT(glm::dot(glm::cross(b.position - a.position, c.position - a.position), a.normal), 0.0f);
  }
  // Without colour encoding the tube is the tube colour.
  s.colour_by_attributes = false;
  for (const auto& v : layers::build_tube(path, s).vertices) EXPECT_FLOAT_EQ(v.colour.r, s.tube_colour[0]);
}

TEST(TrajectoryTube, WidthChannelScalesTheRadiusAtItsPoint) {
  Trajectory t = straight(5, 100.0);
  for (auto& p : t.points) p.width = 0.0f;
  t.points[2].width = 1.0f;
  TrajectorySettings s;
  s.width_by_attribute = true;
  s.width_max_scale = 3.0;
  const layers::Mesh m = layers::build_tube(layers::place_path(t, flat), s);
  auto ring_radius = [&](std::size_t ring) {
    const glm::dvec3 w = m.origin + glm::dvec3(m.vertices[ring * 12].position);
    return std::hypot(w.y, w.z - 1000.0);
  };
  EXPECT_NEAR(ring_radius(1), s.tube_radius_m, 1e-3);
  EXPECT_NEAR(ring_radius(2), 3.0 * s.tube_radius_m, 1e-3);
  EXPECT_NEAR(ring_radius(3), s.tube_radius_m, 1e-3);
  s.width_by_attribute = false;
  EXPECT_DOUBLE_EQ(layers::width_factor(1.0f, s), 1.0);
}

TEST(TrajectoryBoxes, UprightFramesEverySpacingFacingAlongThePath) {
  const Trajectory t = straight(2, 2000.0);  // 2 km along +x
  TrajectorySettings s;
  s.box_spacing_m = 556.0;
  const layers::Mesh m = layers::build_boxes(layers::place_path(t, flat), s);
  ASSERT_EQ(m.vertices.size(), 3u * 8u);  // boxes at 556, 1112, 1668 m
  EXPECT_EQ(m.triangles(), 3u * 8u);
  for (std::size_t b = 0; b < 3; ++b) {
    double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9, zmin = 1e9, zmax = -1e9;
    for (std::size_t k = 0; k < 4; ++k) {  // the outer corners
      const glm::dvec3 w = m.origin + glm::dvec3(m.vertices[b * 8 + k].position);
      xmin = std::min(xmin, w.x), xmax = std::max(xmax, w.x);
      ymin = std::min(ymin, w.y), ymax = std::max(ymax, w.y);
      zmin = std::min(zmin, w.z), zmax = std::max(zmax, w.z);
    }
    EXPECT_NEAR(xmin, 556.0 * static_cast<double>(b + 1), 1e-3);
    EXPECT_NEAR(xmax, 556.0 * static_cast<double>(b + 1), 1e-3);  // a plane across the path
    EXPECT_NEAR(ymax - ymin, s.box_width_m, 1e-3);
    EXPECT_NEAR(zmax - zmin, s.box_height_m, 1e-3);
    EXPECT_NEAR(0.5 * (zmax + zmin), 1000.0, 1e-3);  // centred on the path
    EXPECT_NEAR(m.vertices[b * 8].normal.x, -1.0f, 1e-6);  // facing the approaching aircraft
  }
}

TEST(TrajectoryHalo, OneSegmentPerPathSegmentWithTheTubeRadiusAndGrowingPixels) {
  Trajectory t = straight(4, 300.0);
  TrajectorySettings s;
  s.halo_near_px = 1.0;
  s.halo_far_px = 9.0;
  const auto halo = layers::build_halo(layers::place_path(t, flat), s);
  ASSERT_EQ(halo.size(), 3u);
  EXPECT_FLOAT_EQ(halo[0].world_half_m, static_cast<float>(s.tube_radius_m));
  EXPECT_LT(halo[0].near_px, halo[0].far_px);
  EXPECT_FLOAT_EQ(halo[1].along_a, 300.0f);
}

TEST(TrajectoryDistanceLines, StationsEverySpacingShiftedByThePhase) {
  EXPECT_EQ(layers::distance_line_stations(1000.0, 300.0, 0.0), (std::vector<double>{0.0, 300.0, 600.0, 900.0}));
  EXPECT_EQ(layers::distance_line_stations(1000.0, 300.0, 700.0), (std::vector<double>{100.0, 400.0, 700.0, 1000.0}));
  EXPECT_TRUE(layers::distance_line_stations(1000.0, 0.0, 0.0).empty());
}

TEST(TrajectoryDistanceLines, HeightFieldGivesTheMeshHeightsAndInterpolates) {
  terrain::DemGrid dem;
  dem.width = dem.height = 11;
  dem.lat_north_deg = 46.1;
  dem.lat_south_deg = 46.0;
  dem.lon_west_deg = 7.0;
  dem.lon_east_deg = 7.1;
  for (int r = 0; r < 11; ++r) {
    for (int c = 0; c < 11; ++c) dem.heights_m.push_back(static_cast<float>(100.0 * c + 10.0 * r));
  }
  const terrain::LocalFrame frame(terrain::Geodetic{46.05, 7.05, 0.0});
  terrain::GridMeshOptions o;
  o.center_lat_deg = 46.05;
  o.center_lon_deg = 7.05;
  o.radius_m = 20000.0;
  auto mesh = terrain::build_grid_mesh(dem, frame, o);
  ASSERT_TRUE(mesh.ok());
  const auto field = layers::HeightField::from_grid_mesh(*mesh, frame);
  ASSERT_TRUE(field.has_value());
  EXPECT_NEAR(*field->height_m(46.1, 7.0), 0.0, 1e-3);
  EXPECT_NEAR(*field->height_m(46.05, 7.05), 550.0, 1e-3);  // bilinear = the DEM's own plane here
  EXPECT_NEAR(*field->height_m(46.03, 7.02), *dem.sample(46.03, 7.02), 1e-3);
  EXPECT_FALSE(field->height_m(46.2, 7.05).has_value());
}

TEST(Runways, SurfaceOutlineLandingHighlightAndExtendedCentreline) {
  terrain::Runway rw;
  rw.airport = "TEST";
  rw.width_ft = 150.0;
  rw.le = {"09", 0.0, 0.0, 0.0, 90.0, 0.0};
  rw.he = {"27", 0.0, 0.02, 0.0, 270.0, 0.0};  // 2 km east
  RunwaySettings s;
  s.extended_centreline_nm = 5.0;
  const auto none = layers::build_runways({rw}, {}, s, flat);
  EXPECT_EQ(none.surfaces.triangles(), 2u);
  EXPECT_EQ(none.lines.size(), 5u);  // outline + centreline
  EXPECT_TRUE(none.extended.empty());
  for (const auto& v : none.surfaces.vertices) {
    const glm::dvec3 w = none.surfaces.origin + glm::dvec3(v.position);
    EXPECT_NEAR(std::abs(w.y), 0.5 * 150.0 * 0.3048, 1e-3);
  }
  const auto landing = layers::build_runways({rw}, {"TEST", "27"}, s, flat);  // landing west: approach from the east
  ASSERT_EQ(landing.extended.size(), 5u);
  EXPECT_NEAR(landing.extended.front().a.x, 2000.0, 1e-3);
  EXPECT_NEAR(landing.extended.back().b.x, 2000.0 + 5.0 * 1852.0, 1e-3);
  EXPECT_NEAR(landing.lines.front().colour.g, s.landing_colour[1], 1e-6);
  EXPECT_EQ(landing.lines.size(), 5u + 5u);  // + a tick every NM
  const auto marks = layers::airport_marks({rw}, flat);
  ASSERT_EQ(marks.size(), 1u);
  EXPECT_EQ(marks[0].ident, "TEST");
  EXPECT_NEAR(marks[0].enu.x, 1000.0, 1e-3);
}

TEST(AirportSigns, SignFromFifteenIdentFromEightGoneInsideFourAndAHalf) {
  const RunwaySettings s;
  EXPECT_EQ(layers::airport_sign_stage(16.0, s), layers::SignStage::kNone);
  EXPECT_EQ(layers::airport_sign_stage(15.0, s), layers::SignStage::kSign);
  EXPECT_EQ(layers::airport_sign_stage(8.5, s), layers::SignStage::kSign);
  EXPECT_EQ(layers::airport_sign_stage(8.0, s), layers::SignStage::kSignAndIdent);
  EXPECT_EQ(layers::airport_sign_stage(4.6, s), layers::SignStage::kSignAndIdent);
  EXPECT_EQ(layers::airport_sign_stage(4.4, s), layers::SignStage::kNone);
  RunwaySettings off = s;
  off.signs = false;
  EXPECT_EQ(layers::airport_sign_stage(6.0, off), layers::SignStage::kNone);
  symbology::Overlay o;
  layers::add_airport_sign(o, nullptr, 100.0f, 200.0f, 1.0f, layers::SignStage::kSign, "PHLI");
  ASSERT_EQ(o.fills.size(), 1u);
  for (const auto& p : o.fills[0].triangles) EXPECT_LT(p.y, 200.0f);  // the board stands above the airport
  EXPECT_TRUE(o.texts.empty());
}

TEST(Traffic, RelativeAltitudeLabelsInHundredsOfFeet) {
  EXPECT_EQ(layers::relative_altitude_label(500.0), "+05");
  EXPECT_EQ(layers::relative_altitude_label(-1240.0), "-12");
  EXPECT_EQ(layers::relative_altitude_label(30.0), "00");
  EXPECT_EQ(layers::relative_altitude_label(-60.0), "-01");
  EXPECT_EQ(layers::relative_altitude_label(15000.0), "+150");
}

TEST(Traffic, KindsByDistanceAltitudeAndAlert) {
  const TrafficSettings s;
  TrafficTarget t;
  t.relative_altitude_ft = 800.0;
  EXPECT_EQ(layers::traffic_kind(t, 3.0, s), layers::TrafficKind::kProximate);
  EXPECT_EQ(layers::traffic_kind(t, 8.0, s), layers::TrafficKind::kOther);
  EXPECT_EQ(layers::traffic_kind(t, 25.0, s), layers::TrafficKind::kNone);
  t.relative_altitude_ft = 2000.0;
  EXPECT_EQ(layers::traffic_kind(t, 3.0, s), layers::TrafficKind::kOther);
  t.alert = true;
  EXPECT_EQ(layers::traffic_kind(t, 3.0, s), layers::TrafficKind::kAlert);
}

TEST(Traffic, SymbolLabelAboveWhenAboveArrowWhenClimbing) {
  TrafficTarget t;
  t.relative_altitude_ft = 500.0;
  t.vertical_speed_fpm = 1200.0;
  symbology::Overlay o;
  layers::add_traffic_symbol(o, nullptr, 50.0f, 60.0f, 14.0f, layers::TrafficKind::kOther, t, TrafficSettings{});
  ASSERT_EQ(o.groups.size(), 2u);  // hollow diamond, arrow
  EXPECT_EQ(o.groups[0].segments.size(), 4u);
  const auto& arrow = o.groups[1].segments;
  EXPECT_LT(arrow[0].b.y, arrow[0].a.y);  // tip above the tail: climbing
  symbology::Overlay f;
  layers::add_traffic_symbol(f, nullptr, 50.0f, 60.0f, 14.0f, layers::TrafficKind::kAlert, t, TrafficSettings{});
  ASSERT_EQ(f.fills.size(), 1u);
  EXPECT_NEAR(f.fills[0].rgba[1], TrafficSettings{}.alert_colour[1], 1e-6);
}

TEST(LayerGallery, EntriesCarryTheirLayers) {
  const auto entries = layer_gallery_entries(RenderSettings{});
  ASSERT_GE(entries.size(), 8u);
  for (const auto& e : entries) {
    EXPECT_TRUE(!e.trajectory.empty() || !e.runways.empty()) << e.entry.name;
    EXPECT_FALSE(e.entry.description.empty());
  }
}


// GDL90 traffic reports through the datalink into the snapshot, then into the layer's targets.
TEST(TrafficFromSnapshot, Gdl90ReportsBecomeTargetsAtOwnshipMslPlusThePressureAltitudeDifference) {
  datalink::StateStore store;
  const datalink::SourceId source = store.add_source({"gdl90:4000", 1, 1.0});
  datalink::Ingest ingest(store, datalink::Protocol::kGdl90, source);
  const TimePoint now = Clock::now();
  datalink::Gdl90Traffic own;
  own.ownship = true;
  own.lat_deg = 22.0;
  own.lon_deg = -159.5;
  own.nic = 8;
  own.pressure_altitude_ft = 5000.0;
  ingest.datagram(datalink::gdl90_frame(datalink::gdl90_encode_traffic(own)), now);
  store.publish_position({22.0, -159.5, 5200.0}, now, now);  // MSL from the GPS: 200 ft above pressure altitude
  datalink::Gdl90Traffic t;
  t.address = 0xABCDEF;
  t.lat_deg = 22.05;
  t.lon_deg = -159.45;
  t.nic = 8;
  t.pressure_altitude_ft = 5500.0;
  t.vertical_speed_fpm = -832.0;
  t.alert_status = 1;
  t.airborne = true;
  t.track_type = 1;
  t.track_deg = 90.0;
  t.callsign = "N123AB";
  ingest.datagram(datalink::gdl90_frame(datalink::gdl90_encode_traffic(t)), now);
  datalink::Gdl90Traffic no_altitude = t;
  no_altitude.address = 0x123456;
  no_altitude.pressure_altitude_ft.reset();
  ingest.datagram(datalink::gdl90_frame(datalink::gdl90_encode_traffic(no_altitude)), now);

  const datalink::StateSnapshot snap = store.snapshot(now);
  ASSERT_EQ(snap.traffic.size(), 2u);  // the store carries both reports...
  const auto targets = app::traffic_from(snap);
  ASSERT_EQ(targets.size(), 1u);  // ...the layer only what it can place
  const TrafficTarget& target = targets[0];
  EXPECT_EQ(target.address, 0xABCDEFu);
  EXPECT_EQ(target.callsign, "N123AB");
  EXPECT_NEAR(target.lat_deg, 22.05, 1e-4);
  EXPECT_DOUBLE_EQ(target.relative_altitude_ft, 500.0);
  EXPECT_DOUBLE_EQ(target.altitude_ft_msl, 5700.0);
  EXPECT_TRUE(target.alert);
  ASSERT_TRUE(target.vertical_speed_fpm.has_value());
  EXPECT_LT(*target.vertical_speed_fpm, -500.0);
  ASSERT_TRUE(target.track_deg.has_value());
  EXPECT_NEAR(*target.track_deg, 90.0, 1.5);
  EXPECT_EQ(layers::relative_altitude_label(target.relative_altitude_ft), "+05");
  // Stale reports are dropped.
  EXPECT_TRUE(app::traffic_from(store.snapshot(now + std::chrono::seconds(30))).empty());
}
