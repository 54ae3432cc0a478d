// svs soak: the display with a live, faulty datalink for minutes or hours (soak.h).
//
// Two threads: the sender flies the scenario on the wall clock lap after lap
// (a fresh simulator each lap, as `svs sim --loop`) and injects the faults
// into what it sends; the main thread is `svs run`'s loop (FrameClock,
// FrameLoop with the degrade policy, present) reading the StateStore the
// datalink's threads decode into. Nothing grows with the run's length: frame
// times go into a fixed histogram, the frame clock is renewed every report.
#include "svs/app/soak.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "svs/app/bench.h"
#include "svs/app/frame_loop.h"
#include "svs/app/scenario_display.h"
#include "svs/app/session.h"
#include "svs/app/stop_signal.h"
#include "svs/datalink/decode.h"
#include "svs/datalink/state_store.h"
#include "svs/datalink/transport.h"
#include "svs/display/frame_clock.h"
#include "svs/sim/scenario.h"
#include "svs/sim/simulator.h"
#include "svs/symbology/pfd.h"

namespace svs::app {

const char* to_string(SoakFault f) {
  switch (f) {
    case SoakFault::kNone: return "none";
    case SoakFault::kPause: return "pause";
    case SoakFault::kGarbage: return "garbage";
    case SoakFault::kJump: return "jump";
    case SoakFault::kNan: return "nan";
    case SoakFault::kOffDem: return "off_dem";
  }
  return "?";
}

namespace {

// Where in each cycle the faults fall (fractions of it), apart so each one's
// effect has cleared before the next: 6 % of the cycle with the sender silent,
// one garbage burst, one jumped datagram, 5 % with NaN attitude, a quarter of
// the cycle off the DEM.
constexpr double kPauseFrom = 0.10, kPauseTo = 0.16;
constexpr double kGarbageAt = 0.25;
constexpr double kJumpAt = 0.35;
constexpr double kNanFrom = 0.45, kNanTo = 0.50;
constexpr double kOffDemFrom = 0.60, kOffDemTo = 0.85;
constexpr double kJumpDeg = 9.0;  // about 1000 km north: no aircraft flies that between two fixes
constexpr int kGarbagePerPort = 16;

constexpr std::size_t kXPlaneHeader = 5;  // "DATA" + one byte
constexpr std::size_t kXPlaneRecord = 36;  // int32 index + 8 float32

// The float slots of the first record with that index, or null.
unsigned char* xplane_record(std::vector<std::uint8_t>& d, std::int32_t index) {
  if (d.size() < kXPlaneHeader || std::memcmp(d.data(), "DATA", 4) != 0) return nullptr;
  for (std::size_t at = kXPlaneHeader; at + kXPlaneRecord <= d.size(); at += kXPlaneRecord) {
    std::int32_t i = 0;
    std::memcpy(&i, d.data() + at, 4);  // little-endian on every machine we build for
    if (i == index) return d.data() + at + 4;
  }
  return nullptr;
}

float get_float(const unsigned char* p) {
  float v = 0.0f;
  std::memcpy(&v, p, 4);
  return v;
}
void put_float(unsigned char* p, float v) { std::memcpy(p, &v, 4); }

}  // namespace

SoakFault soak_window_fault(double t_s, double cycle_s) {
  if (cycle_s <= 0.0) return SoakFault::kNone;
  const double f = std::fmod(t_s, cycle_s) / cycle_s;
  if (f >= kPauseFrom && f < kPauseTo) return SoakFault::kPause;
  if (f >= kNanFrom && f < kNanTo) return SoakFault::kNan;
  if (f >= kOffDemFrom && f < kOffDemTo) return SoakFault::kOffDem;
  return SoakFault::kNone;
}

double soak_fault_instant(SoakFault instant, double cycle_s) {
  return (instant == SoakFault::kGarbage ? kGarbageAt : kJumpAt) * cycle_s;
}

bool xplane_shift_latitude(std::vector<std::uint8_t>& datagram, double delta_deg) {
  unsigned char* v = xplane_record(datagram, 20);
  if (v == nullptr) return false;
  put_float(v, static_cast<float>(get_float(v) + delta_deg));
  return true;
}

bool xplane_nan_attitude(std::vector<std::uint8_t>& datagram) {
  unsigned char* v = xplane_record(datagram, 17);
  if (v == nullptr) return false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int slot : {0, 1, 2}) put_float(v + 4 * slot, nan);  // pitch, roll, true heading
  return true;
}

