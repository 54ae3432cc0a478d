// Every rendering method of the gallery: a golden image each, and tests that
// each method changes the image where it should and nowhere else.
// Regenerate the goldens after an intended change (then look at them):
//   SVS_UPDATE_GOLDEN=1 ./build/release/tests/display/test_display_gl --gtest_filter='RenderingMethods.Golden*'
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "image_compare.h"
#include "render_fixture.h"
#include "svs/app/gallery.h"
#include "svs/display/platform.h"

using namespace svs;
using namespace svs::display;
using namespace svs::app;
using namespace svs::test;

namespace {

constexpr int kW = 256;
constexpr int kH = 192;
const std::string kGoldenDir = std::string(SVS_SOURCE_DIR) + "/tests/display/golden/gallery/";

// Largest channel difference of pixel i, 0..255.
int diff_at(const Image& a, const Image& b, std::size_t i) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.rgba[i * 4 + c]) - int(b.rgba[i * 4 + c])));
  return d;
}

bool is_surface(const FloatImage& layer, std::size_t i) { return layer.values[i] == 1.0f || layer.values[i] == 2.0f; }

// Mean pixel difference on terrain nearer than 4 km and farther than 15 km.
struct NearFar {
  double near_mean = 0.0, far_mean = 0.0;
  std::size_t near_n = 0, far_n = 0;
};
NearFar near_far_difference(const Image& on, const Image& off, const FloatImage& distance, const FloatImage& layer) {
  NearFar r;
  for (std::size_t i = 0; i < layer.values.size(); ++i) {
    if (!is_surface(layer, i)) continue;
    if (distance.values[i] < 4000.0f) {
      r.near_mean += diff_at(on, off, i);
      ++r.near_n;
    } else if (distance.values[i] > 15000.0f) {
      r.far_mean += diff_at(on, off, i);
      ++r.far_n;
    }
  }
  if (r.near_n > 0) r.near_mean /= static_cast<double>(r.near_n);
  if (r.far_n > 0) r.far_mean /= static_cast<double>(r.far_n);
  return r;
}


class RenderingMethods : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { world_ = open_kauai_world(kW, kH, 60000).release(); }
  static void TearDownTestSuite() {
    delete world_;
    world_ = nullptr;
  }
  void SetUp() override {
    SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
    ASSERT_NE(world_, nullptr) << "headless EGL or the Kauai scene failed to set up";
  }

  // Renders without symbology so only the terrain methods show.
  static Image render(const RenderSettings& settings, const AircraftPose& pose = kauai_pose(),
                      double scene_scale = 1.0, RenderStats* stats_out = nullptr) {
    Renderer& r = *world_->renderer;
    Camera camera(*world_->scene.frame, nullptr);
    camera.set_viewport(kW, kH);
    camera.set_pose(pose);
    auto stats = r.render({.camera = &camera, .settings = settings, .scene_scale = scene_scale});
    EXPECT_TRUE(stats.ok());
    if (stats_out != nullptr && stats) *stats_out = *stats;
    r.finish();
    return *r.read_frame();
  }
  static FloatImage gbuffer(GBufferQuantity q) { return *world_->renderer->read_gbuffer(q); }

  static GalleryEntry entry(const std::string& name) {
    for (auto& e : gallery_entries(kauai_pose(), RenderSettings{})) {
      if (e.name == name) return e;
    }
    ADD_FAILURE() << "no gallery entry " << name;
    return {};
  }

  // The method changes far terrain (> 15 km) more than twice as much as near (< 4 km).
  static void expect_grows_with_distance(const std::string& method) {
    const Image off = render(entry("distance_no_cue").settings);
    const Image on = render(entry(method).settings);
    const NearFar d =
        near_far_difference(on, off, gbuffer(GBufferQuantity::kDistance), gbuffer(GBufferQuantity::kLayer));
    ASSERT_GT(d.near_n, 100u);
    ASSERT_GT(d.far_n, 100u);
    EXPECT_GT(d.far_mean, 2.0 * d.near_mean + 5.0) << method << ": near " << d.near_mean << ", far " << d.far_mean;
  }

  static KauaiWorld* world_;
};
KauaiWorld* RenderingMethods::world_ = nullptr;

}  // namespace

