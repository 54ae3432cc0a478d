// svs bench: the real-time frame-budget benchmark (docs/bench.md). For each
// scenario x render profile the simulator and the display run in one process
// in REAL time: a sender thread advances the simulator with the wall clock and
// sends each message at its time over loopback UDP into the display's receive
// threads; the display loop runs at the profile's rate on the FrameClock, with
// the DegradePolicy fed every frame. It measures frame times against the
// deadline, datalink-to-frame latency (receive -> render end of the first
// frame whose snapshot saw the message), per-pass medians on every Nth frame
// and the app's CPU steps, prints a table per profile and writes bench.json
// and a frame-time plot per run. A program, not a timed test.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "svs/core/result.h"
#include "svs/app/config.h"
#include "svs/display/degrade.h"

namespace svs::app {

struct BenchOptions {
  std::vector<std::string> scenarios;             // files or "default"; empty: default + Kauai
  std::vector<std::string> profiles{"full", "lean"};
  app::Config display;                        // base settings (--config); size from --size
  std::string out_dir = "svs-bench";
  double duration_s = 0.0;                        // > 0: stop after this many seconds of each scenario
  bool degrade = true;
  int profile_every = 10;                         // every Nth frame times each pass (0: never)
  // A scenario on a DEM is drawn as the chunked LOD of a tile pyramid built
  // into out_dir (svs prep; a no-op when up to date): the terrain error stays
  // within tau on screen. false: the grid mesh (svs replay's), error not bounded.
  bool lod = true;
};

struct BenchRun {
  std::string scenario, profile;
  double rate_hz = 0.0;
  double duration_s = 0.0;
  // Frames without pass profiling (the glFinish per pass would inflate them).
  std::uint64_t frames = 0, missed = 0;
  double p50_ms = 0.0, p99_ms = 0.0, max_ms = 0.0, mean_ms = 0.0;
  std::uint64_t profiled_frames = 0, profiled_missed = 0;
  std::uint64_t skipped_slots = 0;  // periods with no frame started (after overruns)
  double latency_p50_ms = 0.0, latency_p99_ms = 0.0, latency_max_ms = 0.0;
  std::uint64_t latency_samples = 0;
  std::uint64_t messages_sent = 0, send_errors = 0, received = 0, drops = 0;
  std::vector<std::pair<std::string, double>> pass_median_ms;  // in pass order
  std::vector<std::pair<std::string, double>> pass_gpu_median_ms;  // GL timer queries, where the driver has them
  std::vector<std::pair<std::string, double>> cpu_median_ms;   // snapshot, inputs_overlay, submit, finish, coverage
  std::vector<display::DegradeEvent> degrade_events;
  int final_level = 0;
  int max_level = 0;  // the steps the policy has for this profile (0: nothing it could shed)
  std::size_t remeshes = 0;
  std::string terrain;          // "lod" or "grid"
  double tau_px = 0.0;          // LOD: the configured screen-space error bound
  double tau_max_px = 0.0;      // LOD: the largest bound in force during the run (the degrade policy's tau steps)
  double scene_scale_mean = 1.0;  // the 3D scene's linear scale of the output over the run's frames (forward frame)
  double scene_scale_min = 1.0;
  std::uint64_t scale_changes = 0;  // times the dynamic-resolution controller moved it
  std::vector<double> frame_ms;  // the unprofiled frames, in order (the plot)
};

struct BenchResult {
  std::vector<BenchRun> runs;
  std::vector<std::string> skipped;  // "kauai-princeville: ... not found"
  std::string machine, gl;
  int width_px = 0, height_px = 0;
  std::vector<std::string> written;
};

Result<BenchResult> run_bench(const BenchOptions& options);

// Where a scenario argument is: "default", the path as given, under
// $SVS_SCENARIO_DIR (by file name), or under the source tree baked in at build.
std::string find_scenario(const std::string& name);

void add_bench_command(CLI::App& app);

}  // namespace svs::app