std::uint64_t resident_set_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t size_pages = 0, resident_pages = 0;
  if (!(statm >> size_pages >> resident_pages)) return 0;
  return resident_pages * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

std::size_t open_file_descriptors() {
  std::error_code ec;
  std::size_t n = 0;
  for (auto it = std::filesystem::directory_iterator("/proc/self/fd", ec);
       !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
    ++n;
  }
  return n > 0 ? n - 1 : 0;  // the iterator's own descriptor
}

void FrameTimeHistogram::add(double ms) {
  if (!std::isfinite(ms) || ms < 0.0) ms = 0.0;
  const auto bin = static_cast<std::size_t>(std::min(ms / kBinMs, static_cast<double>(kBins)));
  ++bins_[bin];
  ++count_;
  max_ms_ = std::max(max_ms_, ms);
}

double FrameTimeHistogram::percentile_ms(double p) const {
  if (count_ == 0) return 0.0;
  const auto rank = static_cast<std::uint64_t>(std::ceil(std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i <= kBins; ++i) {
    seen += bins_[i];
    if (seen >= std::max<std::uint64_t>(rank, 1)) {
      return i == kBins ? max_ms_ : std::min(max_ms_, static_cast<double>(i + 1) * kBinMs);
    }
  }
  return max_ms_;
}

namespace {

// What the sender did, read by the main thread for the reports.
struct Injected {
  std::atomic<std::uint64_t> sent{0}, send_errors{0}, laps{0};
  std::atomic<std::uint64_t> pauses{0}, paused_messages{0};
  std::atomic<std::uint64_t> garbage_bursts{0}, garbage_datagrams{0};
  std::atomic<std::uint64_t> jumps{0};
  std::atomic<std::uint64_t> nan_windows{0}, nan_datagrams{0};
  std::atomic<std::uint64_t> off_dem_windows{0}, off_dem_datagrams{0};
};

struct SenderThread {
  std::thread thread;
  std::atomic<bool> stop{false};
  ~SenderThread() {
    stop = true;
    if (thread.joinable()) thread.join();
  }
};

struct Annunciation {
  std::uint64_t frames = 0;  // frames it was shown in
  std::uint64_t raised = 0;  // times it appeared (absent in the frame before)
};

// Everything a report shows; the main thread owns it.
struct SoakState {
  double elapsed_s = 0.0;
  std::uint64_t frames = 0, missed = 0, missed_frames = 0, skipped_slots = 0;
  FrameTimeHistogram frame_ms;
  std::uint64_t rss_start = 0, rss_now = 0, rss_max = 0;
  std::size_t fds_start = 0, fds_now = 0, fds_max = 0;
  std::map<std::string, Annunciation> annunciations;
  std::vector<std::string> previous_flags;
  std::uint64_t frames_without_pose = 0, frames_stale = 0;
  std::uint64_t terrain_returns = 0;  // frames back over the terrain after frames outside it
  bool outside_terrain = false;
  datalink::SourceCounters datalink;  // summed over the sources
  std::uint64_t received = 0, queue_drops = 0, kernel_drops = 0;
};

std::string counters_json(const datalink::SourceCounters& c) {
  std::string by_kind;
  for (std::size_t k = 0; k < datalink::kDecodeErrorCount; ++k) {
    if (c.errors_by_kind[k] == 0) continue;
    by_kind += (by_kind.empty() ? "" : ", ") + display::json_string(datalink::to_string(static_cast<datalink::DecodeError>(k))) +
               ": " + std::to_string(c.errors_by_kind[k]);
  }
  return "{\"messages\": " + std::to_string(c.messages) + ", \"decode_errors\": " + std::to_string(c.decode_errors) +
         ", \"range_errors\": " + std::to_string(c.range_errors) + ", \"position_jumps\": " + std::to_string(c.position_jumps) +
         ", \"position_reacquired\": " + std::to_string(c.position_reacquired) + ", \"drops\": " + std::to_string(c.drops) +
         ", \"sequence_gaps\": " + std::to_string(c.sequence_gaps) + ", \"errors_by_kind\": {" + by_kind + "}}";
}

std::string report_json(const SoakState& s, const Injected& in, std::uint64_t frames_outside_terrain, std::size_t remeshes,
                        std::uint64_t cautions) {
  std::string ann;
  for (const auto& [name, a] : s.annunciations) {
    ann += (ann.empty() ? "" : ", ") + display::json_string(name) + ": {\"frames\": " + std::to_string(a.frames) +
           ", \"raised\": " + std::to_string(a.raised) + "}";
  }
  const auto n = [](const std::atomic<std::uint64_t>& v) { return std::to_string(v.load()); };
  return "{\"elapsed_s\": " + json_number(s.elapsed_s) + ", \"frames\": " + std::to_string(s.frames) +
         ", \"frame_ms\": {\"p50\": " + json_number(s.frame_ms.percentile_ms(50.0)) +
         ", \"p99\": " + json_number(s.frame_ms.percentile_ms(99.0)) + ", \"max\": " + json_number(s.frame_ms.max_ms()) +
         "}, \"missed\": " + std::to_string(s.missed) + ", \"missed_frames\": " + std::to_string(s.missed_frames) +
         ", \"skipped_slots\": " + std::to_string(s.skipped_slots) + ", \"display_cautions\": " + std::to_string(cautions) +
         ", \"rss_bytes\": {\"start\": " + std::to_string(s.rss_start) + ", \"now\": " + std::to_string(s.rss_now) +
         ", \"max\": " + std::to_string(s.rss_max) + "}, \"fds\": {\"start\": " + std::to_string(s.fds_start) +
         ", \"now\": " + std::to_string(s.fds_now) + ", \"max\": " + std::to_string(s.fds_max) + "}" +
         ", \"annunciations\": {" + ann + "}, \"frames_without_pose\": " + std::to_string(s.frames_without_pose) +
         ", \"frames_stale\": " + std::to_string(s.frames_stale) +
         ", \"frames_outside_terrain\": " + std::to_string(frames_outside_terrain) +
         ", \"terrain_returns\": " + std::to_string(s.terrain_returns) + ", \"remeshes\": " + std::to_string(remeshes) +
         ", \"datalink\": {\"received\": " + std::to_string(s.received) + ", \"queue_drops\": " + std::to_string(s.queue_drops) +
         ", \"kernel_drops\": " + std::to_string(s.kernel_drops) + ", \"counters\": " + counters_json(s.datalink) + "}" +
         ", \"injected\": {\"sent\": " + n(in.sent) + ", \"send_errors\": " + n(in.send_errors) + ", \"laps\": " + n(in.laps) +
         ", \"pause\": {\"windows\": " + n(in.pauses) + ", \"messages_held\": " + n(in.paused_messages) + "}" +
         ", \"garbage\": {\"bursts\": " + n(in.garbage_bursts) + ", \"datagrams\": " + n(in.garbage_datagrams) + "}" +
         ", \"jump\": {\"datagrams\": " + n(in.jumps) + "}" +
         ", \"nan\": {\"windows\": " + n(in.nan_windows) + ", \"datagrams\": " + n(in.nan_datagrams) + "}" +
         ", \"off_dem\": {\"windows\": " + n(in.off_dem_windows) + ", \"datagrams\": " + n(in.off_dem_datagrams) + "}}}";
}

std::string report_line(const SoakState& s, const Injected& in, std::uint64_t frames_outside_terrain) {
  const int t = static_cast<int>(s.elapsed_s);
  char head[400];
  std::snprintf(head, sizeof head,
                "svs soak: %02d:%02d:%02d | frames %llu | p50 %.1f p99 %.1f max %.1f ms | missed %llu | RSS %.1f MB "
                "(start %.1f, max %.1f) | fds %zu (start %zu) | decode errors %llu, range errors %llu, jumps %llu, "
                "outside terrain %llu frames | faults: %llu pauses, %llu garbage, %llu jumps, %llu NaN, %llu off-DEM",
                t / 3600, t / 60 % 60, t % 60, static_cast<unsigned long long>(s.frames), s.frame_ms.percentile_ms(50.0),
                s.frame_ms.percentile_ms(99.0), s.frame_ms.max_ms(), static_cast<unsigned long long>(s.missed),
                static_cast<double>(s.rss_now) / 1e6, static_cast<double>(s.rss_start) / 1e6,
                static_cast<double>(s.rss_max) / 1e6, s.fds_now, s.fds_start,
                static_cast<unsigned long long>(s.datalink.decode_errors),
                static_cast<unsigned long long>(s.datalink.range_errors),
                static_cast<unsigned long long>(s.datalink.position_jumps),
                static_cast<unsigned long long>(frames_outside_terrain),
                static_cast<unsigned long long>(in.pauses.load()), static_cast<unsigned long long>(in.garbage_bursts.load()),
                static_cast<unsigned long long>(in.jumps.load()), static_cast<unsigned long long>(in.nan_windows.load()),
                static_cast<unsigned long long>(in.off_dem_windows.load()));
  std::string line = head;
  std::string ann;
  for (const auto& [name, a] : s.annunciations) {
    ann += (ann.empty() ? "" : ", ") + name + " " + std::to_string(a.raised) + "x/" + std::to_string(a.frames) + "f";
  }
  return line + "\n  annunciations (raised x / frames f): " + (ann.empty() ? "none" : ann);
}

void sample_process(SoakState& s) {
  s.rss_now = resident_set_bytes();
  s.fds_now = open_file_descriptors();
  s.rss_max = std::max(s.rss_max, s.rss_now);
  s.fds_max = std::max(s.fds_max, s.fds_now);
}

void count_datalink(SoakState& s, const datalink::StateSnapshot& snap, const datalink::Datalink& link) {
  s.datalink = {};
  for (const datalink::SourceSnapshot& src : snap.sources) {
    const datalink::SourceCounters& c = src.counters;
    s.datalink.messages += c.messages;
    s.datalink.decode_errors += c.decode_errors;
    s.datalink.range_errors += c.range_errors;
    s.datalink.position_jumps += c.position_jumps;
    s.datalink.position_reacquired += c.position_reacquired;
    s.datalink.drops += c.drops;
    s.datalink.sequence_gaps += c.sequence_gaps;
    s.datalink.sequence_repeats += c.sequence_repeats;
    for (std::size_t k = 0; k < datalink::kDecodeErrorCount; ++k) s.datalink.errors_by_kind[k] += c.errors_by_kind[k];
  }
  s.received = s.queue_drops = s.kernel_drops = 0;
  for (const datalink::ChannelStats& c : link.stats()) {
    s.received += c.received;
    s.queue_drops += c.queue_drops;
    s.kernel_drops += c.kernel_drops;
  }
}

void count_annunciations(SoakState& s, const std::vector<std::string>& flags) {
  for (const std::string& f : flags) {
    Annunciation& a = s.annunciations[f];
    ++a.frames;
    if (std::find(s.previous_flags.begin(), s.previous_flags.end(), f) == s.previous_flags.end()) ++a.raised;
  }
  s.previous_flags = flags;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "svs: error: %s\n", message.c_str());
  return 1;
}

}  // namespace

