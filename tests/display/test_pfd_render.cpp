// The PFD symbology drawn by the real renderer (headless EGL, llvmpipe): pixels
// where a tape, a marker or a failure flag must be, and golden images of the
// states docs/symbology.md shows. Regenerate the goldens after an intended
// visual change with
//   SVS_UPDATE_GOLDEN=1 ./build/release/tests/display/test_display_gl --gtest_filter='PfdRender.*'
// look at tests/display/golden/pfd/*.png, copy them to docs/images/symbology/, commit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include "image_compare.h"
#include "render_fixture.h"
#include "svs/core/units.h"
#include "svs/display/declutter_layers.h"
#include "svs/display/platform.h"
#include "svs/symbology/attitude.h"
#include "svs/symbology/pfd.h"

using namespace svs;
using namespace svs::test;
using namespace svs::symbology;

namespace {
const std::string kGoldenDir = std::string(SVS_SOURCE_DIR) + "/tests/display/golden/pfd/";
constexpr int kWidth = 640, kHeight = 480;

PfdState level_flight() {
  PfdState s;
  s.pitch_deg = valid(-5.0);  // the Kauai view's pose
  s.roll_deg = valid(0.0);
  s.heading_deg = valid(90.0);
  s.sideslip_deg = valid(0.0);
  s.ias_kt = valid(142.0);
  s.ias_trend_kt = valid(0.0);
  s.altitude_ft = valid(6000.0);
  s.baro_hpa = valid(1013.0);
  s.vs_fpm = valid(0.0);
  s.radar_alt_ft = valid(1850.0);
  s.ground_speed_kt = valid(150.0);
  s.track_deg = valid(93.0);
  s.fpa_deg = valid(-4.0);
  s.position = Validity::kValid;
  s.selected_altitude_ft = 7000.0;
  s.selected_heading_deg = 100.0;
  s.selected_ias_kt = 140.0;
  return s;
}

bool is_red(const std::uint8_t* p) { return p[0] > 180 && p[1] < 90 && p[2] < 90; }
bool is_green(const std::uint8_t* p) { return p[1] > 170 && p[0] < 150 && p[2] < 170; }
bool is_white(const std::uint8_t* p) { return p[0] > 190 && p[1] > 190 && p[2] > 190; }

const std::uint8_t* at(const display::Image& img, int x, int y) {
  return img.rgba.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) * 4;
}

// Pixels in a box that satisfy pred.
int count_in(const display::Image& img, const Box& b, const std::function<bool(const std::uint8_t*)>& pred) {
  int n = 0;
  for (int y = std::max(0, static_cast<int>(b.y0)); y < std::min(img.height, static_cast<int>(b.y1)); ++y)
    for (int x = std::max(0, static_cast<int>(b.x0)); x < std::min(img.width, static_cast<int>(b.x1)); ++x) n += pred(at(img, x, y));
  return n;
}

