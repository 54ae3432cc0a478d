#include "svs/display/frame_clock.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <thread>

#include "svs/display/capture.h"

namespace svs::display {

FrameClock::FrameClock(double rate_hz) : rate_hz_(rate_hz), period_s_(1.0 / rate_hz) { assert(rate_hz > 0.0); }

TimePoint FrameClock::begin_frame() {
  const TimePoint now = Clock::now();
  if (!started_) {
    started_ = true;
    t0_ = now;
    next_slot_ = 0;
  }
  // The first slot whose start is not in the past: overruns skip slots.
  const double since_t0 = seconds_between(t0_, now);
  const auto earliest_slot = static_cast<std::uint64_t>(std::max(0.0, std::ceil(since_t0 / period_s_ - 1e-9)));
  current_skipped_ = 0;
  if (earliest_slot > next_slot_) {
    current_skipped_ = earliest_slot - next_slot_;
    skipped_slots_ += current_skipped_;
    next_slot_ = earliest_slot;
  }
  const TimePoint start =
      t0_ + std::chrono::duration_cast<Clock::duration>(Duration(static_cast<double>(next_slot_) * period_s_));
  std::this_thread::sleep_until(start);
  current_start_ = start;
  current_slot_ = next_slot_;
  ++next_slot_;
  return start;
}

const FrameRecord& FrameClock::end_frame() {
  const TimePoint end = Clock::now();
  FrameRecord r;
  r.index = records_.size();
  r.start_s = seconds_between(t0_, current_start_);
  r.render_end_s = seconds_between(t0_, end);
  r.frame_ms = (r.render_end_s - r.start_s) * 1000.0;
  const double deadline_s = static_cast<double>(current_slot_ + 1) * period_s_;
  r.deadline_met = r.render_end_s <= deadline_s;
  r.skipped_before = current_skipped_;
  records_.push_back(r);
  return records_.back();
}

void FrameClock::record_flip(TimePoint flip) {
  assert(!records_.empty());
  records_.back().flip_s = seconds_between(t0_, flip);
}

FrameSummary FrameClock::summary() const { return summarize(records_, rate_hz_, skipped_slots_); }

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  const double t = rank - static_cast<double>(lo);
  return values[lo] * (1.0 - t) + values[hi] * t;
}

namespace {

void summarize_flips(const std::vector<FrameRecord>& records, FrameSummary& s) {
  const double period_ms = 1000.0 / s.rate_hz;
  std::vector<double> intervals, jitter, photon, wait;
  double previous_flip_s = -1.0;
  for (const auto& r : records) {
    if (r.flip_s < 0.0) continue;
    ++s.flips;
    photon.push_back((r.flip_s - r.start_s) * 1000.0);
    wait.push_back((r.flip_s - r.render_end_s) * 1000.0);
    if (previous_flip_s >= 0.0) {
      intervals.push_back((r.flip_s - previous_flip_s) * 1000.0);
      jitter.push_back(std::abs(intervals.back() - period_ms));
    }
    previous_flip_s = r.flip_s;
  }
  auto mean = [](const std::vector<double>& v) {
    double sum = 0.0;
    for (double x : v) sum += x;
    return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
  };
  s.photon_mean_ms = mean(photon);
  s.photon_p99_ms = percentile(photon, 99.0);
  s.flip_wait_mean_ms = mean(wait);
  s.flip_wait_p99_ms = percentile(wait, 99.0);
  if (intervals.empty()) return;
  s.flip_interval_mean_ms = mean(intervals);
  s.flip_interval_p99_ms = percentile(intervals, 99.0);
  s.flip_interval_max_ms = *std::max_element(intervals.begin(), intervals.end());
  s.flip_jitter_p99_ms = percentile(jitter, 99.0);
  s.flip_jitter_max_ms = *std::max_element(jitter.begin(), jitter.end());
}

}  // namespace

FrameSummary summarize(const std::vector<FrameRecord>& records, double rate_hz,
                       std::uint64_t skipped_slots) {
  FrameSummary s;
  s.rate_hz = rate_hz;
  s.frames = records.size();
  s.skipped_slots = skipped_slots;
  std::vector<double> ms;
  ms.reserve(records.size());
  double sum = 0.0;
  for (const auto& r : records) {
    ms.push_back(r.frame_ms);
    sum += r.frame_ms;
    if (!r.deadline_met) ++s.missed_frames;
  }
  s.missed = s.missed_frames + skipped_slots;
  s.slots = s.frames + skipped_slots;
  if (!records.empty()) {
    s.p50_ms = percentile(ms, 50.0);
    s.p99_ms = percentile(ms, 99.0);
    s.max_ms = *std::max_element(ms.begin(), ms.end());
    s.mean_ms = sum / static_cast<double>(records.size());
    s.wall_s = records.back().render_end_s;
  }
  summarize_flips(records, s);
  return s;
}

