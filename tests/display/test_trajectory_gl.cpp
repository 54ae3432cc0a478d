// The geo-spatial layers drawn by the real renderer (headless EGL): a golden
// image for every layer gallery entry, and tests that each method shows where
// it should — ghosting exactly where the terrain hides the tube, the halo
// widening with distance, the two colour scales on the two halves, distance
// lines ending at the terrain, runways on their thresholds (from the
// OurAirports CSV), airport signs by distance, traffic symbols.
// Regenerate the goldens after an intended change (then look at them):
//   SVS_UPDATE_GOLDEN=1 ./build/lod-rel/tests/display/test_trajectory_gl --gtest_filter='Layers.Golden*'
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <glm/geometric.hpp>

#include "image_compare.h"
#include "layer_fixture.h"
#include "layers/layer_geometry.h"
#include "svs/terrain/runways.h"

using namespace svs;
using namespace svs::display;
using namespace svs::app;
using namespace svs::test;

namespace {

constexpr int kW = 256;
constexpr int kH = 192;
const std::string kGoldenDir = std::string(SVS_SOURCE_DIR) + "/tests/display/golden/trajectory/";

int diff_at(const Image& a, const Image& b, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(a.width) + static_cast<std::size_t>(x)) * 4;
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])));
  return d;
}

// Largest difference in a (2r+1)^2 window: a one-pixel-wide tube still counts.
int diff_near(const Image& a, const Image& b, int x, int y, int r = 1) {
  int d = 0;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const int xx = x + dx, yy = y + dy;
      if (xx >= 0 && yy >= 0 && xx < a.width && yy < a.height) d = std::max(d, diff_at(a, b, xx, yy));
    }
  }
  return d;
}

// Samples of a path every `step` metres: pixel, linear depth, and the terrain's depth there.
struct Sample {
  int x = 0, y = 0;
  double depth = 0.0, distance = 0.0, terrain_depth = 0.0;
  double s_m = 0.0;
};

std::vector<Sample> project_path(const Trajectory& t, const Camera& camera, const FloatImage& depth, double step = 100.0) {
  const layers::Path path = layers::place_path(
      t, [&](double lat, double lon, double alt) { return camera.to_enu(lat, lon, alt); });
  std::vector<Sample> out;
  for (double s = 0.0; s <= path.length_m(); s += step) {
    const glm::dvec3 p = path.at(s).enu;
    double x = 0, y = 0;
    if (!camera.project(p, x, y) || x < 2 || y < 2 || x > kW - 3 || y > kH - 3) continue;
    Sample smp;
    smp.x = static_cast<int>(x);
    smp.y = static_cast<int>(y);
    smp.depth = glm::dot(p - camera.eye_enu(), camera.forward_enu());
    smp.distance = glm::length(p - camera.eye_enu());
    smp.terrain_depth = depth.at(smp.x, smp.y);
    smp.s_m = s;
    out.push_back(smp);
  }
  return out;
}

class Layers : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!std::filesystem::exists(shared_file("dem/N22W160.hgt"))) return;
    scenes_ = LayerScenes::open(kW, kH, 60000).release();
  }
  static void TearDownTestSuite() {
    delete scenes_;
    scenes_ = nullptr;
  }
  void SetUp() override {
    SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
    ASSERT_NE(scenes_, nullptr) << "headless EGL or the layer scenes failed to set up";
  }
  static Image render(const LayerGalleryEntry& e, bool layers = true, bool terrain = true, RenderStats* stats = nullptr) {
    auto image = scenes_->render(e, layers, terrain, stats);
    EXPECT_TRUE(image.ok()) << (image.ok() ? "" : image.error().message);
    return image.ok() ? *image : Image{};
  }
  static FloatImage gbuffer(GBufferQuantity q) { return *scenes_->renderer().read_gbuffer(q); }
  static LayerScenes* scenes_;
};
LayerScenes* Layers::scenes_ = nullptr;

}  // namespace