// Share of points along the segment with a red pixel within 2 px.
double red_along(const display::Image& img, Point a, Point b) {
  int hits = 0, samples = 0;
  for (int i = 4; i <= 96; i += 2, ++samples) {
    const float t = static_cast<float>(i) / 100.0f;
    const Point p{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
    const Box near{p.x - 2.0f, p.y - 2.0f, p.x + 3.0f, p.y + 3.0f};
    hits += count_in(img, near, is_red) > 0;
  }
  return static_cast<double>(hits) / samples;
}

class PfdRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto font = Font::load(kDefaultFontPath, 12);  // 18 px at 1024x768, scaled to 640x480
    ASSERT_TRUE(font.ok()) << font.error().message;
    font_ = std::make_unique<Font>(std::move(*font));
  }
  static void TearDownTestSuite() { font_.reset(); }
  void SetUp() override {
    auto platform = display::create_headless_platform();
    ASSERT_TRUE(platform.ok()) << platform.error().message;
    platform_ = std::move(*platform);
    auto renderer = display::Renderer::create(*platform_, kWidth, kHeight);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    renderer_ = std::move(*renderer);
  }

  // Renders the state over the Kauai terrain; the terrain is removed, as svs run
  // does, when svs_available() says so (attitude, heading, position, below it).
  display::Image render(const PfdState& s, const display::AircraftPose& pose = kauai_pose()) {
    static const auto scene = load_kauai(120000);
    EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message);
    if (!scene.ok()) return {};
    return render_over(*scene, s, pose);
  }

  // The display size and font the renders use: 640x480 unless a test switches
  // to the 1024x768 design size (use_design_size).
  void use_design_size() {
    auto renderer = display::Renderer::create(*platform_, 1024, 768);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    renderer_ = std::move(*renderer);
    auto font = Font::load(kDefaultFontPath, 18);
    ASSERT_TRUE(font.ok()) << font.error().message;
    design_font_ = std::make_unique<Font>(std::move(*font));
    width_ = 1024;
    height_ = 768;
  }

  display::Image render_over(const KauaiScene& scene_ref, const PfdState& s, const display::AircraftPose& pose) {
    const KauaiScene* scene = &scene_ref;
    EXPECT_TRUE(renderer_->set_terrain(scene->mesh, *scene->frame, &scene->dem).ok());
    display::Camera camera(*scene->frame, nullptr);
    camera.set_viewport(width_, height_);
    camera.set_pose(pose);
    const PfdView view{width_, height_, camera.pixels_per_radian()};
    // As the frame loop decides: without the terrain, the blue-over-brown background.
    const bool terrain = svs_available(s);
    PfdState shown = s;
    shown.terrain_removed = !terrain;
    const Overlay overlay = make_pfd_overlay(shown, view, design_font_ ? *design_font_ : *font_);
    // The declutter level's 3D layers go as in the frame loop (display::decluttered).
    return draw({.camera = &camera,
                 .settings = display::decluttered(display::RenderSettings{}, s.declutter),
                 .overlay = &overlay,
                 .draw_terrain = terrain});
  }

  // One frame rendered, finished and read back.
  display::Image draw(const display::FrameView& v) {
    auto stats = renderer_->render(v);
    EXPECT_TRUE(stats.ok()) << (stats.ok() ? "" : stats.error().message);
    renderer_->finish();
    auto image = renderer_->read_frame();
    EXPECT_TRUE(image.ok());
    return image.ok() ? std::move(*image) : display::Image{};
  }

  PfdLayout layout() const { return pfd_layout({kWidth, kHeight, 500.0}); }

  void expect_golden(const std::string& name, const display::Image& image) {
    const std::string path = kGoldenDir + name + ".png";
    if (std::getenv("SVS_UPDATE_GOLDEN") != nullptr) {
      ASSERT_TRUE(display::write_image(path, image).ok());
      GTEST_SKIP() << "golden image rewritten: " << path;
    }
    auto golden = display::read_image_rgba(path);
    ASSERT_TRUE(golden.ok()) << golden.error().message;
    const ImageMatch m = compare_images(image, *golden);
    EXPECT_TRUE(m.matches) << name << ": " << m;
    if (!m.matches) {
      const std::string actual = ::testing::TempDir() + "pfd_" + name + "_actual.png";
      (void)display::write_image(actual, image);
      ADD_FAILURE() << "actual frame written to " << actual;
    }
  }

  static std::unique_ptr<Font> font_;
  std::unique_ptr<Font> design_font_;
  int width_ = kWidth, height_ = kHeight;
  std::unique_ptr<display::Platform> platform_;
  std::unique_ptr<display::Renderer> renderer_;
};
std::unique_ptr<Font> PfdRender::font_;

PfdState with(PfdState s, const std::function<void(PfdState&)>& change) {
  change(s);
  return s;
}

display::AircraftPose climbing_right_turn_pose() {
  auto p = kauai_pose();
  p.pitch_deg = 6.0;
  p.roll_deg = 20.0;
  p.heading_deg = 75.0;
  return p;
}

PfdState climbing_right_turn() {
  return with(level_flight(), [](PfdState& s) {
    s.pitch_deg = valid(6.0);
    s.roll_deg = valid(20.0);
    s.heading_deg = valid(75.0);
    s.sideslip_deg = valid(1.5);
    s.ias_kt = valid(128.0);
    s.ias_trend_kt = valid(-6.0);
    s.vs_fpm = valid(900.0);
    s.fpa_deg = valid(3.5);
    s.track_deg = valid(79.0);
    s.radar_alt_ft = valid(3100.0);
  });
}
}  // namespace

TEST_F(PfdRender, RedCrossCoversTheAttitudeAreaWhenAttitudeFails) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  const Box a = layout().attitude;
  const display::Image failed = render(with(level_flight(), [](PfdState& s) { s.roll_deg.validity = Validity::kFailed; }));
  EXPECT_GT(red_along(failed, {a.x0, a.y0}, {a.x1, a.y1}), 0.9);
  EXPECT_GT(red_along(failed, {a.x0, a.y1}, {a.x1, a.y0}), 0.9);
  const display::Image good = render(level_flight());
  EXPECT_LT(red_along(good, {a.x0, a.y0}, {a.x1, a.y1}), 0.1);
}