int command_soak(const SoakOptions& options) {
  install_stop_handlers();  // first: a signal during start-up still ends the soak with its report
  spdlog::set_level(spdlog::level::warn);  // as run and bench: the reports are the output
  if (!(options.minutes > 0.0) || options.minutes > 7 * 24 * 60.0) return fail("--minutes must be within (0, 10080]");
  auto loaded = sim::load_scenario(find_scenario(options.scenario));
  if (!loaded) return fail(loaded.error().message);
  sim::Scenario sc = std::move(*loaded);
  // The soak's datalink: the flight as X-Plane DATA (the only position and
  // attitude source, so every injected fault reaches the display), the GDL90
  // heartbeat and the scenario's weather. The scenario's own failures are left
  // out: the soak's schedule is the only fault source.
  sc.datalink.streams = {{datalink::Protocol::kXPlane, sim::StreamGroup::kAll, 20.0},
                         {datalink::Protocol::kGdl90, sim::StreamGroup::kHeartbeat, 1.0},
                         {datalink::Protocol::kWeather, sim::StreamGroup::kWeather, 1.0 / sc.weather_period_s}};
  sc.failures.clear();
  const double rate_hz = options.rate_hz > 0.0 ? options.rate_hz : sc.frame_rate_hz;
  app::Config cfg = scenario_display_config(sc, options.display, options.size_from_scenario, rate_hz);

  auto opened = open_display_view(cfg);
  if (!opened) return fail(opened.error().message);
  Scene& scene = (*opened)->scene;
  display::Renderer& renderer = *(*opened)->session.renderer;
  auto first = scenario_simulator(sc, scene.dem);
  if (!first) return fail(first.error().message);
  attach_scenario_layers(renderer, **first, sc);
  // Off the DEM: north by the DEM's own height plus a degree, wherever the flight is.
  const double off_dem_deg = std::abs(scene.dem.lat_north_deg - scene.dem.lat_south_deg) + 1.0;

  datalink::StateStore store;
  datalink::DatalinkConfig dl;
  const std::vector<datalink::Protocol> protocols = scenario_protocols(sc);
  for (datalink::Protocol p : protocols) dl.udp.push_back({p, 0, "127.0.0.1", std::nullopt, std::nullopt});
  dl.socket_receive_buffer_bytes = 4 << 20;  // a weather product arrives as a burst
  auto link = datalink::Datalink::start(dl, store);
  if (!link) return fail(link.error().message);
  const std::vector<std::uint16_t> ports = (*link)->udp_ports();
  std::map<datalink::Protocol, datalink::UdpSender> senders;
  std::vector<datalink::UdpSender*> garbage_targets;
  for (std::size_t i = 0; i < protocols.size(); ++i) {
    auto sender = datalink::UdpSender::open("127.0.0.1", ports[i]);
    if (!sender) return fail(sender.error().message);
    garbage_targets.push_back(&senders.emplace(protocols[i], std::move(*sender)).first->second);
  }

  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) return fail("cannot create " + options.out_dir + ": " + ec.message());
  const std::string json_path = (std::filesystem::path(options.out_dir) / "soak.json").string();

  display::Camera camera = make_camera(scene, cfg);
  camera.set_pose(sim_pose(**first));
  FrameLoop loop(scene, cfg, renderer, (*opened)->font, camera, {.layers = true, .degrade = cfg.degrade.enabled, .log_name = "soak frame"});
  if (Status s = loop.warm_up(/*with_overlay=*/true); !s) return fail(s.error().message);

  const double duration_s = options.minutes * 60.0;
  const double cycle_s = options.fault_cycle_s;
  std::printf("svs soak: %s, %.1f min at %.0f Hz, %lldx%lld headless, faults every %.0f s; reports every %.0f s to %s\n",
              sc.name.c_str(), options.minutes, rate_hz, static_cast<long long>(cfg.view.width_px),
              static_cast<long long>(cfg.view.height_px), cycle_s, options.report_every_s, json_path.c_str());
  std::fflush(stdout);

  Injected injected;
  SenderThread sender;
  const TimePoint t0 = Clock::now();
  sender.thread = std::thread([&] {
    std::mt19937 rng(0x50a4);  // garbage bytes: deterministic, so a run's counters can be compared
    std::uint64_t cycle_garbage = std::numeric_limits<std::uint64_t>::max(), cycle_jump = cycle_garbage;
    SoakFault window = SoakFault::kNone;
    while (!sender.stop.load()) {
      auto simulator = scenario_simulator(sc, scene.dem);
      if (!simulator) {
        ++injected.send_errors;
        return;
      }
      const TimePoint lap0 = Clock::now();
      ++injected.laps;
      for (double t = 0.0; t <= (*simulator)->duration_s() && !sender.stop.load(); t += 0.002) {
        for (sim::Outgoing& m : (*simulator)->advance_to(t)) {
          const TimePoint due = lap0 + std::chrono::duration_cast<Clock::duration>(Duration(m.t_s));
          std::this_thread::sleep_until(due);
          const double soak_t = seconds_between(t0, due);
          const auto cycle = static_cast<std::uint64_t>(soak_t / cycle_s);
          const double in_cycle = soak_t - static_cast<double>(cycle) * cycle_s;
          const SoakFault now = soak_window_fault(soak_t, cycle_s);
          if (now != window && now != SoakFault::kNone) {
            ++(now == SoakFault::kPause ? injected.pauses : now == SoakFault::kNan ? injected.nan_windows : injected.off_dem_windows);
          }
          window = now;
          if (cycle != cycle_garbage && in_cycle >= soak_fault_instant(SoakFault::kGarbage, cycle_s)) {
            cycle_garbage = cycle;
            ++injected.garbage_bursts;
            for (datalink::UdpSender* target : garbage_targets) {
              for (int g = 0; g < kGarbagePerPort; ++g) {
                std::vector<std::uint8_t> junk(1 + rng() % 200);
                for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
                if (target->send(junk)) ++injected.garbage_datagrams;
                else ++injected.send_errors;
              }
            }
          }
          if (now == SoakFault::kPause) {
            ++injected.paused_messages;
            continue;
          }
          if (m.protocol == datalink::Protocol::kXPlane) {
            if (now == SoakFault::kNan && xplane_nan_attitude(m.bytes)) ++injected.nan_datagrams;
            if (now == SoakFault::kOffDem && xplane_shift_latitude(m.bytes, off_dem_deg)) ++injected.off_dem_datagrams;
            if (cycle != cycle_jump && in_cycle >= soak_fault_instant(SoakFault::kJump, cycle_s) &&
                xplane_shift_latitude(m.bytes, kJumpDeg)) {
              cycle_jump = cycle;
              ++injected.jumps;
            }
          }
          if (senders.at(m.protocol).send(m.bytes)) ++injected.sent;
          else ++injected.send_errors;
        }
      }
    }
  });

  SoakState state;
  sample_process(state);
  state.rss_start = state.rss_now;
  state.fds_start = state.fds_now;
  double next_report_s = options.report_every_s;
  std::string error;
  const auto write_report = [&](bool final) {
    const std::string json = "{\"scenario\": " + display::json_string(sc.name) + ", \"final\": " + (final ? "true" : "false") +
                             ", \"minutes\": " + json_number(options.minutes) + ", \"rate_hz\": " + json_number(rate_hz) +
                             ", \"width_px\": " + std::to_string(cfg.view.width_px) + ", \"height_px\": " +
                             std::to_string(cfg.view.height_px) + ", \"fault_cycle_s\": " + json_number(cycle_s) +
                             ", \"error\": " + display::json_string(error) + ", \"report\": " +
                             report_json(state, injected, loop.frames_outside_terrain(), loop.remeshes(),
                                         loop.health().cautions_raised()) + "}\n";
    return write_text_file(json_path, json);
  };
  const auto fold = [&](const display::FrameClock& clock) {
    const display::FrameSummary s = clock.summary();
    state.missed += s.missed;
    state.missed_frames += s.missed_frames;
    state.skipped_slots += s.skipped_slots;
  };
  // A fresh clock per report period: its records never outgrow one period.
  auto clock = std::make_unique<display::FrameClock>(rate_hz);
  while (stop_requested() == 0 && (state.elapsed_s = seconds_between(t0, Clock::now())) < duration_s) {
    clock->begin_frame();
    const datalink::StateSnapshot snap = store.snapshot(Clock::now());
    auto frame = loop.step(snap);
    if (!frame) {
      error = frame.error().message;  // a GL failure, not data: the soak ends and says so
      break;
    }
    const display::FrameRecord& record = clock->end_frame();
    loop.record_deadline(record.deadline_met, &record);
    if (Status s = loop.read_coverage(record.index); !s) {
      error = s.error().message;
      break;
    }
    if (Status s = renderer.present(); !s) {
      error = s.error().message;
      break;
    }
    ++state.frames;
    state.frame_ms.add(record.frame_ms);
    if (!frame->inputs.pose) ++state.frames_without_pose;
    if (snap.attitude.quality == datalink::Quality::kStale || snap.position.quality == datalink::Quality::kStale) {
      ++state.frames_stale;
    }
    count_annunciations(state, symbology::pfd_flags(frame->inputs.pfd));
    const bool outside = loop.display_state().outside_terrain;
    if (state.outside_terrain && !outside) ++state.terrain_returns;
    state.outside_terrain = outside;
    if (state.elapsed_s >= next_report_s) {
      next_report_s += options.report_every_s;
      fold(*clock);
      clock = std::make_unique<display::FrameClock>(rate_hz);
      sample_process(state);
      count_datalink(state, snap, **link);
      std::printf("%s\n", report_line(state, injected, loop.frames_outside_terrain()).c_str());
      std::fflush(stdout);
      if (Status s = write_report(false); !s) {
        error = s.error().message;
        break;
      }
    }
  }
  sender.stop = true;
  sender.thread.join();
  (*link)->stop();
  fold(*clock);
  state.elapsed_s = seconds_between(t0, Clock::now());
  sample_process(state);
  count_datalink(state, store.snapshot(Clock::now()), **link);
  std::printf("svs soak: final report\n%s\n", report_line(state, injected, loop.frames_outside_terrain()).c_str());
  const Status written = write_report(true);
  if (!written) std::fprintf(stderr, "svs: error: %s\n", written.error().message.c_str());
  else std::printf("svs soak: report written to %s\n", json_path.c_str());
  if (!error.empty()) return fail(error);
  if (!written) return 1;
  if (injected.send_errors > 0) return fail(std::to_string(injected.send_errors.load()) + " datagrams could not be sent");
  if (stop_requested() != 0) {
    std::printf("svs soak: stopped by %s after %.1f s\n", stop_signal_name(), state.elapsed_s);
    return stopped_exit_status();
  }
  return 0;
}