TEST_F(RenderingMethods, GoldenImageForEveryGalleryEntry) {
  const bool update = std::getenv("SVS_UPDATE_GOLDEN") != nullptr;
  for (const auto& e : gallery_entries(kauai_pose(), RenderSettings{})) {
    const Image image = render(e.settings, e.pose);
    const std::string path = kGoldenDir + e.name + ".png";
    if (update) {
      ASSERT_TRUE(write_image(path, image).ok());
      continue;
    }
    auto golden = read_image_rgba(path);
    ASSERT_TRUE(golden.ok()) << golden.error().message;
    const ImageMatch m = compare_images(image, *golden);
    EXPECT_TRUE(m.matches) << e.name << ": " << m;
  }
}

TEST_F(RenderingMethods, GridChangesTerrainOnlyAndOnlyNearLines) {
  const Image off = render(entry("distance_no_cue").settings);
  const Image on = render(entry("distance_grid").settings);
  const FloatImage layer = gbuffer(GBufferQuantity::kLayer);
  std::size_t changed_surface = 0, surface = 0, changed_sky = 0;
  for (std::size_t i = 0; i < layer.values.size(); ++i) {
    const bool changed = diff_at(on, off, i) > 2;
    if (is_surface(layer, i)) {
      ++surface;
      changed_surface += changed;
    } else {
      changed_sky += changed;
    }
  }
  EXPECT_EQ(changed_sky, 0u);
  EXPECT_GT(changed_surface, surface / 100);  // lines are visible...
  EXPECT_LT(changed_surface, surface / 3);    // ...and thin
}

TEST_F(RenderingMethods, AmbientOcclusionAndShadowsOnlyDarken) {
  const Image local = render(entry("illumination_local").settings);
  const Image ao = render(entry("illumination_ao").settings);
  const Image shadows = render(entry("illumination_ao_shadows").settings);
  std::size_t darker_ao = 0, darker_shadow = 0, brighter = 0;
  for (std::size_t i = 0; i < local.rgba.size() / 4; ++i) {
    for (int c = 0; c < 3; ++c) {
      const int l = local.rgba[i * 4 + c], a = ao.rgba[i * 4 + c], s = shadows.rgba[i * 4 + c];
      brighter += a > l + 1 || s > a + 1;
    }
    darker_ao += diff_at(ao, local, i) > 2;
    darker_shadow += diff_at(shadows, ao, i) > 4;
  }
  EXPECT_EQ(brighter, 0u);
  EXPECT_GT(darker_ao, local.rgba.size() / 4 / 50);
  EXPECT_GT(darker_shadow, local.rgba.size() / 4 / 200);
}

TEST_F(RenderingMethods, RelativeAltitudeRedLiesWhereTerrainIsAboveTheAircraft) {
  GalleryEntry e = entry("colour_relative_altitude");
  e.settings.shading.shadows = false;  // keep the red readable in every pixel
  const Image image = render(e.settings, e.pose);
  const FloatImage layer = gbuffer(GBufferQuantity::kLayer);
  const FloatImage dz = gbuffer(GBufferQuantity::kHeightAboveEye);
  std::size_t red = 0, red_wrong = 0, high = 0, high_red = 0, yellow = 0;
  for (std::size_t i = 0; i < layer.values.size(); ++i) {
    if (!is_surface(layer, i)) continue;
    const int r = image.rgba[i * 4], g = image.rgba[i * 4 + 1], b = image.rgba[i * 4 + 2];
    const bool is_red = r > 2 * g && r > 2 * b && r > 40;
    const bool is_yellow = r > 40 && g > 0.6 * r && b < 0.4 * g;
    // Height relative to the eye in the scene frame; the scene origin is under
    // the aircraft, so within this view Earth curvature stays under a few metres
    // near the red areas and the 20 m tolerance covers it.
    const double rel_m = dz.values[i];
    red += is_red;
    yellow += is_yellow;
    if (is_red && rel_m < -30.48 - 20.0) ++red_wrong;  // red must be at most 100 ft below (+ tolerance)
    if (rel_m > -30.48 + 20.0) {
      ++high;
      high_red += is_red;
    }
  }
  EXPECT_GT(red, 20u);
  EXPECT_GT(yellow, 200u);
  EXPECT_LE(red_wrong, red / 50) << red_wrong << " of " << red << " red pixels lie lower than 100 ft below";
  EXPECT_GE(high_red, high * 9 / 10) << high_red << " of " << high << " terrain pixels above the aircraft are red";
}

