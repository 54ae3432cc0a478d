#include <gtest/gtest.h>

#include "svs/app/config.h"
#include "svs/app/datalink_options.h"
#include "svs/app/frame_inputs.h"
#include "svs/datalink/state_store.h"

using namespace svs;
using namespace svs::display;
using namespace svs::app;

TEST(Config, LoadsEveryKnownKeyOverDefaults) {
  Config cfg;
  const Status s = load_config_text(R"(
[terrain]
dem = "N22W160.hgt"
max_triangles = 5000
[camera]
lat_deg = 22.1
lon_deg = -159.6
alt_ft = 6000
heading_deg = 90.0
[run]
rate_hz = 60
window = true
)", "test.toml", cfg);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(cfg.terrain.dem, "N22W160.hgt");
  EXPECT_EQ(cfg.terrain.max_triangles, 5000);
  EXPECT_DOUBLE_EQ(cfg.camera.lon_deg, -159.6);
  EXPECT_DOUBLE_EQ(cfg.camera.altitude_ft_msl, 6000.0);  // integer accepted for a float
  EXPECT_DOUBLE_EQ(cfg.run.rate_hz, 60.0);
  EXPECT_TRUE(cfg.run.window);
  EXPECT_EQ(cfg.view.width_px, 1024);  // untouched default
}

TEST(Config, RejectsUnknownKeyNamingIt) {
  Config cfg;
  const Status s = load_config_text("[camera]\naltitude = 3\n", "bad.toml", cfg);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kConfig);
  EXPECT_NE(s.error().message.find("unknown key 'camera.altitude'"), std::string::npos) << s.error().message;
}

TEST(Config, RejectsUnknownSection) {
  Config cfg;
  const Status s = load_config_text("[cameras]\nlat_deg = 3\n", "bad.toml", cfg);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("cameras.lat_deg"), std::string::npos) << s.error().message;
}

TEST(Config, RejectsOutOfRangeValueWithExpectedForm) {
  Config cfg;
  const Status s = load_config_text("[camera]\nlat_deg = 123.0\n", "bad.toml", cfg);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("camera.lat_deg: expected a number in [-90.0, 90.0]"), std::string::npos)
      << s.error().message;
  EXPECT_DOUBLE_EQ(cfg.camera.lat_deg, Config{}.camera.lat_deg);  // nothing half-applied
}

TEST(Config, RejectsWrongType) {
  Config cfg;
  Status s = load_config_text("[run]\nframes = \"many\"\n", "bad.toml", cfg);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("run.frames: expected an integer"), std::string::npos) << s.error().message;
  s = load_config_text("[run]\nframes = 2.5\n", "bad.toml", cfg);
  ASSERT_FALSE(s.ok());
  s = load_config_text("[run]\nwindow = 1\n", "bad.toml", cfg);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("true or false"), std::string::npos);
}

TEST(Config, ReportsTomlSyntaxErrorWithLine) {
  Config cfg;
  const Status s = load_config_text("[camera]\nlat_deg = = 3\n", "broken.toml", cfg);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("broken.toml:2:"), std::string::npos) << s.error().message;
}

TEST(Config, CliFlagOverridesAndValidates) {
  Config cfg;
  ASSERT_TRUE(set_config_value(cfg, "alt-ft", "6000").ok());
  EXPECT_DOUBLE_EQ(cfg.camera.altitude_ft_msl, 6000.0);
  ASSERT_TRUE(set_config_value(cfg, "camera.roll_deg", "-12.5").ok());
  EXPECT_DOUBLE_EQ(cfg.camera.roll_deg, -12.5);
  const Status bad = set_config_value(cfg, "rate", "fast");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("--rate: expected a number in [1.0, 240.0], got 'fast'"), std::string::npos)
      << bad.error().message;
  EXPECT_FALSE(set_config_value(cfg, "no-such-flag", "1").ok());
}

TEST(Config, SavedTomlLoadsBackToTheSameConfig) {
  Config a;
  a.terrain.dem = "some \"quoted\" path.hgt";
  a.camera.heading_deg = 123.456789;
  a.run.window = true;
  a.view.width_px = 640;
  const std::string text = config_to_toml(a);
  Config b;
  const Status s = load_config_text(text, "saved.toml", b);
  ASSERT_TRUE(s.ok()) << s.error().message << "\n" << text;
  EXPECT_EQ(config_to_toml(b), text);
  EXPECT_EQ(b.terrain.dem, a.terrain.dem);
  EXPECT_DOUBLE_EQ(b.camera.heading_deg, a.camera.heading_deg);
  EXPECT_TRUE(b.run.window);
  EXPECT_EQ(b.view.width_px, 640);
}

TEST(Config, MissingFileIsAnIoError) {
  Config cfg;
  const Status s = load_config_file("/nonexistent/svs.toml", cfg);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kIo);
}