// Every cause that removes the terrain: SVS UNAVAILABLE, and with a good
// attitude the blue-over-brown background split at the conformal horizon
// (a conventional PFD's), not black. Without attitude there is no horizon to
// draw: black, under the red cross.
TEST_F(PfdRender, TerrainRemovedLeavesBlueOverBrownAtTheConformalHorizon) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  const auto blue = [](const std::uint8_t* p) { return p[2] > 150 && p[2] > p[0] + 80; };
  const auto brown = [](const std::uint8_t* p) { return p[0] > 90 && p[0] > p[2] + 50 && p[1] > p[2]; };
  const auto black = [](const std::uint8_t* p) { return p[0] < 20 && p[1] < 20 && p[2] < 20; };
  const std::vector<std::pair<std::string, std::function<void(PfdState&)>>> causes{
      {"heading", [](PfdState& s) { s.heading_deg.validity = Validity::kFailed; }},
      {"position", [](PfdState& s) { s.position = Validity::kStale; }},
      {"below terrain", [](PfdState& s) { s.below_terrain = true; }},
  };
  const terrain::LocalFrame frame(terrain::Geodetic{22.10, -159.60, 0.0});
  display::Camera camera(frame, nullptr);
  camera.set_viewport(kWidth, kHeight);
  const PfdView view{kWidth, kHeight, camera.pixels_per_radian()};
  for (const auto& [name, cause] : causes) {
    for (const double roll : {0.0, 30.0}) {
      const PfdState s = with(level_flight(), [&](PfdState& st) {
        cause(st);
        st.roll_deg = valid(roll);
      });
      EXPECT_FALSE(svs_available(s)) << name;
      const auto flags = pfd_flags(s);
      EXPECT_NE(std::find(flags.begin(), flags.end(), "SVS UNAVAILABLE"), flags.end()) << name;
      const display::Image image = render(s);
      // 60 px above and below the horizon's point on the boresight's rolled vertical.
      const AttitudeView attitude{s.pitch_deg.value, roll, view.pixels_per_radian, kWidth, kHeight, true};
      const Point up = ladder_point(attitude, 60.0 / view.pixels_per_radian / units::kDeg, 90.0);
      const Point down = ladder_point(attitude, -60.0 / view.pixels_per_radian / units::kDeg, 90.0);
      const Box above{up.x - 3.0f, up.y - 3.0f, up.x + 3.0f, up.y + 3.0f};
      const Box below{down.x - 3.0f, down.y - 3.0f, down.x + 3.0f, down.y + 3.0f};
      EXPECT_EQ(count_in(image, above, blue), 36) << name << ", roll " << roll;
      EXPECT_EQ(count_in(image, below, brown), 36) << name << ", roll " << roll;
      const Box corner{0.0f, 0.0f, 6.0f, 6.0f};  // outside the attitude area too
      EXPECT_EQ(count_in(image, corner, blue), 36) << name << ", roll " << roll;
    }
  }
  const display::Image no_attitude = render(with(level_flight(), [](PfdState& s) { s.pitch_deg.validity = Validity::kFailed; }));
  const Box left_of_centre{kWidth / 2.0f - 150.0f, kHeight / 2.0f + 20.0f, kWidth / 2.0f - 130.0f, kHeight / 2.0f + 40.0f};
  EXPECT_EQ(count_in(no_attitude, left_of_centre, black), 400);
}

TEST_F(PfdRender, FlightPathMarkerAbsentBelow30KnotsAndPresentAbove) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  const PfdState fast = level_flight();
  const terrain::LocalFrame frame(terrain::Geodetic{22.10, -159.60, 0.0});
  display::Camera camera(frame, nullptr);
  camera.set_viewport(kWidth, kHeight);
  const PfdView camera_view{kWidth, kHeight, camera.pixels_per_radian()};
  const auto fpm = flight_path_marker(fast, camera_view);
  ASSERT_TRUE(fpm.has_value());
  const Box around{fpm->x - 30.0f, fpm->y - 14.0f, fpm->x + 30.0f, fpm->y + 10.0f};
  const int green_fast = count_in(render(fast), around, is_green);
  const int green_slow = count_in(render(with(fast, [](PfdState& s) { s.ground_speed_kt = valid(25.0); })), around, is_green);
  EXPECT_GT(green_fast, 40);
  EXPECT_LT(green_slow, 5);
}

