#include <gtest/gtest.h>

#include "svs/datalink/canfix.h"
#include "svs/datalink/flightgear.h"
#include "svs/datalink/gdl90.h"
#include "svs/datalink/ingest.h"
#include "svs/datalink/xplane.h"

using namespace svs;
using namespace svs::datalink;

namespace {
std::uint64_t errors_of(const StateSnapshot& s, SourceId id, DecodeError kind) {
  return s.sources[id].counters.errors_by_kind[static_cast<std::size_t>(kind)];
}
}  // namespace

TEST(Ingest, Gdl90OwnshipAndAhrsReachTheStore) {
  StateStore store;
  const SourceId src = store.add_source({"gdl90:4000", 1, 0.0});
  Ingest in(store, Protocol::kGdl90, src);
  Gdl90Traffic t;
  t.ownship = true;
  t.lat_deg = 22.1;
  t.lon_deg = -159.6;
  t.nic = 8;
  t.pressure_altitude_ft = 6000;
  t.ground_speed_kt = 120;
  t.track_type = 1;
  t.track_deg = 90;
  ForeFlightAhrs a;
  a.roll_deg = 10;
  a.pitch_deg = -2;
  a.heading_deg = 91;
  auto d = gdl90_frame(gdl90_encode_traffic(t));
  auto d2 = gdl90_frame(gdl90_encode_foreflight_ahrs(a));
  d.insert(d.end(), d2.begin(), d2.end());
  const TimePoint now = Clock::now();
  in.datagram(d, now);
  const auto s = store.snapshot(now);
  EXPECT_EQ(s.sources[src].counters.messages, 2u);
  EXPECT_EQ(s.sources[src].counters.decode_errors, 0u);
  EXPECT_NEAR(s.position.value.lat_deg, 22.1, 1e-4);
  EXPECT_DOUBLE_EQ(s.position.value.altitude_ft_msl, 6000.0);  // pressure altitude stands in
  EXPECT_EQ(s.position.quality, Quality::kValid);
  EXPECT_DOUBLE_EQ(s.attitude.value.roll_deg, 10.0);
  EXPECT_DOUBLE_EQ(s[ValueId::kTrack].value, 90.0);
}

TEST(Ingest, CountsEachMalformedGdl90FrameByKind) {
  StateStore store;
  const SourceId src = store.add_source({"gdl90", 0, 0.0});
  Ingest in(store, Protocol::kGdl90, src);
  auto bad_crc = gdl90_frame(gdl90_encode_heartbeat({}));
  bad_crc[2] ^= 0xFF;
  in.datagram(bad_crc, Clock::now());
  in.datagram(std::vector<std::uint8_t>{0x7E, 0x00, 0x7D, 0x7E}, Clock::now());
  in.datagram(gdl90_frame(std::vector<std::uint8_t>{0x33, 1, 2}), Clock::now());
  in.datagram(std::vector<std::uint8_t>{0x7E, 0x00, 0x01}, Clock::now());
  const auto s = store.snapshot(Clock::now());
  EXPECT_EQ(errors_of(s, src, DecodeError::kBadCrc), 1u);
  EXPECT_EQ(errors_of(s, src, DecodeError::kBadStuffing), 1u);
  EXPECT_EQ(errors_of(s, src, DecodeError::kUnknownId), 1u);
  EXPECT_EQ(errors_of(s, src, DecodeError::kBadFraming), 1u);
  EXPECT_EQ(s.sources[src].counters.decode_errors, 4u);
  EXPECT_EQ(s.sources[src].counters.messages, 0u);
}