TEST(Config, DegradeTableLoadsAndChecksItsSteps) {
  Config cfg;
  Status s = load_config_text(R"(
[degrade]
enabled = false
order = ["volumetric", "dof", "tau"]
shed_above = 0.95
shed_after = 2
restore_below = 0.5
restore_after = 60
tau_step = 2.0
tau_cap_px = 3.0
)", "degrade.toml", cfg);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_FALSE(cfg.degrade.enabled);
  EXPECT_EQ(cfg.degrade.order, (std::vector<std::string>{"volumetric", "dof", "tau"}));
  EXPECT_EQ(cfg.degrade.shed_after, 2);
  EXPECT_DOUBLE_EQ(cfg.degrade.tau_cap_px, 3.0);
  // A step twice, an unknown step, and thresholds that would shed and restore in turn.
  s = load_config_text("[degrade]\norder = [\"dof\", \"dof\"]\n", "bad.toml", cfg);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("degrade.order"), std::string::npos) << s.error().message;
  s = load_config_text("[degrade]\norder = [\"blur\"]\n", "bad.toml", cfg);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("got 'blur'"), std::string::npos) << s.error().message;
  s = load_config_text("[degrade]\nshed_above = 0.5\nrestore_below = 0.7\n", "bad.toml", cfg);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("must be below degrade.shed_above"), std::string::npos) << s.error().message;
  EXPECT_EQ(cfg.degrade.order, (std::vector<std::string>{"volumetric", "dof", "tau"}));  // nothing half-applied
}

TEST(Config, DatalinkFreshnessPerSourceAndPerValue) {
  Config cfg;
  const Status s = load_config_text(R"(
[datalink]
udp = ["fgfs:5500"]
[datalink.freshness]
periods = 3
allowance_s = 0.25
[datalink.freshness.sources]
fgfs-native = 0.5
gdl90 = 4.0
[datalink.freshness.values]
radio_height = 0.75
)", "fresh.toml", cfg);
  ASSERT_TRUE(s.ok()) << s.error().message;
  const auto& f = cfg.datalink.freshness;
  EXPECT_DOUBLE_EQ(f.periods, 3.0);
  EXPECT_DOUBLE_EQ(f.allowance_s, 0.25);
  EXPECT_EQ(f.protocol_limit_s[static_cast<std::size_t>(svs::datalink::Protocol::kFlightGearNative)], 0.5);
  EXPECT_EQ(f.protocol_limit_s[static_cast<std::size_t>(svs::datalink::Protocol::kGdl90)], 4.0);
  EXPECT_FALSE(f.protocol_limit_s[static_cast<std::size_t>(svs::datalink::Protocol::kXPlane)].has_value());
  EXPECT_EQ(f.limit_s[svs::datalink::index_of(svs::datalink::ValueId::kRadioHeight)], 0.75);
  EXPECT_FALSE(f.limit_s[svs::datalink::index_of(svs::datalink::ValueId::kPitch)].has_value());
  EXPECT_EQ(cfg.datalink.udp.size(), 1u);

  // Saved and loaded back: the same limits; 0 leaves a limit derived.
  Config again;
  ASSERT_TRUE(load_config_text(config_to_toml(cfg), "saved.toml", again).ok());
  EXPECT_EQ(again.datalink.freshness.protocol_limit_s, f.protocol_limit_s);
  EXPECT_EQ(again.datalink.freshness.limit_s, f.limit_s);
  EXPECT_TRUE(set_config_value(again, "datalink.freshness.values.radio_height", "0").ok());
  EXPECT_FALSE(again.datalink.freshness.limit_s[svs::datalink::index_of(svs::datalink::ValueId::kRadioHeight)]);
}

TEST(Config, DatalinkFreshnessRejectsBadKeysAndValues) {
  Config cfg;
  Status s = load_config_text("[datalink.freshness.sources]\nxplane11 = 1.0\n", "bad.toml", cfg);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("unknown key 'datalink.freshness.sources.xplane11'"), std::string::npos)
      << s.error().message;
  s = load_config_text("[datalink.freshness.values]\npitch = -1\n", "bad.toml", cfg);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("datalink.freshness.values.pitch: expected seconds"), std::string::npos)
      << s.error().message;
  s = load_config_text("[datalink.freshness]\nperiods = 0.5\n", "bad.toml", cfg);
  EXPECT_FALSE(s.ok());
  s = load_config_text("[datalink.fresh]\nperiods = 2\n", "bad.toml", cfg);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("unknown key 'datalink.fresh'"), std::string::npos) << s.error().message;
}

