// FrameLoop: the one frame step of run, replay and bench, through real GL
// (headless EGL) on a real DEM. The run loop is never ended by data: a
// position off every DEM is annunciated (TERRAIN UNAVAILABLE) and the window
// is re-meshed when the aircraft comes back.
#include <gtest/gtest.h>

#include <algorithm>

#include "svs/app/frame_loop.h"
#include "svs/app/scene.h"
#include "svs/app/session.h"
#include "svs/core/units.h"
#include "svs/datalink/state_store.h"
#include "svs/symbology/pfd.h"
#include "test_data.h"

using namespace svs;
using namespace svs::app;

namespace {

struct Rig {
  Config cfg;
  Scene scene;
  Session session;
  symbology::Font font;
};

std::unique_ptr<Rig> open_rig(const std::string& dem, double lat, double lon) {
  Config cfg;
  cfg.terrain.dem = dem;
  cfg.terrain.radius_m = 5000.0;  // small window: quick re-meshes
  cfg.terrain.max_triangles = 20000;
  cfg.view.width_px = 160;
  cfg.view.height_px = 120;
  cfg.camera = {lat, lon, 6000.0, 90.0, -5.0, 0.0};
  auto scene = load_scene(cfg);
  if (!scene) return nullptr;
  auto session = open_session(cfg, false);
  if (!session) return nullptr;
  auto font = load_symbology_font(cfg);
  if (!font) return nullptr;
  auto rig = std::make_unique<Rig>(Rig{cfg, std::move(*scene), std::move(*session), std::move(*font)});
  if (!attach_terrain(*rig->session.renderer, rig->scene, rig->cfg)) return nullptr;
  return rig;
}

datalink::StateSnapshot at(datalink::StateStore& store, double lat, double lon) {
  const TimePoint now = Clock::now();
  store.publish_position({lat, lon, 6000.0}, now, now);
  store.publish_attitude({90.0, -5.0, 0.0}, now, now);
  return store.snapshot(now);
}

}  // namespace

TEST(FrameLoop, PositionOffTheDemIsAnnunciatedAndTheMeshReturnsWithTheAircraft) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto rig = open_rig(test::shared_file("dem/N22W160.hgt"), 22.10, -159.60);
  ASSERT_NE(rig, nullptr) << "headless EGL or the Kauai DEM failed to open";
  display::Camera camera = make_camera(rig->scene, rig->cfg);
  FrameLoop loop(rig->scene, rig->cfg, *rig->session.renderer, rig->font, camera, {.degrade = false});
  datalink::StateStore store;

  auto over_kauai = loop.step(at(store, 22.10, -159.60));
  ASSERT_TRUE(over_kauai.ok());
  EXPECT_TRUE(over_kauai->terrain_drawn);
  EXPECT_FALSE(over_kauai->inputs.pfd.terrain_unavailable);

  // 1000 km east of the tile: no DEM anywhere near. The step succeeds and says so.
  auto far_away = loop.step(at(store, 22.10, -149.90));
  ASSERT_TRUE(far_away.ok()) << far_away.error().message;
  EXPECT_TRUE(far_away->terrain_drawn);  // position and attitude are good: the view stays up
  EXPECT_TRUE(far_away->inputs.pfd.terrain_unavailable);
  EXPECT_GE(loop.frames_outside_terrain(), 1u);
  const std::size_t remeshes_away = loop.remeshes();
  auto still_away = loop.step(at(store, 22.10, -149.90));
  ASSERT_TRUE(still_away.ok());
  EXPECT_TRUE(still_away->inputs.pfd.terrain_unavailable);

  // Back over the DEM (not where the last mesh was): re-meshed, annunciation gone.
  auto back = loop.step(at(store, 22.05, -159.40));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_FALSE(back->inputs.pfd.terrain_unavailable);
  EXPECT_EQ(loop.remeshes(), remeshes_away + 1);
}

TEST(FrameLoop, InvalidPositionRemovesTheTerrainWithoutEndingTheLoop) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto rig = open_rig(test::shared_file("dem/N22W160.hgt"), 22.10, -159.60);
  ASSERT_NE(rig, nullptr);
  display::Camera camera = make_camera(rig->scene, rig->cfg);
  FrameLoop loop(rig->scene, rig->cfg, *rig->session.renderer, rig->font, camera, {.degrade = false});
  datalink::StateStore store;  // nothing published: position and attitude never received
  auto frame = loop.step(store.snapshot(Clock::now()));
  ASSERT_TRUE(frame.ok());
  EXPECT_FALSE(frame->terrain_drawn);
  EXPECT_FALSE(frame->inputs.pose.has_value());
}

// A position under the terrain (here: 1,500 ft inside Kauai's western ridge,
// whose DEM is about 1,000 m high there) is a data fault: terrain removed,
// SVS UNAVAILABLE with BELOW TERRAIN, counted; a little under the surface
// (within the DEM's error) the eye is drawn just above it instead.
TEST(FrameLoop, EyeBelowTheTerrainRemovesItAndSaysWhy) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto rig = open_rig(test::shared_file("dem/N22W160.hgt"), 22.07, -159.50);
  ASSERT_NE(rig, nullptr);
  display::Camera camera = make_camera(rig->scene, rig->cfg);
  FrameLoop loop(rig->scene, rig->cfg, *rig->session.renderer, rig->font, camera, {.degrade = false});
  datalink::StateStore store;
  auto ground = rig->scene.dem.sample(22.07, -159.50);
  ASSERT_TRUE(ground.ok());
  ASSERT_GT(*ground, 500.0);
  const auto at_height = [&](double metres) {
    const TimePoint now = Clock::now();
    store.publish_position({22.07, -159.50, metres * units::kMetresToFeet}, now, now);
    store.publish_attitude({0.0, 0.0, 0.0}, now, now);
    return store.snapshot(now);
  };

  auto inside = loop.step(at_height(*ground - 200.0));
  ASSERT_TRUE(inside.ok()) << inside.error().message;
  EXPECT_FALSE(inside->terrain_drawn);
  EXPECT_TRUE(inside->inputs.pfd.below_terrain);
  const auto flags = symbology::pfd_flags(inside->inputs.pfd);
  EXPECT_NE(std::find(flags.begin(), flags.end(), "BELOW TERRAIN"), flags.end());
  EXPECT_NE(std::find(flags.begin(), flags.end(), "SVS UNAVAILABLE"), flags.end());
  EXPECT_EQ(loop.frames_below_terrain(), 1u);

  // 10 m under the DEM's surface: within its error, drawn from 2 m above it.
  auto just_under = loop.step(at_height(*ground - 10.0));
  ASSERT_TRUE(just_under.ok());
  EXPECT_TRUE(just_under->terrain_drawn);
  EXPECT_FALSE(just_under->inputs.pfd.below_terrain);
  EXPECT_NEAR(camera.pose().altitude_ft_msl * units::kFeetToMetres, *ground + FrameLoop::kEyeAboveTerrainM, 0.01);
  EXPECT_EQ(loop.frames_below_terrain(), 1u);

  // Above it: as received.
  auto above = loop.step(at_height(*ground + 300.0));
  ASSERT_TRUE(above.ok());
  EXPECT_TRUE(above->terrain_drawn);
  EXPECT_NEAR(camera.pose().altitude_ft_msl * units::kFeetToMetres, *ground + 300.0, 0.01);
}
