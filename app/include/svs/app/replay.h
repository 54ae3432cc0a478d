// svs replay: the simulator and the display in one process, in lock-step on a
// virtual clock. Each frame slot k (t = k / rate) the simulator advances to t
// and its messages go out over the real datalink — loopback UDP sockets, or a
// SocketCAN interface — into the display's real receive threads; the frame
// waits until every message sent so far has arrived, ingests them stamped with
// their virtual send times, takes the StateStore snapshot at t and renders. A
// replay is therefore deterministic (same frames every run on one machine)
// and runs as fast as the CPU allows. Writes selected frames, a contact sheet,
// a frame-time plot and stats.json (docs/scenarios.md).
//
// The messages come from the simulator (a scenario) or from a recording of
// `svs record` (or a tcpdump capture / candump log): each delivered at its
// recorded time from the first, through the same sockets (docs/replay-ci.md).
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "svs/core/result.h"
#include "svs/display/capture.h"
#include "svs/app/config.h"
#include "svs/app/recording.h"

namespace svs::app {

struct ReplayOptions {
  std::string scenario = "default";   // a scenario file, or "default"
  RecordingSource recording;          // path set: replay this recording instead (docs/replay-ci.md)
  std::string size;                   // a recording's WIDTHxHEIGHT override (scenarios: display.view with size_from_scenario)
  double capture_every_s = 0.0;       // > 0: write a frame every so often (scenario default: its [capture]; recordings: 1 s)
  std::string out_dir;                // empty: write nothing (tests)
  app::Config display;            // render settings etc.; size and terrain come from the scenario
  bool size_from_scenario = true;     // false: keep display.view's size
  std::string can_interface;          // for scenarios with CAN streams (e.g. vcan0)
  double max_duration_s = 0.0;        // > 0: stop early
  std::set<std::int64_t> keep_frames; // frame indices returned in memory (tests)
  double sync_timeout_s = 2.0;        // a message not arriving by then: the frame misses its slot
  double frame_rate_hz = 0.0;         // > 0: override the scenario's frame rate (CI: fewer frames)
  bool data_layers = true;            // false: no trajectory/runway/weather layers (terrain + PFD only)
  double max_latency_ms = 0.0;        // > 0: override the scenario's latency bound
  bool progress = false;              // a progress line on a terminal (stderr)
  // Replay-driven CI (command_replay, after the run; docs/replay-ci.md):
  std::string golden_dir;             // compare the written frames with these; report in out_dir/golden/
  bool update_golden = false;         // accept the written frames as golden_dir's
  std::string baseline;               // a stats.json to compare the render times with
  double timing_tolerance = 0.10;     // a regression beyond the noise: the median ratio's interval above 1 + this
};

struct LatencyStats {
  double p50_ms = 0.0, p99_ms = 0.0, max_ms = 0.0;
  std::uint64_t samples = 0;
};

struct ReplaySource {
  std::string name;
  std::uint64_t sent = 0, received = 0, messages = 0, decode_errors = 0, drops = 0, garbage_injected = 0;
  std::uint64_t range_errors = 0, position_jumps = 0;  // the datalink's plausibility checks (values made invalid)
};

// What one frame showed (for the failure tests and stats).
struct ReplayFrame {
  double t_s = 0.0;
  double render_ms = 0.0;
  bool terrain_drawn = false;       // attitude and position good: the synthetic view is up
  std::vector<std::string> flags;   // the PFD's annunciations, e.g. "ATT FAIL", "SVS UNAVAILABLE"
  bool terrain_shown = false;       // the frame drew the synthetic terrain (every removal cause and the SVS switch applied)
};

struct ReplayResult {
  std::string scenario;
  double rate_hz = 30.0;
  std::int64_t frames = 0;            // rendered (fewer than the scenario's when stopped by a signal)
  std::string stopped_by;             // "SIGINT" / "SIGTERM" when a signal ended the replay early
  std::uint64_t deadline_misses = 0;  // slots whose inputs did not arrive in time (virtual clock)
  std::uint64_t over_budget = 0;      // frames whose wall-clock render time exceeded the period
  double p50_ms = 0.0, p99_ms = 0.0, max_ms = 0.0, mean_ms = 0.0;  // wall-clock render time
  LatencyStats latency;              // virtual clock: arrival -> end of the slot of the first frame using it
  LatencyStats latency_with_render;  // the same with the measured render time instead of the slot end (information)
  std::vector<ReplaySource> sources;
  std::uint64_t unexplained_decode_errors = 0;  // decode errors beyond the injected garbage
  std::vector<std::string> check_failures;      // empty: every check passed
  std::vector<double> frame_ms;
  std::vector<ReplayFrame> frame_log;
  std::vector<std::pair<double, std::string>> failure_timeline;  // (t, "attitude") as they start
  std::map<std::int64_t, display::Image> kept;  // ReplayOptions::keep_frames
  std::vector<std::string> written;             // files in out_dir
  double wall_s = 0.0;
  std::string stats_json;
  bool passed() const { return check_failures.empty(); }
};

Result<ReplayResult> run_replay(const ReplayOptions& options);

// The `svs replay` command: runs, prints a summary, returns the exit status
// (0 all checks passed, 1 an error, 2 a check failed).
int command_replay(const ReplayOptions& options);

}  // namespace svs::app
