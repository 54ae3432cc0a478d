#include "svs/app/replay.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>

#include <unistd.h>

#include <spdlog/spdlog.h>

#include "svs/app/frame_loop.h"
#include "svs/app/layers.h"
#include "svs/app/recording.h"
#include "svs/app/replay_check.h"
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
#include "svs/sim/simulator.h"
#include "svs/symbology/pfd.h"
#include "svs/symbology/text.h"

namespace svs::app {
namespace {

using datalink::Protocol;

// The virtual clock's epoch: far from TimePoint{} so no age computation meets zero.
const TimePoint kEpoch = TimePoint{} + std::chrono::hours(1);

TimePoint virtual_time(double t_s) { return kEpoch + std::chrono::duration_cast<Clock::duration>(Duration(t_s)); }

// Packets from the receive threads, in arrival order.
struct Inbox {
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<datalink::Packet> packets;
  std::uint64_t arrived = 0;
  void push(const datalink::Packet& p) {
    {
      std::lock_guard lock(mutex);
      packets.push_back(p);
      ++arrived;
    }
    cv.notify_all();
  }
  // Waits until `count` packets have arrived in all; false on timeout.
  bool wait_for(std::uint64_t count, double timeout_s) {
    std::unique_lock lock(mutex);
    return cv.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return arrived >= count; });
  }
  std::deque<datalink::Packet> take() {
    std::lock_guard lock(mutex);
    std::deque<datalink::Packet> out;
    out.swap(packets);
    return out;
  }
};

struct Channel {
  Protocol protocol;
  std::optional<datalink::UdpSender> udp;
  std::optional<datalink::CanSender> can;
  std::deque<double> in_flight;  // send times, in order (loopback and CAN keep order per socket)
  std::unique_ptr<datalink::Ingest> ingest;
  std::uint64_t sent = 0, received = 0, garbage = 0;
};

// Frames for the contact sheet: evenly spaced, first and last included.
std::set<std::int64_t> sheet_frames(std::int64_t frames, int count) {
  std::set<std::int64_t> out;
  if (frames <= 0) return out;
  for (int i = 0; i < count; ++i) {
    out.insert(count == 1 ? 0 : static_cast<std::int64_t>(std::llround(static_cast<double>(frames - 1) * i / (count - 1))));
  }
  return out;
}

// What a replay delivers, frame slot by frame slot: the simulator's messages or
// a recording's, each at its time.
class ReplayFeed {
 public:
  virtual ~ReplayFeed() = default;
  virtual double duration_s() const = 0;
  virtual std::vector<sim::Outgoing> advance_to(double t) = 0;
  virtual std::vector<std::string> active_failures(double /*t*/) const { return {}; }
  // The camera before the first datalink frame; nullopt: the configuration's.
  virtual std::optional<display::AircraftPose> start_pose() const { return std::nullopt; }
};

class SimulatorFeed final : public ReplayFeed {
 public:
  explicit SimulatorFeed(std::unique_ptr<sim::Simulator> sim) : sim_(std::move(sim)) {}
  double duration_s() const override { return sim_->duration_s(); }
  std::vector<sim::Outgoing> advance_to(double t) override { return sim_->advance_to(t); }
  std::vector<std::string> active_failures(double t) const override { return sim_->active_failures(t); }
  std::optional<display::AircraftPose> start_pose() const override { return sim_pose(*sim_); }

 private:
  std::unique_ptr<sim::Simulator> sim_;
};

class RecordingFeed final : public ReplayFeed {
 public:
  explicit RecordingFeed(std::vector<sim::Outgoing> messages) : messages_(std::move(messages)) {}
  double duration_s() const override { return messages_.empty() ? 0.0 : messages_.back().t_s; }
  std::vector<sim::Outgoing> advance_to(double t) override {
    std::vector<sim::Outgoing> out;
    while (next_ < messages_.size() && messages_[next_].t_s <= t + 1e-9) out.push_back(std::move(messages_[next_++]));
    return out;
  }

 private:
  std::vector<sim::Outgoing> messages_;
  std::size_t next_ = 0;
};

// Everything that differs between replaying a scenario and a recording.
struct ReplayPlan {
  std::string name;
  std::string source;  // "scenario" or "recording"
  app::Config cfg;     // the display's
  double rate_hz = 30.0;
  struct Stream {
    Protocol protocol;
    double period_s;  // the source's expected period (StateStore freshness)
  };
  std::vector<Stream> streams;  // one per protocol
  sim::CaptureSpec capture;
  double latency_bound_ms = 250.0;
  // Made once the display is open (the simulator's radio altimeter needs its DEM); attaches the layers.
  std::function<Result<std::unique_ptr<ReplayFeed>>(Scene&, display::Renderer&, const app::Config&)> make_feed;
};

