// Plausibility in the datalink (issue 17 point 4, issue 16's X-Plane AGL):
// range checks instead of wrapping, per-field validity, radio height above the
// radio altimeter's range, and the StateStore's position rate-of-change check.
// Real decoders, real Ingest, real StateStore.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "svs/datalink/canaerospace.h"
#include "svs/datalink/flightgear.h"
#include "svs/datalink/gdl90.h"
#include "svs/datalink/ingest.h"
#include "svs/datalink/snapshot_json.h"
#include "svs/datalink/xplane.h"

using namespace svs;
using namespace svs::datalink;
using namespace std::chrono_literals;

namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

std::uint64_t errors_of(const StateSnapshot& s, SourceId id, DecodeError kind) {
  return s.sources[id].counters.errors_by_kind[static_cast<std::size_t>(kind)];
}

// One X-Plane DATA datagram: attitude, speeds and position.
std::vector<std::uint8_t> xplane(float heading, float pitch = 2.0f, float roll = 5.0f, float lat = 22.1f,
                                 float lon = -159.6f, float agl = 1500.0f) {
  const XPlaneRecord r[] = {{3, {110, 0, 115, 120, 0, 0, 0, 0}},
                            {17, {pitch, roll, heading, 0, 0, 0, 0, 0}},
                            {18, {3, 0.5f, heading, 0, 0, 0, 0, 0}},
                            {20, {lat, lon, 6000, agl, 0, 0, 0, 0}}};
  return xplane_encode(r);
}

std::vector<std::uint8_t> text(const std::string& s) { return {s.begin(), s.end()}; }

}  // namespace

// --- 1. range checks instead of wrapping ---------------------------------

TEST(Plausibility, HeadingsBeyondOneTurnAreInvalidNotWrapped) {
  for (float bad : {720.0f, -720.0f, 1e30f, 360.5f, -361.0f}) {
    StateStore store;
    const SourceId src = store.add_source({"xplane", 20, 0.0});
    Ingest in(store, Protocol::kXPlane, src);
    const TimePoint t = Clock::now();
    in.datagram(xplane(bad), t);
    const auto s = store.snapshot(t);
    EXPECT_EQ(s[ValueId::kHeading].quality, Quality::kInvalid) << bad;
    EXPECT_EQ(s[ValueId::kTrack].quality, Quality::kInvalid) << bad;
    EXPECT_EQ(s[ValueId::kPitch].quality, Quality::kValid) << bad;      // the rest of the datagram stands
    EXPECT_EQ(s.position.quality, Quality::kValid) << bad;
    EXPECT_EQ(errors_of(s, src, DecodeError::kOutOfRange), 1u) << bad;  // once per datagram
    EXPECT_EQ(s.sources[src].counters.range_errors, 2u) << bad;         // per value: heading and track
    EXPECT_EQ(s.sources[src].counters.messages, 1u);
  }
}

TEST(Plausibility, BothHeadingConventionsAreAcceptedAndStoredIn0To360) {
  const std::pair<float, double> cases[] = {{-90.0f, 270.0}, {-180.0f, 180.0}, {-360.0f, 0.0}, {360.0f, 0.0},
                                            {0.0f, 0.0},     {359.5f, 359.5},  {180.0f, 180.0}, {-0.5f, 359.5}};
  for (const auto& [in_deg, stored] : cases) {
    StateStore store;
    const SourceId src = store.add_source({"xplane", 20, 0.0});
    Ingest in(store, Protocol::kXPlane, src);
    const TimePoint t = Clock::now();
    in.datagram(xplane(in_deg), t);
    const auto s = store.snapshot(t);
    EXPECT_EQ(s[ValueId::kHeading].quality, Quality::kValid) << in_deg;
    EXPECT_NEAR(s[ValueId::kHeading].value, stored, 1e-4) << in_deg;
    EXPECT_GE(s[ValueId::kHeading].value, 0.0);
    EXPECT_LT(s[ValueId::kHeading].value, 360.0);
    EXPECT_EQ(s.sources[src].counters.decode_errors, 0u) << in_deg;
  }
}