std::string format_summary(const FrameSummary& s) {
  char skipped[80] = "";
  if (s.skipped_slots > 0) {
    std::snprintf(skipped, sizeof skipped, " (%llu late, %llu skipped)", static_cast<unsigned long long>(s.missed_frames),
                  static_cast<unsigned long long>(s.skipped_slots));
  }
  char line[320];
  std::snprintf(line, sizeof line,
                "frames %llu | p50 %.2f ms | p99 %.2f ms | max %.2f ms | mean %.2f ms | missed %llu of %llu%s "
                "@ %.0f Hz (period %.2f ms) | wall %.2f s",
                static_cast<unsigned long long>(s.frames), s.p50_ms, s.p99_ms, s.max_ms, s.mean_ms,
                static_cast<unsigned long long>(s.missed), static_cast<unsigned long long>(s.slots), skipped,
                s.rate_hz, 1000.0 / s.rate_hz, s.wall_s);
  if (s.flips == 0) return line;
  char flips[200];
  std::snprintf(flips, sizeof flips, " | flipped %llu, interval mean %.2f ms, jitter p99 %.2f ms, photon p99 %.2f ms",
                static_cast<unsigned long long>(s.flips), s.flip_interval_mean_ms, s.flip_jitter_p99_ms,
                s.photon_p99_ms);
  return line + std::string(flips);
}

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

Status write_timing_json(const std::string& path, const FrameSummary& s,
                         const std::vector<FrameRecord>& records, const std::string& context_json) {
  std::ostringstream out;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "{\n  \"rate_hz\": %.3f,\n  \"period_ms\": %.4f,\n  \"frames\": %llu,\n  \"missed\": %llu,\n"
                "  \"missed_frames\": %llu,\n  \"skipped_slots\": %llu,\n  \"slots\": %llu,\n"
                "  \"p50_ms\": %.4f,\n  \"p99_ms\": %.4f,\n  \"max_ms\": %.4f,\n"
                "  \"mean_ms\": %.4f,\n  \"wall_s\": %.4f,\n",
                s.rate_hz, 1000.0 / s.rate_hz, static_cast<unsigned long long>(s.frames),
                static_cast<unsigned long long>(s.missed), static_cast<unsigned long long>(s.missed_frames),
                static_cast<unsigned long long>(s.skipped_slots), static_cast<unsigned long long>(s.slots),
                s.p50_ms, s.p99_ms, s.max_ms,
                s.mean_ms, s.wall_s);
  out << buf;
  if (s.flips > 0) {
    std::snprintf(buf, sizeof buf,
                  "  \"flips\": {\"frames_flipped\": %llu, \"interval_mean_ms\": %.4f, \"interval_p99_ms\": %.4f, "
                  "\"interval_max_ms\": %.4f, \"jitter_p99_ms\": %.4f, \"jitter_max_ms\": %.4f, "
                  "\"photon_mean_ms\": %.4f, \"photon_p99_ms\": %.4f, \"flip_wait_mean_ms\": %.4f, "
                  "\"flip_wait_p99_ms\": %.4f},\n",
                  static_cast<unsigned long long>(s.flips), s.flip_interval_mean_ms, s.flip_interval_p99_ms,
                  s.flip_interval_max_ms, s.flip_jitter_p99_ms, s.flip_jitter_max_ms, s.photon_mean_ms, s.photon_p99_ms,
                  s.flip_wait_mean_ms, s.flip_wait_p99_ms);
    out << buf;
  }
  out << "  \"context\": " << (context_json.empty() ? "{}" : context_json) << ",\n";
  out << "  \"records\": [\n";
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto& r = records[i];
    std::snprintf(buf, sizeof buf,
                  "    {\"index\": %llu, \"start_s\": %.6f, \"render_end_s\": %.6f, \"frame_ms\": %.4f, "
                  "\"deadline_met\": %s, \"skipped_before\": %llu%s}%s\n",
                  static_cast<unsigned long long>(r.index), r.start_s, r.render_end_s, r.frame_ms,
                  r.deadline_met ? "true" : "false", static_cast<unsigned long long>(r.skipped_before),
                  r.flip_s >= 0.0 ? (", \"flip_s\": " + std::to_string(r.flip_s)).c_str() : "",
                  i + 1 < records.size() ? "," : "");
    out << buf;
  }
  out << "  ]\n}\n";
  const std::string text = out.str();
  return write_file_atomically(path, text.data(), text.size());
}

}  // namespace svs::display