Result<ReplayResult> run_plan(ReplayPlan plan, const ReplayOptions& options, TimePoint wall0);

}  // namespace

Result<ReplayResult> run_replay(const ReplayOptions& options) {
  install_stop_handlers();  // first: a signal during start-up still ends the replay with its stats
  const TimePoint wall0 = Clock::now();
  ReplayPlan plan;
  if (!options.recording.path.empty()) {
    auto rec = load_recording(options.recording, options.display);
    if (!rec) return rec.error();
    plan.name = rec->name;
    plan.source = "recording";
    plan.cfg = rec->display ? *rec->display : options.display;
    if (Status s = apply_size_option(plan.cfg, options.size); !s) return s.error();
    if (Status s = verify_recorded_files(rec->manifest, plan.cfg); !s) return s.error();
    plan.cfg.run.rate_hz = options.frame_rate_hz > 0.0 ? options.frame_rate_hz : plan.cfg.run.rate_hz;
    plan.rate_hz = plan.cfg.run.rate_hz;
    for (std::size_t i = 0; i < rec->manifest.streams.size(); ++i) {
      const RecordedStream& s = rec->manifest.streams[i];
      const bool seen = std::any_of(plan.streams.begin(), plan.streams.end(), [&](const auto& x) { return x.protocol == s.protocol; });
      if (seen) return make_error(ErrorCode::kConfig, plan.name + ": two recorded streams carry " + datalink::to_string(s.protocol) + "; a replay delivers one per protocol");
      if (s.can && options.can_interface.empty()) {
        return make_error(ErrorCode::kConfig, plan.name + " holds " + datalink::to_string(s.protocol) + " over CAN: give --can IFACE (e.g. vcan0)");
      }
      const double measured = rec->period_s[i];
      plan.streams.push_back({s.protocol, measured > 0.0 ? measured : datalink::default_expected_period_s(s.protocol)});
    }
    if (rec->skipped > 0) spdlog::warn("{}: {} capture records skipped: {}", plan.name, rec->skipped, rec->skipped_detail);
    plan.capture.every_s = 1.0;
    plan.latency_bound_ms = sim::CheckSpec{}.max_latency_ms;
    auto messages = std::make_shared<std::vector<sim::Outgoing>>(std::move(rec->messages));
    const bool layers = options.data_layers;
    plan.make_feed = [messages, layers](Scene&, display::Renderer& renderer, const app::Config& c) -> Result<std::unique_ptr<ReplayFeed>> {
      // The layers the configuration names, as svs run draws them.
      if (layers) {
        if (Status s = attach_layers(renderer, c); !s) return s.error();
      }
      return std::unique_ptr<ReplayFeed>(new RecordingFeed(std::move(*messages)));
    };
  } else {
    auto loaded = sim::load_scenario(options.scenario);
    if (!loaded) return loaded.error();
    auto sc = std::make_shared<const sim::Scenario>(std::move(*loaded));
    // A CAN stream needs an interface: say so before any work.
    for (const sim::StreamSpec& s : sc->datalink.streams) {
      if (datalink::is_can(s.protocol) && options.can_interface.empty()) {
        return make_error(ErrorCode::kConfig, sc->name + " sends " + datalink::to_string(s.protocol) +
                                                  " over CAN: give --can IFACE (e.g. vcan0), or use datalink.profile = \"udp\"");
      }
    }
    plan.name = sc->name;
    plan.source = "scenario";
    plan.rate_hz = options.frame_rate_hz > 0.0 ? options.frame_rate_hz : sc->frame_rate_hz;
    plan.cfg = scenario_display_config(*sc, options.display, options.size_from_scenario, plan.rate_hz);
    for (Protocol p : scenario_protocols(*sc)) plan.streams.push_back({p, sim::expected_period_s(*sc, p)});
    plan.capture = sc->capture;
    plan.latency_bound_ms = sc->checks.max_latency_ms;
    const bool layers = options.data_layers;
    plan.make_feed = [sc, layers](Scene& scene, display::Renderer& renderer, const app::Config&) -> Result<std::unique_ptr<ReplayFeed>> {
      // The simulator, with the display's own terrain for its radio altimeter.
      auto simulator = scenario_simulator(*sc, scene.dem);
      if (!simulator) return simulator.error();
      // Layers the scenario defines: the approach as a trajectory, the runway.
      if (layers) attach_scenario_layers(renderer, **simulator, *sc);
      return std::unique_ptr<ReplayFeed>(new SimulatorFeed(std::move(*simulator)));
    };
  }
  if (options.capture_every_s > 0.0) plan.capture.every_s = options.capture_every_s;
  return run_plan(std::move(plan), options, wall0);
}

