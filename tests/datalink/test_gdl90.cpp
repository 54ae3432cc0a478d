#include <gtest/gtest.h>

#include "svs/datalink/gdl90.h"

using namespace svs::datalink;

namespace {
std::vector<std::uint8_t> unframe_ok(const std::vector<std::uint8_t>& framed) {
  auto slices = gdl90_split(framed);
  EXPECT_EQ(slices.size(), 1u);
  EXPECT_TRUE(slices[0].delimited);
  auto raw = gdl90_unframe(slices[0].bytes);
  EXPECT_TRUE(raw.ok()) << (raw ? "" : raw.error().detail);
  return raw ? raw.value() : std::vector<std::uint8_t>{};
}

Gdl90Traffic sample_ownship() {
  Gdl90Traffic t;
  t.ownship = true;
  t.address = 0xABCDEF;
  t.lat_deg = 44.90708;
  t.lon_deg = -122.99488;
  t.pressure_altitude_ft = 5000;
  t.airborne = true;
  t.track_type = 1;
  t.nic = 10;
  t.nacp = 9;
  t.ground_speed_kt = 123;
  t.vertical_speed_fpm = 64;
  t.track_deg = 45.0;
  t.emitter_category = 1;
  t.callsign = "N825V";
  return t;
}
}  // namespace

TEST(Gdl90, CrcMatchesTheIcdHeartbeatVector) {
  const std::vector<std::uint8_t> msg{0x00, 0x81, 0x41, 0xDB, 0xD0, 0x08, 0x02};
  EXPECT_EQ(gdl90_crc(msg), 0x8BB3);
  const auto framed = gdl90_frame(msg);
  const std::vector<std::uint8_t> expected{0x7E, 0x00, 0x81, 0x41, 0xDB, 0xD0, 0x08, 0x02, 0xB3, 0x8B, 0x7E};
  EXPECT_EQ(framed, expected);
}

TEST(Gdl90, DecodesTheIcdHeartbeat) {
  const std::vector<std::uint8_t> framed{0x7E, 0x00, 0x81, 0x41, 0xDB, 0xD0, 0x08, 0x02, 0xB3, 0x8B, 0x7E};
  auto m = gdl90_decode_message(unframe_ok(framed));
  ASSERT_TRUE(m.ok());
  const auto& h = std::get<Gdl90Heartbeat>(*m);
  EXPECT_TRUE(h.gps_position_valid);
  EXPECT_TRUE(h.uat_initialized);
  EXPECT_TRUE(h.utc_ok);
  EXPECT_EQ(h.seconds_since_midnight, 0xD0DBu);
  EXPECT_EQ(h.uplinks_received, 1u);
  EXPECT_EQ(h.basic_long_received, 2u);
}

TEST(Gdl90, StuffsFlagAndEscapeBytesAndUnstuffsThem) {
  const std::vector<std::uint8_t> msg{0x14, 0x7E, 0x7D, 0x01};
  const auto framed = gdl90_frame(msg);
  for (std::size_t i = 1; i + 1 < framed.size(); ++i) EXPECT_NE(framed[i], 0x7E);
  EXPECT_EQ(unframe_ok(framed), msg);
}

TEST(Gdl90, RejectsFrameWithBadCrc) {
  auto framed = gdl90_frame(gdl90_encode_heartbeat({}));
  framed[3] ^= 0x01;
  auto raw = gdl90_unframe(gdl90_split(framed)[0].bytes);
  ASSERT_FALSE(raw.ok());
  EXPECT_EQ(raw.error().kind, DecodeError::kBadCrc);
}

TEST(Gdl90, RejectsBadStuffing) {
  const std::vector<std::uint8_t> trailing_escape{0x00, 0x01, 0x7D};
  EXPECT_EQ(gdl90_unframe(trailing_escape).error().kind, DecodeError::kBadStuffing);
  const std::vector<std::uint8_t> needless_escape{0x00, 0x7D, 0x21, 0x00, 0x00};
  EXPECT_EQ(gdl90_unframe(needless_escape).error().kind, DecodeError::kBadStuffing);
}

TEST(Gdl90, ReportsBytesOutsideFlagsAsFramingErrors) {
  const std::vector<std::uint8_t> no_close{0x7E, 0x00, 0x01, 0x02};
  auto s = gdl90_split(no_close);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_FALSE(s[0].delimited);
  const std::vector<std::uint8_t> no_open{0x00, 0x01, 0x7E};
  EXPECT_FALSE(gdl90_split(no_open)[0].delimited);
}

TEST(Gdl90, SplitsSeveralFramesInOneDatagram) {
  auto a = gdl90_frame(gdl90_encode_heartbeat({}));
  auto b = gdl90_frame(gdl90_encode_geo_altitude({1000.0, false, 10.0}));
  a.insert(a.end(), b.begin(), b.end());
  const auto slices = gdl90_split(a);
  ASSERT_EQ(slices.size(), 2u);
  EXPECT_TRUE(gdl90_unframe(slices[1].bytes).ok());
}

