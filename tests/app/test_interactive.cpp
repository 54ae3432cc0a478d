// The prototype window's input mapping: keys and mouse to config changes,
// the free camera, the tour, the config watcher. No window needed.
#include <gtest/gtest.h>

#include "svs/core/units.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <thread>

#include "svs/app/interactive.h"

using namespace svs::display;
using namespace svs::app;

namespace {
InputEvent key(const char* name, bool press = true) {
  InputEvent e;
  e.type = press ? InputEvent::Type::kKeyPress : InputEvent::Type::kKeyRelease;
  e.key = name;
  return e;
}
InputEvent button(int b, bool press, int x = 0, int y = 0) {
  InputEvent e;
  e.type = press ? InputEvent::Type::kButtonPress : InputEvent::Type::kButtonRelease;
  e.button = b;
  e.x = x;
  e.y = y;
  return e;
}
InputEvent motion(int x, int y) {
  InputEvent e;
  e.type = InputEvent::Type::kPointerMotion;
  e.x = x;
  e.y = y;
  return e;
}
}  // namespace

TEST(Interactive, NumberKeysToggleEachEmphasisMethodAndDataLayer) {
  Config cfg;
  InteractiveState st;
  const std::pair<const char*, bool*> cases[] = {
      {"1", &cfg.render.shading.enabled}, {"2", &cfg.render.edges.enabled}, {"3", &cfg.render.grid.enabled},
      {"4", &cfg.render.aerial.enabled},  {"5", &cfg.render.fog.enabled},   {"6", &cfg.render.dof.enabled},
      {"7", &cfg.render.volumetric.enabled}, {"8", &cfg.render.trajectory.enabled}, {"9", &cfg.render.runways.enabled},
      {"0", &cfg.render.traffic.enabled}};
  for (const auto& [k, flag] : cases) {
    const bool before = *flag;
    const InteractiveEffects fx = handle_input(key(k), cfg, st);
    EXPECT_TRUE(fx.render_settings) << k;
    EXPECT_EQ(*flag, !before) << k;
    EXPECT_FALSE(fx.message.empty());
    handle_input(key(k, false), cfg, st);  // the release does nothing
    EXPECT_EQ(*flag, !before) << k;
    handle_input(key(k), cfg, st);
    EXPECT_EQ(*flag, before) << k;
  }
}

TEST(Interactive, DeclutterStepsAndFovChangesWithinRange) {
  Config cfg;
  InteractiveState st;
  EXPECT_TRUE(handle_input(key("d"), cfg, st).declutter);
  EXPECT_EQ(cfg.symbology.declutter, svs::symbology::Declutter::kReduced);
  handle_input(key("d"), cfg, st);
  handle_input(key("d"), cfg, st);
  EXPECT_EQ(cfg.symbology.declutter, svs::symbology::Declutter::kFull);
  const double fov = cfg.view.horizontal_fov_deg;
  EXPECT_TRUE(handle_input(key("bracketright"), cfg, st).view);
  EXPECT_DOUBLE_EQ(cfg.view.horizontal_fov_deg, fov + kFovStepDeg);
  handle_input(key("bracketleft"), cfg, st);
  handle_input(key("bracketleft"), cfg, st);
  EXPECT_DOUBLE_EQ(cfg.view.horizontal_fov_deg, fov - kFovStepDeg);
  for (int i = 0; i < 40; ++i) handle_input(key("bracketleft"), cfg, st);
  EXPECT_DOUBLE_EQ(cfg.view.horizontal_fov_deg, 10.0);  // the config's lower bound
}