TEST_F(PfdRender, AltitudeTapeShowsTheAltitudeDigits) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  const PfdLayout l = layout();
  const Box readout{l.altitude_tape.x0 + 6.0f * l.unit, l.centre.y - 14.0f * l.unit, l.altitude_tape.x1 - 2.0f * l.unit,
                    l.centre.y + 14.0f * l.unit};
  const int text_good = count_in(render(level_flight()), readout, is_white);
  EXPECT_GT(text_good, 60);  // "6000" in white on black, plus the box outline
  const display::Image failed = render(with(level_flight(), [](PfdState& s) { s.altitude_ft.validity = Validity::kFailed; }));
  const Box tape = l.altitude_tape;
  EXPECT_GT(red_along(failed, {tape.x0, tape.y0}, {tape.x1, tape.y1}), 0.9);
  EXPECT_GT(count_in(failed, tape, is_red), 200);
}

TEST_F(PfdRender, GoldenLevelFlight) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  expect_golden("level_flight", render(level_flight()));
}

TEST_F(PfdRender, GoldenClimbingRightTurn) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  expect_golden("climbing_right_turn", render(climbing_right_turn(), climbing_right_turn_pose()));
}

TEST_F(PfdRender, GoldenFailures) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  expect_golden("attitude_fail", render(with(level_flight(), [](PfdState& s) { s.pitch_deg.validity = Validity::kFailed; })));
  expect_golden("heading_fail", render(with(level_flight(), [](PfdState& s) { s.heading_deg.validity = Validity::kFailed; })));
  expect_golden("gps_stale", render(with(level_flight(), [](PfdState& s) {
                  s.position = Validity::kStale;
                  s.ground_speed_kt.validity = Validity::kStale;
                  s.track_deg.validity = Validity::kStale;
                })));
  expect_golden("altitude_fail", render(with(level_flight(), [](PfdState& s) { s.altitude_ft.validity = Validity::kFailed; })));
  expect_golden("airspeed_fail", render(with(level_flight(), [](PfdState& s) { s.ias_kt.validity = Validity::kFailed; })));
}

namespace {
bool is_amber(const std::uint8_t* p) { return p[0] > 200 && p[1] > 130 && p[1] < 225 && p[2] < 90; }
bool is_magenta(const std::uint8_t* p) { return p[0] > 200 && p[1] < 140 && p[2] > 200; }

// Steep descent on final: 5.5° path, a little above the glideslope and left of
// the localizer, over the outer marker, LOC and G/S captured.
display::AircraftPose final_pose() {
  auto p = kauai_pose();
  p.altitude_ft_msl = 4500.0;
  p.pitch_deg = -4.0;
  return p;
}

PfdState steep_final() {
  return with(level_flight(), [](PfdState& s) {
    s.pitch_deg = valid(-4.0);
    s.altitude_ft = valid(4500.0);
    s.ias_kt = valid(95.0);
    s.ias_trend_kt = valid(-3.0);
    s.vs_fpm = valid(-950.0);
    s.ground_speed_kt = valid(98.0);
    s.fpa_deg = valid(-5.5);
    s.track_deg = valid(91.0);
    s.radar_alt_ft = valid(1400.0);
    s.selected_altitude_ft = 2000.0;
    s.selected_ias_kt = 95.0;
    s.selected_heading_deg = 90.0;
    s.fpa_reference_deg = -5.5;
    s.selected_course_deg = 95.0;
    s.localizer_dots = 0.6;
    s.glideslope_dots = -0.9;
    s.marker = MarkerBeacon::kOuter;
    s.modes = {"LOC", "G/S", "", ""};
    // A light twin's speed bands and V-speed bugs on the tape (95 kt: white, green, amber, the bugs).
    s.speeds.vs0_kt = 56;
    s.speeds.vs1_kt = 62;
    s.speeds.vfe_kt = 110;
    s.speeds.vno_kt = 140;
    s.speeds.vne_kt = 190;
    s.speeds.bugs = {{"R", 72}, {"Y", 88}, {"X", 82}};
  });
}

// The Kauai tile with a database gap ahead (5-10 km east of the aircraft):
// void-flagged and filled with sea level, as an uncovered mosaic cell is.
const KauaiScene& kauai_with_gap() {
  static const KauaiScene scene = [] {
    auto sc = load_kauai(120000, [](terrain::DemGrid& dem) {
      for (int row = 0; row < dem.height; ++row) {
        for (int col = 0; col < dem.width; ++col) {
          const double lat = dem.row_lat_deg(row), lon = dem.col_lon_deg(col);
          if (lat < 22.06 || lat > 22.14 || lon < -159.57 || lon > -159.50) continue;
          const std::size_t i = static_cast<std::size_t>(row) * static_cast<std::size_t>(dem.width) + static_cast<std::size_t>(col);
          dem.void_mask[i] = 1;
          dem.heights_m[i] = 0.0f;
        }
      }
    });
    EXPECT_TRUE(sc.ok());
    return std::move(*sc);
  }();
  return scene;
}
}  // namespace

