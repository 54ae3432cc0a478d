// The sea drawn where no terrain was (shaders/common/sea.glsl), the view's
// coverage saying so, and the reversed-Z depth that keeps the ground under the
// nose: real renderer, real EGL, the Kauai SRTM tile and a flat DEM made here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "render_fixture.h"
#include "sea_surface.h"
#include "svs/core/units.h"
#include "svs/display/platform.h"

using namespace svs;
using namespace svs::display;
using namespace svs::test;

namespace {

constexpr int kW = 512;
constexpr int kH = 384;

// WGS84 Gaussian radius of curvature, written out again (not the renderer's)
// so the test checks the horizon against the geometry, not against itself.
double gaussian_radius_m(double lat_deg) {
  const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
  const double s = std::sin(lat_deg * units::kDeg);
  const double w = 1.0 - e2 * s * s;
  return std::sqrt(a * (1.0 - e2) / (w * std::sqrt(w)) * a / std::sqrt(w));
}

// The first row from the top whose pixel centre's ray is below the sea
// horizon in column x, for a level camera: the dip is acos(R / (R + h)), and a
// ray at azimuth a off the axis projects K tan(dip) / cos(a) under the centre.
int expected_first_sea_row(const Camera& camera, double height_m, int x) {
  const double r = gaussian_radius_m(camera.pose().lat_deg);
  const double dip = std::acos(r / (r + height_m));
  const double k = camera.pixels_per_radian();
  const double azimuth = std::atan((x + 0.5 - kW / 2.0) / k);
  return static_cast<int>(std::ceil(kH / 2.0 + k * std::tan(dip) / std::cos(azimuth) - 0.5));
}

class SeaAndDepth : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { fixture_ = open_kauai_world(kW, kH, 60000).release(); }
  static void TearDownTestSuite() {
    delete fixture_;
    fixture_ = nullptr;
  }
  void SetUp() override {
    SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
    ASSERT_NE(fixture_, nullptr) << "headless EGL or the Kauai scene failed to set up";
  }

  static Camera camera_at(const AircraftPose& pose) {
    Camera camera(*fixture_->scene.frame, nullptr);
    camera.set_viewport(kW, kH);
    camera.set_pose(pose);
    return camera;
  }
  static Image render(const Camera& camera, FramePath frame = FramePath::kForward) {
    RenderSettings settings;
    settings.frame = frame;
    Renderer& r = *fixture_->renderer;
    auto stats = r.render({.camera = &camera, .settings = settings});
    EXPECT_TRUE(stats.ok()) << (stats ? "" : stats.error().message);
    r.finish();
    return *r.read_frame();
  }
  static FloatImage read(GBufferQuantity q) { return *fixture_->renderer->read_gbuffer(q); }

  // South of the tile (it spans 22..23N), looking out to sea, away from the mesh.
  static AircraftPose over_open_sea(double altitude_ft, double pitch_deg = 0.0) {
    return {21.55, -159.60, altitude_ft, 180.0, pitch_deg, 0.0};
  }

  static KauaiWorld* fixture_;
};
KauaiWorld* SeaAndDepth::fixture_ = nullptr;

TEST_F(SeaAndDepth, SeaHorizonSitsAtTheDipAngleInBothFrames) {
  for (FramePath frame : {FramePath::kForward, FramePath::kDeferred}) {
    for (double ft : {500.0, 5000.0, 25000.0, 45000.0}) {
      const Camera camera = camera_at(over_open_sea(ft));
      (void)render(camera, frame);
      const FloatImage layer = read(GBufferQuantity::kLayer);
      int worst = 0;
      for (int x = 0; x < kW; x += 8) {
        int first = kH;
        for (int y = 0; y < kH; ++y) {
          if (layer.at(x, y) != 0.0f) {
            first = y;
            break;
          }
        }
        worst = std::max(worst, std::abs(first - expected_first_sea_row(camera, ft * units::kFeetToMetres, x)));
        // Everything under the horizon is the sea: no sky (or black) below it.
        for (int y = first; y < kH; ++y) ASSERT_EQ(layer.at(x, y), 2.0f) << "column " << x << " row " << y;
      }
      EXPECT_LE(worst, 1) << (frame == FramePath::kForward ? "forward" : "deferred") << " frame, " << ft
                          << " ft: the horizon row off the dip angle's";
    }
  }
}

