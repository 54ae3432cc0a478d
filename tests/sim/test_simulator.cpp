// The simulator: scenarios, the approach it flies, the datalink traffic it
// sends (decoded by the real decoders into a real StateStore), failures,
// recorded tracks, determinism.
#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "svs/datalink/ingest.h"
#include "svs/datalink/state_store.h"
#include "svs/datalink/transport.h"
#include "svs/sim/scenario.h"
#include "svs/sim/simulator.h"
#include "svs/sim/track.h"
#include "test_data.h"

namespace svs::sim {
namespace {

using datalink::Protocol;
using datalink::Quality;
using datalink::ValueId;

Scenario default_scenario() {
  auto sc = load_scenario("default");
  EXPECT_TRUE(sc) << sc.error().message;
  return *sc;
}

// Feeds messages through one Ingest per protocol into a store, at virtual times.
struct Receiver {
  explicit Receiver(const Scenario& sc) : scenario(sc) {}
  const Scenario& scenario;
  datalink::StateStore store;
  std::map<Protocol, std::unique_ptr<datalink::Ingest>> ingest;
  TimePoint epoch{};
  void feed(const std::vector<Outgoing>& msgs) {
    for (const Outgoing& m : msgs) {
      auto& in = ingest[m.protocol];
      if (!in) {
        const auto id = store.add_source({std::string(datalink::to_string(m.protocol)), datalink::default_priority(m.protocol),
                                          expected_period_s(scenario, m.protocol)});
        in = std::make_unique<datalink::Ingest>(store, m.protocol, id);
      }
      const TimePoint rx = epoch + std::chrono::duration_cast<Clock::duration>(Duration(m.t_s));
      if (m.is_can()) in->can_frame(m.frame, rx);
      else in->datagram(m.bytes, rx);
    }
  }
  std::uint64_t decode_errors() {
    std::uint64_t n = 0;
    for (const auto& s : store.snapshot(epoch).sources) n += s.counters.decode_errors;
    return n;
  }
  datalink::StateSnapshot at(double t_s) {
    return store.snapshot(epoch + std::chrono::duration_cast<Clock::duration>(Duration(t_s)));
  }
};

TEST(Scenario, TheBuiltInDefaultParses) {
  const Scenario sc = default_scenario();
  EXPECT_EQ(sc.name, "default");
  EXPECT_TRUE(sc.terrain.procedural());
  EXPECT_EQ(sc.weather_cells.size(), 1u);
  EXPECT_EQ(sc.speeds.size(), 3u);
  EXPECT_FALSE(sc.datalink.streams.empty());
  EXPECT_GT(sc.runway.elevation_ft, 100.0);  // on the valley floor, not the lake
}

TEST(Scenario, ErrorsNameTheFileLineAndKey) {
  const std::string base = "[terrain]\ndem = \"procedural\"\n[runway]\nlat_deg = 1\nlon_deg = 2\nelevation_ft = 3\nheading_true_deg = 90\n";
  EXPECT_TRUE(parse_scenario(base, {}, "ok.toml"));
  auto typo = parse_scenario(base + "[approach]\nglidslope_deg = 3\n", {}, "typo.toml");
  ASSERT_FALSE(typo);
  EXPECT_EQ(typo.error().message, "typo.toml:9: unknown key approach.glidslope_deg");
  auto range = parse_scenario(base + "[approach]\nglideslope_deg = 12\n", {}, "range.toml");
  ASSERT_FALSE(range);
  EXPECT_EQ(range.error().message, "range.toml:9: approach.glideslope_deg must be within 1..8");
  auto type = parse_scenario(base + "[wind]\nspeed_kt = \"fast\"\n", {}, "type.toml");
  ASSERT_FALSE(type);
  EXPECT_EQ(type.error().message, "type.toml:9: wind.speed_kt must be a number");
  EXPECT_FALSE(parse_scenario("[runway]\nlat_deg = 1\n", {}, "noterrain.toml"));
  EXPECT_FALSE(parse_scenario("this is = = not toml", {}, "bad.toml"));
  auto failure = parse_scenario(base + "[[failures]]\nkind = \"engine\"\n", {}, "f.toml");
  ASSERT_FALSE(failure);
  EXPECT_NE(failure.error().message.find("failures.kind must be"), std::string::npos);
  auto group = parse_scenario(base + "[datalink]\n[[datalink.streams]]\nprotocol = \"xplane\"\ngroup = \"heartbeat\"\n", {}, "g.toml");
  ASSERT_FALSE(group);
  EXPECT_NE(group.error().message.find("not something xplane carries"), std::string::npos);
  EXPECT_FALSE(load_scenario("/nonexistent.toml"));
}

TEST(Scenario, RunwayFromTheOurAirportsCsv) {
  SVS_REQUIRE_SHARED_FILE("airports/ourairports_runways_selected.csv");
  const std::string text = "[terrain]\ndem = \"procedural\"\n[runway]\ncsv = \"" +
                           test::shared_file("airports/ourairports_runways_selected.csv") +
                           "\"\nairport = \"LSZH\"\nident = \"14\"\n";
  auto sc = parse_scenario(text, {}, "lszh.toml");
  ASSERT_TRUE(sc) << sc.error().message;
  EXPECT_NEAR(sc->runway.lat_deg, 47.4831, 0.001);
  EXPECT_NEAR(sc->runway.elevation_ft, 1402.0, 5.0);
  EXPECT_GT(sc->runway.length_m, 2000.0);
  const std::string bad = "[terrain]\ndem = \"procedural\"\n[runway]\ncsv = \"" +
                          test::shared_file("airports/ourairports_runways_selected.csv") + "\"\nairport = \"LSZH\"\nident = \"99\"\n";
  auto not_found = parse_scenario(bad, {}, "nf.toml");
  ASSERT_FALSE(not_found);
  EXPECT_NE(not_found.error().message.find("LSZH 99 is not in"), std::string::npos);
}

TEST(Simulator, FliesTheIntermediateSegmentTurnAndGlideslope) {
  const Scenario sc = default_scenario();
  auto sim = Simulator::create(sc);
  ASSERT_TRUE(sim) << sim.error().message;
  Simulator& s = **sim;
  // 2 NM intermediate + turn + 4 NM final at ~130-150 kt: two to four minutes.
  EXPECT_GT(s.duration_s(), 120.0);
  EXPECT_LT(s.duration_s(), 240.0);
  double max_bank = 0.0, max_final_xtk = 0.0, max_final_dh = 0.0;
  const ApproachPath& path = s.path();
  std::size_t hint = 0;
  for (double t = 0.5; t < s.duration_s(); t += 0.5) {
    s.advance_to(t);
    const AircraftState& a = s.state();
    max_bank = std::max(max_bank, std::abs(a.roll_deg));
    const PathGuidance g = path.guide(a.enu, 500.0, hint);
    hint = g.segment;
    // Consistent attitude: pitch = air-mass path angle + AoA (wings level); gusts blur it a little.
    if (std::abs(a.roll_deg) < 3.0) {
      EXPECT_NEAR(a.pitch_deg, a.aoa_deg + a.fpa_deg, 2.0) << "t " << t;
    }
    if (g.remaining_m < path.final_fix_remaining_m() - 1500.0 && g.remaining_m > 300.0) {
      max_final_xtk = std::max(max_final_xtk, std::abs(g.cross_track_m));
      max_final_dh = std::max(max_final_dh, std::abs(a.enu.z - g.desired_height_m));
      EXPECT_NEAR(a.fpa_deg, -sc.approach.glideslope_deg, 1.5) << "t " << t;
    }
  }
  EXPECT_GT(max_bank, 12.0);            // it turned onto final
  EXPECT_LT(max_bank, sc.approach.turn_bank_deg + 5.5);
  EXPECT_LT(max_final_xtk, 30.0);       // on the localizer within 30 m
  EXPECT_LT(max_final_dh, 15.0);        // on the glideslope within 15 m
  EXPECT_LT(s.state().remaining_m, 10.0);
}

TEST(Simulator, EverythingItSendsDecodesCleanly) {
  const Scenario sc = default_scenario();
  auto sim = Simulator::create(sc);
  ASSERT_TRUE(sim);
  Receiver rx(sc);
  rx.feed((*sim)->advance_to(20.0));
  EXPECT_EQ(rx.decode_errors(), 0u);
  const auto snap = rx.at(20.0);
  const AircraftState& truth = (*sim)->state();
  EXPECT_EQ(snap.attitude.quality, Quality::kValid);
  EXPECT_EQ(snap.position.quality, Quality::kValid);
  EXPECT_NEAR(snap.position.value.lat_deg, truth.position.lat_deg, 1e-3);
  EXPECT_NEAR(snap[ValueId::kPitch].value, truth.pitch_deg, 0.5);
  EXPECT_NEAR(snap[ValueId::kIndicatedAirspeed].value, truth.ias_kt, 2.0);
  ASSERT_TRUE(snap.weather_grid);
  ASSERT_TRUE(snap.hazards);
  EXPECT_EQ(snap.hazards->cells.size(), 1u);
  const auto& c = (*sim)->counters();
  EXPECT_EQ(c.messages[static_cast<std::size_t>(Protocol::kXPlane)], 401u);  // 20 Hz from 0 to 20 s inclusive
  EXPECT_EQ(c.messages[static_cast<std::size_t>(Protocol::kGdl90)], 20u + 20u + 100u);  // heartbeat, ownship, AHRS
}

// X-Plane DATA and the FlightGear generic line always have an AGL field: with
// no terrain under the simulated aircraft it carries X-Plane's "unused" marker
// (-999) or the generic protocol's "not known" (-9999), so the display has no
// radio height, not a valid 0 ft; with terrain it carries the true height.
TEST(Simulator, XPlaneAglWithoutTerrainIsNoRadioHeight) {
  const Scenario sc = default_scenario();
  auto bare = Simulator::create(sc);
  ASSERT_TRUE(bare);
  Receiver rx(sc);
  rx.feed((*bare)->advance_to(5.0));
  EXPECT_EQ(rx.decode_errors(), 0u);
  EXPECT_EQ(rx.at(5.0)[ValueId::kRadioHeight].quality, Quality::kNeverReceived);
  Scenario fg = sc;
  fg.datalink.streams = {{Protocol::kFlightGear, StreamGroup::kAll, 30.0}};
  auto fg_sim = Simulator::create(fg);
  ASSERT_TRUE(fg_sim);
  Receiver fg_rx(fg);
  fg_rx.feed((*fg_sim)->advance_to(5.0));
  EXPECT_EQ(fg_rx.decode_errors(), 0u);
  EXPECT_EQ(fg_rx.at(5.0)[ValueId::kAltitudeMsl].quality, Quality::kValid);
  EXPECT_EQ(fg_rx.at(5.0)[ValueId::kRadioHeight].quality, Quality::kNeverReceived);

  // Ground 300 m under where the aircraft is at 5 s (the flight does not depend
  // on the terrain): a radio height well inside the altimeter's range.
  const double ground_m = (*bare)->state().position.altitude_ft_msl * 0.3048 - 300.0;
  auto over_ground = Simulator::create(sc, [ground_m](double, double) -> std::optional<double> { return ground_m; });
  ASSERT_TRUE(over_ground);
  Receiver rx2(sc);
  rx2.feed((*over_ground)->advance_to(5.0));
  const auto snap = rx2.at(5.0);
  const AircraftState& truth = (*over_ground)->state();
  ASSERT_TRUE(truth.radio_height_ft);
  EXPECT_NEAR(*truth.radio_height_ft, 300.0 / 0.3048, 1.0);
  EXPECT_EQ(snap[ValueId::kRadioHeight].quality, Quality::kValid);
  EXPECT_NEAR(snap[ValueId::kRadioHeight].value, *truth.radio_height_ft, 20.0);  // within a 20 Hz step of the descent
}

TEST(Simulator, SendsBothFlightGearFormatsThatDecodeToTheTruth) {
  Scenario sc = default_scenario();
  sc.datalink.streams = {{Protocol::kFlightGear, StreamGroup::kAll, 30.0}, {Protocol::kFlightGearNative, StreamGroup::kAll, 30.0}};
  auto sim = Simulator::create(sc);
  ASSERT_TRUE(sim);
  const auto out = (*sim)->advance_to(10.0);
  const AircraftState& truth = (*sim)->state();
  for (Protocol p : {Protocol::kFlightGear, Protocol::kFlightGearNative}) {
    Receiver rx(sc);
    std::vector<Outgoing> mine;
    for (const Outgoing& m : out) if (m.protocol == p) mine.push_back(m);
    ASSERT_FALSE(mine.empty()) << datalink::to_string(p);
    rx.feed(mine);
    // The state when the last message was made (the simulator is deterministic;
    // advance_to lands within one of its steps of that time, so the tolerances
    // allow one 30 Hz period of motion: the codecs' own precision is checked in
    // tests/datalink).
    auto again = Simulator::create(sc);
    ASSERT_TRUE(again);
    (void)(*again)->advance_to(mine.back().t_s);
    const AircraftState& at = (*again)->state();
    EXPECT_EQ(rx.decode_errors(), 0u) << datalink::to_string(p);
    const auto snap = rx.at(mine.back().t_s);
    EXPECT_NEAR(snap[ValueId::kLatitude].value, at.position.lat_deg, 3e-5) << datalink::to_string(p);
    EXPECT_NEAR(snap[ValueId::kLongitude].value, at.position.lon_deg, 3e-5) << datalink::to_string(p);
    EXPECT_NEAR(snap[ValueId::kAltitudeMsl].value, at.position.altitude_ft_msl, 0.5) << datalink::to_string(p);
    EXPECT_NEAR(snap[ValueId::kPitch].value, at.pitch_deg, 0.05) << datalink::to_string(p);
    EXPECT_NEAR(snap[ValueId::kIndicatedAirspeed].value, at.ias_kt, 0.5) << datalink::to_string(p);
    EXPECT_NEAR(snap[ValueId::kGroundSpeed].value, at.ground_speed_kt, 0.5) << datalink::to_string(p);
    EXPECT_NEAR(snap[ValueId::kVerticalSpeed].value, at.vs_fpm, 10.0) << datalink::to_string(p);
  }
  Receiver rx(sc);
  rx.feed(out);
  const auto snap = rx.at(10.0);
  EXPECT_NEAR(snap[ValueId::kBaroSetting].value, truth.baro_hpa, 0.005);  // generic only
  EXPECT_NEAR(snap[ValueId::kTrueAirspeed].value, truth.tas_kt, 0.05);    // generic only
  const auto& c = (*sim)->counters();
  EXPECT_GE(c.messages[static_cast<std::size_t>(Protocol::kFlightGearNative)], 300u);  // 30 Hz for 10 s
}

TEST(Simulator, IsDeterministic) {
  const Scenario sc = default_scenario();
  auto a = Simulator::create(sc);
  auto b = Simulator::create(sc);
  ASSERT_TRUE(a && b);
  // Different call patterns, same messages.
  std::vector<Outgoing> ma, mb;
  for (double t = 0.0; t <= 30.0; t += 1.0 / 30.0) {
    auto m = (*a)->advance_to(t);
    ma.insert(ma.end(), m.begin(), m.end());
  }
  auto last = (*a)->advance_to(30.0);
  ma.insert(ma.end(), last.begin(), last.end());
  mb = (*b)->advance_to(30.0);
  ASSERT_EQ(ma.size(), mb.size());
  for (std::size_t i = 0; i < ma.size(); ++i) {
    EXPECT_EQ(ma[i].bytes, mb[i].bytes) << i;
    EXPECT_EQ(ma[i].frame, mb[i].frame) << i;
  }
}

Scenario with_failures(const std::string& profile, const std::string& failures) {
  std::string text(default_scenario_toml());
  const auto p = text.find("profile = \"udp\"");
  text.replace(p, std::string("profile = \"udp\"").size(), "profile = \"" + profile + "\"");
  auto sc = parse_scenario(text + failures, {}, "failures.toml");
  EXPECT_TRUE(sc) << sc.error().message;
  return *sc;
}

void expect_attitude_fails_and_recovers(const std::string& profile) {
  const Scenario sc = with_failures(profile, "[[failures]]\nkind = \"attitude\"\nat_s = 10\nduration_s = 10\n");
  auto sim = Simulator::create(sc);
  ASSERT_TRUE(sim);
  Receiver rx(sc);
  rx.feed((*sim)->advance_to(9.9));
  EXPECT_EQ(rx.at(9.9).attitude.quality, Quality::kValid) << profile;
  rx.feed((*sim)->advance_to(12.5));  // 2.5 s: longer than any source's freshness limit
  EXPECT_NE(rx.at(12.5).attitude.quality, Quality::kValid) << profile;
  EXPECT_EQ((*sim)->active_failures(12.5), std::vector<std::string>{"attitude"});
  rx.feed((*sim)->advance_to(21.0));
  EXPECT_EQ(rx.at(21.0).attitude.quality, Quality::kValid) << profile;
  EXPECT_EQ(rx.decode_errors(), 0u);
}

TEST(Simulator, AttitudeFailureReachesTheStoreAndRecovers) {
  expect_attitude_fails_and_recovers("udp");
  expect_attitude_fails_and_recovers("can");
  expect_attitude_fails_and_recovers("canfix");
}

TEST(Simulator, GpsStaleAndSilentCanBus) {
  const Scenario sc = with_failures("can", "[[failures]]\nkind = \"gps_stale\"\nat_s = 5\nduration_s = 5\n"
                                           "[[failures]]\nkind = \"can_silent\"\nat_s = 15\nduration_s = 3\n");
  auto sim = Simulator::create(sc);
  ASSERT_TRUE(sim);
  Receiver rx(sc);
  rx.feed((*sim)->advance_to(8.0));
  auto snap = rx.at(8.0);
  EXPECT_NE(snap.position.quality, Quality::kValid);  // CAN GPS and GDL90 ownship both silent
  EXPECT_EQ(snap.attitude.quality, Quality::kValid);
  rx.feed((*sim)->advance_to(12.0));
  EXPECT_EQ(rx.at(12.0).position.quality, Quality::kValid);
  rx.feed((*sim)->advance_to(16.0));
  snap = rx.at(16.0);
  // The CAN attitude went silent; the GDL90 AHRS (lower priority) takes over.
  EXPECT_EQ(snap[ValueId::kPitch].selection, datalink::Selection::kFallback);
  EXPECT_GT((*sim)->counters().suppressed, 0u);
}

TEST(Simulator, InjectedGarbageIsOneDecodeErrorPerFrame) {
  const Scenario sc = with_failures("can", "[[failures]]\nkind = \"garbage\"\nat_s = 2\nduration_s = 4\nrate_hz = 10\n");
  auto sim = Simulator::create(sc);
  ASSERT_TRUE(sim);
  Receiver rx(sc);
  rx.feed((*sim)->advance_to(10.0));
  std::uint64_t garbage = 0;
  for (auto g : (*sim)->counters().garbage) garbage += g;
  EXPECT_EQ(garbage, 40u);
  EXPECT_EQ(rx.decode_errors(), garbage);
  EXPECT_EQ(rx.at(10.0).attitude.quality, Quality::kValid);
}

TEST(Track, ZurichAdsbOutliersAreRejectedAndCounted) {
  SVS_REQUIRE_SHARED_FILE("tracks/lszh_DLH4TR_20191111_approach_rwy14.csv");
  auto track = read_track(test::shared_file("tracks/lszh_DLH4TR_20191111_approach_rwy14.csv"));
  ASSERT_TRUE(track) << track.error().message;
  EXPECT_EQ(track->format, TrackFormat::kOpenSky);
  EXPECT_EQ(track->stats.rows, 848u);
  EXPECT_FALSE(track->has_attitude);
  EXPECT_GE(track->stats.baro_outliers, 3u);
  // After rejection no 1000 ft jump is left between neighbours.
  for (std::size_t i = 1; i < track->samples.size(); ++i) {
    ASSERT_TRUE(track->samples[i].baro_altitude_ft);
    EXPECT_LT(std::abs(*track->samples[i].baro_altitude_ft - *track->samples[i - 1].baro_altitude_ft), 1000.0) << i;
  }
  // Attitude derived from the path: a descent with a negative flight-path angle, level wings on final.
  const terrain::LocalFrame frame({47.4831, 8.5347, 0.0});
  const TrackPlayer player(*track, frame);
  const AircraftState end = player.at(track->duration_s() - 30.0);
  EXPECT_LT(end.fpa_deg, -1.5);
  EXPECT_GT(end.fpa_deg, -5.0);
  EXPECT_NEAR(end.pitch_deg, end.fpa_deg + end.aoa_deg, 1e-9);
  EXPECT_LT(std::abs(end.roll_deg), 5.0);
  EXPECT_NEAR(end.heading_deg, 137.0, 10.0);  // on the RWY 14 localizer
}

TEST(Track, G1000LogHasAttitudeAndDuplicateSeconds) {
  SVS_REQUIRE_SHARED_FILE("tracks/loih_edty_g1000_datalog_20240121.csv");
  auto track = read_track(test::shared_file("tracks/loih_edty_g1000_datalog_20240121.csv"));
  ASSERT_TRUE(track) << track.error().message;
  EXPECT_EQ(track->format, TrackFormat::kG1000);
  EXPECT_TRUE(track->has_attitude);
  EXPECT_EQ(track->stats.rows, 4307u);
  EXPECT_GT(track->stats.duplicate_times, 0u);
  EXPECT_NEAR(track->duration_s(), 72.0 * 60.0, 5.0 * 60.0);
  const terrain::LocalFrame frame({47.38, 9.70, 0.0});
  const TrackPlayer player(*track, frame);
  const AircraftState s = player.at(0.0);
  EXPECT_NEAR(s.pitch_deg, 1.26, 0.01);
  EXPECT_NEAR(s.heading_deg, 36.9, 0.01);
}

TEST(Track, MalformedRowsAreCountedNotFatal) {
  const std::string csv =
      "time_utc,epoch_s,icao24,callsign,latitude_deg,longitude_deg,baro_altitude_ft,geo_altitude_ft,groundspeed_kt,track_deg,vertical_rate_fpm\n"
      "a,100,x,y,47.0,8.0,5000,5000,150,90,0\n"
      "a,101,x,y,north,8.0,5000,5000,150,90,0\n"
      "a,99,x,y,47.0,8.001,5000,5000,150,90,0\n"
      "a,102,x,y,47.0,8.002,5000,5000,150,90,0\n";
  auto track = parse_track(csv, TrackFormat::kAuto, "t.csv");
  ASSERT_TRUE(track) << track.error().message;
  EXPECT_EQ(track->stats.rows, 4u);
  EXPECT_EQ(track->stats.rejected_rows, 2u);
  EXPECT_EQ(track->samples.size(), 2u);
  ASSERT_EQ(track->stats.errors.size(), 2u);
  EXPECT_EQ(track->stats.errors[0], "t.csv:3: no latitude/longitude");
  EXPECT_EQ(track->stats.errors[1], "t.csv:4: time goes backwards");
  EXPECT_FALSE(parse_track("a,b\n1,2\n", TrackFormat::kAuto, "x.csv"));
}

TEST(Track, OutlierRejectionKeepsRealDescents) {
  std::vector<std::optional<double>> alt;
  for (int i = 0; i < 100; ++i) alt.emplace_back(10000.0 - 15.0 * i);  // 900 ft/min at 1 Hz
  alt[40] = 31000.0;
  alt[41] = 31000.0;
  EXPECT_EQ(reject_altitude_outliers(alt), 2u);
  EXPECT_FALSE(alt[40]);
  EXPECT_TRUE(alt[39]);
}

}  // namespace
}  // namespace svs::sim

