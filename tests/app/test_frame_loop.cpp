// FrameLoop: the one frame step of run, replay and bench, through real GL
// (headless EGL) on a real DEM. The run loop is never ended by data: a
// position off every DEM is annunciated (TERRAIN UNAVAILABLE) and the window
// is re-meshed when the aircraft comes back.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>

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

// The grid mesh unless asked: most tests here are about its re-meshing.
std::unique_ptr<Rig> open_rig(const std::string& dem, double lat, double lon,
                              TerrainMesh mesh = TerrainMesh::kGrid) {
  Config cfg;
  cfg.terrain.dem = dem;
  cfg.terrain.mesh = mesh;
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

// A frame loop over Kauai's DEM, flown by position: the rig, its camera and
// the loop that steps it.
struct Flight {
  std::unique_ptr<Rig> rig;
  display::Camera camera;
  FrameLoop loop;
  datalink::StateStore store;

  explicit Flight(std::unique_ptr<Rig> r)
      : rig(std::move(r)),
        camera(make_camera(rig->scene, rig->cfg)),
        loop(rig->scene, rig->cfg, *rig->session.renderer, rig->font, camera, {.degrade = false}) {}
  Result<FrameOutcome> step(double lat, double lon) { return loop.step(at(store, lat, lon)); }
};

// Starts over 22.10 N 159.60 W; null when headless EGL or the DEM failed to open.
std::unique_ptr<Flight> fly_over_kauai(TerrainMesh mesh = TerrainMesh::kGrid) {
  auto rig = open_rig(test::shared_file("dem/N22W160.hgt"), 22.10, -159.60, mesh);
  if (!rig) return nullptr;
  return std::make_unique<Flight>(std::move(rig));
}

}  // namespace

TEST(FrameLoop, PositionOffTheDemIsAnnunciatedAndTheMeshReturnsWithTheAircraft) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto flight = fly_over_kauai();
  ASSERT_NE(flight, nullptr) << "headless EGL or the Kauai DEM failed to open";
  FrameLoop& loop = flight->loop;

  auto over_kauai = flight->step(22.10, -159.60);
  ASSERT_TRUE(over_kauai.ok());
  EXPECT_TRUE(over_kauai->terrain_drawn);
  EXPECT_FALSE(over_kauai->inputs.pfd.terrain_unavailable);

  // 1000 km east of the tile: no DEM anywhere near. The step succeeds and says so.
  auto far_away = flight->step(22.10, -149.90);
  ASSERT_TRUE(far_away.ok()) << far_away.error().message;
  EXPECT_TRUE(far_away->terrain_drawn);  // position and attitude are good: the view stays up
  EXPECT_TRUE(far_away->inputs.pfd.terrain_unavailable);
  EXPECT_GE(loop.frames_outside_terrain(), 1u);
  const std::size_t remeshes_away = loop.remeshes();
  auto still_away = flight->step(22.10, -149.90);
  ASSERT_TRUE(still_away.ok());
  EXPECT_TRUE(still_away->inputs.pfd.terrain_unavailable);

  // Back over the DEM (not where the last mesh was): re-meshed, annunciation gone.
  auto back = flight->step(22.05, -159.40);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_FALSE(back->inputs.pfd.terrain_unavailable);
  EXPECT_EQ(loop.remeshes(), remeshes_away + 1);
}

// The soak's finding (docs/soak.md): off the DEM, back inside the old mesh's
// window (no re-mesh needed), then off to the same place again. The second
// excursion must be annunciated like the first, not only counted.
TEST(FrameLoop, SecondExcursionOffTheDemToTheSamePlaceIsAnnunciatedAgain) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto flight = fly_over_kauai();
  ASSERT_NE(flight, nullptr) << "headless EGL or the Kauai DEM failed to open";
  // One frame at lat/lon: whether it showed TERRAIN UNAVAILABLE (a failed step fails the test).
  const auto unavailable_at = [&](double lat, double lon) {
    auto frame = flight->step(lat, lon);
    EXPECT_TRUE(frame.ok()) << (frame.ok() ? std::string() : frame.error().message);
    return frame.ok() && frame->inputs.pfd.terrain_unavailable;
  };

  EXPECT_FALSE(unavailable_at(22.10, -159.60));
  const std::size_t remeshes_before = flight->loop.remeshes();
  EXPECT_TRUE(unavailable_at(22.10, -149.90));  // 1000 km east: the re-mesh finds no DEM
  const std::size_t outside_first = flight->loop.frames_outside_terrain();
  EXPECT_GE(outside_first, 1u);

  // Back where the mesh still is: no re-mesh, the annunciation gone.
  EXPECT_FALSE(unavailable_at(22.10, -159.60));
  EXPECT_EQ(flight->loop.remeshes(), remeshes_before);

  // Off to the same place again: annunciated again (not only counted), and it stays up.
  EXPECT_TRUE(unavailable_at(22.10, -149.90)) << "the second excursion was counted but not annunciated";
  EXPECT_GT(flight->loop.frames_outside_terrain(), outside_first);
  EXPECT_TRUE(unavailable_at(22.10, -149.90));
  EXPECT_EQ(flight->loop.remeshes(), remeshes_before);
}