void add_soak_command(CLI::App& app) {
  auto o = std::make_shared<SoakOptions>();
  auto config_path = std::make_shared<std::string>();
  auto size = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "soak", "run the display for minutes or hours with a live simulated datalink and injected faults; report RSS, "
              "file descriptors, frame times, missed deadlines, annunciations and datalink errors (docs/soak.md)");
  cmd->add_option("--minutes", o->minutes, "how long (fractions allowed, e.g. 0.25)")->check(CLI::Range(0.001, 10080.0));
  cmd->add_option("--scenario", o->scenario, "the flight flown lap after lap: a scenario file, or \"default\"");
  cmd->add_option("--out", o->out_dir, "output folder for soak.json (created)");
  cmd->add_option("--config", *config_path, "display configuration (TOML); terrain comes from the scenario");
  cmd->add_option("--size", *size, "image size WIDTHxHEIGHT (default: the scenario's)");
  cmd->add_option("--rate", o->rate_hz, "frame rate (default: the scenario's)")->check(CLI::Range(1.0, 240.0));
  cmd->add_option("--report-every", o->report_every_s, "seconds between reports")->check(CLI::Range(1.0, 86400.0));
  cmd->add_option("--fault-cycle", o->fault_cycle_s, "seconds between two rounds of the faults")->check(CLI::Range(5.0, 86400.0));
  cmd->callback([o, config_path, size] {
    if (Status s = apply_display_options(o->display, *config_path, *size); !s) {
      std::fprintf(stderr, "svs: error: %s\n", s.error().message.c_str());
      throw CLI::RuntimeError(2);
    }
    o->size_from_scenario = size->empty();
    throw CLI::RuntimeError(command_soak(*o));
  });
}

}  // namespace svs::app
