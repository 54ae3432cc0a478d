#include "svs/app/bench.h"

#include <sys/utsname.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include <spdlog/spdlog.h>

#include "svs/app/frame_loop.h"
#include "svs/app/stop_signal.h"
#include "svs/app/report_images.h"
#include "svs/app/scenario_display.h"
#include "svs/app/scene.h"
#include "svs/app/session.h"
#include "svs/datalink/ingest.h"
#include "svs/datalink/state_store.h"
#include "svs/datalink/transport.h"
#include "svs/display/camera.h"
#include "svs/display/frame_clock.h"
#include "svs/display/renderer.h"
#include "svs/sim/scenario.h"
#include "svs/sim/simulator.h"
#include "svs/terrain/dem_readers.h"
#include "svs/terrain/prep.h"
#include "svs/symbology/pfd.h"

namespace svs::app {
namespace {

// Receive times of the messages decoded into the store, in order. The decode
// thread appends after ingesting, so a message taken here before a snapshot
// is in that snapshot (one ingested between the take and the snapshot is
// counted for the next frame: latency is over- rather than under-stated).
struct Arrivals {
  std::mutex mutex;
  std::vector<TimePoint> pending;
  void push(TimePoint t) {
    std::lock_guard lock(mutex);
    pending.push_back(t);
  }
  std::vector<TimePoint> take() {
    std::lock_guard lock(mutex);
    std::vector<TimePoint> out;
    out.swap(pending);
    return out;
  }
};

double ms_between(TimePoint a, TimePoint b) { return seconds_between(a, b) * 1000.0; }

double median(std::vector<double> v) { return display::percentile(std::move(v), 50.0); }

std::string machine_description() {
  std::string model;
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  }
  utsname u{};
  std::string system = ::uname(&u) == 0 ? std::string(u.sysname) + " " + u.release + " " + u.machine : "unknown";
  return std::to_string(std::thread::hardware_concurrency()) + " cores" + (model.empty() ? "" : " (" + model + ")") +
         ", " + system;
}

// The sender: the simulator on the wall clock, each message sent at its time
// (2 ms steps, as `svs sim` does).
struct Sender {
  std::thread thread;
  std::atomic<bool> done{false}, stop{false};
  std::atomic<std::uint64_t> sent{0}, errors{0};
  std::string first_error;  // written by the thread before done, read after join
  // An early return (an error) must not leave the thread running.
  ~Sender() {
    stop = true;
    if (thread.joinable()) thread.join();
  }
};

struct Sample {
  bool profiled = false;
  double snapshot_ms = 0, inputs_ms = 0, submit_ms = 0, finish_ms = 0, coverage_ms = 0;
};

// One scenario at one profile, in real time.
Result<BenchRun> bench_one(const sim::Scenario& sc, const display::RenderProfile& profile, const BenchOptions& options,
                           BenchResult& result) {
  app::Config cfg = scenario_display_config(sc, options.display, /*size_from_scenario=*/false, profile.rate_hz);
  cfg.render = profile.settings;
  BenchRun run;
  run.terrain = "grid";
  cfg.terrain.mesh = options.lod ? TerrainMesh::kLod : TerrainMesh::kGrid;  // a DEM's pyramid from the cache
  if (options.lod && !sc.terrain.procedural()) {
    run.terrain = "lod";
    run.tau_px = run.tau_max_px = cfg.terrain.tau_px;
  }
  auto opened = open_display_view(cfg);
  if (!opened) return opened.error();
  Scene* scene = &(*opened)->scene;
  display::Renderer& renderer = *(*opened)->session.renderer;
  const symbology::Font* font = &(*opened)->font;
  if (result.gl.empty()) result.gl = (*opened)->session.platform->gl_description();
  auto simulator = scenario_simulator(sc, scene->dem);
  if (!simulator) return simulator.error();
  sim::Simulator& sim = **simulator;
  attach_scenario_layers(renderer, sim, sc);

  // The display's datalink: one loopback UDP endpoint per protocol; the decode
  // thread ingests (as Datalink's own decoding does) and then stamps the arrival.
  const std::vector<datalink::Protocol> protocols = scenario_protocols(sc);
  datalink::DatalinkConfig dl;
  for (datalink::Protocol p : protocols) dl.udp.push_back({p, 0, "127.0.0.1", std::nullopt, std::nullopt});
  dl.decode = false;
  dl.queue_capacity = 1 << 16;
  dl.socket_receive_buffer_bytes = 4 << 20;  // a weather product arrives as a burst
  datalink::StateStore store(cfg.datalink.freshness);
  std::vector<std::unique_ptr<datalink::Ingest>> ingests;
  Arrivals arrivals;
  dl.tap = [&ingests, &arrivals](const datalink::Packet& p) {
    ingests[p.channel]->datagram(p.bytes, p.receive_time);
    arrivals.push(p.receive_time);
  };
  auto link = datalink::Datalink::start(dl, store);
  if (!link) return link.error();
  const std::vector<std::uint16_t> ports = (*link)->udp_ports();
  std::map<datalink::Protocol, datalink::UdpSender> senders;
  for (std::size_t i = 0; i < protocols.size(); ++i) {
    const datalink::SourceId id = store.add_source({channel_name(protocols[i], std::to_string(ports[i])),
                                                    datalink::default_priority(protocols[i]),
                                                    sim::expected_period_s(sc, protocols[i]), protocols[i]});
    ingests.push_back(std::make_unique<datalink::Ingest>(store, protocols[i], id));
    auto sender = datalink::UdpSender::open("127.0.0.1", ports[i]);
    if (!sender) return sender.error();
    senders.emplace(protocols[i], std::move(*sender));
  }

  display::Camera camera = make_camera(*scene, cfg);
  camera.set_pose(sim_pose(sim));
  FrameLoop loop(*scene, cfg, renderer, *font, camera,
                 {.layers = true, .degrade = options.degrade, .log_name = "bench " + sc.name + " " + profile.name + ": frame"});

  // Warm-up outside the measurement: Mesa compiles shader variants on first use.
  if (Status s = loop.warm_up(/*with_overlay=*/false, /*profiled_too=*/true); !s) return s.error();
  const double duration = options.duration_s > 0.0 ? std::min(options.duration_s, sim.duration_s()) : sim.duration_s();

  Sender sender;
  const TimePoint t0 = Clock::now();
  sender.thread = std::thread([&] {
    for (double t = 0.0; t <= duration && !sender.stop.load(); t += 0.002) {
      for (const sim::Outgoing& m : sim.advance_to(t)) {
        std::this_thread::sleep_until(t0 + std::chrono::duration_cast<Clock::duration>(Duration(m.t_s)));
        const Status s = senders.at(m.protocol).send(m.bytes);
        if (s) {
          ++sender.sent;
        } else if (sender.errors++ == 0) {
          sender.first_error = s.error().message;
        }
      }
    }
    sender.done = true;
  });

  run.scenario = sc.name;
  run.profile = profile.name;
  run.rate_hz = profile.rate_hz;
  run.duration_s = duration;
  display::FrameClock clock(profile.rate_hz);
  std::vector<Sample> samples;
  std::vector<double> latencies_ms;
  std::map<std::string, std::vector<double>> pass_ms, pass_gpu_ms;
  std::vector<std::string> pass_order, pass_gpu_order;
  Status failed;
  for (std::uint64_t k = 0; !sender.done.load() && stop_requested() == 0; ++k) {
    const TimePoint start = clock.begin_frame();
    Sample sample;
    sample.profiled = options.profile_every > 0 && k % static_cast<std::uint64_t>(options.profile_every) ==
                                                       static_cast<std::uint64_t>(options.profile_every) - 1;
    const std::vector<TimePoint> arrived = arrivals.take();
    const datalink::StateSnapshot snap = store.snapshot(Clock::now());
    const TimePoint t_snap = Clock::now();
    auto frame = loop.step(snap, {.profile = sample.profiled});
    if (!frame) {
      failed = frame.error();
      break;
    }
    const display::FrameRecord& record = clock.end_frame();
    if (sample.profiled) {
      for (const auto& [name, ms] : frame->stats.pass_ms) {
        if (!pass_ms.contains(name)) pass_order.push_back(name);
        pass_ms[name].push_back(ms);
      }
      for (const auto& [name, ms] : frame->stats.pass_gpu_ms) {
        if (!pass_gpu_ms.contains(name)) pass_gpu_order.push_back(name);
        pass_gpu_ms[name].push_back(ms);
      }
    } else {
      for (TimePoint a : arrived) latencies_ms.push_back(ms_between(a, frame->finished));
    }
    sample.snapshot_ms = ms_between(start, t_snap);
    sample.inputs_ms = ms_between(t_snap, frame->inputs_done);
    sample.submit_ms = ms_between(frame->inputs_done, frame->submitted);
    sample.finish_ms = ms_between(frame->submitted, frame->finished);
    if (!record.deadline_met) {
      // Counted in the table and bench.json; one line per miss only with -v-level logging.
      spdlog::debug("bench {} {}: frame {} missed its deadline: {:.2f} ms > {:.2f} ms{}", sc.name, profile.name,
                   record.index, record.frame_ms, 1000.0 / profile.rate_hz, sample.profiled ? " (profiled frame)" : "");
    }
    // A profiled frame's time includes a glFinish per pass: it would shed work
    // (or block a restore) for a cost the display never pays, so the policy skips it.
    if (loop.record_deadline(record.deadline_met, &record, sample.profiled) && run.terrain == "lod") {
      run.tau_max_px = std::max(run.tau_max_px, loop.degrade().tau_px());
    }
    const TimePoint c0 = Clock::now();
    if (Status s = loop.read_coverage(record.index); !s) {
      failed = s.error();
      break;
    }
    sample.coverage_ms = ms_between(c0, Clock::now());
    samples.push_back(sample);
  }
  sender.stop = true;
  sender.thread.join();
  (*link)->stop();
  if (!failed) return failed.error();
  if (sender.errors > 0) {
    return make_error(ErrorCode::kIo, sc.name + ": " + std::to_string(sender.errors.load()) +
                                          " messages could not be sent, the first: " + sender.first_error);
  }

  // The summary over the unprofiled frames; the profiled ones counted apart.
  std::vector<display::FrameRecord> plain;
  std::vector<double> snapshot_ms, inputs_ms, submit_ms, finish_ms, coverage_ms;
  const std::vector<display::FrameRecord>& records = clock.records();
  for (std::size_t i = 0; i < records.size() && i < samples.size(); ++i) {
    const Sample& s = samples[i];
    if (s.profiled) {
      ++run.profiled_frames;
      run.profiled_missed += records[i].deadline_met ? 0 : 1;
      continue;
    }
    plain.push_back(records[i]);
    run.frame_ms.push_back(records[i].frame_ms);
    snapshot_ms.push_back(s.snapshot_ms);
    inputs_ms.push_back(s.inputs_ms);
    submit_ms.push_back(s.submit_ms);
    finish_ms.push_back(s.finish_ms);
    coverage_ms.push_back(s.coverage_ms);
  }
  const display::FrameSummary summary = display::summarize(plain, profile.rate_hz, clock.summary().skipped_slots);
  run.frames = summary.frames;
  run.missed = summary.missed;
  run.p50_ms = summary.p50_ms;
  run.p99_ms = summary.p99_ms;
  run.max_ms = summary.max_ms;
  run.mean_ms = summary.mean_ms;
  run.skipped_slots = summary.skipped_slots;
  run.latency_samples = latencies_ms.size();
  run.latency_p50_ms = display::percentile(latencies_ms, 50.0);
  run.latency_p99_ms = display::percentile(latencies_ms, 99.0);
  run.latency_max_ms = latencies_ms.empty() ? 0.0 : *std::max_element(latencies_ms.begin(), latencies_ms.end());
  run.messages_sent = sender.sent;
  for (const datalink::ChannelStats& c : (*link)->stats()) {
    run.received += c.received;
    run.drops += c.queue_drops + c.kernel_drops;
  }
  for (const std::string& name : pass_order) run.pass_median_ms.emplace_back(name, median(pass_ms[name]));
  for (const std::string& name : pass_gpu_order) run.pass_gpu_median_ms.emplace_back(name, median(pass_gpu_ms[name]));
  run.cpu_median_ms = {{"snapshot", median(snapshot_ms)},
                       {"inputs_overlay", median(inputs_ms)},
                       {"submit", median(submit_ms)},
                       {"finish", median(finish_ms)},
                       {"coverage", median(coverage_ms)}};
  run.remeshes = loop.remeshes();
  run.scene_scale_mean = loop.scene_scale().mean();
  run.scene_scale_min = loop.scene_scale().min;
  run.scale_changes = loop.degrade().scale_changes();
  run.degrade_events = loop.degrade().events();
  run.final_level = loop.degrade().level();
  run.max_level = options.degrade ? loop.degrade().max_level() : 0;
  return run;
}

std::string pairs_json(const std::vector<std::pair<std::string, double>>& pairs) {
  std::string j = "{";
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    j += std::string(i ? ", " : "") + display::json_string(pairs[i].first) + ": " + json_number(pairs[i].second);
  }
  return j + "}";
}