namespace {

Result<ReplayResult> run_plan(ReplayPlan plan, const ReplayOptions& options, TimePoint wall0) {
  const double rate_hz = plan.rate_hz;
  app::Config& cfg = plan.cfg;
  cfg.terrain.complete_frames = true;  // on the virtual clock: each frame's tiles loaded, byte-identical reruns
  const int width = static_cast<int>(cfg.view.width_px), height = static_cast<int>(cfg.view.height_px);
  auto opened = open_display_view(cfg);
  if (!opened) return opened.error();
  Scene* scene = &(*opened)->scene;
  display::Renderer& renderer = *(*opened)->session.renderer;
  const symbology::Font* font = &(*opened)->font;
  auto report_font = symbology::Font::load(symbology::kDefaultFontPath, 14);
  if (!report_font) return report_font.error();

  auto fed = plan.make_feed(*scene, renderer, cfg);
  if (!fed) return fed.error();
  ReplayFeed& feed = **fed;

  // The datalink: one receive endpoint per protocol delivered.
  std::vector<Protocol> protocols;
  for (const ReplayPlan::Stream& s : plan.streams) protocols.push_back(s.protocol);
  datalink::DatalinkConfig dl;
  std::vector<Protocol> channel_protocol;
  std::size_t can_protocols = 0;
  for (Protocol p : protocols) {
    if (datalink::is_can(p)) continue;
    dl.udp.push_back({p, 0, "127.0.0.1", std::nullopt, std::nullopt});
    channel_protocol.push_back(p);
  }
  for (Protocol p : protocols) {
    if (!datalink::is_can(p)) continue;
    if (++can_protocols > 1) return make_error(ErrorCode::kConfig, plan.name + ": a replay carries one CAN protocol per interface");
    dl.can.push_back({p, options.can_interface, std::nullopt});
    channel_protocol.push_back(p);
  }
  dl.decode = false;  // we ingest ourselves, at virtual times
  dl.queue_capacity = 1 << 16;
  dl.socket_receive_buffer_bytes = 4 << 20;
  Inbox inbox;
  dl.tap = [&inbox](const datalink::Packet& p) { inbox.push(p); };
  datalink::StateStore store(cfg.datalink.freshness);
  auto link = datalink::Datalink::start(dl, store);
  if (!link) return link.error();
  const std::vector<std::uint16_t> ports = (*link)->udp_ports();
  std::vector<Channel> channels;
  for (std::size_t i = 0; i < channel_protocol.size(); ++i) {
    Channel ch;
    ch.protocol = channel_protocol[i];
    const bool can = datalink::is_can(ch.protocol);
    if (can) {
      auto sender = datalink::CanSender::open(options.can_interface);
      if (!sender) return sender.error();
      ch.can.emplace(std::move(*sender));
    } else {
      auto sender = datalink::UdpSender::open("127.0.0.1", ports[i]);
      if (!sender) return sender.error();
      ch.udp.emplace(std::move(*sender));
    }
    const std::string where = can ? options.can_interface : std::to_string(ports[i]);
    const datalink::SourceId id = store.add_source({channel_name(ch.protocol, where), datalink::default_priority(ch.protocol),
                                                    plan.streams[i].period_s, ch.protocol});
    ch.ingest = std::make_unique<datalink::Ingest>(store, ch.protocol, id);
    channels.push_back(std::move(ch));
  }
  const auto channel_of = [&](Protocol p) -> Channel& {
    for (Channel& c : channels) {
      if (c.protocol == p) return c;
    }
    return channels.front();  // unreachable: every stream's protocol has a channel
  };

  ReplayResult result;
  result.scenario = plan.name;
  result.rate_hz = rate_hz;
  const double period_s = 1.0 / rate_hz;
  const double duration = options.max_duration_s > 0.0 ? std::min(options.max_duration_s, feed.duration_s()) : feed.duration_s();
  // A recording's last message gets its frame too (a scenario ends on its last slot).
  const double slots = duration * rate_hz;
  const auto frames = static_cast<std::int64_t>(plan.source == "recording" ? std::ceil(slots - 1e-9) : std::floor(slots + 1e-9)) + 1;
  result.frames = frames;

  std::set<std::int64_t> to_write;
  for (double t : plan.capture.at_s) to_write.insert(static_cast<std::int64_t>(std::llround(t * rate_hz)));
  if (plan.capture.every_s > 0.0) {
    const auto step = std::max<std::int64_t>(1, std::llround(plan.capture.every_s * rate_hz));
    for (std::int64_t k = 0; k < frames; k += step) to_write.insert(k);
  }
  const std::set<std::int64_t> sheet = sheet_frames(frames, plan.capture.contact_sheet_frames);
  to_write.insert(sheet.begin(), sheet.end());
  std::vector<SheetFrame> sheet_images;
  const bool writing = !options.out_dir.empty();
  if (writing) {
    std::error_code ec;
    std::filesystem::create_directories(options.out_dir, ec);
    if (ec) return make_error(ErrorCode::kIo, "cannot create " + options.out_dir + ": " + ec.message());
  }

  display::Camera camera = make_camera(*scene, cfg);
  camera.set_pose(feed.start_pose().value_or(cfg.camera));
  // No degrade policy: the frames must not depend on this machine's timing.
  FrameLoop loop(*scene, cfg, renderer, *font, camera, {.layers = options.data_layers, .degrade = false, .log_name = "replay frame"});

  // Warm-up outside the measurement: Mesa compiles shader variants on first use.
  if (Status s = loop.warm_up(/*with_overlay=*/false); !s) return s.error();

  std::vector<double> latencies_ms, wall_latencies_ms;
  std::uint64_t sent_total = 0;
  std::vector<std::string> previous_failures;
  const bool show_progress = options.progress && ::isatty(STDERR_FILENO) == 1;
  std::int64_t frames_done = 0;
  for (std::int64_t k = 0; k < frames && stop_requested() == 0; ++k, ++frames_done) {
    const double t = static_cast<double>(k) * period_s;
    if (show_progress && (k % 15 == 0 || k + 1 == frames)) {
      // Frames done and the time left at the rate so far (against the scenario's own length).
      const double spent_s = seconds_between(wall0, Clock::now());
      const double eta_s = k > 0 ? spent_s / static_cast<double>(k) * static_cast<double>(frames - k) : 0.0;
      std::fprintf(stderr, "\r  frame %lld of %lld, t = %.1f s of %.1f s, %.0f s elapsed, ETA %.0f s ",
                   static_cast<long long>(k + 1), static_cast<long long>(frames), t, duration, spent_s, eta_s);
      if (k + 1 == frames) std::fputc('\n', stderr);
    }
    // 1. The simulator's messages for this slot go out over the real sockets,
    //    paced so a weather burst never overruns the socket buffers.
    const std::vector<sim::Outgoing> out = feed.advance_to(t);
    bool synced = true;
    for (std::size_t i = 0; i < out.size(); ++i) {
      const sim::Outgoing& m = out[i];
      Channel& ch = channel_of(m.protocol);
      const Status sent = m.is_can() ? ch.can->send(m.frame) : ch.udp->send(m.bytes);
      if (!sent) return make_error(sent.error().code, "replay: sending " + std::string(datalink::to_string(m.protocol)) + ": " + sent.error().message);
      ch.in_flight.push_back(m.garbage ? -m.t_s - 1.0 : m.t_s);  // garbage: negative, no latency sample
      ++ch.sent;
      ch.garbage += m.garbage;
      ++sent_total;
      if ((i + 1) % 64 == 0) synced = inbox.wait_for(sent_total, options.sync_timeout_s) && synced;
    }
    // 2. Wait for all of it; a message that does not arrive costs this slot.
    synced = inbox.wait_for(sent_total, options.sync_timeout_s) && synced;
    if (!synced) {
      ++result.deadline_misses;
      spdlog::warn("replay frame {}: {} of {} messages arrived within {:.1f} s", k, inbox.arrived, sent_total, options.sync_timeout_s);
    }
    // 3. Ingest at the virtual send times.
    std::vector<double> delivered;
    for (const datalink::Packet& p : inbox.take()) {
      Channel& ch = channels[p.channel];
      double t_send = t;
      if (!ch.in_flight.empty()) {
        t_send = ch.in_flight.front();
        ch.in_flight.pop_front();
      }
      ++ch.received;
      const bool garbage = t_send < 0.0;
      if (garbage) t_send = -t_send - 1.0;
      if (p.is_can) ch.ingest->can_frame(p.frame, virtual_time(t_send));
      else ch.ingest->datagram(p.bytes, virtual_time(t_send));
      if (!garbage) delivered.push_back(t_send);
    }
    for (const std::string& f : feed.active_failures(t)) {
      if (std::find(previous_failures.begin(), previous_failures.end(), f) == previous_failures.end()) {
        result.failure_timeline.emplace_back(t, f);
      }
    }
    previous_failures = feed.active_failures(t);

    // 4. The frame, from the snapshot at t.
    const datalink::StateSnapshot snap = store.snapshot(virtual_time(t));
    // The display's own state on the virtual clock: a slot whose inputs did not
    // arrive is its missed deadline (wall-clock render time would make frames
    // differ between runs), known before the frame.
    loop.record_deadline(synced);
    auto frame = loop.step(snap);
    if (!frame) return frame.error();
    const double render_ms = seconds_between(frame->inputs_done, frame->finished) * 1000.0;
    result.frame_ms.push_back(render_ms);
    result.frame_log.push_back({t, render_ms, frame->inputs.pose.has_value(), symbology::pfd_flags(frame->inputs.pfd), frame->terrain_drawn});
    if (render_ms > period_s * 1000.0) ++result.over_budget;
    // TERRAIN UNAVAILABLE on the next frame, as in svs run.
    if (Status s = loop.read_coverage(static_cast<std::uint64_t>(k)); !s) return s.error();
    // Latency on the virtual clock: from the message's arrival to the end of the
    // slot of the first frame using it (the frame is due by t + period). That is
    // deterministic and what the display guarantees when it meets its deadline; the
    // same with this machine's measured render time instead is kept as information
    // (real-time latency is `svs bench`'s).
    for (double t_send : delivered) {
      latencies_ms.push_back((t - t_send + period_s) * 1000.0);
      wall_latencies_ms.push_back((t - t_send) * 1000.0 + render_ms);
    }

    const bool keep = options.keep_frames.contains(k);
    if (keep || (writing && to_write.contains(k))) {
      auto image = renderer.read_frame();
      if (!image) return image.error();
      if (writing && to_write.contains(k)) {
        char name[32];
        std::snprintf(name, sizeof name, "frame-%05lld.png", static_cast<long long>(k));
        const std::string path = (std::filesystem::path(options.out_dir) / name).string();
        if (Status s = display::write_image(path, *image); !s) return s.error();
        result.written.push_back(path);
        if (sheet.contains(k)) {
          char label[64];
          std::snprintf(label, sizeof label, "t = %.1f s  (frame %lld)", t, static_cast<long long>(k));
          sheet_images.push_back({*image, label});
        }
      }
      if (keep) result.kept.emplace(k, std::move(*image));
    }
  }
  (*link)->stop();
  if (stop_requested() != 0) {
    // What ran is reported as such: the frames done, and a check failure naming the signal.
    result.stopped_by = stop_signal_name();
    result.check_failures.push_back("stopped by " + result.stopped_by + " after " + std::to_string(frames_done) + " of " +
                                    std::to_string(frames) + " frames");
    result.frames = frames_done;
  }

  // Summary.
  result.p50_ms = display::percentile(result.frame_ms, 50.0);
  result.p99_ms = display::percentile(result.frame_ms, 99.0);
  result.max_ms = result.frame_ms.empty() ? 0.0 : *std::max_element(result.frame_ms.begin(), result.frame_ms.end());
  for (double v : result.frame_ms) result.mean_ms += v / static_cast<double>(result.frame_ms.size());
  result.latency.samples = latencies_ms.size();
  result.latency.p50_ms = display::percentile(latencies_ms, 50.0);
  result.latency.p99_ms = display::percentile(latencies_ms, 99.0);
  result.latency.max_ms = latencies_ms.empty() ? 0.0 : *std::max_element(latencies_ms.begin(), latencies_ms.end());
  result.latency_with_render.samples = wall_latencies_ms.size();
  result.latency_with_render.p50_ms = display::percentile(wall_latencies_ms, 50.0);
  result.latency_with_render.p99_ms = display::percentile(wall_latencies_ms, 99.0);
  result.latency_with_render.max_ms =
      wall_latencies_ms.empty() ? 0.0 : *std::max_element(wall_latencies_ms.begin(), wall_latencies_ms.end());
  const datalink::StateSnapshot final_snap = store.snapshot(virtual_time(duration));
  std::uint64_t errors = 0, garbage = 0;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const Channel& ch = channels[i];
    ReplaySource s;
    const datalink::SourceSnapshot& src = final_snap.sources[ch.ingest->source()];
    s.name = src.name;
    s.sent = ch.sent;
    s.received = ch.received;
    s.messages = src.counters.messages;
    s.decode_errors = src.counters.decode_errors;
    s.drops = src.counters.drops;
    s.range_errors = src.counters.range_errors;
    s.position_jumps = src.counters.position_jumps;
    s.garbage_injected = ch.garbage;
    errors += s.decode_errors;
    garbage += ch.garbage;
    result.sources.push_back(s);
  }
  result.unexplained_decode_errors = errors > garbage ? errors - garbage : 0;