TEST(Interactive, SaveReloadQuitAndUnboundKeys) {
  Config cfg;
  InteractiveState st;
  EXPECT_TRUE(handle_input(key("s"), cfg, st).save);
  EXPECT_EQ(save_path(cfg), "svs.toml");
  cfg.source_path = "/tmp/x.toml";
  EXPECT_EQ(save_path(cfg), "/tmp/x.toml");
  EXPECT_TRUE(handle_input(key("r"), cfg, st).reload);
  cfg.source_path.clear();
  EXPECT_FALSE(handle_input(key("r"), cfg, st).reload);  // nothing to reload
  EXPECT_TRUE(handle_input(key("q"), cfg, st).quit);
  EXPECT_TRUE(handle_input(key("Escape"), cfg, st).quit);
  const Config before = cfg;
  const InteractiveEffects fx = handle_input(key("z"), cfg, st);
  EXPECT_FALSE(fx.render_settings || fx.view || fx.save || fx.reload || fx.quit || fx.declutter || fx.camera_source);
  // Every binding is a distinct key.
  for (std::size_t i = 0; i < key_bindings().size(); ++i)
    for (std::size_t j = i + 1; j < key_bindings().size(); ++j)
      EXPECT_STRNE(key_bindings()[i].key, key_bindings()[j].key);
}

TEST(Interactive, CameraSourceTogglesBetweenDatalinkFreeAndTour) {
  Config cfg;
  InteractiveState st;
  EXPECT_EQ(st.source, CameraSource::kDatalink);
  EXPECT_TRUE(handle_input(key("f"), cfg, st).camera_source);
  EXPECT_EQ(st.source, CameraSource::kFree);
  handle_input(key("t"), cfg, st);
  EXPECT_EQ(st.source, CameraSource::kTour);
  handle_input(key("t"), cfg, st);
  EXPECT_EQ(st.source, CameraSource::kDatalink);
}

TEST(FreeCamera, KeysHeldFlyItAndTheMouseLooks) {
  Config cfg;
  InteractiveState st;
  st.source = CameraSource::kFree;
  st.free_camera.set_pose({22.1, -159.6, 6000.0, 90.0, 0.0, 0.0});
  // Level, due east at 140 kt for 10 s: 720 m east, same latitude and altitude.
  for (int i = 0; i < 100; ++i) st.free_camera.step(0.1);
  EXPECT_NEAR(st.free_camera.pose().lat_deg, 22.1, 1e-9);
  EXPECT_NEAR((st.free_camera.pose().lon_deg + 159.6) * svs::units::metres_per_deg_lon(22.1), 140 * 1852.0 / 3600.0 * 10.0, 1.0);
  EXPECT_NEAR(st.free_camera.pose().altitude_ft_msl, 6000.0, 1e-6);
  // Right arrow held for 1 s: 30° of turn; released, the turn stops.
  handle_input(key("Right"), cfg, st);
  for (int i = 0; i < 10; ++i) st.free_camera.step(0.1);
  handle_input(key("Right", false), cfg, st);
  st.free_camera.step(0.1);
  EXPECT_NEAR(st.free_camera.pose().heading_deg, 120.0, 1e-9);
  // Home: climb 2000 ft/min.
  const double alt = st.free_camera.pose().altitude_ft_msl;
  handle_input(key("Home"), cfg, st);
  for (int i = 0; i < 30; ++i) st.free_camera.step(0.1);
  handle_input(key("Home", false), cfg, st);
  EXPECT_NEAR(st.free_camera.pose().altitude_ft_msl - alt, 100.0, 1e-6);
  // Page up: faster; wheel down: slower.
  handle_input(key("Prior"), cfg, st);
  EXPECT_DOUBLE_EQ(st.free_camera.speed_kt(), 160.0);
  handle_input(button(5, true), cfg, st);
  EXPECT_DOUBLE_EQ(st.free_camera.speed_kt(), 140.0);
  // Drag: 50 px right, 25 px up = 10° right, 5° up.
  handle_input(button(1, true, 100, 100), cfg, st);
  handle_input(motion(150, 75), cfg, st);
  handle_input(button(1, false, 150, 75), cfg, st);
  handle_input(motion(300, 300), cfg, st);  // not dragging: nothing
  EXPECT_NEAR(st.free_camera.pose().heading_deg, 130.0, 1e-9);
  EXPECT_NEAR(st.free_camera.pose().pitch_deg, 5.0, 1e-9);
  // The arrows are the free camera's, not bindings, and do nothing in datalink mode.
  st.source = CameraSource::kDatalink;
  handle_input(key("Right"), cfg, st);
  st.free_camera.step(1.0);
  EXPECT_NEAR(st.free_camera.pose().heading_deg, 130.0, 1e-9);
}