TEST(Config, XPlaneAddressIsWhereXPlaneRrefEndpointsSubscribe) {
  Config cfg;
  ASSERT_TRUE(load_config_text("[datalink]\nudp = [\"xplane-rref:49010\", \"xplane:49003\"]\nxplane_address = \"[::1]:49001\"\n",
                               "x.toml", cfg).ok());
  auto peer = parse_peer(cfg.datalink.xplane_address);
  ASSERT_TRUE(peer.ok());
  EXPECT_EQ(peer->host, "::1");
  EXPECT_EQ(peer->port, 49001);
  auto eps = parse_udp_list(cfg.datalink.udp, cfg.datalink.bind, false, *peer);
  ASSERT_TRUE(eps.ok());
  ASSERT_EQ(eps->size(), 2u);
  EXPECT_EQ((*eps)[0].protocol, svs::datalink::Protocol::kXPlaneRref);
  ASSERT_TRUE((*eps)[0].subscribe_to.has_value());
  EXPECT_EQ((*eps)[0].subscribe_to->port, 49001);
  EXPECT_FALSE((*eps)[1].subscribe_to.has_value());  // DATA is sent, not asked for
  EXPECT_EQ(Config{}.datalink.xplane_address, "127.0.0.1:49000");

  for (const char* bad : {"127.0.0.1", "xplane.local:49000", "127.0.0.1:0", "127.0.0.1:70000", ":49000"}) {
    const Status s = set_config_value(cfg, "datalink.xplane_address", bad);
    ASSERT_FALSE(s.ok()) << bad;
    EXPECT_NE(s.error().message.find("xplane-address: expected HOST:PORT"), std::string::npos) << s.error().message;
  }
  EXPECT_EQ(cfg.datalink.xplane_address, "[::1]:49001");  // nothing half-applied
}

// [symbology] minimums, baro units and transition altitude reach the PFD
// state the frame draws; a radio height never received is no radio altimeter,
// one received and then failed is a fitted one's failure (RA FAIL).
TEST(Config, SymbologyKeysReachThePfdState) {
  Config cfg;
  ASSERT_TRUE(load_config_text("[symbology]\nminimums_ft = 200\nbaro_units = \"inhg\"\ntransition_altitude_ft = 5000\n",
                               "test.toml", cfg)
                  .ok());
  DisplayState display;
  display.minimums_ft = cfg.symbology.minimums_ft;
  display.baro_units = cfg.symbology.baro_units;
  display.transition_altitude_ft = cfg.symbology.transition_altitude_ft;
  datalink::StateStore store;
  const TimePoint now = Clock::now();
  FrameInputs in = frame_inputs(store.snapshot(now), display);
  ASSERT_TRUE(in.pfd.minimums_ft);
  EXPECT_DOUBLE_EQ(*in.pfd.minimums_ft, 200.0);
  EXPECT_EQ(in.pfd.baro_units, symbology::BaroUnits::kInHg);
  EXPECT_DOUBLE_EQ(in.pfd.transition_altitude_ft, 5000.0);
  EXPECT_FALSE(in.pfd.radar_altimeter_fitted);  // never received
  const datalink::Sample failed(datalink::ValueId::kRadioHeight, 0.0, datalink::Quality::kFailed, now);
  store.publish(0, {&failed, 1}, now);
  in = frame_inputs(store.snapshot(now), display);
  EXPECT_TRUE(in.pfd.radar_altimeter_fitted);
  EXPECT_FALSE(in.pfd.radar_alt_ft.good());
  EXPECT_FALSE(load_config_text("[symbology]\nbaro_units = \"mmhg\"\n", "test.toml", cfg).ok());
}

namespace svs::app {
namespace {

TEST(Config, AirspeedBandsAndVSpeedsReachThePfdState) {
  Config cfg;
  ASSERT_TRUE(load_config_text("[symbology]\nvs0_kt = 40\nvs1_kt = 48\nvfe_kt = 85\nvno_kt = 129\nvne_kt = 163\n"
                               "v_speeds = \"R 55, Y 74, G 68\"\n",
                               "c172.toml", cfg)
                  .ok());
  EXPECT_DOUBLE_EQ(cfg.symbology.speeds.vno_kt, 129.0);
  ASSERT_EQ(cfg.symbology.speeds.bugs.size(), 3u);
  EXPECT_EQ(cfg.symbology.speeds.bugs[1], (symbology::SpeedBug{"Y", 74.0}));
  EXPECT_TRUE(cfg.symbology.heading_tape);  // on by default
  Config no_tape;
  ASSERT_TRUE(load_config_text("[symbology]\nheading_tape = false\n", "hsi-only.toml", no_tape).ok());
  DisplayState hsi_only;
  hsi_only.heading_tape = no_tape.symbology.heading_tape;
  datalink::StateStore empty;
  EXPECT_FALSE(frame_inputs(empty.snapshot(Clock::now()), hsi_only).pfd.heading_tape);
  DisplayState display;
  display.speeds = cfg.symbology.speeds;
  datalink::StateStore store;
  EXPECT_EQ(frame_inputs(store.snapshot(Clock::now()), display).pfd.speeds, cfg.symbology.speeds);
  // `svs config` writes them back as it read them.
  EXPECT_NE(config_to_toml(cfg).find("v_speeds = \"R 55, Y 74, G 68\""), std::string::npos);

  Config bad;
  auto r = load_config_text("[symbology]\nv_speeds = \"R fast\"\n", "bad.toml", bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("v_speeds"), std::string::npos) << r.error().message;
  r = load_config_text("[symbology]\nvs1_kt = 48\nvno_kt = 40\n", "bad.toml", bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("symbology.vno_kt (40) is below vs1_kt (48)"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace svs::app
