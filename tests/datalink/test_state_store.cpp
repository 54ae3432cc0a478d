#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "svs/datalink/state_store.h"

using namespace svs;
using namespace svs::datalink;
using namespace std::chrono_literals;

TEST(StateStore, ReportsNeverReceivedBeforeAnyPublish) {
  StateStore store;
  const auto s = store.snapshot(Clock::now());
  EXPECT_EQ(s.position.quality, Quality::kNeverReceived);
  EXPECT_EQ(s.attitude.quality, Quality::kNeverReceived);
  EXPECT_EQ(s[ValueId::kPitch].selection, Selection::kNone);
  EXPECT_FALSE(s.attitude.usable());
}

TEST(StateStore, MarksAttitudeStaleAfterTwoPeriods) {
  StateStore store;  // AHRS nominal 50 Hz: stale after 40 ms
  const TimePoint t0 = Clock::now();
  store.publish_attitude({90.0, -5.0, 10.0}, t0, t0);
  store.publish_position({22.1, -159.6, 6000.0}, t0, t0);
  auto fresh = store.snapshot(t0 + 30ms);
  EXPECT_EQ(fresh.attitude.quality, Quality::kValid);
  EXPECT_DOUBLE_EQ(fresh.attitude.value.roll_deg, 10.0);
  EXPECT_NEAR(fresh.attitude.age_s, 0.030, 1e-9);
  auto old = store.snapshot(t0 + 50ms);
  EXPECT_EQ(old.attitude.quality, Quality::kStale);
  EXPECT_EQ(old[ValueId::kPitch].freshness_limit_s, 0.04);
  EXPECT_EQ(store.snapshot(t0 + 150ms).position.quality, Quality::kValid);  // altitude 0.2 s, lat/lon 0.4 s
  EXPECT_EQ(store.snapshot(t0 + 450ms).position.quality, Quality::kStale);
}

TEST(StateStore, FreshnessLimitIsConfigurablePerValue) {
  FreshnessLimits limits;
  limits.set(ValueId::kPitch, 1.0);
  StateStore store(limits);
  const TimePoint t0 = Clock::now();
  store.publish_attitude({0, 1, 2}, t0, t0);
  const auto s = store.snapshot(t0 + 500ms);
  EXPECT_EQ(s[ValueId::kPitch].quality, Quality::kValid);
  EXPECT_EQ(s[ValueId::kRoll].quality, Quality::kStale);
  EXPECT_EQ(s.attitude.quality, Quality::kStale);  // worst component
}

TEST(StateStore, SourceDeclaredPeriodSetsItsDefaultLimit) {
  StateStore store;
  const SourceId gdl = store.add_source({"gdl90:4000", 1, 0.2});  // ForeFlight AHRS at 5 Hz
  const TimePoint t0 = Clock::now();
  const Sample s[] = {{ValueId::kPitch, 3.0}};
  store.publish(gdl, s, t0);
  EXPECT_EQ(store.snapshot(t0 + 300ms)[ValueId::kPitch].quality, Quality::kValid);
  EXPECT_EQ(store.snapshot(t0 + 500ms)[ValueId::kPitch].quality, Quality::kStale);
}

TEST(StateStore, KeepsFailedQualityFromTheSource) {
  StateStore store;
  const TimePoint t0 = Clock::now();
  store.publish_attitude({0, 0, 0}, t0, t0, Quality::kFailed);
  EXPECT_EQ(store.snapshot(t0 + 10s).attitude.quality, Quality::kFailed);  // never "stale" over failed
}

TEST(StateStore, PrefersHigherPrioritySourceAndRecordsTheChoice) {
  StateStore store;
  const SourceId can = store.add_source({"canaerospace:can0", 10, 0.0});
  const SourceId gdl = store.add_source({"gdl90:4000", 5, 0.2});
  const TimePoint t0 = Clock::now();
  const Sample from_gdl[] = {{ValueId::kRoll, 20.0}};
  const Sample from_can[] = {{ValueId::kRoll, 21.0}};
  store.publish(gdl, from_gdl, t0);
  store.publish(can, from_can, t0);
  auto s = store.snapshot(t0 + 10ms);
  EXPECT_EQ(s[ValueId::kRoll].source, can);
  EXPECT_DOUBLE_EQ(s[ValueId::kRoll].value, 21.0);
  EXPECT_EQ(s[ValueId::kRoll].selection, Selection::kHighestPriority);
  EXPECT_EQ(s[ValueId::kRoll].candidates, 2);
  // CAN goes stale (40 ms); GDL90 (limit 0.4 s) takes over, recorded as a fallback.
  store.publish(gdl, from_gdl, t0 + 90ms);
  s = store.snapshot(t0 + 100ms);
  EXPECT_EQ(s[ValueId::kRoll].source, gdl);
  EXPECT_EQ(s[ValueId::kRoll].selection, Selection::kFallback);
  EXPECT_EQ(s[ValueId::kRoll].quality, Quality::kValid);
  EXPECT_EQ(s[ValueId::kRoll].source_switches, 1u);
}