std::string bench_json(const BenchResult& r, const BenchOptions& options) {
  std::string j = "{\n";
  j += "  \"machine\": " + display::json_string(r.machine) + ",\n";
  j += "  \"gl\": " + display::json_string(r.gl) + ",\n";
  j += "  \"width_px\": " + std::to_string(r.width_px) + ", \"height_px\": " + std::to_string(r.height_px) + ",\n";
  j += "  \"clock\": \"real time\",\n";
  j += "  \"degrade\": " + std::string(options.degrade ? "true" : "false") + ",\n";
  j += "  \"profile_every\": " + std::to_string(options.profile_every) + ",\n";
  j += "  \"skipped\": [";
  for (std::size_t i = 0; i < r.skipped.size(); ++i) j += std::string(i ? ", " : "") + display::json_string(r.skipped[i]);
  j += "],\n  \"profiles\": {";
  bool first_profile = true;
  for (const std::string& profile : options.profiles) {
    j += std::string(first_profile ? "\n" : ",\n") + "    " + display::json_string(profile) + ": {";
    first_profile = false;
    bool first_run = true;
    for (const BenchRun& run : r.runs) {
      if (run.profile != profile) continue;
      j += std::string(first_run ? "\n" : ",\n") + "      " + display::json_string(run.scenario) + ": {\n";
      first_run = false;
      const std::string in = "        ";
      j += in + "\"rate_hz\": " + json_number(run.rate_hz) + ", \"duration_s\": " + json_number(run.duration_s) + ",\n";
      j += in + "\"frames\": " + std::to_string(run.frames) + ", \"missed\": " + std::to_string(run.missed) +
           ", \"skipped_slots\": " + std::to_string(run.skipped_slots) + ",\n";
      j += in + "\"p50_ms\": " + json_number(run.p50_ms) + ", \"p99_ms\": " + json_number(run.p99_ms) +
           ", \"max_ms\": " + json_number(run.max_ms) + ", \"mean_ms\": " + json_number(run.mean_ms) + ",\n";
      j += in + "\"profiled_frames\": " + std::to_string(run.profiled_frames) +
           ", \"profiled_missed\": " + std::to_string(run.profiled_missed) + ",\n";
      j += in + "\"latency_p50_ms\": " + json_number(run.latency_p50_ms) + ", \"latency_p99_ms\": " +
           json_number(run.latency_p99_ms) + ", \"latency_max_ms\": " + json_number(run.latency_max_ms) +
           ", \"latency_samples\": " + std::to_string(run.latency_samples) + ",\n";
      j += in + "\"messages_sent\": " + std::to_string(run.messages_sent) + ", \"received\": " + std::to_string(run.received) +
           ", \"drops\": " + std::to_string(run.drops) + ", \"remeshes\": " + std::to_string(run.remeshes) + ",\n";
      j += in + "\"pass_median_ms\": " + pairs_json(run.pass_median_ms) + ",\n";
      j += in + "\"pass_gpu_median_ms\": " + pairs_json(run.pass_gpu_median_ms) + ",\n";
      j += in + "\"cpu_median_ms\": " + pairs_json(run.cpu_median_ms) + ",\n";
      j += in + "\"terrain\": " + display::json_string(run.terrain) + ", \"tau_px\": " + json_number(run.tau_px) +
           ", \"tau_max_px\": " + json_number(run.tau_max_px) + ",\n";
      j += in + "\"scene_scale\": {\"mean\": " + json_number(run.scene_scale_mean) + ", \"min\": " +
           json_number(run.scene_scale_min) + ", \"changes\": " + std::to_string(run.scale_changes) + "},\n";
      j += in + "\"degrade_final_level\": " + std::to_string(run.final_level) + ", \"degrade_max_level\": " +
           std::to_string(run.max_level) + ",\n";
      j += in + "\"degrade_events\": [";
      for (std::size_t i = 0; i < run.degrade_events.size(); ++i) {
        const display::DegradeEvent& e = run.degrade_events[i];
        j += std::string(i ? ",\n" : "\n") + in + "  {\"frame\": " + std::to_string(e.frame) + ", \"t\": " + json_number(e.t_s) +
             ", \"action\": " + display::json_string(e.action) + ", \"level\": " + std::to_string(e.level) +
             ", \"frame_ms\": " + json_number(e.frame_ms) + "}";
      }
      j += std::string(run.degrade_events.empty() ? "" : "\n" + in) + "]\n      }";
    }
    j += std::string(first_run ? "" : "\n    ") + "}";
  }
  j += "\n  }\n}\n";
  return j;
}