TEST(Gdl90, RoundTripsOwnshipReport) {
  const auto t = sample_ownship();
  auto m = gdl90_decode_message(unframe_ok(gdl90_frame(gdl90_encode_traffic(t))));
  ASSERT_TRUE(m.ok()) << m.error().detail;
  const auto& d = std::get<Gdl90Traffic>(*m);
  EXPECT_TRUE(d.ownship);
  EXPECT_EQ(d.address, 0xABCDEFu);
  EXPECT_NEAR(d.lat_deg, 44.90708, 180.0 / (1 << 23));
  EXPECT_NEAR(d.lon_deg, -122.99488, 180.0 / (1 << 23));
  EXPECT_DOUBLE_EQ(*d.pressure_altitude_ft, 5000.0);
  EXPECT_DOUBLE_EQ(*d.ground_speed_kt, 123.0);
  EXPECT_DOUBLE_EQ(*d.vertical_speed_fpm, 64.0);
  EXPECT_NEAR(d.track_deg, 45.0, 1.41);
  EXPECT_EQ(d.callsign, "N825V");
  EXPECT_EQ(d.nic, 10);
  EXPECT_TRUE(d.airborne);
}

TEST(Gdl90, DecodesIcdTrafficExample) {
  // GDL 90 ICD section 3.5.4 example: traffic report, address 0xAB4549, lat 44.90708,
  // lon -122.99488, 5000 ft, airborne, NIC 10 NACp 9, 123 kt, +64 fpm, track 45, "N825V".
  const std::vector<std::uint8_t> msg{0x14, 0x00, 0xAB, 0x45, 0x49, 0x1F, 0xEF, 0x15, 0xA8, 0x89, 0x78, 0x0F, 0x09,
                                      0xA9, 0x07, 0xB0, 0x01, 0x20, 0x01, 0x4E, 0x38, 0x32, 0x35, 0x56, 0x20, 0x20,
                                      0x20, 0x00};
  auto m = gdl90_decode_message(msg);
  ASSERT_TRUE(m.ok()) << m.error().detail;
  const auto& t = std::get<Gdl90Traffic>(*m);
  EXPECT_FALSE(t.ownship);
  EXPECT_EQ(t.address, 0xAB4549u);
  EXPECT_NEAR(t.lat_deg, 44.90708, 1e-4);
  EXPECT_NEAR(t.lon_deg, -122.99488, 1e-4);
  EXPECT_DOUBLE_EQ(*t.pressure_altitude_ft, 5000.0);
  EXPECT_TRUE(t.airborne);
  EXPECT_EQ(t.nic, 10);
  EXPECT_EQ(t.nacp, 9);
  EXPECT_DOUBLE_EQ(*t.ground_speed_kt, 123.0);
  EXPECT_DOUBLE_EQ(*t.vertical_speed_fpm, 64.0);
  EXPECT_NEAR(t.track_deg, 45.0, 0.01);
  EXPECT_EQ(t.callsign, "N825V");
}

TEST(Gdl90, MarksUnknownAltitudeAndVelocityAbsent) {
  auto t = sample_ownship();
  t.pressure_altitude_ft.reset();
  t.ground_speed_kt.reset();
  t.vertical_speed_fpm.reset();
  auto m = gdl90_decode_message(gdl90_encode_traffic(t));
  ASSERT_TRUE(m.ok());
  const auto& d = std::get<Gdl90Traffic>(*m);
  EXPECT_FALSE(d.pressure_altitude_ft);
  EXPECT_FALSE(d.ground_speed_kt);
  EXPECT_FALSE(d.vertical_speed_fpm);
}

TEST(Gdl90, RejectsShortAndLongMessages) {
  auto msg = gdl90_encode_traffic(sample_ownship());
  auto shorter = msg;
  shorter.pop_back();
  EXPECT_EQ(gdl90_decode_message(shorter).error().kind, DecodeError::kTooShort);
  auto longer = msg;
  longer.push_back(0);
  EXPECT_EQ(gdl90_decode_message(longer).error().kind, DecodeError::kTooLong);
  EXPECT_EQ(gdl90_decode_message(std::vector<std::uint8_t>{}).error().kind, DecodeError::kTooShort);
  EXPECT_EQ(gdl90_decode_message(std::vector<std::uint8_t>{0x00, 1, 2}).error().kind, DecodeError::kTooShort);
}

TEST(Gdl90, RejectsUnknownMessageId) {
  EXPECT_EQ(gdl90_decode_message(std::vector<std::uint8_t>{0x42, 0, 0}).error().kind, DecodeError::kUnknownId);
  EXPECT_EQ(gdl90_decode_message(std::vector<std::uint8_t>{0x65, 0x09, 0}).error().kind, DecodeError::kUnknownId);
}