TEST_F(RenderingMethods, AerialPerspectiveGrowsWithDistance) { expect_grows_with_distance("distance_aerial"); }

TEST_F(RenderingMethods, SilhouettesLieOnDepthDiscontinuities) {
  const Image off = render(entry("distance_no_cue").settings);
  const Image on = render(entry("edges_silhouettes").settings);
  const FloatImage depth = gbuffer(GBufferQuantity::kLinearDepth);
  const FloatImage layer = gbuffer(GBufferQuantity::kLayer);
  std::size_t changed = 0, on_jump = 0;
  for (int y = 1; y + 1 < kH; ++y) {
    for (int x = 1; x + 1 < kW; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x);
      if (diff_at(on, off, i) <= 8) continue;
      ++changed;
      float jump = 0.0f;
      const float centre = depth.values[i];
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const std::size_t j = static_cast<std::size_t>(y + dy) * kW + static_cast<std::size_t>(x + dx);
          const float other = is_surface(layer, j) ? depth.values[j] : 1e9f;
          jump = std::max(jump, (other - centre) / centre);
        }
      }
      on_jump += jump > 0.03f;
    }
  }
  EXPECT_GT(changed, 50u);
  EXPECT_GE(on_jump, changed * 95 / 100);
}

TEST_F(RenderingMethods, DepthOfFieldKeepsTheFocusRangeSharp) {
  const Image off = render(entry("distance_no_cue").settings);
  const GalleryEntry e = entry("distance_dof");
  const Image on = render(e.settings);
  const FloatImage depth = gbuffer(GBufferQuantity::kLinearDepth);
  const FloatImage layer = gbuffer(GBufferQuantity::kLayer);
  const double f = e.settings.dof.focus_distance_m, r = e.settings.dof.focus_range_m;
  std::size_t in_focus = 0, in_focus_changed = 0, blurred = 0, blurred_changed = 0;
  for (std::size_t i = 0; i < layer.values.size(); ++i) {
    if (!is_surface(layer, i)) continue;
    const double d = depth.values[i];
    if (std::abs(d - f) < 0.5 * r) {
      ++in_focus;
      in_focus_changed += diff_at(on, off, i) > 3;
    } else if (d > f + r + 0.5 * f) {
      ++blurred;
      blurred_changed += diff_at(on, off, i) > 0;
    }
  }
  ASSERT_GT(in_focus, 100u);
  ASSERT_GT(blurred, 100u);
  EXPECT_LT(in_focus_changed, in_focus / 20);
  EXPECT_GT(blurred_changed, blurred / 4);
}

TEST_F(RenderingMethods, FogThickensWithDistance) { expect_grows_with_distance("distance_fog"); }

TEST_F(RenderingMethods, VolumetricLightActsOnlyWithTheSunAhead) {
  GalleryEntry ahead = entry("distance_volumetric");
  RenderSettings without = ahead.settings;
  without.volumetric.enabled = false;
  const Image shafts = render(ahead.settings);
  const Image none = render(without);
  std::size_t changed = 0;
  for (std::size_t i = 0; i < shafts.rgba.size() / 4; ++i) changed += diff_at(shafts, none, i) > 4;
  EXPECT_GT(changed, shafts.rgba.size() / 4 / 10);

  RenderSettings behind = ahead.settings;
  behind.shading.sun_azimuth_deg = ahead.pose.heading_deg + 180.0;
  RenderSettings behind_off = behind;
  behind_off.volumetric.enabled = false;
  const Image a = render(behind), b = render(behind_off);
  // Without the pass the chain before it writes the 8-bit output directly instead
  // of a 16-bit float target: rounding may differ by one step, nothing more.
  int worst = 0;
  for (std::size_t i = 0; i < a.rgba.size() / 4; ++i) worst = std::max(worst, diff_at(a, b, i));
  EXPECT_LE(worst, 1);
}

