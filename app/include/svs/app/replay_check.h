// svs/app/replay_check.h — what replay-driven CI checks after `svs replay`
// (docs/replay-ci.md): the frames against golden frames of the same times,
// with diff images and a report, and the render times against a baseline.
#pragma once

#include <string>
#include <vector>

#include "svs/core/result.h"
#include "svs/display/image_compare.h"

namespace svs::app {

struct FrameCheck {
  std::string name;              // frame-00030.png
  bool has_frame = false, has_golden = false;
  display::ImageMatch match;
  std::string side_by_side;      // file in the report folder (failing frames)
  std::string difference;
  bool passed() const { return has_frame && has_golden && match.matches; }
};

struct GoldenReport {
  std::string golden_dir, report_dir;
  std::vector<FrameCheck> frames;  // failing first, then by name
  std::size_t failed = 0;
  bool passed() const { return failed == 0 && !frames.empty(); }
};

// Compares every frame-*.png of out_dir with the one of the same name in
// golden_dir (a frame on one side only fails); writes out_dir/golden/ with an
// amplified difference and a side-by-side (replay | golden | difference) for each
// failing frame, report.json and a self-contained report.html (failing frames
// first, their pictures embedded).
Result<GoldenReport> check_against_golden(const std::string& out_dir, const std::string& golden_dir,
                                          const display::ImageTolerance& tolerance = {});

// Copies out_dir's frame-*.png into golden_dir (created), removing golden frames
// the replay no longer writes. Returns how many it copied.
Result<std::size_t> update_golden(const std::string& out_dir, const std::string& golden_dir);

struct TimingCheck {
  std::size_t samples = 0, baseline_samples = 0;
  double median_ms = 0.0, baseline_median_ms = 0.0;
  double ratio = 1.0;                    // median / baseline median
  double ratio_low = 1.0, ratio_high = 1.0;  // 95 % bootstrap interval of the ratio
  double tolerance = 0.10;               // a regression is beyond the noise when ratio_low > 1 + tolerance
  bool regression = false;
};

// The render-time samples of a stats.json ("render_ms_samples").
Result<std::vector<double>> read_render_samples(const std::string& stats_json_path);

// The ratio of medians with a seeded bootstrap interval (deterministic).
TimingCheck compare_timing(const std::vector<double>& samples, const std::vector<double>& baseline, double tolerance);

}  // namespace svs::app
