// `svs soak --minutes N`: the display as `svs run` drives it (headless EGL,
// the fixed-rate clock, the degrade policy) fed by a live datalink from the
// simulator in the same process over loopback UDP, with faults injected on a
// schedule: sender pauses, garbage datagrams, a one-datagram position jump,
// NaN attitude fields, and the position moved off the DEM and back. It reports
// periodically and at the end (stdout and soak.json): RSS, open file
// descriptors, frame-time percentiles, missed deadlines, annunciations and the
// datalink's error counters (docs/soak.md). Not a test: a long run of it is
// the evidence that nothing leaks, stalls or ends the display.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "svs/app/config.h"

namespace CLI {
class App;
}

namespace svs::app {

// The faults, each once per cycle at a fixed fraction of it (docs/soak.md).
enum class SoakFault : std::uint8_t { kNone, kPause, kGarbage, kJump, kNan, kOffDem };
const char* to_string(SoakFault f);

// The window faults active at soak time t (kPause, kNan, kOffDem, or kNone);
// the instant faults (kGarbage, kJump) are due once per cycle at
// soak_fault_instant(kind, cycle).
SoakFault soak_window_fault(double t_s, double cycle_s);
double soak_fault_instant(SoakFault instant, double cycle_s);  // seconds into each cycle

// X-Plane DATA surgery on a datagram the simulator built: adds to the
// latitude of record 20 (position), or sets pitch, roll and heading of record
// 17 to NaN. Returns whether the datagram had that record.
bool xplane_shift_latitude(std::vector<std::uint8_t>& datagram, double delta_deg);
bool xplane_nan_attitude(std::vector<std::uint8_t>& datagram);

// Resident set size (bytes) and open file descriptors of this process (Linux /proc).
std::uint64_t resident_set_bytes();
std::size_t open_file_descriptors();

// Frame times in a fixed histogram (0.1 ms bins to 2 s, one overflow bin):
// percentiles over an hour of frames without a growing buffer.
class FrameTimeHistogram {
 public:
  void add(double ms);
  std::uint64_t count() const { return count_; }
  double max_ms() const { return max_ms_; }
  // The bin's upper edge at rank p (0..100); max_ms in the overflow bin; 0 when empty.
  double percentile_ms(double p) const;

 private:
  static constexpr double kBinMs = 0.1;
  static constexpr std::size_t kBins = 20000;
  std::vector<std::uint64_t> bins_ = std::vector<std::uint64_t>(kBins + 1, 0);
  std::uint64_t count_ = 0;
  double max_ms_ = 0.0;
};

struct SoakOptions {
  double minutes = 10.0;
  std::string scenario = "default";
  std::string out_dir = "svs-soak";
  app::Config display;             // --config, --size
  bool size_from_scenario = true;  // no --size given
  double rate_hz = 0.0;            // 0: the scenario's
  double report_every_s = 60.0;
  double fault_cycle_s = 60.0;
};

void add_soak_command(CLI::App& app);
// The soak; 0, 1 (start-up error), 128 + signal (stopped; the report still written).
int command_soak(const SoakOptions& options);

}  // namespace svs::app