void print_tables(const BenchResult& r, const BenchOptions& options) {
  for (const std::string& profile : options.profiles) {
    std::vector<const BenchRun*> runs;
    for (const BenchRun& run : r.runs) {
      if (run.profile == profile) runs.push_back(&run);
    }
    if (runs.empty()) continue;
    std::printf("\nprofile %s @ %.0f Hz, %dx%d\n", profile.c_str(), runs.front()->rate_hz, r.width_px, r.height_px);
    std::printf("  %-20s | %6s | %7s | %7s | %7s | %6s | %11s | %6s | %s\n", "scenario", "frames", "p50", "p99", "max ms",
                "missed", "latency p50", "p99 ms", "degrade changes");
    for (const BenchRun* run : runs) {
      std::printf("  %-20s | %6llu | %7.2f | %7.2f | %7.2f | %6llu | %11.2f | %6.2f | %zu (level %d of %d)\n",
                  run->scenario.c_str(), static_cast<unsigned long long>(run->frames), run->p50_ms, run->p99_ms,
                  run->max_ms, static_cast<unsigned long long>(run->missed), run->latency_p50_ms, run->latency_p99_ms,
                  run->degrade_events.size(), run->final_level, run->max_level);
    }
    for (const BenchRun* run : runs) {
      std::printf("  %s: per-pass medians over %llu profiled frames (every %d; excluded above, %llu missed):\n   ",
                  run->scenario.c_str(), static_cast<unsigned long long>(run->profiled_frames), options.profile_every,
                  static_cast<unsigned long long>(run->profiled_missed));
      for (const auto& [name, ms] : run->pass_median_ms) std::printf(" %s %.2f", name.c_str(), ms);
      if (!run->pass_gpu_median_ms.empty()) {
        std::printf("\n    GL timer queries:");
        for (const auto& [name, ms] : run->pass_gpu_median_ms) std::printf(" %s %.2f", name.c_str(), ms);
      }
      std::printf("\n  %s: CPU-step medians (ms):", run->scenario.c_str());
      for (const auto& [name, ms] : run->cpu_median_ms) std::printf(" %s %.2f", name.c_str(), ms);
      if (run->terrain == "lod") {
        std::printf("\n  %s: terrain chunked LOD, screen-space error <= %.2f px (configured %.2f px)", run->scenario.c_str(),
                    run->tau_max_px, run->tau_px);
      } else {
        std::printf("\n  %s: terrain grid mesh (its screen-space error is not bounded)", run->scenario.c_str());
      }
      std::printf("\n  %s: scene scale mean %.3f, min %.2f (%llu changes)", run->scenario.c_str(), run->scene_scale_mean,
                  run->scene_scale_min, static_cast<unsigned long long>(run->scale_changes));
      std::printf("\n  %s: %llu messages sent, %llu received, %llu dropped, %llu latency samples, %zu remeshes\n",
                  run->scenario.c_str(), static_cast<unsigned long long>(run->messages_sent),
                  static_cast<unsigned long long>(run->received), static_cast<unsigned long long>(run->drops),
                  static_cast<unsigned long long>(run->latency_samples), run->remeshes);
    }
  }
}