// Per-field validity: a latitude beyond the pole or a reserved vertical-velocity
// code does not reject the report; Ingest invalidates those fields
// (test_ingest.cpp, Ingest.Gdl90OwnshipBadFieldsInvalidateOnlyThemselves).
TEST(Gdl90, ReturnsLatitudeBeyondThePoleAsDecoded) {
  auto msg = gdl90_encode_traffic(sample_ownship());
  msg[5] = 0x7F; msg[6] = 0xFF; msg[7] = 0xFF;  // +180 deg
  auto m = gdl90_decode_message(msg);
  ASSERT_TRUE(m.ok()) << m.error().detail;
  EXPECT_GT(std::get<Gdl90Traffic>(*m).lat_deg, 179.9);
}

TEST(Gdl90, MarksAReservedVerticalVelocityCodeAndKeepsTheReport) {
  auto msg = gdl90_encode_traffic(sample_ownship());
  msg[15] = static_cast<std::uint8_t>((msg[15] & 0xF0) | 0x02);
  msg[16] = 0x00;  // 0x200 = 512 > 510: reserved
  auto m = gdl90_decode_message(msg);
  ASSERT_TRUE(m.ok()) << m.error().detail;
  const auto& t = std::get<Gdl90Traffic>(*m);
  EXPECT_TRUE(t.vertical_speed_reserved);
  EXPECT_FALSE(t.vertical_speed_fpm);
  EXPECT_TRUE(t.ground_speed_kt);
}

TEST(Gdl90, DecodesGeometricAltitude) {
  auto m = gdl90_decode_message(gdl90_encode_geo_altitude({-125.0, true, 50.0}));
  ASSERT_TRUE(m.ok());
  const auto& g = std::get<Gdl90GeoAltitude>(*m);
  EXPECT_DOUBLE_EQ(g.height_ellipsoid_ft, -125.0);
  EXPECT_TRUE(g.vertical_warning);
  EXPECT_DOUBLE_EQ(*g.vfom_m, 50.0);
}

TEST(Gdl90, DecodesUplinkPayloadAndTime) {
  Gdl90Uplink u;
  u.time_of_reception_80ns = 0x123456;
  u.payload[0] = 0xAA;
  u.payload[431] = 0x55;
  auto m = gdl90_decode_message(unframe_ok(gdl90_frame(gdl90_encode_uplink(u))));
  ASSERT_TRUE(m.ok());
  const auto& d = std::get<Gdl90Uplink>(*m);
  EXPECT_EQ(*d.time_of_reception_80ns, 0x123456u);
  EXPECT_EQ(d.payload[0], 0xAA);
  EXPECT_EQ(d.payload[431], 0x55);
}

TEST(ForeFlight, DecodesAhrsWithInvalidMarkers) {
  ForeFlightAhrs a;
  a.roll_deg = -12.3;
  a.pitch_deg = 4.5;
  a.heading_deg = 271.2;
  a.heading_magnetic = true;
  a.ias_kt = 110;
  auto m = gdl90_decode_message(gdl90_encode_foreflight_ahrs(a));
  ASSERT_TRUE(m.ok()) << m.error().detail;
  const auto& d = std::get<ForeFlightAhrs>(*m);
  EXPECT_NEAR(*d.roll_deg, -12.3, 1e-9);
  EXPECT_NEAR(*d.pitch_deg, 4.5, 1e-9);
  EXPECT_NEAR(*d.heading_deg, 271.2, 1e-9);
  EXPECT_TRUE(d.heading_magnetic);
  EXPECT_DOUBLE_EQ(*d.ias_kt, 110.0);
  EXPECT_FALSE(d.tas_kt);  // 0xFFFF
}

TEST(ForeFlight, ReturnsRollBeyond180AsDecodedForTheRangeCheck) {
  auto msg = gdl90_encode_foreflight_ahrs({});
  msg[2] = 0x07; msg[3] = 0x09;  // 1801 tenths
  auto m = gdl90_decode_message(msg);
  ASSERT_TRUE(m.ok()) << m.error().detail;
  EXPECT_NEAR(*std::get<ForeFlightAhrs>(*m).roll_deg, 180.1, 1e-9);
}

TEST(ForeFlight, DecodesIdMessage) {
  ForeFlightId id{1, 0x0102030405060708ULL, "SVS", "SVS test device", 1};
  auto m = gdl90_decode_message(gdl90_encode_foreflight_id(id));
  ASSERT_TRUE(m.ok()) << m.error().detail;
  const auto& d = std::get<ForeFlightId>(*m);
  EXPECT_EQ(d.serial, 0x0102030405060708ULL);
  EXPECT_EQ(d.name, "SVS");
  EXPECT_EQ(d.long_name, "SVS test device");
  auto bad = gdl90_encode_foreflight_id(id);
  bad[2] = 2;
  EXPECT_EQ(gdl90_decode_message(bad).error().kind, DecodeError::kBadVersion);
}
