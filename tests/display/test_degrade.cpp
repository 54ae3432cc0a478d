// The degrade policy sheds in its documented order when frames run long,
// restores with headroom, skips steps that would change nothing, caps tau,
// and records every change.
#include <gtest/gtest.h>

#include "svs/display/degrade.h"

using namespace svs::display;

namespace {

constexpr double kPeriod = 1.0 / 30.0;  // 33.3 ms

// The cue-shedding steps alone (the scene-scale controller, which comes first, off).
DegradeSettings cues_only() {
  DegradeSettings ds;
  ds.dynamic_scale = false;
  return ds;
}

RenderSettings everything_on() {
  RenderSettings s;
  s.dof.enabled = true;
  s.volumetric.enabled = true;
  s.edges.suggestive_contours = true;
  s.fog.enabled = true;
  s.weather.wind_glyphs = true;
  return s;
}

// Feeds n frames of ms each; returns how many changed the level.
int feed(DegradePolicy& p, std::uint64_t& frame, int n, double ms) {
  int changes = 0;
  for (int i = 0; i < n; ++i, ++frame) changes += p.record(frame, static_cast<double>(frame) * kPeriod, ms);
  return changes;
}

}  // namespace

TEST(Degrade, ShedsInTheDocumentedOrderThenTauUpToItsCap) {
  DegradeSettings ds = cues_only();  // shed after 3 frames over 30 ms; tau 1 -> 1.5 -> 2 (cap)
  DegradePolicy p(ds, kPeriod, everything_on(), 1.0);
  ASSERT_EQ(p.max_level(), 6);  // dof, volumetric, contours, glyphs, tau 1.5, tau 2 (fog is not in the default order)
  std::uint64_t frame = 0;
  EXPECT_EQ(feed(p, frame, 2, 40.0), 0);  // two long frames: not yet
  EXPECT_EQ(feed(p, frame, 1, 40.0), 1);
  EXPECT_FALSE(p.settings().dof.enabled);
  EXPECT_TRUE(p.settings().volumetric.enabled);
  EXPECT_EQ(feed(p, frame, 3 * 10, 40.0), 5);  // then every third frame one more, until nothing is left
  EXPECT_EQ(p.level(), 6);
  EXPECT_FALSE(p.settings().volumetric.enabled);
  EXPECT_FALSE(p.settings().edges.suggestive_contours);
  EXPECT_TRUE(p.settings().fog.enabled);
  EXPECT_FALSE(p.settings().weather.wind_glyphs);
  EXPECT_DOUBLE_EQ(p.tau_px(), 2.0);
  // What the profiles need is never shed.
  EXPECT_TRUE(p.settings().shading.ambient_occlusion);
  EXPECT_TRUE(p.settings().edges.silhouettes);
  EXPECT_TRUE(p.settings().grid.enabled);
  EXPECT_TRUE(p.settings().aerial.enabled);
  std::vector<std::string> actions;
  for (const auto& e : p.events()) actions.push_back(e.action);
  EXPECT_EQ(actions, (std::vector<std::string>{"shed dof", "shed volumetric", "shed contours", "shed glyphs",
                                               "shed tau 1.50 px", "shed tau 2.00 px"}));
  EXPECT_EQ(p.events().front().frame, 2u);
  EXPECT_DOUBLE_EQ(p.events().front().frame_ms, 40.0);
}

TEST(Degrade, RestoresOneStepPerRunOfFastFramesInReverse) {
  DegradeSettings ds = cues_only();
  ds.restore_after = 10;
  DegradePolicy p(ds, kPeriod, everything_on(), 1.0);
  std::uint64_t frame = 0;
  feed(p, frame, 6, 40.0);  // two steps: dof, volumetric
  ASSERT_EQ(p.level(), 2);
  EXPECT_EQ(feed(p, frame, 9, 10.0), 0);
  EXPECT_EQ(feed(p, frame, 1, 10.0), 1);
  EXPECT_EQ(p.events().back().action, "restore volumetric");
  EXPECT_TRUE(p.settings().volumetric.enabled);
  EXPECT_FALSE(p.settings().dof.enabled);
  // A frame in between (neither long nor fast) restarts the count.
  feed(p, frame, 9, 10.0);
  feed(p, frame, 1, 25.0);
  EXPECT_EQ(feed(p, frame, 9, 10.0), 0);
  EXPECT_EQ(feed(p, frame, 1, 10.0), 1);
  EXPECT_EQ(p.level(), 0);
  EXPECT_TRUE(p.settings().dof.enabled);
  EXPECT_EQ(feed(p, frame, 50, 10.0), 0);  // nothing left to restore
}

TEST(Degrade, SkipsStepsThatShedNothingAndTauAlreadyAtItsCap) {
  RenderSettings plain;  // DOF, volumetric, contours, fog, glyphs are off by default
  DegradeSettings ds;
  ds.tau_cap_px = 1.0;
  DegradePolicy p(ds, kPeriod, plain, 1.0);
  EXPECT_EQ(p.max_level(), 0);
  std::uint64_t frame = 0;
  EXPECT_EQ(feed(p, frame, 30, 80.0), 0);  // over budget, nothing to shed: the caller's miss counter says so
  EXPECT_TRUE(p.events().empty());
}

TEST(Degrade, NoTauStepsWithoutALodTerrainAndFogOnlyWhenListed) {
  DegradeSettings ds;
  ds.order = {"fog", "tau"};
  DegradePolicy p(ds, kPeriod, everything_on(), 1.0, /*has_lod=*/false);
  EXPECT_EQ(p.max_level(), 1);
  std::uint64_t frame = 0;
  feed(p, frame, 30, 80.0);
  EXPECT_FALSE(p.settings().fog.enabled);
  EXPECT_DOUBLE_EQ(p.tau_px(), 1.0);
}

