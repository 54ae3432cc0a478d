// svs run --uat: a dump978 / Stratux capture replayed as a live FIS-B
// receiver: the uplinks of the shared real capture arrive over time at the
// nominal rate through the GDL90 Ingest (messages counted, NEXRAD blocks
// growing in the store), a capture with reception times is paced by them, and
// bad lines are counted without ending the replay.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "svs/app/uat_replay.h"
#include "test_data.h"

namespace svs::app {
namespace {

constexpr const char* kCapture = "weather/fisb/dump978_sample-data.txt.gz";

std::size_t blocks_held(datalink::StateStore& store) {
  const auto s = store.snapshot(Clock::now());
  return s.nexrad ? s.nexrad->size() : 0;
}

std::string hex(const std::vector<std::uint8_t>& bytes) {
  std::string out;
  char b[3];
  for (std::uint8_t v : bytes) {
    std::snprintf(b, sizeof b, "%02x", v);
    out += b;
  }
  return out;
}

std::string write_capture(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()) + ".txt");
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace

TEST(UatReplay, TheSharedCaptureArrivesOverTimeAtTheNominalRate) {
  SVS_REQUIRE_SHARED_FILE(kCapture);
  const std::string path = svs::test::shared_file(kCapture);
  datalink::StateStore store;
  auto replay = UatReplay::open(path, 10.0, store);
  ASSERT_TRUE(replay) << replay.error().message;
  UatReplay& r = **replay;
  EXPECT_EQ(r.progress().uplinks, 704u);
  EXPECT_EQ(r.progress().downlinks, 439u);
  EXPECT_EQ(r.progress().bad_lines, 0u);
  EXPECT_FALSE(r.progress().timed);  // dump978's sample has no reception times
  EXPECT_NEAR(r.progress().duration_s, 70.3, 1e-9);  // 703 intervals of 0.1 s

  const auto counters = [&] { return store.snapshot(Clock::now()).sources[r.source()].counters; };
  // Stepped as frames would be: uplink k is due at k / 10 s; the mosaic fills as they come.
  std::vector<std::pair<double, std::size_t>> growth;  // (time, blocks held) whenever it grew
  for (int step = 0; step <= 1500 && !r.finished(); ++step) {  // 75 s: past the last uplink at 70.3 s
    const double t = 0.05 * step;
    r.feed(t, Clock::now());
    EXPECT_EQ(r.progress().fed_uplinks, std::min<std::uint64_t>(704, static_cast<std::uint64_t>(std::floor(t * 10.0 + 1e-9)) + 1))
        << "t " << t;
    if (step == 100) {
      EXPECT_EQ(counters().messages, 51u);  // 5 s: one GDL90 uplink message each
    }
    const std::size_t held = blocks_held(store);
    if (held > (growth.empty() ? 0 : growth.back().second)) growth.emplace_back(t, held);
  }
  EXPECT_TRUE(r.finished());
  // The sample's NEXRAD uplinks come as a burst: the first at uplink 73 (7.3 s at 10/s), the 100
  // distinct blocks complete within a few uplinks, later uplinks repeat them. Nothing before it.
  ASSERT_GE(growth.size(), 2u) << "the NEXRAD blocks arrive with their uplinks, not at once";
  EXPECT_NEAR(growth.front().first, 7.3, 1e-9);
  EXPECT_GT(growth.back().first, growth.front().first);
  EXPECT_EQ(r.progress().fed_uplinks, 704u);
  EXPECT_EQ(r.progress().fed_lines, r.progress().uplinks + r.progress().downlinks);
  EXPECT_EQ(counters().messages, 704u);
  EXPECT_EQ(counters().decode_errors, 0u);
  auto whole = read_uat_capture(path);
  ASSERT_TRUE(whole);
  EXPECT_LT(growth.front().second, whole->blocks.size());  // more arrived later
  EXPECT_EQ(blocks_held(store), whole->blocks.size());     // in the end, what the static reader finds
}

TEST(UatReplay, IsPacedByTheCapturesOwnTimesAndCountsBadLines) {
  SVS_REQUIRE_SHARED_FILE(kCapture);
  auto lines = read_uat_lines(svs::test::shared_file(kCapture));
  ASSERT_TRUE(lines);
  std::vector<std::string> uplinks;
  for (const UatLine& l : lines->lines) {
    if (l.parsed && l.parsed->uplink && uplinks.size() < 3) uplinks.push_back(hex(l.parsed->bytes));
  }
  ASSERT_EQ(uplinks.size(), 3u);
  // dump978-fa's trailer; a downlink, a bad line without a time (goes with the one before),
  // a clock that steps back (held, never replayed earlier).
  const std::string fa = write_capture("uat-fa", "+" + uplinks[0] + ";rs=2;t=1000.000;\n"
                                                 "-00a66ef135445d525a0c0519119021204800;t=1000.200;\n"
                                                 "this is no dump978 line\n"
                                                 "+" + uplinks[1] + ";rs=3;t=1002.500;\n"
                                                 "+" + uplinks[2] + ";t=1001.000;\n");
  datalink::StateStore store;
  auto replay = UatReplay::open(fa, kUatNominalUplinksPerS, store);
  ASSERT_TRUE(replay) << replay.error().message;
  UatReplay& r = **replay;
  EXPECT_TRUE(r.progress().timed);
  EXPECT_EQ(r.progress().bad_lines, 1u);
  EXPECT_DOUBLE_EQ(r.progress().duration_s, 2.5);
  const auto counters = [&] { return store.snapshot(Clock::now()).sources[r.source()].counters; };
  r.feed(0.1, Clock::now());
  EXPECT_EQ(r.progress().fed_lines, 1u);
  r.feed(0.2, Clock::now());
  EXPECT_EQ(r.progress().fed_lines, 3u);
  EXPECT_EQ(counters().errors_by_kind[static_cast<std::size_t>(datalink::DecodeError::kBadText)], 1u);
  r.feed(2.49, Clock::now());
  EXPECT_EQ(r.progress().fed_uplinks, 1u);
  r.feed(2.5, Clock::now());
  EXPECT_TRUE(r.finished());
  EXPECT_EQ(r.progress().fed_uplinks, 3u);
  EXPECT_EQ(counters().messages, 3u);
  EXPECT_EQ(counters().decode_errors, 1u);

  // A Stratux log: "TIME," before each line.
  const std::string stratux = write_capture("uat-stratux", "12.5,+" + uplinks[0] + ";\n13.25,+" + uplinks[1] + ";\n");
  datalink::StateStore store2;
  auto s = UatReplay::open(stratux, kUatNominalUplinksPerS, store2);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_TRUE((*s)->progress().timed);
  EXPECT_DOUBLE_EQ((*s)->progress().duration_s, 0.75);
  (*s)->feed(0.7, Clock::now());
  EXPECT_EQ((*s)->progress().fed_uplinks, 1u);
  (*s)->feed(0.75, Clock::now());
  EXPECT_EQ((*s)->progress().fed_uplinks, 2u);
  std::filesystem::remove(fa);
  std::filesystem::remove(stratux);
}

TEST(UatReplay, RefusesAMissingFileAndARateOfZero) {
  datalink::StateStore store;
  auto missing = UatReplay::open("/nonexistent/capture.txt", 1.0, store);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("/nonexistent/capture.txt"), std::string::npos);
  EXPECT_FALSE(UatReplay::open("/nonexistent/capture.txt", 0.0, store));
}

}  // namespace svs::app