TEST(StateStore, ShowsBestInvalidSourceWhenNoneIsValid) {
  StateStore store;
  const SourceId a = store.add_source({"a", 10, 0.0});
  const SourceId b = store.add_source({"b", 1, 0.0});
  const TimePoint t0 = Clock::now();
  const Sample failed[] = {{ValueId::kPitch, 0.0, Quality::kFailed}};
  const Sample invalid[] = {{ValueId::kPitch, 100.0, Quality::kInvalid}};
  store.publish(a, failed, t0);
  store.publish(b, invalid, t0);
  const auto s = store.snapshot(t0);
  EXPECT_EQ(s[ValueId::kPitch].source, a);
  EXPECT_EQ(s[ValueId::kPitch].quality, Quality::kFailed);
  EXPECT_EQ(s[ValueId::kPitch].selection, Selection::kBestOfInvalid);
}

TEST(StateStore, CarriesSourceTimeAndReceiveTime) {
  StateStore store;
  const SourceId src = store.add_source({"x", 0, 0.0});
  const TimePoint t0 = Clock::now();
  const Sample s[] = {{ValueId::kLatitude, 47.0, Quality::kValid, t0 - 5ms}};
  store.publish(src, s, t0);
  const auto snap = store.snapshot(t0 + 1ms);
  ASSERT_TRUE(snap[ValueId::kLatitude].source_time.has_value());
  EXPECT_EQ(*snap[ValueId::kLatitude].source_time, t0 - 5ms);
  EXPECT_EQ(snap[ValueId::kLatitude].receive_time, t0);
}

TEST(StateStore, SnapshotIsACopyUnaffectedByLaterPublishes) {
  StateStore store;
  const TimePoint t0 = Clock::now();
  store.publish_position({1.0, 2.0, 3.0}, t0, t0);
  const auto before = store.snapshot(t0);
  store.publish_position({4.0, 5.0, 6.0}, t0, t0);
  EXPECT_DOUBLE_EQ(before.position.value.lat_deg, 1.0);
  EXPECT_DOUBLE_EQ(store.snapshot(t0).position.value.lat_deg, 4.0);
}

TEST(StateStore, SnapshotNeverSeesHalfAMessage) {
  // A publisher writes lat = lon = k together; a reader must never see them differ.
  StateStore store;
  const SourceId src = store.add_source({"writer", 0, 0.0});
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    for (int k = 0; !stop.load(); ++k) {
      const double v = k % 80;
      const Sample s[] = {{ValueId::kLatitude, v}, {ValueId::kLongitude, v}};
      store.publish(src, s, Clock::now());
    }
  });
  int torn = 0;
  for (int i = 0; i < 20000; ++i) {
    const auto snap = store.snapshot(Clock::now());
    if (snap[ValueId::kLatitude].value != snap[ValueId::kLongitude].value) ++torn;
  }
  stop = true;
  writer.join();
  EXPECT_EQ(torn, 0);
}

TEST(StateStore, CountsErrorsByKindPerSource) {
  StateStore store;
  const SourceId src = store.add_source({"x", 0, 0.0});
  store.count_error(src, DecodeError::kBadCrc);
  store.count_error(src, DecodeError::kBadCrc);
  store.count_drops(src, 3);
  const auto s = store.snapshot(Clock::now());
  EXPECT_EQ(s.sources[src].counters.decode_errors, 2u);
  EXPECT_EQ(s.sources[src].counters.errors_by_kind[static_cast<std::size_t>(DecodeError::kBadCrc)], 2u);
  EXPECT_EQ(s.sources[src].counters.drops, 3u);
}

#include "svs/datalink/discretes.h"

TEST(Debouncer, FollowsALevelOnlyAfterItHeldForTheDebounceTime) {
  Debouncer d(0.02);
  const TimePoint t0 = Clock::now();
  EXPECT_FALSE(d.update(false, t0));
  EXPECT_FALSE(d.update(true, t0 + 5ms));   // bounce
  EXPECT_FALSE(d.update(false, t0 + 8ms));
  EXPECT_FALSE(d.update(true, t0 + 10ms));
  EXPECT_FALSE(d.update(true, t0 + 25ms));  // held 15 ms
  EXPECT_TRUE(d.update(true, t0 + 31ms));   // held 21 ms
  EXPECT_TRUE(d.update(false, t0 + 40ms));
  EXPECT_FALSE(d.update(false, t0 + 61ms));
}
