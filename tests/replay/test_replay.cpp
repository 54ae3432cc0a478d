// Replay-driven end-to-end tests (svs replay's engine, run_replay):
//   - the built-in default scenario through loopback UDP, every check passing;
//   - determinism: two replays render identical frames;
//   - failures: attitude lost -> terrain removed and a red X, GPS stale ->
//     flagged and terrain removed, recovery restores both; injected garbage is
//     counted and nothing else is;
//   - Kauai (Princeville RWY 23) frames against committed golden images.
// Regenerate the goldens (after a deliberate change, then look at them):
//   SVS_UPDATE_GOLDEN=1 ./build/release/tests/replay/test_replay --gtest_filter='Replay.Kauai*'
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "svs/app/replay.h"
#include "image_compare.h"
#include "svs/sim/scenario.h"
#include "svs/symbology/pfd.h"
#include "test_data.h"

namespace svs::app {
namespace {

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("svs-replay-test-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

ReplayOptions small(const std::string& scenario, int width, int height) {
  ReplayOptions o;
  o.scenario = scenario;
  o.size_from_scenario = false;
  o.display.view.width_px = width;
  o.display.view.height_px = height;
  return o;
}

bool has_flag(const ReplayFrame& f, const std::string& prefix) {
  for (const std::string& s : f.flags) {
    if (s.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

// Red-X pixels (strong red, little green/blue) inside a box.
std::size_t red_pixels(const display::Image& img, const symbology::Box& b) {
  std::size_t n = 0;
  for (int y = static_cast<int>(b.y0); y < static_cast<int>(b.y1); ++y) {
    for (int x = static_cast<int>(b.x0); x < static_cast<int>(b.x1); ++x) {
      const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
      n += p[0] > 180 && p[1] < 80 && p[2] < 80;
    }
  }
  return n;
}

// Share of the commonest colour below the horizon, centre third: terrain is
// shaded and textured (low), a fallback background is flat (high).
double dominant_fraction_below_centre(const display::Image& img) {
  std::vector<std::uint32_t> seen;
  for (int y = img.height * 3 / 4; y < img.height - 4; y += 2) {
    for (int x = img.width / 3; x < img.width * 2 / 3; x += 2) {
      const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
      seen.push_back(static_cast<std::uint32_t>((p[0] >> 3) << 10 | (p[1] >> 3) << 5 | (p[2] >> 3)));
    }
  }
  std::sort(seen.begin(), seen.end());
  std::size_t best = 0;
  for (std::size_t i = 0; i < seen.size();) {
    std::size_t j = i;
    while (j < seen.size() && seen[j] == seen[i]) ++j;
    best = std::max(best, j - i);
    i = j;
  }
  return seen.empty() ? 0.0 : static_cast<double>(best) / static_cast<double>(seen.size());
}

TEST(Replay, DefaultScenarioThroughLoopbackUdpPassesEveryCheck) {
  const auto dir = temp_dir("default");
  ReplayOptions o = small("default", 480, 360);
  o.out_dir = dir.string();
  o.max_duration_s = 12.0;  // intermediate segment: a full approach runs in the CLI test
  auto r = run_replay(o);
  ASSERT_TRUE(r) << r.error().message;
  for (const auto& f : r->check_failures) ADD_FAILURE() << f;
  EXPECT_EQ(r->frames, 361);
  EXPECT_EQ(r->deadline_misses, 0u);
  EXPECT_EQ(r->unexplained_decode_errors, 0u);
  ASSERT_EQ(r->sources.size(), 3u);  // X-Plane, GDL90, weather
  for (const ReplaySource& s : r->sources) {
    EXPECT_GT(s.sent, 0u) << s.name;
    EXPECT_EQ(s.received, s.sent) << s.name;
    EXPECT_EQ(s.decode_errors, 0u) << s.name;
  }
  EXPECT_GT(r->latency.samples, 400u);
  // Virtual-clock latency: a message waits less than one 33.3 ms slot, and its frame
  // is due one period later; so every sample lies in [33.3, 66.7) ms.
  EXPECT_GE(r->latency.p50_ms, 1000.0 / 30.0 - 1e-6);
  EXPECT_LT(r->latency.max_ms, 2000.0 / 30.0);
  EXPECT_GT(r->latency_with_render.p50_ms, 0.0);
  // Every frame after the first messages has the synthetic view up and no flag.
  for (std::size_t i = 3; i < r->frame_log.size(); ++i) {
    ASSERT_TRUE(r->frame_log[i].terrain_drawn) << "frame " << i;
    ASSERT_TRUE(r->frame_log[i].flags.empty()) << "frame " << i << ": " << r->frame_log[i].flags.front();
  }
  for (const char* f : {"stats.json", "contact-sheet.png", "frame-times.png", "frame-00000.png", "frame-00360.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  std::ifstream in(dir / "stats.json");
  std::stringstream json;
  json << in.rdbuf();
  for (const char* key : {"\"frames\": 361", "\"deadline_misses\": 0", "\"latency_ms\"", "\"p99\"", "\"sources\"",
                          "\"checks_passed\": true", "\"unexplained_decode_errors\": 0"}) {
    EXPECT_NE(json.str().find(key), std::string::npos) << key;
  }
  auto sheet = display::read_image_rgba((dir / "contact-sheet.png").string());
  ASSERT_TRUE(sheet);
  EXPECT_GT(sheet->width, 1000);
}

TEST(Replay, TwoReplaysRenderIdenticalFrames) {
  ReplayOptions o = small("default", 320, 240);
  o.max_duration_s = 3.0;
  o.keep_frames = {0, 45, 90};
  auto a = run_replay(o);
  auto b = run_replay(o);
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->kept.size(), 3u);
  for (const auto& [k, image] : a->kept) {
    const display::Image& other = b->kept.at(k);
    EXPECT_EQ(image.rgba, other.rgba) << "frame " << k << " differs between two replays";
  }
}

TEST(Replay, FailuresAreAnnunciatedAndRecovered) {
  // The default scenario with an attitude failure, a stale GPS and garbage on every UDP port.
  const auto dir = temp_dir("failures");
  const auto file = dir / "failures.toml";
  {
    std::ofstream out(file);
    out << sim::default_scenario_toml()
        << "\n[[failures]]\nkind = \"attitude\"\nat_s = 2\nduration_s = 2\n"
           "[[failures]]\nkind = \"gps_stale\"\nat_s = 6\nduration_s = 2\n"
           "[[failures]]\nkind = \"garbage\"\nat_s = 1\nduration_s = 8\nrate_hz = 5\n";
  }
  ReplayOptions o = small(file.string(), 400, 300);
  o.max_duration_s = 10.0;
  o.keep_frames = {45, 90, 150, 210, 270};
  auto r = run_replay(o);
  ASSERT_TRUE(r) << r.error().message;
  for (const auto& f : r->check_failures) ADD_FAILURE() << f;
  std::uint64_t garbage = 0, errors = 0;
  for (const ReplaySource& s : r->sources) {
    garbage += s.garbage_injected;
    errors += s.decode_errors;
  }
  EXPECT_EQ(garbage, 40u);
  EXPECT_EQ(errors, garbage);  // exactly the injected ones, nothing else

  const symbology::PfdLayout layout = symbology::pfd_layout({400, 300, 800.0});
  const auto& log = r->frame_log;
  // Before (1.5 s): the synthetic view, no flags, no red X.
  EXPECT_TRUE(log[45].terrain_drawn);
  EXPECT_TRUE(log[45].flags.empty());
  EXPECT_LT(red_pixels(r->kept.at(45), layout.attitude), 20u);
  // Attitude lost (3 s): terrain removed, ATT flagged, the red X over the attitude area.
  EXPECT_FALSE(log[90].terrain_drawn);
  EXPECT_TRUE(has_flag(log[90], "ATT")) << (log[90].flags.empty() ? "no flags" : log[90].flags.front());
  EXPECT_TRUE(has_flag(log[90], "SVS UNAVAILABLE"));
  EXPECT_GT(red_pixels(r->kept.at(90), layout.attitude), 200u);
  EXPECT_LT(dominant_fraction_below_centre(r->kept.at(45)), 0.4);   // terrain
  EXPECT_GT(dominant_fraction_below_centre(r->kept.at(90)), 0.6);   // no terrain
  // Recovered (5 s).
  EXPECT_TRUE(log[150].terrain_drawn);
  EXPECT_FALSE(has_flag(log[150], "ATT"));
  EXPECT_LT(red_pixels(r->kept.at(150), layout.attitude), 20u);
  // GPS stale (7 s): the position-dependent view goes, GPS flagged; attitude itself still good.
  EXPECT_FALSE(log[210].terrain_drawn);
  EXPECT_TRUE(has_flag(log[210], "GPS"));
  EXPECT_FALSE(has_flag(log[210], "ATT"));
  EXPECT_LT(dominant_fraction_below_centre(r->kept.at(150)), 0.4);
  EXPECT_GT(dominant_fraction_below_centre(r->kept.at(210)), 0.6);
  // Recovered (9 s).
  EXPECT_TRUE(log[270].terrain_drawn);
  EXPECT_TRUE(log[270].flags.empty());
  ASSERT_EQ(r->failure_timeline.size(), 3u);
  EXPECT_EQ(r->failure_timeline[0].second, "garbage");
}

TEST(Replay, KauaiPrincevilleApproachMatchesGoldenFrames) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  ReplayOptions o = small(std::string(SVS_SCENARIO_DIR) + "/kauai-princeville.toml", 512, 384);
  o.frame_rate_hz = 5.0;     // the same flight, fewer frames: CI time
  o.data_layers = false;     // terrain + PFD: the layers have goldens of their own
  o.max_duration_s = 141.0;
  o.max_latency_ms = 400.0;  // at 5 Hz: < one 200 ms slot of waiting + the 200 ms period
  o.keep_frames = {100, 300, 500, 700};  // t = 20, 60, 100, 140 s
  auto r = run_replay(o);
  ASSERT_TRUE(r) << r.error().message;
  for (const auto& f : r->check_failures) ADD_FAILURE() << f;
  EXPECT_EQ(r->unexplained_decode_errors, 0u);
  const bool update = std::getenv("SVS_UPDATE_GOLDEN") != nullptr;
  for (const auto& [k, image] : r->kept) {
    const std::string path = std::string(SVS_REPLAY_GOLDEN_DIR) + "/kauai-frame-" + std::to_string(k) + ".png";
    if (update) {
      ASSERT_TRUE(display::write_image(path, image));
      continue;
    }
    auto golden = display::read_image_rgba(path);
    ASSERT_TRUE(golden) << path << ": " << golden.error().message;
    const test::ImageMatch m = test::compare_images(image, *golden);
    EXPECT_TRUE(m.matches) << path << ": " << m;
  }
}

}  // namespace
}  // namespace svs::app