struct BenchArgs {
  std::vector<std::string> scenarios;
  std::string profiles = "full,lean";
  std::string size = "1024x768";
  std::string out_dir = "svs-bench";
  std::string config_path;
  double duration_s = 0.0;
  bool no_degrade = false;
  int profile_every = 10;
  std::string terrain = "lod";
};

int run_bench_command(const BenchArgs& a) {
  BenchOptions o;
  o.scenarios = a.scenarios;
  o.out_dir = a.out_dir;
  o.duration_s = a.duration_s;
  o.degrade = !a.no_degrade;
  o.profile_every = a.profile_every;
  o.lod = a.terrain == "lod";
  o.profiles.clear();
  std::stringstream list(a.profiles);
  for (std::string p; std::getline(list, p, ',');) {
    if (!p.empty()) o.profiles.push_back(p);
  }
  if (Status s = apply_display_options(o.display, a.config_path, a.size); !s) {
    std::fprintf(stderr, "svs: error: %s\n", s.error().message.c_str());
    return 1;
  }
  // [degrade] enabled = false in the --config file is the same as --no-degrade.
  o.degrade = o.degrade && o.display.degrade.enabled;
  auto r = run_bench(o);
  if (!r) {
    std::fprintf(stderr, "svs: error: %s\n", r.error().message.c_str());
    return 1;
  }
  print_tables(*r, o);
  std::printf("\nsvs bench: %s, %s\n", r->machine.c_str(), r->gl.c_str());
  std::printf("svs bench: wrote %zu files to %s\n", r->written.size(), o.out_dir.c_str());
  if (stop_requested() != 0) {
    std::printf("svs bench: stopped by %s; the tables and bench.json cover what ran\n", stop_signal_name());
    return stopped_exit_status();
  }
  return 0;
}

}  // namespace