TEST(Ingest, RangeCheckMarksValueInvalidAndCountsIt) {
  StateStore store;
  const SourceId src = store.add_source({"fgfs", 0, 0.0});
  Ingest in(store, Protocol::kFlightGear, src);
  FlightGearData f{};
  f.lat_deg = 22;
  f.baro_hpa = 1013.25;
  f.pitch_deg = 95;  // beyond +-90
  const std::string line = flightgear_encode(f);
  in.datagram({reinterpret_cast<const std::uint8_t*>(line.data()), line.size()}, Clock::now());
  const auto s = store.snapshot(Clock::now());
  EXPECT_EQ(s[ValueId::kPitch].quality, Quality::kInvalid);
  EXPECT_EQ(s[ValueId::kLatitude].quality, Quality::kValid);
  EXPECT_EQ(errors_of(s, src, DecodeError::kOutOfRange), 1u);
}

TEST(Ingest, FlightGearPublishesTrueAirspeedAndBaroSetting) {
  StateStore store;
  const SourceId src = store.add_source({"fgfs", 0, 0.0});
  Ingest in(store, Protocol::kFlightGear, src);
  FlightGearData f{};
  f.lat_deg = 22;
  f.lon_deg = -159.5;
  f.agl_ft = 12000;  // above the radio altimeter's range: no computed data, not an error
  f.ias_kt = 100;
  f.tas_kt = 112.5;
  f.baro_hpa = 1009.25;
  const std::string line = flightgear_encode(f);
  in.datagram({reinterpret_cast<const std::uint8_t*>(line.data()), line.size()}, Clock::now());
  const auto s = store.snapshot(Clock::now());
  EXPECT_EQ(s[ValueId::kTrueAirspeed].quality, Quality::kValid);
  EXPECT_DOUBLE_EQ(s[ValueId::kTrueAirspeed].value, 112.5);
  EXPECT_EQ(s[ValueId::kBaroSetting].quality, Quality::kValid);
  EXPECT_DOUBLE_EQ(s[ValueId::kBaroSetting].value, 1009.25);
  EXPECT_EQ(s[ValueId::kRadioHeight].quality, Quality::kInvalid);
  EXPECT_EQ(errors_of(s, src, DecodeError::kOutOfRange), 0u);
  EXPECT_EQ(s.sources[src].counters.decode_errors, 0u);
}

TEST(Ingest, CanAerospaceCountsMessageCodeGapsAndRepeats) {
  StateStore store;
  const SourceId src = store.add_source({"can", 0, 0.0});
  Ingest in(store, Protocol::kCanAerospace, src);
  for (int code : {0, 1, 1, 5}) in.can_frame(canas_encode_float(311, 1, static_cast<std::uint8_t>(code), 3.0), Clock::now());
  const auto s = store.snapshot(Clock::now());
  EXPECT_EQ(s.sources[src].counters.sequence_repeats, 1u);
  EXPECT_EQ(s.sources[src].counters.sequence_gaps, 3u);
  EXPECT_NEAR(s[ValueId::kPitch].value, 3.0, 1e-6);
}

TEST(Ingest, CanFixFailureFlagReachesTheStoreAsFailed) {
  StateStore store;
  const SourceId src = store.add_source({"canfix", 0, 0.0});
  Ingest in(store, Protocol::kCanFix, src);
  in.can_frame(canfix_encode(385, 1, 12.0, false, true), Clock::now());
  EXPECT_EQ(store.snapshot(Clock::now())[ValueId::kRoll].quality, Quality::kFailed);
}

TEST(Ingest, WeatherProductReachesTheStoreWhenComplete) {
  StateStore store;
  const SourceId src = store.add_source({"weather", 0, 0.0});
  Ingest in(store, Protocol::kWeather, src);
  HazardSet set;
  set.sequence = 9;
  set.cells.push_back({1, 0, 10000, 4, HazardTrend::kSteady, {{1, 1}, {1, 2}, {2, 2}}});
  for (const auto& d : weather_encode_hazards(set)) in.datagram(d, Clock::now());
  const auto s = store.snapshot(Clock::now());
  ASSERT_TRUE(s.hazards);
  EXPECT_EQ(s.hazards->sequence, 9);
  EXPECT_EQ(s.hazards->cells.size(), 1u);
}