TEST(Degrade, DisabledPolicyNeverChangesAnything) {
  DegradeSettings ds;
  ds.enabled = false;
  DegradePolicy p(ds, kPeriod, everything_on(), 1.0);
  std::uint64_t frame = 0;
  EXPECT_EQ(feed(p, frame, 30, 80.0), 0);
  EXPECT_TRUE(p.settings().dof.enabled);
}

TEST(Degrade, NewBaseKeepsTheLevelAndReapplies) {
  DegradePolicy p(cues_only(), kPeriod, everything_on(), 1.0);
  std::uint64_t frame = 0;
  feed(p, frame, 3, 40.0);
  ASSERT_FALSE(p.settings().dof.enabled);
  RenderSettings changed = everything_on();
  changed.grid.enabled = false;  // e.g. a key toggled the grid
  p.set_base(changed, 1.0);
  EXPECT_EQ(p.level(), 1);
  EXPECT_FALSE(p.settings().dof.enabled);
  EXPECT_FALSE(p.settings().grid.enabled);
}

TEST(Degrade, SceneScaleComesDownBeforeAnyCueIsShedAndGoesBackUpWithHeadroom) {
  DegradeSettings ds;  // scale 1 -> floor 0.7 in steps of 0.05, aimed at 75 % of the period
  DegradePolicy p(ds, kPeriod, everything_on(), 1.0);
  ASSERT_DOUBLE_EQ(p.scene_scale(), 1.0);
  std::uint64_t frame = 0;
  // One long frame (40 ms of 33.3): the scale drops at once, towards 25 ms,
  // by sqrt(25 / 40) = 0.79 -> 0.75 in whole steps; no cue is shed.
  EXPECT_EQ(feed(p, frame, 1, 40.0), 0);
  EXPECT_NEAR(p.scene_scale(), 0.75, 1e-9);
  EXPECT_EQ(p.level(), 0);
  // Still long: down to the floor, never below, and only then are cues shed.
  EXPECT_EQ(feed(p, frame, 1, 40.0), 0);
  EXPECT_NEAR(p.scene_scale(), 0.7, 1e-9);
  EXPECT_EQ(feed(p, frame, 2, 40.0), 0);  // frames over the budget at the floor: towards the first shed
  EXPECT_EQ(feed(p, frame, 1, 40.0), 1);
  EXPECT_FALSE(p.settings().dof.enabled);
  EXPECT_NEAR(p.scene_scale(), 0.7, 1e-9);
  // Fast frames: the shed cue comes back first (restore_after frames), then
  // the scale, one step per scale_raise_after frames under 65 % of the period.
  EXPECT_EQ(feed(p, frame, static_cast<int>(ds.restore_after), 10.0), 1);
  EXPECT_TRUE(p.settings().dof.enabled);
  EXPECT_NEAR(p.scene_scale(), 0.7, 1e-9);
  feed(p, frame, static_cast<int>(ds.scale_raise_after), 10.0);
  EXPECT_NEAR(p.scene_scale(), 0.75, 1e-9);
  feed(p, frame, static_cast<int>(ds.scale_raise_after) * 10, 10.0);
  EXPECT_DOUBLE_EQ(p.scene_scale(), 1.0);  // and never above scale_max
  // A frame between the thresholds (25 ms: under shed_above, over scale_raise_below) changes nothing.
  const std::uint64_t changes = p.scale_changes();
  feed(p, frame, 100, 25.0);
  EXPECT_EQ(p.scale_changes(), changes);
}

TEST(Degrade, SceneScaleStaysAtScaleMaxWithoutThePolicy) {
  DegradeSettings ds;
  ds.scale_max = 0.8;
  ds.enabled = false;  // svs replay: frames must not depend on timing
  DegradePolicy p(ds, kPeriod, everything_on(), 1.0);
  std::uint64_t frame = 0;
  feed(p, frame, 30, 80.0);
  EXPECT_DOUBLE_EQ(p.scene_scale(), 0.8);
}

TEST(Degrade, ProfilesSayWhatTheyDraw) {
  auto full = render_profile("full", RenderSettings{});
  ASSERT_TRUE(full);
  EXPECT_DOUBLE_EQ(full->rate_hz, 30.0);
  const RenderSettings& f = full->settings;
  EXPECT_TRUE(f.shading.ambient_occlusion && f.edges.enabled && f.grid.enabled && f.aerial.enabled);
  EXPECT_TRUE(f.weather.enabled && f.weather.highlight && f.trajectory.halo);
  EXPECT_NE(f.trajectory.ghost, GhostStyle::kOff);
  EXPECT_FALSE(f.dof.enabled || f.volumetric.enabled || f.fog.enabled);
  auto lean = render_profile("lean", RenderSettings{});
  ASSERT_TRUE(lean);
  EXPECT_DOUBLE_EQ(lean->rate_hz, 60.0);
  const RenderSettings& l = lean->settings;
  EXPECT_TRUE(l.shading.enabled && l.edges.enabled && l.grid.enabled && l.fog.enabled && l.trajectory.enabled);
  EXPECT_FALSE(l.shading.ambient_occlusion || l.aerial.enabled || l.weather.enabled || l.trajectory.halo);
  auto bad = render_profile("fast", RenderSettings{});
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("full, lean"), std::string::npos);
}