// The forward frame scissors its sky and sea programs to boxes found from a
// grid of rays (sea_surface.h): every pixel whose ray meets the sea must be in
// the sea's box and every other in the sky's, whatever the attitude, and in
// level flight the boxes must split the screen (else nothing is saved).
TEST_F(SeaAndDepth, SkyAndSeaBoxesHoldEveryPixelOfTheirSide) {
  struct Case {
    double ft, pitch, roll;
  };
  for (const Case c : {Case{500, 0, 0}, Case{3000, -3, 0}, Case{45000, 0, 0}, Case{3000, -10, 70}, Case{3000, 0, 170},
                       Case{30000, -60, 10}, Case{3000, 30, -20}, Case{3000, -89, 0}, Case{3000, 89, 45}}) {
    AircraftPose pose = over_open_sea(c.ft, c.pitch);
    pose.roll_deg = c.roll;
    const Camera camera = camera_at(pose);
    const SeaSurface sea = sea_surface(camera, true);
    const glm::dmat4 inverse = glm::inverse(camera.projection() * camera.view_rotation());
    const SeaSkySplit split = split_sea_and_sky(sea, glm::mat4(inverse), kW, kH);
    const double dip_s = sea.dip_sine_squared();
    const auto inside = [](const ScreenBox& b, int x, int y) { return x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1; };
    std::size_t sea_pixels = 0;
    for (int y = 0; y < kH; ++y) {  // GL rows, from the bottom
      for (int x = 0; x < kW; ++x) {
        const glm::dvec4 far = inverse * glm::dvec4((x + 0.5) / kW * 2.0 - 1.0, (y + 0.5) / kH * 2.0 - 1.0, 1.0, 1.0);
        const double mu = glm::dot(glm::normalize(glm::dvec3(far) / far.w), glm::dvec3(sea.up));
        const bool is_sea = mu < 0.0 && mu * mu - dip_s >= 0.0;  // common/sea.glsl's test
        sea_pixels += is_sea;
        ASSERT_TRUE(inside(is_sea ? split.sea : split.sky, x, y))
            << c.ft << " ft, pitch " << c.pitch << ", roll " << c.roll << ": " << (is_sea ? "sea" : "sky")
            << " pixel (" << x << ", " << y << ") outside its box";
      }
    }
    if (c.pitch == 0.0 && c.roll == 0.0) {  // level: the horizon a little under the centre
      EXPECT_LT(split.sea.y1, kH * 6 / 10) << c.ft << " ft: the sea's box reaches the upper half";
      EXPECT_GT(split.sky.y0, kH * 3 / 10) << c.ft << " ft: the sky's box reaches the lower part";
    }
    if (sea_pixels == 0) {
      EXPECT_TRUE(split.sea.empty());
    }
  }
  // No sea (the terrain removed): the sky's box is the whole screen.
  const Camera level = camera_at(over_open_sea(3000.0));
  const SeaSkySplit none = split_sea_and_sky(sea_surface(level, false),
                                             glm::mat4(glm::inverse(level.projection() * level.view_rotation())), kW, kH);
  EXPECT_TRUE(none.sea.empty());
  EXPECT_EQ(none.sky.x0, 0);
  EXPECT_EQ(none.sky.y0, 0);
  EXPECT_EQ(none.sky.x1, kW);
  EXPECT_EQ(none.sky.y1, kH);
}

// Rolled and inverted over the sea the forward frame (scissored sky and sea)
// draws the layers the deferred frame (one sea pass over every pixel) draws.
TEST_F(SeaAndDepth, ForwardSkyAndSeaMatchTheDeferredFrameRolledAndInverted) {
  for (double roll : {70.0, 170.0, -120.0}) {
    AircraftPose pose = over_open_sea(3000.0, -10.0);
    pose.roll_deg = roll;
    const Camera camera = camera_at(pose);
    (void)render(camera, FramePath::kForward);
    const FloatImage forward = read(GBufferQuantity::kLayer);
    (void)render(camera, FramePath::kDeferred);
    const FloatImage deferred = read(GBufferQuantity::kLayer);
    std::size_t differ = 0, sea = 0;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        differ += forward.at(x, y) != deferred.at(x, y);
        sea += forward.at(x, y) == 2.0f;
      }
    }
    EXPECT_GT(sea, static_cast<std::size_t>(kW * kH / 10)) << "roll " << roll << ": no sea in view";
    EXPECT_LE(differ, static_cast<std::size_t>(kW)) << "roll " << roll << ": layers differ between the frames";
  }
}

TEST_F(SeaAndDepth, TheSeaFillsTheViewBelowTheHorizonAtZeroAndNegativeAltitudes) {
  for (double ft : {0.0, -1000.0, -1500.0}) {
    const Image image = render(camera_at(over_open_sea(ft, -5.0)));
    const FloatImage layer = read(GBufferQuantity::kLayer);
    std::size_t sea = 0, black = 0;
    for (int y = kH / 2 + 2; y < kH; ++y) {  // pitched 5° down: the horizon is above the centre
      for (int x = 0; x < kW; ++x) {
        sea += layer.at(x, y) == 2.0f;
        const std::size_t i = (static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x)) * 4;
        black += std::max({image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]}) < 16;
      }
    }
    const std::size_t n = static_cast<std::size_t>(kH / 2 - 2) * kW;
    EXPECT_EQ(sea, n) << ft << " ft";
    EXPECT_EQ(black, 0u) << ft << " ft";
  }
}