TEST_F(Layers, GoldenImageForEveryLayerEntry) {
  const bool update = std::getenv("SVS_UPDATE_GOLDEN") != nullptr;
  const auto entries = layer_gallery_entries(RenderSettings{});
  ASSERT_GE(entries.size(), 8u);
  for (const auto& e : entries) {
    const Image image = render(e);
    const std::string path = kGoldenDir + e.entry.name + ".png";
    if (update) {
      ASSERT_TRUE(write_image(path, image).ok());
      continue;
    }
    auto golden = read_image_rgba(path);
    ASSERT_TRUE(golden.ok()) << golden.error().message;
    const ImageMatch m = compare_images(image, *golden);
    EXPECT_TRUE(m.matches) << e.entry.name << ": " << m;
    // The layers cover a few percent of the frame: also require that the
    // pixels the layers change (against the same view without them) match.
    const Image bare = render(e, /*layers=*/false);
    std::size_t layer_pixels = 0, layer_failing = 0;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        if (diff_at(*golden, bare, x, y) <= 13 && diff_at(image, bare, x, y) <= 13) continue;
        ++layer_pixels;
        layer_failing += diff_at(image, *golden, x, y) > 13;
      }
    }
    EXPECT_GT(layer_pixels, 60u) << e.entry.name << ": the layers hardly show";
    EXPECT_LE(layer_failing, layer_pixels / 10 + 2) << e.entry.name << ": " << layer_failing << " of " << layer_pixels
                                                   << " layer pixels differ from the golden";
  }
}

TEST_F(Layers, GhostingShowsTheTubeWhereTheTerrainHidesIt) {
  LayerGalleryEntry ghosted = layer_entry("trajectory_ghosting");
  LayerGalleryEntry dropped = ghosted;
  dropped.entry.settings.trajectory.ghost = GhostStyle::kOff;
  const Image bare = render(ghosted, false);
  const FloatImage depth = gbuffer(GBufferQuantity::kLinearDepth);
  const Image with_ghost = render(ghosted);
  const Image without = render(dropped);
  const Camera camera = scenes_->camera(ghosted);
  std::size_t hidden = 0, hidden_ghosted = 0, hidden_drawn_without = 0, visible = 0, visible_drawn = 0;
  for (const Sample& s : project_path(ghosted.trajectory, camera, depth, 50.0)) {
    const double margin = 80.0 + 0.02 * s.depth;  // clearly in front of or behind the terrain
    if (s.terrain_depth < s.depth - margin) {
      ++hidden;
      hidden_ghosted += diff_near(with_ghost, bare, s.x, s.y) > 6;
      hidden_drawn_without += diff_near(without, bare, s.x, s.y) > 6;
    } else if (s.terrain_depth > s.depth + margin) {
      ++visible;
      visible_drawn += diff_near(without, bare, s.x, s.y) > 6;
    }
  }
  ASSERT_GE(hidden, 20u) << "the view must hide part of the path behind the ridge";
  ASSERT_GE(visible, 20u);
  EXPECT_GE(hidden_ghosted, hidden * 9 / 10) << hidden_ghosted << " of " << hidden;
  EXPECT_LE(hidden_drawn_without, hidden / 20) << hidden_drawn_without << " of " << hidden;
  EXPECT_GE(visible_drawn, visible * 9 / 10) << visible_drawn << " of " << visible;
}


TEST_F(Layers, HaloIsWiderOnScreenFarAwayThanNear) {
  const LayerGalleryEntry halo = layer_entry("trajectory_tube_halo");
  LayerGalleryEntry tube = halo;
  tube.entry.settings.trajectory.halo = false;
  (void)render(halo, false);
  const FloatImage depth = gbuffer(GBufferQuantity::kLinearDepth);
  const Image with_halo = render(halo);
  const Image without = render(tube);
  const Camera camera = scenes_->camera(halo);
  // Pixels the halo adds in a window around each visible path sample.
  double near_sum = 0, far_sum = 0, near_n = 0, far_n = 0;
  for (const Sample& s : project_path(halo.trajectory, camera, depth, 250.0)) {
    if (s.terrain_depth < s.depth + 100.0 || s.x < 8 || s.y < 8 || s.x >= kW - 8 || s.y >= kH - 8) continue;
    int added = 0;
    for (int dy = -6; dy <= 6; ++dy) {
      for (int dx = -6; dx <= 6; ++dx) added += diff_at(with_halo, without, s.x + dx, s.y + dy) > 8;
    }
    if (s.distance < 6000.0) {
      near_sum += added;
      ++near_n;
    } else if (s.distance > 12000.0) {
      far_sum += added;
      ++far_n;
    }
  }
  ASSERT_GE(near_n, 3.0);
  ASSERT_GE(far_n, 3.0);
  EXPECT_GT(far_sum / far_n, 1.5 * near_sum / near_n) << "near " << near_sum / near_n << " far " << far_sum / far_n;
}