TEST_F(RenderingMethods, DisabledOrUnlistedPassesLeaveNoTrace) {
  RenderSettings listed = entry("distance_grid").settings;
  listed.grid.enabled = false;
  RenderSettings unlisted = entry("distance_grid").settings;
  unlisted.order = {"shading", "edges", "aerial", "fog", "dof", "volumetric"};
  const Image a = render(listed), b = render(unlisted), c = render(entry("distance_no_cue").settings);
  EXPECT_EQ(a.rgba, c.rgba);
  EXPECT_EQ(b.rgba, c.rgba);
}

// Fused passes (display/src/passes/fused_pass.h) must draw what the passes draw
// one by one: every method on, and a few on/off and mode combinations that
// compile different variants (Phong, arc-minute grid, contours, wider windows).
TEST_F(RenderingMethods, FusedPassesDrawWhatThePassesDrawOneByOne) {
  std::vector<std::pair<std::string, RenderSettings>> cases;
  RenderSettings all;
  all.edges.suggestive_contours = true;
  all.fog.enabled = true;
  cases.emplace_back("every pointwise method", all);
  RenderSettings phong = all;
  phong.shading.model = ShadingModel::kPhong;
  phong.grid.arc_minutes = true;
  phong.edges.silhouette_width_px = 2.0;
  phong.edges.ridges = false;
  cases.emplace_back("phong, arc-minute grid, 2 px silhouettes, no ridges", phong);
  RenderSettings some;
  some.grid.enabled = false;
  some.aerial.enabled = false;
  some.fog.enabled = true;
  some.dof.enabled = true;  // not pointwise: runs on its own after the fused chain
  cases.emplace_back("no grid, no aerial, fog, then DOF", some);
  RenderSettings reordered = all;
  reordered.order = {"grid", "shading", "dof", "edges", "fog"};  // DOF splits the chain in two
  reordered.dof.enabled = true;
  cases.emplace_back("reordered around DOF", reordered);
  for (auto [name, settings] : cases) {
    settings.frame = FramePath::kDeferred;  // the post chain fused or pass by pass
    settings.fuse_passes = false;
    const Image one_by_one = render(settings);
    settings.fuse_passes = true;
    const Image fused = render(settings);
    std::size_t differing = 0;
    int worst = 0;
    for (std::size_t i = 0; i < one_by_one.rgba.size() / 4; ++i) {
      const int d = diff_at(fused, one_by_one, i);
      worst = std::max(worst, d);
      differing += d > 2;  // RGBA16F between passes vs a register: rounding only
    }
    EXPECT_EQ(differing, 0u) << name << ": worst channel difference " << worst;
  }
}

