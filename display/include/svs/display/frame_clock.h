// svs/display/frame_clock.h — the fixed-rate frame clock and its record.
//
// Frame k is due to start at t0 + k*period and must finish rendering (after
// glFinish) before its deadline t0 + (k+1)*period. A frame that runs over
// misses its deadline; the clock then skips to the next whole period instead
// of drifting, so the display keeps its fixed rate and every miss is recorded.
// A skipped period is a slot the display showed no new frame in: each one
// counts as a missed deadline too (FrameSummary::missed, the DISPLAY caution).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "svs/core/clock.h"
#include "svs/core/result.h"

namespace svs::display {

struct FrameRecord {
  std::uint64_t index = 0;
  double start_s = 0.0;       // since the clock started
  double render_end_s = 0.0;  // after glFinish
  double frame_ms = 0.0;      // render_end - start
  bool deadline_met = true;
  std::uint64_t skipped_before = 0;  // slots skipped (after an overrun) between the previous frame and this one
  double flip_s = -1.0;  // when it reached the screen (the KMS page-flip event's vblank); -1: not known
};

struct FrameSummary {
  double rate_hz = 0.0;
  std::uint64_t frames = 0;
  std::uint64_t missed = 0;         // deadlines missed: late frames + skipped slots
  std::uint64_t missed_frames = 0;  // frames that finished after their deadline
  std::uint64_t skipped_slots = 0;  // periods with no frame started because of overruns
  std::uint64_t slots = 0;          // frames + skipped slots: the periods the run covered
  double p50_ms = 0.0, p99_ms = 0.0, max_ms = 0.0, mean_ms = 0.0;
  double wall_s = 0.0;
  // Presentation, from frames with a flip time (KMS): intervals between
  // successive flips, jitter = |interval - frame period|, photon = start -> flip,
  // flip wait = render end -> flip (what svs run does between them: coverage
  // read-back, present blit, swap; then the wait for the vblank).
  std::uint64_t flips = 0;
  double flip_interval_mean_ms = 0.0, flip_interval_p99_ms = 0.0, flip_interval_max_ms = 0.0;
  double flip_jitter_p99_ms = 0.0, flip_jitter_max_ms = 0.0;
  double photon_mean_ms = 0.0, photon_p99_ms = 0.0;
  double flip_wait_mean_ms = 0.0, flip_wait_p99_ms = 0.0;
};

class FrameClock {
 public:
  explicit FrameClock(double rate_hz);

  double period_s() const { return period_s_; }
  double rate_hz() const { return rate_hz_; }

  // Waits until the next frame's start time (not before the previous frame
  // ended) and returns it.
  TimePoint begin_frame();
  // Marks the current frame's render end (call after glFinish).
  const FrameRecord& end_frame();
  // The last ended frame reached the screen at flip (the platform's flip event).
  void record_flip(TimePoint flip);

  const std::vector<FrameRecord>& records() const { return records_; }
  FrameSummary summary() const;

 private:
  double rate_hz_;
  double period_s_;
  TimePoint t0_{};
  bool started_ = false;
  std::uint64_t next_slot_ = 0;
  std::uint64_t skipped_slots_ = 0;
  TimePoint current_start_{};
  std::uint64_t current_slot_ = 0;
  std::uint64_t current_skipped_ = 0;
  std::vector<FrameRecord> records_;
};

// Percentile with linear interpolation (p in [0,100]); 0 for an empty set.
double percentile(std::vector<double> values, double p);

FrameSummary summarize(const std::vector<FrameRecord>& records, double rate_hz,
                       std::uint64_t skipped_slots);

// "frames 300 | p50 12.3 ms | p99 20.1 ms | max 25.0 ms | missed 0 of 300 @ 30 Hz"; with
// skipped slots "missed 5 of 302 (3 late, 2 skipped)": of the slots, not the frames.
// With flips: "| flipped 300, interval mean 33.33 ms, jitter p99 0.12 ms, photon p99 20.5 ms".
std::string format_summary(const FrameSummary& summary);

// A JSON string literal (quotes included) for text such as file paths.
std::string json_string(const std::string& text);

// Writes the summary and every frame record as JSON.
Status write_timing_json(const std::string& path, const FrameSummary& summary,
                         const std::vector<FrameRecord>& records, const std::string& context_json);

}  // namespace svs::display