  // The checks replay-driven CI relies on.
  if (result.deadline_misses > 0) result.check_failures.push_back(std::to_string(result.deadline_misses) + " frame slots missed (virtual clock)");
  if (result.unexplained_decode_errors > 0) {
    result.check_failures.push_back(std::to_string(result.unexplained_decode_errors) + " decode errors that were not injected");
  }
  if (errors < garbage) result.check_failures.push_back("injected garbage not all counted as decode errors (" + std::to_string(errors) + " of " + std::to_string(garbage) + ")");
  const double latency_bound_ms = options.max_latency_ms > 0.0 ? options.max_latency_ms : plan.latency_bound_ms;
  if (result.latency.p99_ms > latency_bound_ms) {
    result.check_failures.push_back("datalink-to-frame latency p99 " + json_number(result.latency.p99_ms) + " ms > bound " +
                                    json_number(latency_bound_ms) + " ms");
  }
  result.wall_s = seconds_between(wall0, Clock::now());

  std::string j = "{\n";
  j += "  \"" + plan.source + "\": " + display::json_string(plan.name) + ",\n";
  j += "  \"clock\": \"virtual\",\n";
  j += "  \"rate_hz\": " + json_number(rate_hz) + ",\n";
  j += "  \"duration_s\": " + json_number(duration) + ",\n";
  j += "  \"frames\": " + std::to_string(result.frames) + ",\n";
  if (!result.stopped_by.empty()) j += "  \"stopped_by\": " + display::json_string(result.stopped_by) + ",\n";
  j += "  \"width_px\": " + std::to_string(width) + ", \"height_px\": " + std::to_string(height) + ",\n";
  j += "  \"deadline_misses\": " + std::to_string(result.deadline_misses) + ",\n";
  j += "  \"frame_ms\": {\"p50\": " + json_number(result.p50_ms) + ", \"p99\": " + json_number(result.p99_ms) +
       ", \"max\": " + json_number(result.max_ms) + ", \"mean\": " + json_number(result.mean_ms) + "},\n";
  j += "  \"over_budget_frames\": " + std::to_string(result.over_budget) + ",\n";
  // Every frame's render time, for `svs replay --baseline` (a timing regression test needs the samples).
  j += "  \"render_ms_samples\": [";
  for (std::size_t i = 0; i < result.frame_ms.size(); ++i) {
    j += (i ? (i % 16 == 0 ? ",\n    " : ", ") : "") + json_number(result.frame_ms[i]);
  }
  j += "],\n";
  j += "  \"scene_scale\": {\"mean\": " + json_number(loop.scene_scale().mean()) + ", \"min\": " +
       json_number(loop.scene_scale().min) + "},\n";
  j += "  \"latency_ms\": {\"p50\": " + json_number(result.latency.p50_ms) + ", \"p99\": " + json_number(result.latency.p99_ms) +
       ", \"max\": " + json_number(result.latency.max_ms) + ", \"samples\": " + std::to_string(result.latency.samples) +
       ", \"bound_p99\": " + json_number(latency_bound_ms) + "},\n";
  j += "  \"latency_with_render_ms\": {\"p50\": " + json_number(result.latency_with_render.p50_ms) +
       ", \"p99\": " + json_number(result.latency_with_render.p99_ms) + ", \"max\": " +
       json_number(result.latency_with_render.max_ms) + "},\n";
  j += "  \"sources\": [";
  for (std::size_t i = 0; i < result.sources.size(); ++i) {
    const ReplaySource& s = result.sources[i];
    j += std::string(i ? ",\n" : "\n") + "    {\"name\": " + display::json_string(s.name) + ", \"sent\": " + std::to_string(s.sent) +
         ", \"received\": " + std::to_string(s.received) + ", \"messages\": " + std::to_string(s.messages) +
         ", \"decode_errors\": " + std::to_string(s.decode_errors) + ", \"garbage_injected\": " + std::to_string(s.garbage_injected) +
         ", \"drops\": " + std::to_string(s.drops) + ", \"range_errors\": " + std::to_string(s.range_errors) +
         ", \"position_jumps\": " + std::to_string(s.position_jumps) + "}";
  }
  j += "\n  ],\n";
  j += "  \"unexplained_decode_errors\": " + std::to_string(result.unexplained_decode_errors) + ",\n";
  // What the pilot was shown: frames without the synthetic terrain, and each annunciation's frame count
  // (a recording's gaps show here as stale values and flags).
  {
    std::map<std::string, std::int64_t> shown;
    std::int64_t without_terrain = 0;
    for (const ReplayFrame& f : result.frame_log) {
      without_terrain += !f.terrain_shown;
      for (const std::string& flag : f.flags) ++shown[flag];
    }
    j += "  \"frames_without_terrain\": " + std::to_string(without_terrain) + ",\n  \"annunciated_frames\": {";
    bool first = true;
    for (const auto& [flag, n] : shown) {
      j += std::string(first ? "" : ", ") + display::json_string(flag) + ": " + std::to_string(n);
      first = false;
    }
    j += "},\n";
  }
  j += "  \"failures\": [";
  for (std::size_t i = 0; i < result.failure_timeline.size(); ++i) {
    j += std::string(i ? ", " : "") + "{\"t_s\": " + json_number(result.failure_timeline[i].first) +
         ", \"kind\": " + display::json_string(result.failure_timeline[i].second) + "}";
  }
  j += "],\n";
  j += "  \"checks_passed\": " + std::string(result.passed() ? "true" : "false") + ",\n";
  j += "  \"check_failures\": [";
  for (std::size_t i = 0; i < result.check_failures.size(); ++i) j += std::string(i ? ", " : "") + display::json_string(result.check_failures[i]);
  j += "],\n";
  j += "  \"platform\": " + display::json_string((*opened)->session.platform->gl_description()) + ",\n";
  j += "  \"wall_s\": " + json_number(result.wall_s) + "\n}\n";
  result.stats_json = j;