TEST_F(PfdRender, GoldenSteepDescentOnFinalWithDeviationScales) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  const PfdState s = steep_final();
  const display::Image image = render(s, final_pose());
  const PfdLayout l = layout();
  // Magenta diamonds where the deviations put them (the scales do not depend on the camera).
  const auto loc = localizer_diamond(s, {kWidth, kHeight, 500.0});
  const auto gs = glideslope_diamond(s, {kWidth, kHeight, 500.0});
  ASSERT_TRUE(loc && gs);
  EXPECT_GT(count_in(image, {loc->x - 4, loc->y - 4, loc->x + 5, loc->y + 5}, is_magenta), 30);
  EXPECT_GT(count_in(image, {gs->x - 4, gs->y - 4, gs->x + 5, gs->y + 5}, is_magenta), 30);
  EXPECT_GT(count_in(image, l.marker, [](const std::uint8_t* p) { return p[2] > 200 && p[1] > 170 && p[0] < 120; }), 20);  // cyan OM
  EXPECT_GT(count_in(image, l.modes, is_green), 40);  // LOC  G/S
  // The HSI's CDI bar, right of the rose's centre (course right: fly right), magenta.
  const auto cdi = hsi_cdi_centre(s, {kWidth, kHeight, 500.0});
  ASSERT_TRUE(cdi);
  EXPECT_GT(cdi->x, l.hsi_centre.x + 5.0f);
  EXPECT_GT(count_in(image, {cdi->x - 3, cdi->y - 8, cdi->x + 4, cdi->y + 9}, is_magenta), 10);
  // The course pointer stops short of the centre: the bar alone shows the deviation there.
  EXPECT_EQ(count_in(image, {l.hsi_centre.x - 3, l.hsi_centre.y - 3, l.hsi_centre.x + 4, l.hsi_centre.y + 4}, is_magenta), 0);
  expect_golden("steep_final", image);
}

TEST_F(PfdRender, RecoveryRestoresTheLevelFlightFrame) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  // Each failure, then the values good again: the frame is level flight's, nothing left over.
  for (auto fail : std::vector<std::function<void(PfdState&)>>{
           [](PfdState& s) { s.pitch_deg.validity = Validity::kFailed; },
           [](PfdState& s) { s.heading_deg.validity = Validity::kFailed; },
           [](PfdState& s) { s.position = Validity::kStale; },
           [](PfdState& s) { s.altitude_ft.validity = Validity::kFailed; }}) {
    (void)render(with(level_flight(), fail));
    expect_golden("level_flight", render(level_flight()));
  }
}

TEST_F(PfdRender, TerrainGapIsFoundInTheGBufferAndAnnunciatedInItsFixedPlace) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  // Without the gap: the tile's own filled SRTM voids show as a few specks near the horizon, no gap.
  (void)render(level_flight());
  auto clean = renderer_->read_terrain_coverage();
  ASSERT_TRUE(clean.ok()) << clean.error().message;
  EXPECT_FALSE(clean->gap);
  EXPECT_LT(clean->void_fraction, 0.01);

  // With it: the coverage finds it ahead, below the horizon.
  (void)render_over(kauai_with_gap(), level_flight(), kauai_pose());
  auto coverage = renderer_->read_terrain_coverage();
  ASSERT_TRUE(coverage.ok()) << coverage.error().message;
  ASSERT_TRUE(coverage->gap);
  EXPECT_GT(coverage->void_fraction, 0.01);
  EXPECT_NEAR(coverage->gap_x_px, kWidth / 2.0, kWidth / 4.0);
  EXPECT_GT(coverage->gap_y_px, kHeight / 2.0 - 40.0);

  // The next frame says so, in amber, in the SVS status place (not over the
  // gap, where it would sit on the ladder and the aircraft symbol); the gap
  // itself shows grey.
  const PfdState s = with(level_flight(), [&](PfdState& st) {
    st.terrain_unavailable = true;
    st.terrain_gap_px = Point{static_cast<float>(coverage->gap_x_px), static_cast<float>(coverage->gap_y_px)};
  });
  const display::Image image = render_over(kauai_with_gap(), s, kauai_pose());
  const Box at = layout().terrain_flag;
  EXPECT_GT(count_in(image, at, is_amber), 150);
  EXPECT_LT(count_in(render_over(kauai_with_gap(), level_flight(), kauai_pose()), at, is_amber), 10);
  const Box gap{static_cast<float>(coverage->gap_x_px) - 60.0f, static_cast<float>(coverage->gap_y_px) - 8.0f,
                static_cast<float>(coverage->gap_x_px) + 60.0f, static_cast<float>(coverage->gap_y_px) + 8.0f};
  EXPECT_LT(count_in(image, gap, is_amber), 10);
  expect_golden("terrain_unavailable", image);

  // Terrain removed (attitude lost): nothing to measure, no gap.
  (void)render_over(kauai_with_gap(), with(level_flight(), [](PfdState& st) { st.pitch_deg.validity = Validity::kFailed; }),
                    kauai_pose());
  auto removed = renderer_->read_terrain_coverage();
  ASSERT_TRUE(removed.ok());
  EXPECT_FALSE(removed->gap);
}

