// FlightGear native FDM (FGNetFDM v24): layout, units, errors, ingest.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <limits>
#include <numbers>
#include <vector>

#include "svs/datalink/flightgear.h"
#include "svs/datalink/flightgear_native.h"
#include "svs/datalink/ingest.h"

using namespace svs;
using namespace svs::datalink;

namespace {

constexpr double kPi = std::numbers::pi;

void put32(std::vector<std::uint8_t>& b, std::size_t off, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[off + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
}
void putf(std::vector<std::uint8_t>& b, std::size_t off, float f) { put32(b, off, std::bit_cast<std::uint32_t>(f)); }
void putd(std::vector<std::uint8_t>& b, std::size_t off, double d) {
  const auto v = std::bit_cast<std::uint64_t>(d);
  put32(b, off, static_cast<std::uint32_t>(v >> 32));
  put32(b, off + 4, static_cast<std::uint32_t>(v));
}

// A datagram laid out by hand from net_fdm.hxx's member list (not by the
// encoder), so the decoder's offsets are checked independently.
std::vector<std::uint8_t> handmade() {
  std::vector<std::uint8_t> b(408, 0);
  put32(b, 0, 24);                                 // version
  putd(b, 8, -159.34 * kPi / 180);                 // longitude
  putd(b, 16, 21.98 * kPi / 180);                  // latitude
  putd(b, 24, 1000.0);                             // altitude, m
  putf(b, 32, 300.0f);                             // agl, m
  putf(b, 36, static_cast<float>(10 * kPi / 180));   // phi (roll)
  putf(b, 40, static_cast<float>(-2 * kPi / 180));   // theta (pitch)
  putf(b, 44, static_cast<float>(270 * kPi / 180));  // psi (heading)
  putf(b, 48, static_cast<float>(4 * kPi / 180));    // alpha
  putf(b, 52, static_cast<float>(-1 * kPi / 180));   // beta
  putf(b, 68, 95.0f);                              // vcas, kt
  putf(b, 72, -8.0f);                              // climb_rate, ft/s
  putf(b, 76, 0.0f);                               // v_north, ft/s
  putf(b, 80, -168.781f);                          // v_east: 100 kt due west
  putf(b, 84, 8.0f);                               // v_down
  putf(b, 88, 168.781f);                           // u body: 100 kt TAS
  put32(b, 120, 1);                                // num_engines
  put32(b, 284, 2);                                // num_tanks
  put32(b, 304, 3);                                // num_wheels
  put32(b, 356, 1700000000);                       // cur_time
  putf(b, 364, 16000.0f);                          // visibility
  return b;
}

std::uint64_t errors_of(const StateSnapshot& s, SourceId id, DecodeError kind) {
  return s.sources[id].counters.errors_by_kind[static_cast<std::size_t>(kind)];
}

}  // namespace

TEST(FlightGearNative, DecodesTheNetFdmLayout) {
  auto d = flightgear_native_decode(handmade());
  ASSERT_TRUE(d.ok()) << d.error().detail;
  EXPECT_EQ(d->num_engines, 1u);
  EXPECT_EQ(d->num_tanks, 2u);
  EXPECT_EQ(d->num_wheels, 3u);
  EXPECT_EQ(d->cur_time, 1700000000u);
  EXPECT_FLOAT_EQ(d->visibility_m, 16000.0f);
  const FlightGearNativeState s = flightgear_native_state(*d);
  EXPECT_NEAR(s.lat_deg, 21.98, 1e-12);
  EXPECT_NEAR(s.lon_deg, -159.34, 1e-12);
  EXPECT_NEAR(s.alt_ft_msl, 3280.84, 0.01);
  ASSERT_TRUE(s.agl_ft.has_value());
  EXPECT_NEAR(*s.agl_ft, 984.25, 0.01);
  EXPECT_NEAR(s.roll_deg, 10.0, 1e-5);
  EXPECT_NEAR(s.pitch_deg, -2.0, 1e-5);
  EXPECT_NEAR(s.heading_true_deg, 270.0, 1e-4);
  EXPECT_NEAR(s.aoa_deg, 4.0, 1e-5);
  EXPECT_NEAR(s.sideslip_deg, -1.0, 1e-5);
  EXPECT_DOUBLE_EQ(s.cas_kt, 95.0);
  EXPECT_NEAR(s.tas_kt, 100.0, 1e-3);
  EXPECT_NEAR(s.ground_speed_kt, 100.0, 1e-3);
  ASSERT_TRUE(s.track_deg.has_value());
  EXPECT_NEAR(*s.track_deg, 270.0, 1e-6);
  EXPECT_NEAR(s.vertical_speed_fpm, -480.0, 1e-4);
}

TEST(FlightGearNative, EncoderWritesTheSameBytesAsTheLayout) {
  auto d = flightgear_native_decode(handmade());
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(flightgear_native_encode(*d), handmade());
}

TEST(FlightGearNative, RoundTripsTheDisplayUnits) {
  FlightGearNativeState in;
  in.lat_deg = 22.0219876543;
  in.lon_deg = -159.7854321987;
  in.alt_ft_msl = 6543.21;
  in.agl_ft = 1234.5;
  in.roll_deg = -25;
  in.pitch_deg = 3;
  in.heading_true_deg = 45;
  in.aoa_deg = 5;
  in.sideslip_deg = 2;
  in.cas_kt = 120;
  in.tas_kt = 131;
  in.ground_speed_kt = 140;
  in.track_deg = 50;
  in.vertical_speed_fpm = -700;
  auto d = flightgear_native_decode(flightgear_native_encode(flightgear_native_from_state(in)));
  ASSERT_TRUE(d.ok()) << d.error().detail;
  const FlightGearNativeState s = flightgear_native_state(*d);
  EXPECT_NEAR(s.lat_deg, in.lat_deg, 1e-12);  // double on the wire
  EXPECT_NEAR(s.lon_deg, in.lon_deg, 1e-12);
  EXPECT_NEAR(s.alt_ft_msl, in.alt_ft_msl, 1e-9);
  EXPECT_NEAR(*s.agl_ft, 1234.5, 1e-3);
  EXPECT_NEAR(s.roll_deg, -25, 1e-5);
  EXPECT_NEAR(s.heading_true_deg, 45, 1e-5);
  EXPECT_NEAR(s.tas_kt, 131, 1e-3);
  EXPECT_NEAR(s.ground_speed_kt, 140, 1e-3);
  EXPECT_NEAR(*s.track_deg, 50, 1e-4);
  EXPECT_NEAR(s.vertical_speed_fpm, -700, 1e-3);
}

TEST(FlightGearNative, UnknownAglAndStandstillTrackAreLeftOut) {
  FlightGearNativeData d;
  d.agl_m = -9999.0f;  // FlightGear's "not known"
  const FlightGearNativeState s = flightgear_native_state(d);
  EXPECT_FALSE(s.agl_ft.has_value());
  EXPECT_FALSE(s.track_deg.has_value());  // 0 kt over ground: no direction of travel
}

TEST(FlightGearNative, RejectsMalformedDatagrams) {
  const auto good = handmade();
  EXPECT_EQ(flightgear_native_decode({}).error().kind, DecodeError::kTooShort);
  EXPECT_EQ(flightgear_native_decode(std::vector<std::uint8_t>(good.begin(), good.end() - 1)).error().kind,
            DecodeError::kTooShort);
  auto longer = good;
  longer.push_back(0);
  EXPECT_EQ(flightgear_native_decode(longer).error().kind, DecodeError::kTooLong);
  auto v25 = good;
  put32(v25, 0, 25);
  EXPECT_EQ(flightgear_native_decode(v25).error().kind, DecodeError::kBadVersion);
  auto host_order = good;
  host_order[0] = 24;
  host_order[3] = 0;
  const auto h = flightgear_native_decode(host_order);
  EXPECT_EQ(h.error().kind, DecodeError::kBadVersion);
  EXPECT_NE(h.error().detail.find("byte order"), std::string::npos);
  auto engines = good;
  put32(engines, 120, 5);
  EXPECT_EQ(flightgear_native_decode(engines).error().kind, DecodeError::kOutOfRange);
  auto wheels = good;
  put32(wheels, 304, 0xFFFFFFFFu);
  EXPECT_EQ(flightgear_native_decode(wheels).error().kind, DecodeError::kOutOfRange);
}

TEST(FlightGearNative, ProtocolNamesAndPort) {
  EXPECT_EQ(protocol_from_name("fgfs-native"), Protocol::kFlightGearNative);
  EXPECT_EQ(protocol_from_name("native-fdm"), Protocol::kFlightGearNative);
  EXPECT_EQ(protocol_from_name("fgfs"), Protocol::kFlightGear);
  EXPECT_EQ(protocol_from_name("flightgear"), Protocol::kFlightGear);
  EXPECT_FALSE(protocol_from_name("native").has_value());
  EXPECT_STREQ(to_string(Protocol::kFlightGearNative), "fgfs-native");
  EXPECT_EQ(default_port(Protocol::kFlightGearNative), 5501);
  EXPECT_EQ(default_port(Protocol::kFlightGear), 5500);
  EXPECT_FALSE(is_can(Protocol::kFlightGearNative));
  // One table: every canonical name is to_string's, every entry round-trips.
  std::size_t canonical = 0;
  for (const ProtocolName& n : protocol_names()) {
    EXPECT_EQ(protocol_from_name(n.name), n.protocol) << n.name;
    if (!n.alias) {
      EXPECT_EQ(n.name, to_string(n.protocol));
      ++canonical;
    }
  }
  EXPECT_EQ(canonical, kProtocolCount);
}

TEST(FlightGearNative, IngestPublishesAndCountsErrors) {
  StateStore store;
  const SourceId src = store.add_source({"fgfs-native", 0, 0.0});
  Ingest in(store, Protocol::kFlightGearNative, src);
  in.datagram(handmade(), Clock::now());
  auto s = store.snapshot(Clock::now());
  EXPECT_EQ(s.sources[src].counters.messages, 1u);
  EXPECT_EQ(s.sources[src].counters.decode_errors, 0u);
  EXPECT_EQ(s[ValueId::kLatitude].quality, Quality::kValid);
  EXPECT_NEAR(s[ValueId::kLatitude].value, 21.98, 1e-9);
  EXPECT_NEAR(s[ValueId::kLongitude].value, -159.34, 1e-9);
  EXPECT_NEAR(s[ValueId::kHeading].value, 270.0, 1e-4);
  // FlightGear sends beta = 0 and ground-relative "air-mass" velocities: not published.
  EXPECT_EQ(s[ValueId::kTrueAirspeed].quality, Quality::kNeverReceived);
  EXPECT_EQ(s[ValueId::kSideslip].quality, Quality::kNeverReceived);
  EXPECT_NEAR(s[ValueId::kAngleOfAttack].value, 4.0, 1e-5);
  EXPECT_NEAR(s[ValueId::kIndicatedAirspeed].value, 95.0, 1e-9);
  EXPECT_NEAR(s[ValueId::kVerticalSpeed].value, -480.0, 1e-3);
  EXPECT_NEAR(s[ValueId::kRadioHeight].value, 984.25, 0.01);
  EXPECT_EQ(s[ValueId::kRadioHeight].quality, Quality::kValid);

  auto bad = handmade();
  bad.resize(200);
  in.datagram(bad, Clock::now());
  put32(bad = handmade(), 0, 23);
  in.datagram(bad, Clock::now());
  s = store.snapshot(Clock::now());
  EXPECT_EQ(errors_of(s, src, DecodeError::kTooShort), 1u);
  EXPECT_EQ(errors_of(s, src, DecodeError::kBadVersion), 1u);
  EXPECT_EQ(s.sources[src].counters.decode_errors, 2u);
  EXPECT_EQ(s.sources[src].counters.messages, 1u);
}

TEST(FlightGearNative, HighAboveGroundRadioHeightIsNoDataNotAnError) {
  StateStore store;
  const SourceId src = store.add_source({"fgfs-native", 0, 0.0});
  Ingest in(store, Protocol::kFlightGearNative, src);
  auto b = handmade();
  putf(b, 32, 9000.0f);  // 29,500 ft above ground: beyond any radio altimeter
  in.datagram(b, Clock::now());
  auto s = store.snapshot(Clock::now());
  EXPECT_EQ(s[ValueId::kRadioHeight].quality, Quality::kInvalid);
  EXPECT_EQ(errors_of(s, src, DecodeError::kOutOfRange), 0u);
  EXPECT_EQ(s[ValueId::kLatitude].quality, Quality::kValid);
}

namespace {
constexpr SourceId kIngestedSource = 1;  // the first source after "local"
// The snapshot after one datagram through Ingest into a fresh store.
StateSnapshot ingested(const std::vector<std::uint8_t>& datagram) {
  StateStore store;
  const SourceId src = store.add_source({"fgfs-native", 0, 0.0});
  Ingest in(store, Protocol::kFlightGearNative, src);
  in.datagram(datagram, Clock::now());
  return store.snapshot(Clock::now());
}
}  // namespace

// Per-field validity (docs/protocols/README.md): one bad field invalidates
// only the value made from it, counted; the rest of the datagram is valid.
TEST(FlightGearNative, NanFieldInvalidatesOnlyItsOwnValue) {
  auto b = handmade();
  putf(b, 44, std::numeric_limits<float>::infinity());  // psi
  auto d = flightgear_native_decode(b);
  ASSERT_TRUE(d.ok()) << d.error().detail;
  EXPECT_EQ(d->non_finite_fields, 1u);

  const auto s = ingested(b);
  const SourceId src = kIngestedSource;
  EXPECT_EQ(s[ValueId::kHeading].quality, Quality::kInvalid);
  EXPECT_EQ(s[ValueId::kHeading].value, 0.0);  // the store never holds a NaN
  for (ValueId id : {ValueId::kLatitude, ValueId::kLongitude, ValueId::kAltitudeMsl, ValueId::kPitch, ValueId::kRoll,
                     ValueId::kIndicatedAirspeed, ValueId::kGroundSpeed, ValueId::kTrack, ValueId::kRadioHeight}) {
    EXPECT_EQ(s[id].quality, Quality::kValid) << value_info(id).name;
  }
  EXPECT_NEAR(s[ValueId::kLatitude].value, 21.98, 1e-9);
  EXPECT_EQ(s.sources[src].counters.messages, 1u);
  EXPECT_EQ(errors_of(s, src, DecodeError::kNonFinite), 1u);
  EXPECT_EQ(s.sources[src].counters.range_errors, 1u);
}

TEST(FlightGearNative, NanPositionInvalidatesThePositionNotTheAttitude) {
  auto b = handmade();
  putd(b, 16, std::numeric_limits<double>::quiet_NaN());  // latitude
  putf(b, 32, std::numeric_limits<float>::quiet_NaN());   // agl: a NaN is an error, not "unknown"
  const auto s = ingested(b);
  const SourceId src = kIngestedSource;
  EXPECT_EQ(s[ValueId::kLatitude].quality, Quality::kInvalid);
  EXPECT_EQ(s[ValueId::kRadioHeight].quality, Quality::kInvalid);
  EXPECT_EQ(s[ValueId::kLongitude].quality, Quality::kValid);
  EXPECT_EQ(s[ValueId::kPitch].quality, Quality::kValid);
  EXPECT_NEAR(s[ValueId::kRoll].value, 10.0, 1e-5);
  EXPECT_EQ(errors_of(s, src, DecodeError::kNonFinite), 1u);  // once per datagram and kind
  EXPECT_EQ(s.sources[src].counters.range_errors, 2u);        // once per value
  EXPECT_EQ(s.sources[src].counters.decode_errors, 1u);
}

TEST(FlightGearNative, BadVelocityInvalidatesGroundSpeedAndTrack) {
  auto b = handmade();
  putf(b, 80, std::numeric_limits<float>::quiet_NaN());  // v_east
  const auto s = ingested(b);
  const SourceId src = kIngestedSource;
  EXPECT_EQ(s[ValueId::kGroundSpeed].quality, Quality::kInvalid);
  EXPECT_EQ(s[ValueId::kTrack].quality, Quality::kInvalid);  // not silently left out
  EXPECT_EQ(s[ValueId::kHeading].quality, Quality::kValid);
  EXPECT_EQ(s.sources[src].counters.range_errors, 2u);
}

TEST(FlightGearNative, LatitudeBeyondThePoleIsInvalidTheRestValid) {
  auto b = handmade();
  putd(b, 16, 2.0);  // radians: beyond the pole (a degrees value sent by mistake)
  const auto s = ingested(b);
  const SourceId src = kIngestedSource;
  EXPECT_EQ(s[ValueId::kLatitude].quality, Quality::kInvalid);
  EXPECT_NEAR(s[ValueId::kLatitude].value, 2.0 * 180 / kPi, 1e-9);  // kept as received for svs monitor
  EXPECT_EQ(s[ValueId::kHeading].quality, Quality::kValid);
  EXPECT_EQ(errors_of(s, src, DecodeError::kOutOfRange), 1u);
}

TEST(FlightGearNative, NanInAFieldTheDisplayDoesNotReadIsIgnored) {
  auto b = handmade();
  putf(b, 56, std::numeric_limits<float>::quiet_NaN());   // phidot
  putf(b, 364, std::numeric_limits<float>::quiet_NaN());  // visibility
  auto d = flightgear_native_decode(b);
  ASSERT_TRUE(d.ok()) << d.error().detail;
  EXPECT_EQ(d->non_finite_fields, 0u);
  const auto s = ingested(b);
  const SourceId src = kIngestedSource;
  EXPECT_EQ(s.sources[src].counters.decode_errors, 0u);
  EXPECT_EQ(s.sources[src].counters.range_errors, 0u);
  EXPECT_EQ(s[ValueId::kRoll].quality, Quality::kValid);
}

namespace {
// "WALL_TIME PROTOCOL HEX" lines of tests/datalink/data/flightgear-2020.3-frozen.cap.
std::vector<std::uint8_t> captured(const std::string& protocol) {
  const std::string path = std::string(SVS_SOURCE_DIR) + "/tests/datalink/data/flightgear-2020.3-frozen.cap";
  FILE* f = std::fopen(path.c_str(), "r");
  if (!f) return {};
  std::vector<std::uint8_t> out;
  char t[64], p[32];
  static char hex[4096];
  char line[5000];
  while (std::fgets(line, sizeof line, f)) {
    if (line[0] == '#') continue;
    if (std::sscanf(line, "%63s %31s %4095s", t, p, hex) == 3 && protocol == p) {
      for (std::size_t i = 0; hex[i] && hex[i + 1]; i += 2) {
        const char b[3] = {hex[i], hex[i + 1], 0};
        out.push_back(static_cast<std::uint8_t>(std::strtoul(b, nullptr, 16)));
      }
      break;
    }
  }
  std::fclose(f);
  return out;
}
}  // namespace

// Real datagrams from FlightGear 2020.3.16 (scripts/flightgear-e2e.sh, sim
// frozen) against FlightGear's own property values at that moment
// (tests/datalink/data/flightgear-2020.3-frozen.props).
TEST(FlightGearReal, NativeDatagramMatchesFlightGearsProperties) {
  const auto b = captured("fgfs-native");
  ASSERT_EQ(b.size(), kFgNetFdmSize);
  auto d = flightgear_native_decode(b);
  ASSERT_TRUE(d.ok()) << d.error().detail;
  const auto s = flightgear_native_state(*d);
  EXPECT_NEAR(s.lat_deg, 21.97428339, 2e-6);  // the FDM's position, ~0.1 m from /position/*
  EXPECT_NEAR(s.lon_deg, -159.3392618, 2e-6);
  EXPECT_NEAR(s.alt_ft_msl, 3001.697022, 1e-3);
  ASSERT_TRUE(s.agl_ft.has_value());
  EXPECT_NEAR(*s.agl_ft, 2884.658152, 1e-2);
  EXPECT_NEAR(s.pitch_deg, -3.161987541, 1e-5);
  EXPECT_NEAR(s.roll_deg, -23.27363328, 1e-5);
  EXPECT_NEAR(s.heading_true_deg, 24.7276005, 1e-5);
  EXPECT_NEAR(s.aoa_deg, 0.5460100571, 1e-5);
  EXPECT_NEAR(s.cas_kt, 72.4889225, 1e-4);
  EXPECT_NEAR(s.ground_speed_kt, 75.23924938, 1e-3);
  EXPECT_NEAR(s.vertical_speed_fpm, -9.520932995 * 60, 1e-2);
  ASSERT_TRUE(s.track_deg.has_value());
  EXPECT_NEAR(*s.track_deg, 31.09978204, 0.05);
  EXPECT_EQ(s.sideslip_deg, 0.0);  // FlightGear sends beta = 0 (property: -1.515 deg)
}

TEST(FlightGearReal, GenericLineMatchesFlightGearsProperties) {
  const auto b = captured("fgfs");
  ASSERT_FALSE(b.empty());
  auto f = flightgear_decode(b);
  ASSERT_TRUE(f.ok()) << f.error().detail;
  EXPECT_NEAR(f->lat_deg, 21.97428339, 1e-8);
  EXPECT_NEAR(f->lon_deg, -159.3392618, 1e-7);
  EXPECT_NEAR(f->alt_ft_msl, 3001.697022, 0.01);
  EXPECT_NEAR(f->pitch_deg, -3.161987541, 1e-3);
  EXPECT_NEAR(f->roll_deg, -23.27363328, 1e-3);
  EXPECT_NEAR(f->heading_true_deg, 24.7276005, 1e-3);
  EXPECT_NEAR(f->sideslip_deg, -1.515338706, 1e-3);
  EXPECT_NEAR(f->tas_kt, 76.07711329, 0.05);
  EXPECT_NEAR(f->baro_hpa, 1013.207481, 0.01);
}