TEST(Plausibility, AttitudeAndPositionRangesPerValue) {
  struct Case {
    float pitch, roll, lat, lon;
    ValueId bad;
  };
  const Case cases[] = {{91, 0, 22, -159, ValueId::kPitch},   {-90.5f, 0, 22, -159, ValueId::kPitch},
                        {0, 181, 22, -159, ValueId::kRoll},   {0, -180.5f, 22, -159, ValueId::kRoll},
                        {0, 0, 90.5f, -159, ValueId::kLatitude}, {0, 0, -91, -159, ValueId::kLatitude},
                        {0, 0, 22, 180.5f, ValueId::kLongitude}, {0, 0, 22, -181, ValueId::kLongitude}};
  for (const Case& c : cases) {
    StateStore store;
    const SourceId src = store.add_source({"xplane", 20, 0.0});
    Ingest in(store, Protocol::kXPlane, src);
    const TimePoint t = Clock::now();
    in.datagram(xplane(90, c.pitch, c.roll, c.lat, c.lon), t);
    const auto s = store.snapshot(t);
    for (std::size_t i = 0; i < kValueCount; ++i) {
      const ValueId id = value_at(i);
      if (s.values[i].quality == Quality::kNeverReceived) continue;
      EXPECT_EQ(s.values[i].quality, id == c.bad ? Quality::kInvalid : Quality::kValid) << value_info(id).name;
    }
    EXPECT_EQ(s.sources[src].counters.range_errors, 1u);
    EXPECT_EQ(errors_of(s, src, DecodeError::kOutOfRange), 1u);
  }
  // The limits themselves are valid.
  StateStore store;
  const SourceId src = store.add_source({"xplane", 20, 0.0});
  Ingest in(store, Protocol::kXPlane, src);
  in.datagram(xplane(90, -90, 180, 90, -180), Clock::now());
  EXPECT_EQ(store.snapshot(Clock::now()).sources[src].counters.range_errors, 0u);
}

TEST(Plausibility, RangeTableCoversEveryValue) {
  for (std::size_t i = 0; i < kValueCount; ++i) {
    const ValueId id = value_at(i);
    const ValueInfo& info = value_info(id);
    EXPECT_LT(info.min, info.max) << info.name;
    EXPECT_TRUE(in_range(id, info.min)) << info.name;
    EXPECT_TRUE(in_range(id, info.max)) << info.name;
    EXPECT_FALSE(in_range(id, std::nextafter(info.max, 1e300))) << info.name;
    EXPECT_FALSE(in_range(id, std::nextafter(info.min, -1e300))) << info.name;
    EXPECT_FALSE(in_range(id, std::numeric_limits<double>::quiet_NaN())) << info.name;
    EXPECT_FALSE(in_range(id, std::numeric_limits<double>::infinity())) << info.name;
  }
  EXPECT_DOUBLE_EQ(normalised(ValueId::kHeading, -90.0), 270.0);
  EXPECT_DOUBLE_EQ(normalised(ValueId::kTrack, 360.0), 0.0);
  EXPECT_DOUBLE_EQ(normalised(ValueId::kRoll, -170.0), -170.0);  // not an angle to wrap
}

TEST(Plausibility, CanAerospaceHeadingBeyondOneTurnIsInvalid) {
  StateStore store;
  const SourceId src = store.add_source({"canaerospace", 30, 0.0});
  Ingest in(store, Protocol::kCanAerospace, src);
  const TimePoint t = Clock::now();
  in.can_frame(canas_encode_float(321, 1, 0, 720.0), t);  // 321: heading
  auto s = store.snapshot(t);
  EXPECT_EQ(s[ValueId::kHeading].quality, Quality::kInvalid);
  EXPECT_EQ(errors_of(s, src, DecodeError::kOutOfRange), 1u);
  in.can_frame(canas_encode_float(321, 1, 1, -45.0), t);
  s = store.snapshot(t);
  EXPECT_EQ(s[ValueId::kHeading].quality, Quality::kValid);
  EXPECT_DOUBLE_EQ(s[ValueId::kHeading].value, 315.0);
}

