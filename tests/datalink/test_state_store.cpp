#include <gtest/gtest.h>

#include <chrono>

#include "svs/datalink/state_store.h"

using namespace svs;
using namespace svs::datalink;
using namespace std::chrono_literals;

TEST(StateStore, ReportsNeverReceivedBeforeAnyPublish) {
  StateStore store;
  const auto s = store.snapshot(Clock::now());
  EXPECT_EQ(s.position.quality, Quality::kNeverReceived);
  EXPECT_EQ(s.attitude.quality, Quality::kNeverReceived);
  EXPECT_FALSE(s.attitude.usable());
}

TEST(StateStore, MarksAttitudeStaleAfterItsFreshnessLimit) {
  StateStore store(FreshnessLimits{2.0, 0.2, 2.0});
  const TimePoint t0 = Clock::now();
  store.publish_attitude({90.0, -5.0, 10.0}, t0, t0);
  store.publish_position({22.1, -159.6, 6000.0}, t0, t0);
  auto fresh = store.snapshot(t0 + 150ms);
  EXPECT_EQ(fresh.attitude.quality, Quality::kValid);
  EXPECT_DOUBLE_EQ(fresh.attitude.value.roll_deg, 10.0);
  auto old = store.snapshot(t0 + 250ms);
  EXPECT_EQ(old.attitude.quality, Quality::kStale);   // 0.2 s limit
  EXPECT_EQ(old.position.quality, Quality::kValid);   // 2 s limit
  EXPECT_EQ(store.snapshot(t0 + 2100ms).position.quality, Quality::kStale);
}

TEST(StateStore, KeepsFailedQualityFromTheSource) {
  StateStore store;
  const TimePoint t0 = Clock::now();
  store.publish_attitude({0, 0, 0}, t0, t0, Quality::kFailed);
  EXPECT_EQ(store.snapshot(t0 + 10s).attitude.quality, Quality::kFailed);  // never "stale" over failed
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