std::string find_scenario(const std::string& name) {
  namespace fs = std::filesystem;
  if (name == "default" || fs::exists(name)) return name;
  const std::string file = fs::path(name).filename().string();
  if (const char* dir = std::getenv("SVS_SCENARIO_DIR"); dir != nullptr && fs::exists(fs::path(dir) / file)) {
    return (fs::path(dir) / file).string();
  }
  if (fs::exists(fs::path(SVS_SOURCE_DIR) / name)) return (fs::path(SVS_SOURCE_DIR) / name).string();
  if (fs::exists(fs::path(SVS_SOURCE_DIR) / "sim/scenarios" / file)) return (fs::path(SVS_SOURCE_DIR) / "sim/scenarios" / file).string();
  return name;  // loading it names the missing file
}

Result<BenchResult> run_bench(const BenchOptions& options) {
  install_stop_handlers();  // first: a signal during start-up still ends the bench with its report
  if (options.profile_every < 0) return make_error(ErrorCode::kConfig, "--profile-every must be 0 (never) or more");
  const std::vector<std::string> names =
      options.scenarios.empty() ? std::vector<std::string>{"default", "sim/scenarios/kauai-princeville.toml"} : options.scenarios;
  std::vector<display::RenderProfile> profiles;
  for (const std::string& name : options.profiles) {
    auto p = display::render_profile(name, options.display.render);
    if (!p) return p.error();
    profiles.push_back(std::move(*p));
  }
  if (profiles.empty()) return make_error(ErrorCode::kConfig, "--profile: no profile given (full, lean)");
  std::vector<sim::Scenario> scenarios;
  BenchResult result;
  for (const std::string& name : names) {
    auto sc = sim::load_scenario(find_scenario(name));
    if (!sc) return sc.error();
    for (const sim::StreamSpec& s : sc->datalink.streams) {
      if (datalink::is_can(s.protocol)) {
        return make_error(ErrorCode::kConfig, sc->name + " sends " + datalink::to_string(s.protocol) +
                                                  " over CAN: svs bench sends over loopback UDP only (use datalink.profile = \"udp\")");
      }
    }
    if (!sc->terrain.procedural() && !std::filesystem::exists(sc->terrain.dem)) {
      const std::string why = sc->name + ": skipped, its terrain " + sc->terrain.dem + " is not there (../shared/data, see SOURCES.md)";
      std::printf("svs bench: %s\n", why.c_str());
      result.skipped.push_back(why);
      continue;
    }
    scenarios.push_back(std::move(*sc));
  }
  result.machine = machine_description();
  result.width_px = static_cast<int>(options.display.view.width_px);
  result.height_px = static_cast<int>(options.display.view.height_px);
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) return make_error(ErrorCode::kIo, "cannot create " + options.out_dir + ": " + ec.message());
  auto report_font = symbology::Font::load(symbology::kDefaultFontPath, 14);
  if (!report_font) return report_font.error();

  for (const display::RenderProfile& profile : profiles) {
    for (const sim::Scenario& sc : scenarios) {
      if (stop_requested() != 0) break;  // what ran so far is still reported
      std::printf("svs bench: %s, profile %s @ %.0f Hz, %dx%d, real time...\n", sc.name.c_str(), profile.name.c_str(),
                  profile.rate_hz, result.width_px, result.height_px);
      std::fflush(stdout);
      auto run = bench_one(sc, profile, options, result);
      if (!run) return make_error(run.error().code, sc.name + " (" + profile.name + "): " + run.error().message);
      char title[200];
      std::snprintf(title, sizeof title, "svs bench %s, profile %s: frame time (start to render end), %dx%d, %.0f Hz, real time",
                    sc.name.c_str(), profile.name.c_str(), result.width_px, result.height_px, profile.rate_hz);
      const display::Image plot =
          frame_time_plot({{"frame ms", run->frame_ms, {30, 90, 200}}}, 1000.0 / profile.rate_hz, *report_font, title);
      const std::string path =
          (std::filesystem::path(options.out_dir) / ("frame-times-" + sc.name + "-" + profile.name + ".png")).string();
      if (Status s = display::write_image(path, plot); !s) return s.error();
      result.written.push_back(path);
      result.runs.push_back(std::move(*run));
    }
  }
  const std::string json_path = (std::filesystem::path(options.out_dir) / "bench.json").string();
  if (Status s = write_text_file(json_path, bench_json(result, options)); !s) return s.error();
  result.written.push_back(json_path);
  return result;
}