// --- 3. per-field validity ---------------------------------------------------

TEST(Plausibility, XPlaneNanFieldInvalidatesOnlyItsOwnValue) {
  StateStore store;
  const SourceId src = store.add_source({"xplane", 20, 0.0});
  Ingest in(store, Protocol::kXPlane, src);
  const TimePoint t = Clock::now();
  in.datagram(xplane(90, kNan), t);  // pitch NaN
  const auto s = store.snapshot(t);
  EXPECT_EQ(s[ValueId::kPitch].quality, Quality::kInvalid);
  EXPECT_TRUE(std::isfinite(s[ValueId::kPitch].value));  // the store never holds a NaN
  EXPECT_EQ(s[ValueId::kRoll].quality, Quality::kValid);
  EXPECT_EQ(s[ValueId::kHeading].quality, Quality::kValid);
  EXPECT_EQ(s.position.quality, Quality::kValid);
  EXPECT_NEAR(s.position.value.lat_deg, 22.1, 1e-5);
  EXPECT_EQ(s[ValueId::kIndicatedAirspeed].quality, Quality::kValid);
  EXPECT_EQ(s.attitude.quality, Quality::kInvalid);  // the composite shows the loss
  EXPECT_EQ(errors_of(s, src, DecodeError::kNonFinite), 1u);
  EXPECT_EQ(s.sources[src].counters.range_errors, 1u);
  EXPECT_EQ(s.sources[src].counters.messages, 1u);
}

TEST(Plausibility, XPlaneSeveralBadFieldsAreEachCountedOnceAsValues) {
  StateStore store;
  const SourceId src = store.add_source({"xplane", 20, 0.0});
  Ingest in(store, Protocol::kXPlane, src);
  const TimePoint t = Clock::now();
  in.datagram(xplane(1e30f, kNan, std::numeric_limits<float>::infinity()), t);  // heading+track, pitch, roll
  const auto s = store.snapshot(t);
  EXPECT_EQ(s.sources[src].counters.range_errors, 4u);
  EXPECT_EQ(errors_of(s, src, DecodeError::kNonFinite), 1u);
  EXPECT_EQ(errors_of(s, src, DecodeError::kOutOfRange), 1u);
  EXPECT_EQ(s.sources[src].counters.decode_errors, 2u);
  EXPECT_EQ(s.position.quality, Quality::kValid);
}

TEST(Plausibility, FlightGearNanFieldInvalidatesOnlyItsOwnValue) {
  StateStore store;
  const SourceId src = store.add_source({"fgfs", 20, 0.0});
  Ingest in(store, Protocol::kFlightGear, src);
  const TimePoint t = Clock::now();
  in.datagram(text("22.1,-159.6,6000,1500,2,nan,90,110,0,120,90,3,0.5,115,1013.25\n"), t);  // roll nan
  const auto s = store.snapshot(t);
  EXPECT_EQ(s[ValueId::kRoll].quality, Quality::kInvalid);
  EXPECT_EQ(s[ValueId::kPitch].quality, Quality::kValid);
  EXPECT_EQ(s[ValueId::kBaroSetting].quality, Quality::kValid);
  EXPECT_EQ(s.position.quality, Quality::kValid);
  EXPECT_EQ(errors_of(s, src, DecodeError::kNonFinite), 1u);
  EXPECT_EQ(s.sources[src].counters.range_errors, 1u);
}