namespace svs::sim {
namespace {

TEST(Simulator, FliesARecordedTrackScenario) {
  SVS_REQUIRE_SHARED_FILE("tracks/lszh_DLH4TR_20191111_approach_rwy14.csv");
  SVS_REQUIRE_SHARED_FILE("airports/ourairports_runways_selected.csv");
  const std::string text = "[terrain]\ndem = \"procedural\"\n[runway]\ncsv = \"" +
                           test::shared_file("airports/ourairports_runways_selected.csv") +
                           "\"\nairport = \"LSZH\"\nident = \"14\"\n[approach]\nkind = \"track\"\ntrack_file = \"" +
                           test::shared_file("tracks/lszh_DLH4TR_20191111_approach_rwy14.csv") +
                           "\"\ntrack_start_s = 600\n[datalink]\nprofile = \"can\"\n";
  auto sc = parse_scenario(text, {}, "lszh-track.toml");
  ASSERT_TRUE(sc) << sc.error().message;
  auto sim = Simulator::create(*sc);
  ASSERT_TRUE(sim) << sim.error().message;
  ASSERT_NE((*sim)->track_stats(), nullptr);
  EXPECT_GE((*sim)->track_stats()->baro_outliers, 3u);
  EXPECT_NEAR((*sim)->duration_s(), 848.0 - 1.0 - 600.0, 5.0);
  Receiver rx(*sc);
  rx.feed((*sim)->advance_to(60.0));
  EXPECT_EQ(rx.decode_errors(), 0u);
  const auto snap = rx.at(60.0);
  EXPECT_EQ(snap.position.quality, Quality::kValid);
  EXPECT_EQ(snap.attitude.quality, Quality::kValid);
  // On the way down to RWY 14 from the north: near Zurich, descending, heading roughly south-east.
  EXPECT_NEAR(snap.position.value.lat_deg, 47.55, 0.2);
  EXPECT_NEAR(snap.position.value.lon_deg, 8.5, 0.2);
  EXPECT_LT(snap[ValueId::kVerticalSpeed].value, 0.0);
}

}  // namespace
}  // namespace svs::sim