TEST_F(Layers, TwoColourScalesShowOnTheTwoHalvesOfTheTube) {
  const LayerGalleryEntry colour = layer_entry("trajectory_two_scale_colour");
  LayerGalleryEntry plain = colour;
  plain.entry.settings.trajectory.colour_by_attributes = false;
  const Image bare = render(colour, false);
  const Image coloured = render(colour);
  const Image magenta = render(plain);
  std::size_t warm = 0, blue = 0, tube = 0, tube_magenta = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x)) * 4;
      if (diff_at(coloured, bare, x, y) > 30) {
        const int r = coloured.rgba[i], g = coloured.rgba[i + 1], b = coloured.rgba[i + 2];
        warm += r > b + 60 && r > 100;             // yellow to red: channel a on the upper faces
        blue += b > r + 40 && b > g;               // light to dark blue: channel b on the lower faces
      }
      if (diff_at(magenta, bare, x, y) > 30) {
        ++tube;
        const int r = magenta.rgba[i], g = magenta.rgba[i + 1], b = magenta.rgba[i + 2];
        tube_magenta += r > g + 40 && b > g + 40;
      }
    }
  }
  EXPECT_GT(warm, 100u);
  EXPECT_GT(blue, 50u);
  EXPECT_GT(tube_magenta, tube * 8 / 10);  // without the encoding: the tube colour
}

TEST_F(Layers, DistanceLinesRunFromTheTubeDownToTheTerrain) {
  const LayerGalleryEntry lines = layer_entry("trajectory_distance_lines");
  LayerGalleryEntry tube = lines;
  tube.entry.settings.trajectory.distance_lines = false;
  const Image with_lines = render(lines);
  const Image without = render(tube);
  const Camera camera = scenes_->camera(lines);
  const layers::Path path = layers::place_path(
      lines.trajectory, [&](double lat, double lon, double alt) { return camera.to_enu(lat, lon, alt); });
  const auto& s = lines.entry.settings.trajectory;
  std::size_t stations = 0, drawn_high = 0, drawn_low = 0;
  for (double at : layers::distance_line_stations(path.length_m(), s.distance_line_spacing_m, 0.0)) {
    const glm::dvec3 p = path.at(at).enu;
    const terrain::Geodetic g = camera.scene().to_geodetic(p);
    const auto ground = scenes_->dem(lines.terrain).sample(g.lat_deg, g.lon_deg);
    if (!ground) continue;
    const double top = p.z - s.tube_radius_m, bottom = camera.to_enu(g.lat_deg, g.lon_deg, *ground).z;
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    if (!camera.project({p.x, p.y, top - 0.25 * (top - bottom)}, x0, y0) ||
        !camera.project({p.x, p.y, top - 0.85 * (top - bottom)}, x1, y1)) {
      continue;
    }
    if (x0 < 2 || x1 < 2 || x0 > kW - 3 || x1 > kW - 3 || y0 < 2 || y1 > kH - 3) continue;
    ++stations;
    drawn_high += diff_near(with_lines, without, static_cast<int>(x0), static_cast<int>(y0)) > 20;
    drawn_low += diff_near(with_lines, without, static_cast<int>(x1), static_cast<int>(y1)) > 20;
  }
  ASSERT_GE(stations, 5u);
  EXPECT_GE(drawn_high, stations * 8 / 10) << drawn_high << " of " << stations;
  EXPECT_GE(drawn_low, stations * 7 / 10) << drawn_low << " of " << stations << " reach near the ground";
}