TEST(Plausibility, ForeFlightAhrsRollBeyond180InvalidatesOnlyRoll) {
  StateStore store;
  const SourceId src = store.add_source({"gdl90", 10, 0.0});
  Ingest in(store, Protocol::kGdl90, src);
  auto msg = gdl90_encode_foreflight_ahrs({std::nullopt, 3.0, 91.0, false, 110.0, std::nullopt});
  msg[2] = 0x07; msg[3] = 0x09;  // roll 180.1
  const TimePoint t = Clock::now();
  in.datagram(gdl90_frame(msg), t);
  const auto s = store.snapshot(t);
  EXPECT_EQ(s[ValueId::kRoll].quality, Quality::kInvalid);
  EXPECT_EQ(s[ValueId::kPitch].quality, Quality::kValid);
  EXPECT_EQ(s[ValueId::kHeading].quality, Quality::kValid);
  EXPECT_DOUBLE_EQ(s[ValueId::kIndicatedAirspeed].value, 110.0);
  EXPECT_EQ(errors_of(s, src, DecodeError::kOutOfRange), 1u);
  EXPECT_EQ(s.sources[src].counters.messages, 1u);
}

TEST(Plausibility, Gdl90OwnshipBadFieldsInvalidateOnlyThemselves) {
  StateStore store;
  const SourceId src = store.add_source({"gdl90", 10, 0.0});
  Ingest in(store, Protocol::kGdl90, src);
  Gdl90Traffic o;
  o.ownship = true;
  o.lat_deg = 22.1;
  o.lon_deg = -159.6;
  o.nic = 9;
  o.pressure_altitude_ft = 6000;
  o.ground_speed_kt = 120;
  o.vertical_speed_fpm = 640;
  o.track_type = 1;
  o.track_deg = 90;
  auto msg = gdl90_encode_traffic(o);
  msg[15] = static_cast<std::uint8_t>((msg[15] & 0xF0) | 0x02);
  msg[16] = 0x00;  // vertical velocity code 512: reserved
  const TimePoint t = Clock::now();
  in.datagram(gdl90_frame(msg), t);
  auto s = store.snapshot(t);
  EXPECT_EQ(s[ValueId::kVerticalSpeed].quality, Quality::kInvalid);
  EXPECT_EQ(s.position.quality, Quality::kValid);
  EXPECT_EQ(s[ValueId::kGroundSpeed].quality, Quality::kValid);
  EXPECT_EQ(errors_of(s, src, DecodeError::kOutOfRange), 1u);
  // Latitude beyond the pole: that value invalid, the rest of the report published.
  auto pole = gdl90_encode_traffic(o);
  pole[5] = 0x7F; pole[6] = 0xFF; pole[7] = 0xFF;
  in.datagram(gdl90_frame(pole), t + 200ms);
  s = store.snapshot(t + 200ms);
  EXPECT_EQ(s[ValueId::kLatitude].quality, Quality::kInvalid);
  EXPECT_EQ(s[ValueId::kLongitude].quality, Quality::kValid);
  EXPECT_EQ(s[ValueId::kVerticalSpeed].quality, Quality::kValid);
  EXPECT_EQ(errors_of(s, src, DecodeError::kOutOfRange), 2u);
  EXPECT_EQ(s.sources[src].counters.range_errors, 2u);
  // A traffic target beyond the pole is counted and not shown.
  Gdl90Traffic tr = o;
  tr.ownship = false;
  tr.address = 0x123456;
  auto target = gdl90_encode_traffic(tr);
  target[5] = 0x7F; target[6] = 0xFF; target[7] = 0xFF;
  in.datagram(gdl90_frame(target), t + 300ms);
  s = store.snapshot(t + 300ms);
  EXPECT_TRUE(s.traffic.empty());
  EXPECT_EQ(errors_of(s, src, DecodeError::kOutOfRange), 3u);
}

// --- 4. X-Plane radio height above the radio altimeter's range -----------------