void add_bench_command(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "real-time frame-budget benchmark: scenarios x render profiles, simulator and display in one process "
               "over loopback UDP; prints a table per profile, writes bench.json and frame-time plots (docs/bench.md)");
  cmd->add_option("scenario", a->scenarios, "scenario files or \"default\" (default: default and kauai-princeville)");
  cmd->add_option("--profile", a->profiles, "render profiles, comma-separated (full, lean)");
  cmd->add_option("--size", a->size, "image size WIDTHxHEIGHT");
  cmd->add_option("--out", a->out_dir, "output folder (created)");
  cmd->add_option("--duration", a->duration_s, "seconds of each scenario (0: the whole scenario)")->check(CLI::Range(0.0, 1e6));
  cmd->add_flag("--no-degrade", a->no_degrade, "do not run the degrade policy");
  cmd->add_option("--profile-every", a->profile_every, "time each pass on every Nth frame (0: never)")->check(CLI::Range(0, 1000000));
  cmd->add_option("--config", a->config_path, "display configuration (TOML) the profiles apply over");
  cmd->add_option("--terrain", a->terrain, "a DEM scenario's terrain: lod (its pyramid from the terrain cache, error <= tau) or grid")
      ->check(CLI::IsMember({"lod", "grid"}));
  cmd->callback([a] { throw CLI::RuntimeError(run_bench_command(*a)); });
}

}  // namespace svs::app