// The forward frame (the terrain shading itself, the sky where no terrain is,
// the edges over two lean targets) draws what the deferred frame draws: the
// same layers and distances everywhere and the same colours but for the
// edges, which the forward frame applies after the aerial perspective and fog
// (a silhouette far away is not hazed: 5.7 % of this view's pixels differ by
// more than the golden threshold), and the grid, whose anti-aliasing takes
// its derivatives inside the triangle rather than across the G-buffer (1.3 %
// without edges); the mean error within the golden tolerance's. Suggestive
// contours fill whole triangles (issue 18), unhazed and from a 32-bit n.v
// instead of 16: there only the mean.
TEST_F(RenderingMethods, ForwardFrameDrawsWhatTheDeferredFrameDraws) {
  std::vector<std::pair<std::string, RenderSettings>> cases;
  RenderSettings all;
  all.fog.enabled = true;
  cases.emplace_back("every forward method", all);
  RenderSettings contours = all;
  contours.edges.suggestive_contours = true;
  cases.emplace_back("with suggestive contours", contours);
  RenderSettings phong = all;
  phong.shading.model = ShadingModel::kPhong;
  phong.grid.arc_minutes = true;
  phong.colouring.scheme = ColourScheme::kNatural;
  cases.emplace_back("phong, natural colours, arc-minute grid", phong);
  RenderSettings no_edges = all;
  no_edges.edges.enabled = false;
  cases.emplace_back("no edges (the colour is copied)", no_edges);
  // The forward terrain takes the aerial perspective per vertex
  // (common/aerial_vertex.glsl), the deferred frame per pixel.
  RenderSettings aerial_only = no_edges;
  aerial_only.aerial.enabled = true;
  aerial_only.fog.enabled = false;
  aerial_only.grid.enabled = false;
  cases.emplace_back("aerial perspective alone (per vertex against per pixel)", aerial_only);
  for (auto [name, settings] : cases) {
    RenderStats fs, ds;
    settings.frame = FramePath::kForward;
    const Image forward = render(settings, kauai_pose(), 1.0, &fs);
    const FloatImage forward_layer = gbuffer(GBufferQuantity::kLayer);
    const FloatImage forward_distance = gbuffer(GBufferQuantity::kDistance);
    settings.frame = FramePath::kDeferred;
    const Image deferred = render(settings, kauai_pose(), 1.0, &ds);
    const FloatImage deferred_layer = gbuffer(GBufferQuantity::kLayer);
    const FloatImage deferred_distance = gbuffer(GBufferQuantity::kDistance);
    EXPECT_TRUE(fs.forward) << name;
    EXPECT_FALSE(ds.forward) << name;
    std::size_t layer_differs = 0, distance_differs = 0;
    for (std::size_t i = 0; i < forward_layer.values.size(); ++i) {
      layer_differs += forward_layer.values[i] != deferred_layer.values[i];
      const float a = forward_distance.values[i], b = deferred_distance.values[i];
      distance_differs += std::abs(a - b) > 1e-3f * std::max(b, 1.0f) + 0.5f;
    }
    EXPECT_LT(layer_differs, forward_layer.values.size() / 1000) << name;  // rasterisation ties only
    EXPECT_LT(distance_differs, forward_layer.values.size() / 1000) << name << ": the rebuilt position";
    const ImageMatch m = compare_images(forward, deferred);
    EXPECT_LT(m.mean_error, name == "with suggestive contours" ? 0.015 : 0.01) << name << ": " << m;
    const bool edges = settings.edges.enabled;
    if (name != "with suggestive contours") {
      EXPECT_LT(m.fail_fraction, edges ? 0.07 : 0.02) << name << ": " << m;
    }
  }
}

// A scene drawn at 0.7 of the output and filled up to it is the same picture,
// softer; a method only the deferred frame has switches the frame to it.
TEST_F(RenderingMethods, DynamicResolutionKeepsThePictureAndDeferredOnlyMethodsSwitchFrames) {
  RenderSettings s;
  RenderStats full, scaled, with_dof;
  const Image a = render(s, kauai_pose(), 1.0, &full);
  const Image b = render(s, kauai_pose(), 0.7, &scaled);
  EXPECT_DOUBLE_EQ(full.scene_scale, 1.0);
  EXPECT_DOUBLE_EQ(scaled.scene_scale, 0.7);
  EXPECT_EQ(b.width, kW);
  EXPECT_EQ(b.height, kH);
  const ImageMatch m = compare_images(a, b);
  EXPECT_LT(m.mean_error, 0.02) << m;
  EXPECT_LT(m.fail_fraction, 0.15) << m;  // edges and grid lines, softer
  s.dof.enabled = true;
  (void)render(s, kauai_pose(), 0.7, &with_dof);
  EXPECT_FALSE(with_dof.forward);
  EXPECT_DOUBLE_EQ(with_dof.scene_scale, 1.0);  // the deferred frame is always full size
}