TEST(Plausibility, XPlaneAglAboveTheRadioAltimeterIsNoComputedDataNotAnError) {
  StateStore store;
  const SourceId src = store.add_source({"xplane", 20, 0.0});
  Ingest in(store, Protocol::kXPlane, src);
  TimePoint t = Clock::now();
  for (int i = 0; i < 20; ++i, t += 50ms) in.datagram(xplane(90, 2, 0, 22.1f, -159.6f, 25000.0f), t);  // cruise
  auto s = store.snapshot(t);
  EXPECT_EQ(s[ValueId::kRadioHeight].quality, Quality::kInvalid);
  EXPECT_EQ(s.sources[src].counters.decode_errors, 0u);
  EXPECT_EQ(s.sources[src].counters.range_errors, 0u);
  EXPECT_EQ(s.sources[src].counters.messages, 20u);
  EXPECT_EQ(s.position.quality, Quality::kValid);
  in.datagram(xplane(90, 2, 0, 22.1f, -159.6f, 2400.0f), t);  // descending into range: valid again
  s = store.snapshot(t);
  EXPECT_EQ(s[ValueId::kRadioHeight].quality, Quality::kValid);
  EXPECT_DOUBLE_EQ(s[ValueId::kRadioHeight].value, 2400.0);
  in.datagram(xplane(90, 2, 0, 22.1f, -159.6f, kNan), t);  // a NaN AGL is an error, though
  s = store.snapshot(t);
  EXPECT_EQ(s[ValueId::kRadioHeight].quality, Quality::kInvalid);
  EXPECT_EQ(errors_of(s, src, DecodeError::kNonFinite), 1u);
}

// --- 2. position rate of change ----------------------------------------------

namespace {

struct Feed {
  StateStore store;
  SourceId src = store.add_source({"xplane", 20, 0.0});
  Ingest in{store, Protocol::kXPlane, src};
  TimePoint t = Clock::now();
  StateSnapshot fix(double lat, double lon, std::chrono::milliseconds dt = 50ms) {
    t += dt;
    in.datagram(xplane(90, 2, 0, static_cast<float>(lat), static_cast<float>(lon)), t);
    return store.snapshot(t);
  }
  const SourceCounters& counters(const StateSnapshot& s) const { return s.sources[src].counters; }
};

}  // namespace

TEST(Plausibility, PositionJumpIsInvalidUntilConfirmedByThreeConsistentFixes) {
  Feed f;
  EXPECT_EQ(f.fix(22.1, -159.6).position.quality, Quality::kValid);
  EXPECT_EQ(f.fix(22.1003, -159.6).position.quality, Quality::kValid);  // ~33 m in 50 ms: 650 kt, under the floor
  // 1000 km north in one datagram.
  auto s = f.fix(31.1, -159.6);
  EXPECT_EQ(s.position.quality, Quality::kInvalid);
  EXPECT_EQ(s[ValueId::kLatitude].quality, Quality::kInvalid);
  EXPECT_EQ(s[ValueId::kPitch].quality, Quality::kValid);  // only the position is held
  EXPECT_EQ(f.counters(s).position_jumps, 1u);
  EXPECT_EQ(f.counters(s).decode_errors, 0u);  // not a decode error
  s = f.fix(31.1001, -159.6);
  EXPECT_EQ(s.position.quality, Quality::kInvalid);  // 2 consistent fixes
  EXPECT_EQ(f.counters(s).position_jumps, 2u);
  s = f.fix(31.1002, -159.6);
  EXPECT_EQ(s.position.quality, Quality::kValid);  // the third confirms it
  EXPECT_NEAR(s.position.value.lat_deg, 31.1002, 1e-4);
  EXPECT_EQ(f.counters(s).position_jumps, 2u);
  EXPECT_EQ(f.counters(s).position_reacquired, 1u);
  EXPECT_EQ(f.fix(31.1003, -159.6).position.quality, Quality::kValid);
}

TEST(Plausibility, SingleOutlierIsRejectedAndTheTrackContinues) {
  Feed f;
  f.fix(22.1, -159.6);
  EXPECT_EQ(f.fix(40.0, 10.0).position.quality, Quality::kInvalid);  // one garbage fix
  auto s = f.fix(22.1002, -159.6);                                     // back on the track: plausible
  EXPECT_EQ(s.position.quality, Quality::kValid);
  EXPECT_EQ(f.counters(s).position_jumps, 1u);
  EXPECT_EQ(f.counters(s).position_reacquired, 0u);
}