TEST_F(SeaAndDepth, CoverageFlagsTheSeaBeyondTheTerrainButNotTheTerrain) {
  // Out to sea beyond the tile: most of the view is beyond the terrain.
  (void)render(camera_at(over_open_sea(5000.0, -10.0)));
  auto open_sea = fixture_->renderer->read_terrain_coverage();
  ASSERT_TRUE(open_sea.ok());
  EXPECT_TRUE(open_sea->partial);
  EXPECT_GT(open_sea->beyond_fraction, 0.3);
  EXPECT_FALSE(open_sea->gap);  // the sea is not a DEM void
  // Pitched down onto the island, inside the mesh: nothing beyond.
  (void)render(camera_at({22.10, -159.60, 6000.0, 90.0, -30.0, 0.0}));
  auto island = fixture_->renderer->read_terrain_coverage();
  ASSERT_TRUE(island.ok());
  EXPECT_FALSE(island->partial);
  EXPECT_LT(island->beyond_fraction, 0.01);
  // The deferred frame says the same.
  RenderSettings deferred;
  deferred.frame = FramePath::kDeferred;
  const Camera sea_camera = camera_at(over_open_sea(5000.0, -10.0));
  ASSERT_TRUE(fixture_->renderer->render({.camera = &sea_camera, .settings = deferred}).ok());
  auto deferred_sea = fixture_->renderer->read_terrain_coverage();
  ASSERT_TRUE(deferred_sea.ok());
  EXPECT_TRUE(deferred_sea->partial);
  EXPECT_NEAR(deferred_sea->beyond_fraction, open_sea->beyond_fraction, 0.02);
}

TEST_F(SeaAndDepth, NoSeaAndNoTerrainWhenTheTerrainIsRemoved) {
  const Camera camera = camera_at(over_open_sea(5000.0));
  ASSERT_TRUE(fixture_->renderer->render({.camera = &camera, .draw_terrain = false}).ok());
  fixture_->renderer->finish();
  const Image image = *fixture_->renderer->read_frame();
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    ASSERT_EQ(image.rgba[i] | image.rgba[i + 1] | image.rgba[i + 2], 0) << "pixel " << i / 4;
  }
  auto coverage = fixture_->renderer->read_terrain_coverage();
  ASSERT_TRUE(coverage.ok());
  EXPECT_FALSE(coverage->partial);
}

// A flat plateau 120 m high, meshed exactly: at 1 m above it the bottom rows'
// rays (25° down) meet it 2.4 m ahead, inside the old 5 m near plane.
TEST(ReversedDepth, GroundUnderTheNoseAtOneMetreAboveIt) {
  auto platform = create_headless_platform();
  ASSERT_TRUE(platform.ok()) << platform.error().message;
  auto renderer = Renderer::create(**platform, kW, kH);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  terrain::DemGrid dem;
  dem.width = dem.height = 201;
  dem.lat_north_deg = 46.1;
  dem.lat_south_deg = 45.9;
  dem.lon_west_deg = 7.9;
  dem.lon_east_deg = 8.1;
  dem.heights_m.assign(static_cast<std::size_t>(dem.width) * dem.height, 120.0f);
  dem.void_mask.assign(dem.heights_m.size(), 0);
  dem.source = "flat plateau";
  const terrain::LocalFrame frame(terrain::Geodetic{46.0, 8.0, 0.0});
  terrain::GridMeshOptions options;
  options.center_lat_deg = 46.0;
  options.center_lon_deg = 8.0;
  options.radius_m = 5000.0;
  auto mesh = terrain::build_grid_mesh(dem, frame, options);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  ASSERT_TRUE((*renderer)->set_terrain(*mesh, frame, &dem).ok());
  Camera camera(frame, nullptr);
  camera.set_viewport(kW, kH);
  camera.set_pose({46.0, 8.0, 121.0 * units::kMetresToFeet, 0.0, 0.0, 0.0});
  for (FramePath path : {FramePath::kForward, FramePath::kDeferred}) {
    RenderSettings settings;
    settings.frame = path;
    ASSERT_TRUE((*renderer)->render({.camera = &camera, .settings = settings}).ok());
    const FloatImage depth = *(*renderer)->read_gbuffer(GBufferQuantity::kLinearDepth);
    const FloatImage layer = *(*renderer)->read_gbuffer(GBufferQuantity::kLayer);
    for (int x = 0; x < kW; x += 16) {
      // The plateau, not the sea 120 m under it: a couple of metres ahead.
      EXPECT_LT(depth.at(x, kH - 1), 3.0f) << "column " << x;
      EXPECT_EQ(layer.at(x, kH - 1), 1.0f) << "column " << x;
    }
    // And 2.5 pixels under the horizon, 160 m out, the depth is still exact.
    const double expected = 1.0 / std::tan(2.5 / camera.pixels_per_radian());
    EXPECT_NEAR(depth.at(kW / 2, kH / 2 + 2), expected, 0.03 * expected);
  }
}

}  // namespace