  if (writing) {
    const std::filesystem::path dir(options.out_dir);
    if (Status s = write_text_file((dir / "stats.json").string(), j); !s) return s.error();
    result.written.push_back((dir / "stats.json").string());
    char title[160];
    std::snprintf(title, sizeof title, "svs replay %s: %lld frames at %.0f Hz (virtual clock), %dx%d", plan.name.c_str(),
                  static_cast<long long>(frames), rate_hz, width, height);
    const display::Image sheet_image = contact_sheet(sheet_images, *report_font, 4, 320, title);
    if (Status s = display::write_image((dir / "contact-sheet.png").string(), sheet_image); !s) return s.error();
    result.written.push_back((dir / "contact-sheet.png").string());
    char plot_title[160];
    std::snprintf(plot_title, sizeof plot_title, "%s: render time per frame (wall clock), %dx%d, %.0f Hz virtual clock",
                  plan.name.c_str(), width, height, rate_hz);
    const display::Image plot =
        frame_time_plot({{"render ms", result.frame_ms, {30, 90, 200}}}, period_s * 1000.0, *report_font, plot_title);
    if (Status s = display::write_image((dir / "frame-times.png").string(), plot); !s) return s.error();
    result.written.push_back((dir / "frame-times.png").string());
  }
  return result;
}

}  // namespace