TEST(Plausibility, InconsistentJumpsNeverConfirm) {
  Feed f;
  f.fix(22.1, -159.6);
  for (int i = 0; i < 6; ++i) {  // wandering far away, each fix far from the one before
    const auto s = f.fix(30.0 + (i % 2 ? 5.0 : -5.0), -150.0);
    EXPECT_EQ(s.position.quality, Quality::kInvalid) << i;
  }
  EXPECT_EQ(f.counters(f.store.snapshot(f.t)).position_jumps, 6u);
}

TEST(Plausibility, TheBoundGrowsWithTheTimeSinceTheLastFix) {
  Feed f;
  f.fix(22.1, -159.6);
  // 1000 kt for 60 s = 30.9 km; 0.25 deg of latitude = 27.8 km: plausible after a minute's silence.
  EXPECT_EQ(f.fix(22.35, -159.6, 60s).position.quality, Quality::kValid);
  // The same distance 1 s later is not (1000 kt x 1 s = 514 m).
  EXPECT_EQ(f.fix(22.6, -159.6, 1s).position.quality, Quality::kInvalid);
  // Just inside the floor: 450 m in 50 ms.
  EXPECT_EQ(f.fix(22.35 + 450.0 / 111195.0, -159.6, 60s).position.quality, Quality::kValid);
  EXPECT_EQ(f.fix(22.35 + 900.0 / 111195.0, -159.6).position.quality, Quality::kValid);
  EXPECT_EQ(f.fix(22.35 + 1500.0 / 111195.0, -159.6).position.quality, Quality::kInvalid);
}

TEST(Plausibility, PositionCheckIsPerSource) {
  StateStore store;
  const SourceId a = store.add_source({"xplane", 20, 0.0});
  const SourceId b = store.add_source({"fgfs", 10, 0.0});
  Ingest xa(store, Protocol::kXPlane, a);
  Ingest fb(store, Protocol::kFlightGear, b);
  TimePoint t = Clock::now();
  xa.datagram(xplane(90, 2, 0, 22.1f, -159.6f), t);
  // Another source 1000 km away is not a jump of the first one.
  fb.datagram(text("31.1,-159.6,6000,1500,2,0,90,110,0,120,90,3,0.5,115,1013.25\n"), t + 10ms);
  t += 50ms;
  xa.datagram(xplane(90, 2, 0, 22.1001f, -159.6f), t);
  const auto s = store.snapshot(t);
  EXPECT_EQ(s.sources[a].counters.position_jumps, 0u);
  EXPECT_EQ(s.sources[b].counters.position_jumps, 0u);
  EXPECT_EQ(s[ValueId::kLatitude].source, a);
  EXPECT_EQ(s.position.quality, Quality::kValid);
}

TEST(Plausibility, HigherPrioritySourceJumpFallsBackToTheOtherSource) {
  StateStore store;
  const SourceId hi = store.add_source({"xplane", 20, 0.0});
  const SourceId lo = store.add_source({"fgfs", 10, 0.0});
  Ingest xa(store, Protocol::kXPlane, hi);
  Ingest fb(store, Protocol::kFlightGear, lo);
  TimePoint t = Clock::now();
  xa.datagram(xplane(90, 2, 0, 22.1f, -159.6f), t);
  fb.datagram(text("22.1,-159.6,6000,1500,2,0,90,110,0,120,90,3,0.5,115,1013.25\n"), t);
  t += 50ms;
  xa.datagram(xplane(90, 2, 0, 31.1f, -159.6f), t);  // the higher-priority source jumps
  fb.datagram(text("22.1001,-159.6,6000,1500,2,0,90,110,0,120,90,3,0.5,115,1013.25\n"), t);
  const auto s = store.snapshot(t);
  EXPECT_EQ(s[ValueId::kLatitude].source, lo);
  EXPECT_EQ(s[ValueId::kLatitude].selection, Selection::kFallback);
  EXPECT_EQ(s.position.quality, Quality::kValid);
  EXPECT_EQ(s.sources[hi].counters.position_jumps, 1u);
}