TEST_F(PfdRender, DisplayCautionIsAmberInItsBox) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  const Box b = layout().display_flag;
  EXPECT_LT(count_in(render(level_flight()), b, is_amber), 5);
  EXPECT_GT(count_in(render(with(level_flight(), [](PfdState& s) { s.display_degraded = true; })), b, is_amber), 80);
}

TEST_F(PfdRender, MinimalDeclutterRemovesTheGridAndKeepsTheLadder) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  const PfdLayout l = layout();
  // The "10" labels of the pitch ladder, left and right of the boresight, 10° below the horizon (pitch -5).
  const Box labels{l.centre.x - 110.0f * l.unit, l.centre.y + 30.0f * l.unit, l.centre.x + 110.0f * l.unit,
                   l.centre.y + 110.0f * l.unit};
  const display::Image full = render(level_flight());
  const display::Image minimal = render(with(level_flight(), [](PfdState& s) { s.declutter = Declutter::kMinimal; }));
  const int full_labels = count_in(full, labels, is_white), minimal_labels = count_in(minimal, labels, is_white);
  EXPECT_GT(full_labels, 40);
  EXPECT_GE(minimal_labels, full_labels * 9 / 10) << "the ladder is required: minimal keeps it";
  // The grid's lines are in the terrain at full and gone at minimal: the
  // terrain low left, clear of the symbology, changes.
  const Box terrain{l.attitude.x0 + 10.0f * l.unit, l.centre.y + 150.0f * l.unit, l.centre.x - 60.0f * l.unit,
                    static_cast<float>(kHeight) - 10.0f};
  int changed = 0;
  for (int y = static_cast<int>(terrain.y0); y < static_cast<int>(terrain.y1); ++y)
    for (int x = static_cast<int>(terrain.x0); x < static_cast<int>(terrain.x1); ++x) {
      const std::uint8_t *a = at(full, x, y), *b = at(minimal, x, y);
      changed += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 30;
    }
  EXPECT_GT(changed, 100) << "the grid is still drawn at minimal";
  const display::RenderSettings s = display::decluttered({}, Declutter::kMinimal);
  EXPECT_FALSE(s.grid.enabled);
  EXPECT_FALSE(s.runways.signs);
  EXPECT_TRUE(s.runways.enabled && s.trajectory.enabled && s.traffic.enabled);
}

TEST_F(PfdRender, RedChevronsAtLargePitch) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto pose = kauai_pose();
  pose.pitch_deg = 45.0;
  const PfdState s = with(level_flight(), [](PfdState& st) { st.pitch_deg = valid(45.0); });
  const terrain::LocalFrame frame(terrain::Geodetic{22.10, -159.60, 0.0});
  display::Camera camera(frame, nullptr);
  camera.set_viewport(kWidth, kHeight);
  const auto chevrons = pitch_chevrons(s, {kWidth, kHeight, camera.pixels_per_radian()});
  ASSERT_FALSE(chevrons.empty());
  const display::Image image = render(s, pose);
  int red = 0;
  for (const Chevron& c : chevrons) {
    red += count_in(image, {c.apex.x - 3, c.apex.y - 3, c.apex.x + 4, c.apex.y + 4}, is_red);
  }
  EXPECT_GT(red, 10);
  expect_golden("nose_high_chevrons", image);
}

TEST_F(PfdRender, GoldenDeclutterLevels) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  const PfdState s = with(level_flight(), [](PfdState& st) { st.modes = {"HDG", "ALT", "LOC", "G/S"}; });
  expect_golden("declutter_full", render(s));
  expect_golden("declutter_reduced", render(with(s, [](PfdState& st) { st.declutter = Declutter::kReduced; })));
  expect_golden("declutter_minimal", render(with(s, [](PfdState& st) { st.declutter = Declutter::kMinimal; })));
}