namespace {

// Golden frames and the timing baseline (replay-driven CI): 0 passed, 1 an error, 2 a regression.
int check_replay_outputs(const ReplayOptions& options, const ReplayResult& r) {
  std::fflush(stdout);  // the summary before any verdict on stderr
  if ((!options.golden_dir.empty() || options.update_golden || !options.baseline.empty()) && options.out_dir.empty()) {
    std::fprintf(stderr, "svs replay: error: --golden, --update-golden and --baseline need --out\n");
    return 1;
  }
  int status = 0;
  if (options.update_golden) {
    auto n = update_golden(options.out_dir, options.golden_dir);
    if (!n) {
      std::fprintf(stderr, "svs replay: error: %s\n", n.error().message.c_str());
      return 1;
    }
    std::printf("  golden: accepted %zu frames into %s\n", *n, options.golden_dir.c_str());
  } else if (!options.golden_dir.empty()) {
    auto g = check_against_golden(options.out_dir, options.golden_dir);
    if (!g) {
      std::fprintf(stderr, "svs replay: error: %s\n", g.error().message.c_str());
      return 1;
    }
    std::printf("  golden: %zu of %zu frames differ from %s (report: %s/report.html)\n", g->failed, g->frames.size(),
                options.golden_dir.c_str(), g->report_dir.c_str());
    for (const FrameCheck& f : g->frames) {
      if (f.passed()) break;  // failing ones come first
      std::ostringstream why;
      if (!f.has_golden) why << "no golden frame";
      else if (!f.has_frame) why << "not written by this replay";
      else why << f.match;
      std::fprintf(stderr, "svs replay: golden: %s: %s\n", f.name.c_str(), why.str().c_str());
    }
    if (!g->passed()) status = 2;
  }
  if (!options.baseline.empty()) {
    auto base = read_render_samples(options.baseline);
    if (!base) {
      std::fprintf(stderr, "svs replay: error: %s\n", base.error().message.c_str());
      return 1;
    }
    const TimingCheck t = compare_timing(r.frame_ms, *base, options.timing_tolerance);
    std::printf("  timing: median %.2f ms against %.2f ms (baseline, %zu frames): ratio %.3f, 95%% interval %.3f..%.3f; %s\n",
                t.median_ms, t.baseline_median_ms, t.baseline_samples, t.ratio, t.ratio_low, t.ratio_high,
                t.regression ? "a regression beyond the noise" : "within the noise");
    if (t.regression) {
      std::fprintf(stderr, "svs replay: timing regression: render median %.2f ms is %.0f %% over the baseline's %.2f ms (interval from %.0f %%, tolerance %.0f %%)\n",
                   t.median_ms, (t.ratio - 1.0) * 100.0, t.baseline_median_ms, (t.ratio_low - 1.0) * 100.0, t.tolerance * 100.0);
      status = 2;
    }
  }
  return status;
}

}  // namespace