TEST(Plausibility, SeparateLatitudeAndLongitudeMessagesConfirmTogether) {
  // CAN sends latitude and longitude in separate frames: each forms a fix with
  // the other's latest value; a held component is released when the fix it is
  // part of is accepted.
  StateStore store;
  const SourceId src = store.add_source({"can", 30, 0.0});
  TimePoint t = Clock::now();
  const auto send = [&](ValueId id, double v) {
    t += 100ms;
    const Sample s[] = {{id, v}};
    store.publish(src, s, t);
    return store.snapshot(t);
  };
  send(ValueId::kAltitudeMsl, 6000.0);
  send(ValueId::kLatitude, 22.1);
  EXPECT_EQ(send(ValueId::kLongitude, -159.6).position.quality, Quality::kValid);
  EXPECT_EQ(send(ValueId::kLatitude, 31.1).position.quality, Quality::kInvalid);
  EXPECT_EQ(send(ValueId::kLongitude, -150.0).position.quality, Quality::kInvalid);
  auto s = send(ValueId::kLatitude, 31.1001);
  s = send(ValueId::kLongitude, -150.0001);  // the third consistent fix: confirmed
  EXPECT_EQ(s[ValueId::kLongitude].quality, Quality::kValid);
  EXPECT_EQ(s[ValueId::kLatitude].quality, Quality::kValid);  // held in the last message, released with this fix
  EXPECT_DOUBLE_EQ(s[ValueId::kLatitude].value, 31.1001);
  s = send(ValueId::kLatitude, 31.1002);
  send(ValueId::kAltitudeMsl, 6000.0);
  s = store.snapshot(t);
  EXPECT_EQ(s[ValueId::kLatitude].quality, Quality::kValid);
  EXPECT_EQ(s[ValueId::kLongitude].quality, Quality::kValid);  // released, not only the latitude
  EXPECT_EQ(s.position.quality, Quality::kValid);
  EXPECT_GE(s.sources[src].counters.position_reacquired, 1u);
}

TEST(Plausibility, LocalSourceIsNotRateChecked) {
  StateStore store;  // source 0: the program's own scripted flight / free camera
  const TimePoint t = Clock::now();
  store.publish_position({22.1, -159.6, 6000}, t, t);
  store.publish_position({35.3, 138.7, 12000}, t + 33ms, t + 33ms);
  const auto s = store.snapshot(t + 33ms);
  EXPECT_EQ(s.position.quality, Quality::kValid);
  EXPECT_EQ(s.sources[0].counters.position_jumps, 0u);
}

TEST(Plausibility, MonitorJsonShowsTheNewCounters) {
  Feed f;
  f.fix(22.1, -159.6);
  f.fix(31.1, -159.6);
  f.in.datagram(xplane(720), f.t);
  const std::string j = snapshot_to_json(f.store.snapshot(f.t), 1.0);
  EXPECT_NE(j.find("\"position_jumps\":1"), std::string::npos) << j;  // the 720 datagram is back at 22.1
  EXPECT_NE(j.find("\"range_errors\":2"), std::string::npos) << j;
  EXPECT_NE(j.find("\"position_reacquired\":0"), std::string::npos) << j;
}

TEST(Plausibility, GreatCircleDistance) {
  EXPECT_NEAR(great_circle_m(0, 0, 1, 0), 111195.0, 1.0);
  EXPECT_NEAR(great_circle_m(22.1, -159.6, 22.1, -159.6), 0.0, 1e-9);
  EXPECT_NEAR(great_circle_m(0, 179.9, 0, -179.9), 22239.0, 2.0);  // across the antimeridian
}