// The unusual-attitude declutter at the 1024x768 design size: nose 35° up,
// minimal with DCLTR AUTO at the top right, every required element still there
// (ladder with its chevrons, roll scale, slip, tapes, baro, selected values, modes).
TEST_F(PfdRender, GoldenUnusualAttitudeDeclutterAt1024x768) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  use_design_size();
  auto pose = kauai_pose();
  pose.pitch_deg = 35.0;
  const PfdState s = with(level_flight(), [](PfdState& st) {
    st.pitch_deg = valid(35.0);
    st.modes = {"HDG", "ALT", "LOC", "G/S"};
    UnusualAttitudeDeclutter unusual;  // as the frame loop runs it over the pilot's full level
    st.declutter_auto = unusual.update(true, st.pitch_deg.value, st.roll_deg.value);
    st.declutter = unusual.level(Declutter::kFull);
  });
  ASSERT_TRUE(s.declutter_auto);
  const display::Image image = render(s, pose);
  const PfdLayout l = pfd_layout({1024, 768, 800.0});
  EXPECT_GT(count_in(image, l.declutter_flag, is_white), 40);  // DCLTR AUTO
  expect_golden("declutter_auto_1024x768", image);
}

TEST_F(PfdRender, GoldenDisplayCaution) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  expect_golden("display_caution", render(with(level_flight(), [](PfdState& s) { s.display_degraded = true; })));
}

namespace {

// WCAG relative luminance of an 8-bit sRGB pixel.
double luminance(const std::uint8_t* p) {
  const auto lin = [](std::uint8_t c) {
    const double v = c / 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * lin(p[0]) + 0.7152 * lin(p[1]) + 0.0722 * lin(p[2]);
}
double contrast(double a, double b) { return (std::max(a, b) + 0.05) / (std::min(a, b) + 0.05); }

// The overlay with only the groups of one colour (or every group), drawn white
// on nothing and without a halo: where that class's ink is.
Overlay ink_of(const Overlay& o, const std::optional<Rgba>& only) {
  Overlay m;
  m.atlas = o.atlas;
  m.halo.width_px = 0.0f;
  const Rgba white{1.0f, 1.0f, 1.0f, 1.0f};
  for (const auto& f : o.fills)
    if (f.halo && (!only || f.rgba == *only)) m.fills.push_back({white, f.triangles, false});
  for (const auto& g : o.groups)
    if (!only || g.rgba == *only) m.groups.push_back({white, g.width_px, g.segments, false});
  for (const auto& t : o.texts)
    if (!only || t.rgba == *only) m.texts.push_back({white, t.quads, false});
  return m;
}

Overlay over_background(const Overlay& o, const Rgba& background, int w, int h) {
  Overlay m = o;
  FillGroup bg{background, {}, false};
  bg.add_rect(0.0f, 0.0f, static_cast<float>(w), static_cast<float>(h));
  m.fills.insert(m.fills.begin(), bg);
  return m;
}

}  // namespace

// Every symbol class (one per colour) against the brightest and darkest
// backgrounds a frame can have: white and black bound every DEM's snow, sea and
// sky, and the Kauai frame's own brightest and darkest pixels are measured. The
// contrast is that of a symbol's edge pixels (full ink next to the pixels just
// outside the ink): with the halo at least 3:1 (10th percentile) for every
// class; without it, on white, the light classes fall below.
TEST_F(PfdRender, EverySymbolClassKeepsThreeToOneContrastWithItsHalo) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  PfdState s = with(steep_final(), [](PfdState& st) {
    st.minimums_ft = 1500.0;  // RA 1400: amber digits and MINIMUMS
    st.vs_fpm.validity = Validity::kFailed;  // a red flag
  });
  const PfdView view{kWidth, kHeight, 500.0};
  const Overlay pfd = make_pfd_overlay(s, view, *font_);
  ASSERT_GT(pfd.halo.width_px, 0.0f);

  static const auto kauai = load_kauai(120000);
  ASSERT_TRUE(kauai.ok()) << kauai.error().message;
  ASSERT_TRUE(renderer_->set_terrain(kauai->mesh, *kauai->frame, &kauai->dem).ok());
  display::Camera camera(*kauai->frame, nullptr);
  camera.set_viewport(kWidth, kHeight);
  camera.set_pose(final_pose());
  const auto render_kauai = [&](const Overlay* o, bool terrain) { return draw({.camera = &camera, .overlay = o, .draw_terrain = terrain}); };