TEST(Tour, FollowsItsPathAtConstantSpeedAndLoops) {
  // A 4 km square at 6000 ft, flown at 100 kt.
  const double d = 4000.0 / svs::units::metres_per_deg_lat(22.1);
  const double e = 4000.0 / svs::units::metres_per_deg_lon(22.1);
  const Tour tour({{22.1, -159.6, 6000.0}, {22.1 + d, -159.6, 6000.0}, {22.1 + d, -159.6 + e, 6000.0}, {22.1, -159.6 + e, 6000.0}},
                  100.0);
  ASSERT_FALSE(tour.empty());
  EXPECT_NEAR(tour.loop_length_m(), 16000.0, 5.0);
  const double v = 100.0 * 1852.0 / 3600.0;
  // Mid first leg: heading north, wings level, halfway.
  const auto mid = tour.at(2000.0 / v);
  EXPECT_NEAR(mid.lat_deg, 22.1 + d / 2.0, 1e-6);
  EXPECT_NEAR(mid.heading_deg, 0.0, 1e-6);
  EXPECT_NEAR(mid.roll_deg, 0.0, 1e-9);
  // At the corner: half-way through the right turn, banked right.
  const auto corner = tour.at(4000.0 / v);
  EXPECT_NEAR(corner.heading_deg, 45.0, 0.5);
  EXPECT_GT(corner.roll_deg, 10.0);
  // Heading never jumps along the loop.
  double prev = tour.at(0.0).heading_deg;
  for (double t = 0.5; t < 16000.0 / v; t += 0.5) {
    const double h = tour.at(t).heading_deg;
    EXPECT_LT(std::abs(std::remainder(h - prev, 360.0)), 2.0) << t;
    prev = h;
  }
  // Loops.
  EXPECT_NEAR(tour.at((tour.loop_length_m() + 2000.0) / v).lat_deg, mid.lat_deg, 1e-6);
  EXPECT_TRUE(Tour({{22.1, -159.6, 6000.0}}, 100.0).empty());
}

TEST(ConfigWatcher, ReportsEachChangeOnceAndReloadKeepsRestartOnlyKeys) {
  const std::string path = ::testing::TempDir() + "svs_watch.toml";
  std::ofstream(path) << "[edges]\nenabled = false\n";
  ConfigWatcher w(path);
  EXPECT_FALSE(w.changed());
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::ofstream(path) << "[edges]\nenabled = true\n[view]\nhfov_deg = 40.0\nwidth_px = 320\n[symbology]\ndeclutter = \"minimal\"\n";
  std::filesystem::last_write_time(path, std::filesystem::last_write_time(path) + std::chrono::seconds(1));
  EXPECT_TRUE(w.changed());
  EXPECT_FALSE(w.changed());
  Config cfg;
  cfg.render.edges.enabled = false;
  ASSERT_TRUE(reload_config(path, cfg).ok());
  EXPECT_TRUE(cfg.render.edges.enabled);
  EXPECT_DOUBLE_EQ(cfg.view.horizontal_fov_deg, 40.0);
  EXPECT_EQ(cfg.symbology.declutter, svs::symbology::Declutter::kMinimal);
  EXPECT_EQ(cfg.view.width_px, 1024);  // needs a restart
  // A broken file leaves the running configuration alone.
  std::ofstream(path) << "[edges]\nenabled = maybe\n";
  const svs::Status bad = reload_config(path, cfg);
  EXPECT_FALSE(bad.ok());
  EXPECT_TRUE(cfg.render.edges.enabled);
  // Saving writes what reloads.
  cfg.render.grid.enabled = false;
  std::ofstream(path) << config_to_toml(cfg);
  Config back;
  ASSERT_TRUE(reload_config(path, back).ok());
  EXPECT_FALSE(back.render.grid.enabled);
  EXPECT_EQ(back.symbology.declutter, svs::symbology::Declutter::kMinimal);
  std::filesystem::remove(path);
}