// The default: a DEM is drawn through its pyramid (built into the terrain
// cache) and the DEM stays the ground under it. Off the DEM and under the
// terrain are annunciated as on the grid path.
TEST(FrameLoop, DemDrawnByDefaultAsItsCachedPyramidAnnunciatesOffTheDemAndBelowTheTerrain) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  EXPECT_EQ(Config{}.terrain.mesh, TerrainMesh::kLod);
  auto flight = fly_over_kauai(TerrainMesh::kLod);
  ASSERT_NE(flight, nullptr) << "headless EGL, the Kauai DEM or its cached pyramid failed to open";
  ASSERT_TRUE(flight->rig->scene.uses_pyramid());
  EXPECT_TRUE(std::filesystem::exists(flight->rig->scene.pyramid)) << flight->rig->scene.pyramid;
  EXPECT_GT(flight->rig->scene.dem.width, 1000) << "the DEM is the ground under the pyramid";

  auto over = flight->step(22.10, -159.60);
  ASSERT_TRUE(over.ok()) << over.error().message;
  EXPECT_TRUE(over->terrain_drawn);
  EXPECT_FALSE(over->inputs.pfd.terrain_unavailable);
  auto away = flight->step(22.10, -149.90);  // 1000 km east
  ASSERT_TRUE(away.ok()) << away.error().message;
  EXPECT_TRUE(away->inputs.pfd.terrain_unavailable);
  EXPECT_EQ(flight->loop.frames_outside_terrain(), 1u);
  auto back = flight->step(22.05, -159.40);
  ASSERT_TRUE(back.ok());
  EXPECT_FALSE(back->inputs.pfd.terrain_unavailable);
  EXPECT_EQ(flight->loop.remeshes(), 0u) << "the LOD follows the eye without re-meshing";

  // Inside the western ridge: the DEM under the pyramid says so.
  auto ground = flight->rig->scene.dem.sample(22.07, -159.50);
  ASSERT_TRUE(ground.ok());
  const TimePoint now = Clock::now();
  flight->store.publish_position({22.07, -159.50, (*ground - 200.0) * units::kMetresToFeet}, now, now);
  auto inside = flight->loop.step(flight->store.snapshot(now));
  ASSERT_TRUE(inside.ok());
  EXPECT_FALSE(inside->terrain_drawn);
  EXPECT_TRUE(inside->inputs.pfd.below_terrain);
  EXPECT_EQ(flight->loop.frames_below_terrain(), 1u);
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

// The unusual-attitude declutter runs where the PFD state is built: the pilot's
// level, minimal with DCLTR AUTO beyond the G1000's thresholds (held through the
// hysteresis), the pilot's level again on recovery.
TEST(FrameLoop, UnusualAttitudeDecluttersToMinimalAndRecoversToTheSelectedLevel) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto flight = fly_over_kauai();
  ASSERT_NE(flight, nullptr) << "headless EGL or the Kauai DEM failed to open";
  flight->loop.display_state().declutter = symbology::Declutter::kReduced;
  auto step_at = [&](double pitch_deg, double roll_deg) {
    const TimePoint now = Clock::now();
    flight->store.publish_position({22.10, -159.60, 6000.0}, now, now);
    flight->store.publish_attitude({90.0, pitch_deg, roll_deg}, now, now);
    return flight->loop.step(flight->store.snapshot(now));
  };
  struct Sample {
    double pitch, roll;
    bool automatic;
  };
  for (const Sample& s : {Sample{-5.0, 0.0, false}, Sample{35.0, 0.0, true}, Sample{28.0, 0.0, true}, Sample{20.0, 0.0, false},
                          Sample{0.0, 70.0, true}, Sample{0.0, 62.0, true}, Sample{0.0, 30.0, false}}) {
    auto frame = step_at(s.pitch, s.roll);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    EXPECT_EQ(frame->inputs.pfd.declutter_auto, s.automatic) << s.pitch << " " << s.roll;
    EXPECT_EQ(frame->inputs.pfd.declutter, s.automatic ? symbology::Declutter::kMinimal : symbology::Declutter::kReduced)
        << s.pitch << " " << s.roll;
  }
  EXPECT_EQ(flight->loop.display_state().declutter, symbology::Declutter::kReduced);  // the selection is untouched
}
