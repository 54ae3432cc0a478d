#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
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

TEST(StateStore, MarksAttitudeStaleAfterTwoAndAHalfPeriodsPlusTheAllowance) {
  StateStore store;  // AHRS nominal 50 Hz: 2.5 x 20 ms + 100 ms = 150 ms
  const TimePoint t0 = Clock::now();
  store.publish_attitude({90.0, -5.0, 10.0}, t0, t0);
  store.publish_position({22.1, -159.6, 6000.0}, t0, t0);
  auto fresh = store.snapshot(t0 + 140ms);
  EXPECT_EQ(fresh.attitude.quality, Quality::kValid);  // held: the last valid value, still valid
  EXPECT_DOUBLE_EQ(fresh.attitude.value.roll_deg, 10.0);
  EXPECT_NEAR(fresh.attitude.age_s, 0.140, 1e-9);
  auto old = store.snapshot(t0 + 160ms);
  EXPECT_EQ(old.attitude.quality, Quality::kStale);
  EXPECT_NEAR(old[ValueId::kPitch].freshness_limit_s, 0.15, 1e-12);
  EXPECT_EQ(store.snapshot(t0 + 300ms).position.quality, Quality::kValid);  // altitude 0.35 s, lat/lon 0.6 s
  EXPECT_EQ(store.snapshot(t0 + 400ms).position.quality, Quality::kStale);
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

TEST(StateStore, FreshnessLimitPerProtocolAndItsPrecedence) {
  FreshnessLimits limits;
  limits.set(Protocol::kXPlane, 2.0);
  limits.set(ValueId::kRoll, 0.5);  // a value's own limit wins over its source's
  limits.periods = 3.0;
  limits.allowance_s = 0.0;
  StateStore store(limits);
  const SourceId xp = store.add_source({"xplane:49003", 20, 0.05, Protocol::kXPlane});
  const SourceId fg = store.add_source({"fgfs:5500", 20, 0.1, Protocol::kFlightGear});
  const TimePoint t0 = Clock::now();
  const Sample att[] = {{ValueId::kPitch, 1.0}, {ValueId::kRoll, 2.0}};
  store.publish(xp, att, t0);
  const Sample alt[] = {{ValueId::kAltitudeMsl, 5000.0}};
  store.publish(fg, alt, t0);
  const auto s = store.snapshot(t0 + 1s);
  EXPECT_EQ(s[ValueId::kPitch].quality, Quality::kValid);
  EXPECT_DOUBLE_EQ(s[ValueId::kPitch].freshness_limit_s, 2.0);
  EXPECT_EQ(s[ValueId::kRoll].quality, Quality::kStale);
  EXPECT_DOUBLE_EQ(s[ValueId::kRoll].freshness_limit_s, 0.5);
  EXPECT_EQ(s[ValueId::kAltitudeMsl].quality, Quality::kStale);
  EXPECT_NEAR(s[ValueId::kAltitudeMsl].freshness_limit_s, 0.3, 1e-12);  // 3 periods of 0.1 s, no allowance
}

TEST(StateStore, SourceDeclaredPeriodSetsItsDefaultLimit) {
  StateStore store;
  const SourceId gdl = store.add_source({"gdl90:4000", 1, 0.2});  // ForeFlight AHRS at 5 Hz: 0.6 s
  const TimePoint t0 = Clock::now();
  const Sample s[] = {{ValueId::kPitch, 3.0}};
  store.publish(gdl, s, t0);
  EXPECT_EQ(store.snapshot(t0 + 550ms)[ValueId::kPitch].quality, Quality::kValid);
  EXPECT_EQ(store.snapshot(t0 + 650ms)[ValueId::kPitch].quality, Quality::kStale);
}

namespace {

// A source sending pitch at rate_hz for 10 s (one datagram `late_s` late at
// 5 s, with the one after it arriving at the same time, as a socket delivers
// a queue), the display snapshotting at 30 Hz: how many frames saw it stale.
int stale_frames(StateStore& store, SourceId src, double rate_hz, double late_s, double outage_from_s = 1e9,
                 double outage_s = 0.0) {
  const TimePoint t0 = Clock::now();
  auto at = [&](double s) { return t0 + std::chrono::duration_cast<Clock::duration>(Duration(s)); };
  std::vector<double> arrivals;
  const double period = 1.0 / rate_hz;
  for (int i = 0; i * period < 10.0; ++i) {
    double t = i * period;
    if (t >= outage_from_s && t < outage_from_s + outage_s) continue;
    if (std::abs(t - 5.0) < period / 2) t += late_s;
    arrivals.push_back(t);
  }
  // The datagrams after the late one are queued behind it.
  for (std::size_t i = 1; i < arrivals.size(); ++i) arrivals[i] = std::max(arrivals[i], arrivals[i - 1]);
  int stale = 0;
  std::size_t next = 0;
  for (double frame = 0.0; frame < 10.0; frame += 1.0 / 30.0) {
    while (next < arrivals.size() && arrivals[next] <= frame) {
      const Sample s[] = {{ValueId::kPitch, 2.0}};
      store.publish(src, s, at(arrivals[next++]));
    }
    if (store.snapshot(at(frame))[ValueId::kPitch].quality == Quality::kStale) ++stale;
  }
  return stale;
}

}  // namespace

// Issue 16: one late datagram made every value stale (the limit was two
// nominal periods), removing the terrain. The defaults hold the last value
// through it, at the protocol's rate and at a lower one the sender was set to.
TEST(StateStore, OneLateDatagramAt10And30HzDoesNotMakeValuesStale) {
  for (const double rate_hz : {10.0, 30.0}) {
    StateStore store;
    const SourceId fg = store.add_source({"fgfs:5500", 20, 1.0 / 30.0, Protocol::kFlightGear});  // nominal 30 Hz
    // 1.5 periods late: the next arrives 2.5 periods after the one before it.
    EXPECT_EQ(stale_frames(store, fg, rate_hz, 1.5 / rate_hz), 0) << rate_hz << " Hz";
  }
  // A 100 ms scheduling hiccup at 30 Hz (3 periods) is the allowance's.
  StateStore store;
  const SourceId fg = store.add_source({"fgfs:5500", 20, 1.0 / 30.0, Protocol::kFlightGear});
  EXPECT_EQ(stale_frames(store, fg, 30.0, 0.1), 0);
}

TEST(StateStore, ARealOutageMakesValuesStale) {
  for (const double rate_hz : {10.0, 30.0}) {
    StateStore store;
    const SourceId fg = store.add_source({"fgfs:5500", 20, 1.0 / 30.0, Protocol::kFlightGear});
    // 1 s without a datagram: stale once the limit has passed (0.35 s at 10 Hz,
    // 0.18 s at 30 Hz), for the rest of the outage; valid again after it.
    const int stale = stale_frames(store, fg, rate_hz, 0.0, 4.0, 1.0);
    const double limit_s = 2.5 / rate_hz + 0.1;
    const int expected = static_cast<int>((1.0 + 1.0 / rate_hz - limit_s) * 30.0);
    EXPECT_NEAR(stale, expected, 2) << rate_hz << " Hz";
  }
}

TEST(StateStore, LearnsTheRateASourceSendsAtButNotFromAnOutage) {
  StateStore store;
  const SourceId fg = store.add_source({"fgfs:5500", 20, 1.0 / 30.0, Protocol::kFlightGear});
  const TimePoint t0 = Clock::now();
  const Sample s[] = {{ValueId::kRoll, 1.0}};
  EXPECT_NEAR(store.snapshot(t0)[ValueId::kRoll].freshness_limit_s, 0.0, 1e-12);  // never received: no limit shown
  for (int i = 0; i <= 100; ++i) store.publish(fg, s, t0 + i * 100ms);  // 10 Hz, not the nominal 30
  auto snap = store.snapshot(t0 + 10s);
  EXPECT_NEAR(snap[ValueId::kRoll].freshness_limit_s, 2.5 * 0.1 + 0.1, 1e-4);
  store.publish(fg, s, t0 + 20s);  // 10 s outage: not a rate
  snap = store.snapshot(t0 + 20s);
  EXPECT_NEAR(snap[ValueId::kRoll].freshness_limit_s, 2.5 * 0.1 + 0.1, 1e-4);
  EXPECT_EQ(snap[ValueId::kRoll].quality, Quality::kValid);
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
  // CAN goes stale (150 ms); GDL90 (limit 0.6 s) takes over, recorded as a fallback.
  store.publish(gdl, from_gdl, t0 + 190ms);
  s = store.snapshot(t0 + 200ms);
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
