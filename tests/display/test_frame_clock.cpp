#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "svs/display/frame_clock.h"

using namespace svs::display;

TEST(FrameClock, PercentileInterpolatesBetweenRanks) {
  EXPECT_DOUBLE_EQ(percentile({}, 50.0), 0.0);
  EXPECT_DOUBLE_EQ(percentile({5.0}, 99.0), 5.0);
  EXPECT_DOUBLE_EQ(percentile({4.0, 1.0, 3.0, 2.0}, 50.0), 2.5);
  EXPECT_DOUBLE_EQ(percentile({1.0, 2.0, 3.0, 4.0, 5.0}, 100.0), 5.0);
  EXPECT_DOUBLE_EQ(percentile({1.0, 2.0, 3.0, 4.0, 5.0}, 0.0), 1.0);
}

TEST(FrameClock, SummaryCountsMissedDeadlines) {
  std::vector<FrameRecord> records(4);
  const double ms[] = {10.0, 40.0, 12.0, 20.0};
  for (int i = 0; i < 4; ++i) {
    records[i].index = static_cast<std::uint64_t>(i);
    records[i].frame_ms = ms[i];
    records[i].deadline_met = ms[i] <= 33.3;
    records[i].render_end_s = i * 0.0333 + ms[i] / 1000.0;
  }
  const FrameSummary s = summarize(records, 30.0, 1);
  EXPECT_EQ(s.frames, 4u);
  // The late frame and the slot its overrun skipped: two missed deadlines of five slots.
  EXPECT_EQ(s.missed_frames, 1u);
  EXPECT_EQ(s.skipped_slots, 1u);
  EXPECT_EQ(s.missed, 2u);
  EXPECT_EQ(s.slots, 5u);
  EXPECT_DOUBLE_EQ(s.max_ms, 40.0);
  EXPECT_DOUBLE_EQ(s.p50_ms, 16.0);
  EXPECT_NE(format_summary(s).find("missed 2 of 5 (1 late, 1 skipped)"), std::string::npos) << format_summary(s);
  const FrameSummary none = summarize(records, 30.0, 0);
  EXPECT_EQ(none.missed, 1u);
  EXPECT_NE(format_summary(none).find("missed 1 of 4 @"), std::string::npos) << format_summary(none);
}

TEST(FrameClock, StartsFramesOnFixedPeriodBoundaries) {
  FrameClock clock(50.0);  // 20 ms period
  for (int i = 0; i < 5; ++i) {
    clock.begin_frame();
    clock.end_frame();
  }
  const auto& r = clock.records();
  ASSERT_EQ(r.size(), 5u);
  // Every start is scheduled on a period boundary, never drifting; on a loaded
  // machine a late wake-up may skip a slot, which the summary then counts.
  std::uint64_t slots = 0;
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(std::remainder(r[i].start_s, 0.020), 0.0, 1e-9) << "frame " << i;
    if (i > 0) {
      EXPECT_GT(r[i].start_s, r[i - 1].start_s);
    }
    slots = static_cast<std::uint64_t>(std::llround(r[i].start_s / 0.020));
  }
  EXPECT_EQ(slots, 4u + clock.summary().skipped_slots);
}

TEST(FrameClock, OverrunMissesDeadlineAndSkipsToNextSlot) {
  FrameClock clock(100.0);  // 10 ms
  clock.begin_frame();
  std::this_thread::sleep_for(std::chrono::milliseconds(25));  // overruns 2.5 periods
  const FrameRecord first = clock.end_frame();
  EXPECT_FALSE(first.deadline_met);
  clock.begin_frame();
  const FrameRecord second = clock.end_frame();
  EXPECT_GE(second.start_s, 0.025);  // never starts in the past
  EXPECT_NEAR(std::remainder(second.start_s, 0.010), 0.0, 1e-6);  // on a period boundary
  const FrameSummary s = clock.summary();
  EXPECT_GE(s.skipped_slots, 1u);
  EXPECT_EQ(second.skipped_before, s.skipped_slots);  // the skip is the second frame's to report
  EXPECT_EQ(s.missed_frames, 1u + (second.deadline_met ? 0u : 1u));
  EXPECT_EQ(s.missed, s.missed_frames + s.skipped_slots);  // every skipped slot is a missed deadline
  EXPECT_EQ(s.slots, 2u + s.skipped_slots);
}

TEST(FrameClock, WritesTimingJsonWithSummaryAndRecords) {
  FrameClock clock(500.0);
  for (int i = 0; i < 3; ++i) {
    clock.begin_frame();
    clock.end_frame();
  }
  const auto path = std::filesystem::temp_directory_path() / "svs_timing_test.json";
  ASSERT_TRUE(write_timing_json(path.string(), clock.summary(), clock.records(), R"({"k": 1})").ok());
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string json = ss.str();
  EXPECT_NE(json.find("\"frames\": 3"), std::string::npos);
  EXPECT_NE(json.find("\"p99_ms\""), std::string::npos);
  EXPECT_NE(json.find("\"deadline_met\""), std::string::npos);
  EXPECT_NE(json.find("\"context\": {\"k\": 1}"), std::string::npos);
  std::filesystem::remove(path);
  EXPECT_FALSE(write_timing_json("/nonexistent/dir/t.json", clock.summary(), clock.records(), "").ok());
}

TEST(FrameClock, JsonStringEscapesQuotesBackslashesAndControls) {
  EXPECT_EQ(json_string("a\"b\\c\nd\x01"), "\"a\\\"b\\\\c\\nd\\u0001\"");
}

TEST(FrameClock, FlipStatisticsMeasureIntervalsAgainstThePeriod) {
  // 30 Hz frames flipped 20 ms after their start, the third one a vblank (16.7 ms) late.
  std::vector<FrameRecord> records(4);
  for (int i = 0; i < 4; ++i) {
    records[i].start_s = i / 30.0;
    records[i].render_end_s = records[i].start_s + 0.015;
    records[i].flip_s = records[i].start_s + 0.020 + (i == 2 ? 1.0 / 60.0 : 0.0);
  }
  const FrameSummary s = summarize(records, 30.0, 0);
  EXPECT_EQ(s.flips, 4u);
  // Intervals 33.3, 50.0, 16.7 ms: mean one period, jitter up to a vblank.
  EXPECT_NEAR(s.flip_interval_mean_ms, 1000.0 / 30.0, 1e-6);
  EXPECT_NEAR(s.flip_interval_max_ms, 50.0, 1e-6);
  EXPECT_NEAR(s.flip_jitter_max_ms, 1000.0 / 60.0, 1e-6);
  EXPECT_NEAR(s.photon_mean_ms, 20.0 + 1000.0 / 60.0 / 4.0, 1e-6);
  EXPECT_NEAR(s.flip_wait_mean_ms, 5.0 + 1000.0 / 60.0 / 4.0, 1e-6);
  EXPECT_NE(format_summary(s).find("flipped 4, interval mean 33.33 ms"), std::string::npos) << format_summary(s);
}

TEST(FrameClock, FramesWithoutFlipTimesReportNoFlips) {
  std::vector<FrameRecord> records(3);
  const FrameSummary s = summarize(records, 30.0, 0);
  EXPECT_EQ(s.flips, 0u);
  EXPECT_EQ(format_summary(s).find("flipped"), std::string::npos);
}