TEST_F(Layers, RunwaysFromTheOurAirportsCsvLieOnTheirThresholds) {
  SVS_REQUIRE_SHARED_FILE("airports/ourairports_runways_selected.csv");
  auto table = terrain::read_runways_csv(shared_file("airports/ourairports_runways_selected.csv"));
  ASSERT_TRUE(table.ok()) << table.error().message;
  EXPECT_EQ(table->rejected + table->runways.size(), 53u);  // rows without usable thresholds are counted
  std::vector<terrain::Runway> phli;
  for (const auto& rw : table->runways) {
    if (rw.airport == "PHLI") phli.push_back(rw);
  }
  ASSERT_EQ(phli.size(), 2u);  // 03/21 and 17/35
  LayerGalleryEntry e = layer_entry("trajectory_tube");
  e.trajectory = {};
  e.runways = phli;
  e.landing = {"PHLI", "17"};
  e.entry.pose = {22.03, -159.336, 3000.0, 180.0, -14.0, 0.0};  // north of Lihue, looking south down runway 17
  const Image bare = render(e, false);
  const Image drawn = render(e);
  const Camera camera = scenes_->camera(e);
  for (const auto& rw : phli) {
    const glm::dvec3 le = camera.to_enu(rw.le.lat_deg, rw.le.lon_deg, rw.le.elevation_ft * 0.3048);
    const glm::dvec3 he = camera.to_enu(rw.he.lat_deg, rw.he.lon_deg, rw.he.elevation_ft * 0.3048);
    for (double t : {0.3, 0.5, 0.7}) {
      double x = 0, y = 0;
      ASSERT_TRUE(camera.project(le + (he - le) * t, x, y));
      ASSERT_GT(x, 2);
      ASSERT_LT(x, kW - 3);
      EXPECT_GT(diff_near(drawn, bare, static_cast<int>(x), static_cast<int>(y)), 20)
          << rw.le.ident << "/" << rw.he.ident << " at " << t;
    }
  }
  // The landing runway's outline is in the landing colour near its threshold (17: the north end).
  const auto& r17 = phli[1].le.ident == "17" ? phli[1] : phli[0];
  double x = 0, y = 0;
  ASSERT_TRUE(camera.project(camera.to_enu(r17.le.lat_deg, r17.le.lon_deg, r17.le.elevation_ft * 0.3048), x, y));
  int landing_coloured = 0;
  for (int dy = -3; dy <= 3; ++dy) {
    for (int dx = -6; dx <= 6; ++dx) {
      const std::size_t i = (static_cast<std::size_t>(y + dy) * kW + static_cast<std::size_t>(x + dx)) * 4;
      landing_coloured += drawn.rgba[i + 2] > 180 && drawn.rgba[i + 1] > 160 && drawn.rgba[i] < 120;
    }
  }
  EXPECT_GT(landing_coloured, 3);
}

TEST_F(Layers, AirportSignAndTrafficSymbolsSitAtTheirPositions) {
  const LayerGalleryEntry e = layer_entry("airport_sign");
  const Image bare = render(e, false);
  RenderStats stats;
  const Image drawn = render(e, true, true, &stats);
  const Camera camera = scenes_->camera(e);
  // The sign stands above the airport's reference point (mean of the runway ends).
  const auto& rw = e.runways.front();
  const glm::dvec3 arp = 0.5 * (camera.to_enu(rw.le.lat_deg, rw.le.lon_deg, rw.le.elevation_ft * 0.3048) +
                                camera.to_enu(rw.he.lat_deg, rw.he.lon_deg, rw.he.elevation_ft * 0.3048));
  double x = 0, y = 0;
  ASSERT_TRUE(camera.project(arp, x, y));
  int above = 0, below = 0;
  for (int dy = 2; dy <= 20; ++dy) {
    above += diff_at(drawn, bare, static_cast<int>(x), static_cast<int>(y) - dy) > 40;
    if (y + dy < kH) below += diff_at(drawn, bare, static_cast<int>(x) + 6, static_cast<int>(y) + dy) > 40;
  }
  EXPECT_GT(above, 8);
  for (const auto& t : e.traffic) {
    ASSERT_TRUE(camera.project(camera.to_enu(t.lat_deg, t.lon_deg, t.altitude_ft_msl * 0.3048), x, y));
    EXPECT_GT(diff_near(drawn, bare, static_cast<int>(x), static_cast<int>(y), 3), 60) << t.address;
  }
  // Inside 4.5 NM the sign is gone.
  LayerGalleryEntry near = layer_entry("runway");
  near.traffic.clear();
  const Image near_bare = render(near, false);
  const Image near_drawn = render(near);
  const Camera near_camera = scenes_->camera(near);
  ASSERT_TRUE(near_camera.project(arp, x, y));
  int sign_pixels = 0;
  for (int dy = 12; dy <= 30; ++dy) {
    if (y - dy >= 0) sign_pixels += diff_at(near_drawn, near_bare, static_cast<int>(x), static_cast<int>(y) - dy) > 40;
  }
  EXPECT_EQ(sign_pixels, 0);
}

TEST_F(Layers, LayersGoWithTheTerrainWhenItIsRemoved) {
  for (const char* name : {"trajectory_ghosting", "airport_sign"}) {
    const LayerGalleryEntry e = layer_entry(name);
    RenderStats stats;
    const Image off = render(e, true, /*terrain=*/false, &stats);
    const Image bare = render(e, false, false);
    EXPECT_EQ(stats.layer_triangles, 0u);
    EXPECT_TRUE(off.rgba == bare.rgba) << name;
  }
}

TEST_F(Layers, EveryLayerStaysWithinAFewThousandTriangles) {
  for (const auto& e : layer_gallery_entries(RenderSettings{})) {
    RenderStats stats;
    (void)render(e, true, true, &stats);
    EXPECT_GT(stats.layer_triangles, 0u) << e.entry.name;
    EXPECT_LT(stats.layer_triangles, 3000u) << e.entry.name;
  }
}