int command_replay(const ReplayOptions& options) {
  auto r = run_replay(options);
  if (!r) {
    std::fprintf(stderr, "svs: error: %s\n", r.error().message.c_str());
    return 1;
  }
  std::printf("svs replay %s: %lld frames at %.0f Hz (virtual clock) in %.1f s wall\n", r->scenario.c_str(),
              static_cast<long long>(r->frames), r->rate_hz, r->wall_s);
  std::printf("  render  p50 %.1f ms | p99 %.1f ms | max %.1f ms | over the %.1f ms budget: %llu frames\n", r->p50_ms,
              r->p99_ms, r->max_ms, 1000.0 / r->rate_hz, static_cast<unsigned long long>(r->over_budget));
  std::printf("  latency p50 %.1f ms | p99 %.1f ms | max %.1f ms (%llu messages; arrival to the end of the frame's slot)\n",
              r->latency.p50_ms, r->latency.p99_ms, r->latency.max_ms, static_cast<unsigned long long>(r->latency.samples));
  std::printf("  with this machine's render time instead of the slot: p50 %.1f ms | p99 %.1f ms\n",
              r->latency_with_render.p50_ms, r->latency_with_render.p99_ms);
  for (const ReplaySource& s : r->sources) {
    std::printf("  %-24s sent %6llu  received %6llu  messages %6llu  decode errors %4llu (injected %llu)\n", s.name.c_str(),
                static_cast<unsigned long long>(s.sent), static_cast<unsigned long long>(s.received),
                static_cast<unsigned long long>(s.messages), static_cast<unsigned long long>(s.decode_errors),
                static_cast<unsigned long long>(s.garbage_injected));
  }
  if (!options.out_dir.empty()) std::printf("  wrote %zu files to %s\n", r->written.size(), options.out_dir.c_str());
  if (int status = check_replay_outputs(options, *r); status != 0) {
    if (!r->passed()) {
      for (const std::string& f : r->check_failures) std::fprintf(stderr, "svs replay: check failed: %s\n", f.c_str());
    }
    return status;
  }
  if (!r->passed()) {
    for (const std::string& f : r->check_failures) std::fprintf(stderr, "svs replay: check failed: %s\n", f.c_str());
    return r->stopped_by.empty() ? 2 : stopped_exit_status();
  }
  std::printf("  checks passed: no missed slot, no unexplained decode error, latency within bound\n");
  return 0;
}

}  // namespace svs::app