  // The measured extremes of a real frame (terrain, sea and sky, no symbology).
  const display::Image scene = render_kauai(nullptr, true);
  std::vector<std::pair<double, Rgba>> lum;
  for (int y = 0; y < scene.height; ++y)
    for (int x = 0; x < scene.width; ++x) {
      const std::uint8_t* p = at(scene, x, y);
      lum.push_back({luminance(p), {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, 1.0f}});
    }
  std::sort(lum.begin(), lum.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::vector<std::pair<std::string, Rgba>> backgrounds{
      {"white", {1.0f, 1.0f, 1.0f, 1.0f}},
      {"black", {0.0f, 0.0f, 0.0f, 1.0f}},
      {"Kauai brightest", lum[lum.size() * 999 / 1000].second},
      {"Kauai darkest", lum[lum.size() / 1000].second}};

  std::vector<Rgba> classes;
  for (const auto& g : pfd.groups)
    if (g.halo && std::find(classes.begin(), classes.end(), g.rgba) == classes.end()) classes.push_back(g.rgba);
  for (const auto& t : pfd.texts)
    if (t.halo && std::find(classes.begin(), classes.end(), t.rgba) == classes.end()) classes.push_back(t.rgba);
  ASSERT_GE(classes.size(), 6u);  // white (the aircraft symbol's rim too), green, magenta, cyan, amber, red

  const auto draw_over = [&](const Overlay& o, const Rgba& bg) {
    const Overlay framed = over_background(o, bg, kWidth, kHeight);
    return render_kauai(&framed, false);
  };
  const display::Image all_ink = draw_over(ink_of(pfd, std::nullopt), {0, 0, 0, 1});
  const auto no_ink = [&](int x, int y) { return at(all_ink, x, y)[0] < 10; };

  // 10th percentile of the edge contrast of one class in one frame.
  const auto edge_contrast = [&](const display::Image& frame, const display::Image& ink, const Rgba& k) {
    const auto shows = [&](const std::uint8_t* p) {  // this class's colour, not a symbol drawn over it
      for (int i = 0; i < 3; ++i)
        if (std::abs(p[i] - static_cast<int>(k[static_cast<std::size_t>(i)] * 255.0f)) > 40) return false;
      return true;
    };
    std::vector<double> c;
    for (int y = 2; y < kHeight - 2; ++y)
      for (int x = 2; x < kWidth - 2; ++x) {
        if (at(ink, x, y)[0] < 230 || !shows(at(frame, x, y))) continue;  // not full, visible ink of this class
        // The pixels just outside the ink: the 4-neighbours with no ink, else
        // the ones two pixels away (past a glyph's anti-aliased rim).
        double ring = 0.0;
        int n = 0;
        for (int d = 1; d <= 2 && n == 0; ++d)
          for (const auto& [dx, dy] : {std::pair{d, 0}, std::pair{-d, 0}, std::pair{0, d}, std::pair{0, -d}}) {
            if (!no_ink(x + dx, y + dy)) continue;
            ring += luminance(at(frame, x + dx, y + dy));
            ++n;
          }
        if (n > 0) c.push_back(contrast(luminance(at(frame, x, y)), ring / n));
      }
    if (c.empty()) return 0.0;
    std::sort(c.begin(), c.end());
    return c[c.size() / 10];
  };

  Overlay bare = pfd;
  bare.halo.width_px = 0.0f;
  const display::Image bare_on_white = draw_over(bare, backgrounds[0].second);
  int below_without_halo = 0;
  for (const Rgba& k : classes) {
    const display::Image ink = draw_over(ink_of(pfd, k), {0, 0, 0, 1});
    const std::string name = "class rgb(" + std::to_string(k[0]) + ", " + std::to_string(k[1]) + ", " + std::to_string(k[2]) + ")";
    for (const auto& [bg_name, bg] : backgrounds) {
      const display::Image framed = draw_over(pfd, bg);
      if (std::getenv("SVS_DEBUG_CONTRAST")) (void)display::write_image("/tmp/contrast_" + bg_name + ".png", framed);
      const double c = edge_contrast(framed, ink, k);
      EXPECT_GE(c, 3.0) << name << " over " << bg_name;
      std::printf("contrast %-44s over %-16s %.1f:1\n", name.c_str(), bg_name.c_str(), c);
    }
    const double bare_c = edge_contrast(bare_on_white, ink, k);
    std::printf("contrast %-44s over white without the halo %.1f:1\n", name.c_str(), bare_c);
    below_without_halo += bare_c < 3.0;
  }
  EXPECT_GE(below_without_halo, 3) << "the halo is what keeps the light classes readable on white";
}
