// svs replay SCENARIO --out DIR   (simulator + display, virtual clock, loopback UDP / CAN)
// svs sim SCENARIO --udp HOST --can IFACE [--rref]   (live: sends in real time for `svs run`;
//   --rref: answers X-Plane RREF subscriptions on X-Plane's port, as X-Plane would)
#include "svs/app/scenario_commands.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <thread>

#include "svs/app/datalink_options.h"
#include "svs/app/replay.h"
#include "svs/app/session.h"
#include "svs/datalink/transport.h"
#include "svs/app/config.h"
#include "svs/sim/simulator.h"
#include "svs/sim/xplane_rref_server.h"

namespace svs::app {
namespace {

struct ReplayArgs {
  std::string scenario = "default";
  std::string out_dir = "svs-replay";
  std::string config_path;
  std::string size;
  std::string can_interface;
  double max_duration_s = 0.0;
  double rate_hz = 0.0;
  double max_latency_ms = 0.0;
  std::vector<std::string> udp;  // PROTO:PORT: what a capture file's ports carry
  double every_s = 0.0;
  std::string golden;
  bool update_golden = false;
  std::string baseline;
  double timing_tolerance = 0.10;
};

// A scenario is "default" or a .toml file; anything else (a folder, a capture,
// a candump log) is a recording.
bool is_recording(const std::string& what) {
  if (what == "default") return false;
  std::error_code ec;
  if (std::filesystem::is_directory(what, ec)) return true;
  return std::filesystem::path(what).extension() != ".toml";
}

int run_replay_command(const ReplayArgs& a) {
  ReplayOptions o;
  o.scenario = a.scenario;
  o.out_dir = a.out_dir;
  // --can [PROTO:]IFACE: the interface CAN messages go out on; PROTO says what a bare candump log carries.
  const auto colon = a.can_interface.find(':');
  o.can_interface = colon == std::string::npos ? a.can_interface : a.can_interface.substr(colon + 1);
  if (is_recording(a.scenario)) {
    o.recording.path = a.scenario;
    o.recording.udp = a.udp;
    if (colon != std::string::npos) o.recording.can = a.can_interface.substr(0, colon);
  } else if (!a.udp.empty()) {
    std::fprintf(stderr, "svs: error: --udp says what a capture file's ports carry; a scenario names its own streams\n");
    return 2;
  }
  o.size = a.size;
  o.capture_every_s = a.every_s;
  o.golden_dir = a.golden;
  o.update_golden = a.update_golden;
  o.baseline = a.baseline;
  o.timing_tolerance = a.timing_tolerance;
  if (o.update_golden && o.golden_dir.empty()) {
    std::fprintf(stderr, "svs: error: --update-golden needs --golden DIR (the folder to write)\n");
    return 2;
  }
  o.max_duration_s = a.max_duration_s;
  o.frame_rate_hz = a.rate_hz;
  o.max_latency_ms = a.max_latency_ms;
  o.progress = true;
  if (Status s = apply_display_options(o.display, a.config_path, a.size); !s) {
    std::fprintf(stderr, "svs: error: %s\n", s.error().message.c_str());
    return 1;
  }
  o.display.source_path = a.config_path;  // a recording's display.toml is loaded under it
  o.size_from_scenario = a.size.empty();
  return command_replay(o);
}

struct SimArgs {
  std::string scenario = "default";
  std::string udp_host;
  std::vector<std::string> ports;  // PROTO:PORT overrides
  std::string can_interface;
  double speed = 1.0;
  bool loop = false;
  bool rref = false;                       // act as X-Plane for RREF subscriptions
  std::string rref_bind = "::";
  std::uint16_t rref_port = datalink::kXPlaneReceivePort;
};

void print_rref_summary(const sim::XPlaneRrefServer& server) {
  const sim::RrefServerCounters& c = server.counters();
  std::printf("svs sim: rref: %llu requests (%llu cancellations, %llu bad, %llu for datarefs not simulated), "
              "%zu subscriptions at the end, %llu replies with %llu values, %llu withheld (failed sensor, no terrain for y_agl), "
              "%llu send errors\n",
              static_cast<unsigned long long>(c.requests), static_cast<unsigned long long>(c.cancellations),
              static_cast<unsigned long long>(c.bad_requests), static_cast<unsigned long long>(c.unknown_datarefs),
              server.subscriptions().size(), static_cast<unsigned long long>(c.replies),
              static_cast<unsigned long long>(c.values), static_cast<unsigned long long>(c.withheld),
              static_cast<unsigned long long>(c.send_errors));
}

int run_sim_command(const SimArgs& a) {
  auto sc = sim::load_scenario(a.scenario);
  if (!sc) {
    std::fprintf(stderr, "svs: error: %s\n", sc.error().message.c_str());
    return 1;
  }
  std::map<datalink::Protocol, std::uint16_t> port;
  for (const sim::StreamSpec& s : sc->datalink.streams) port[s.protocol] = datalink::default_port(s.protocol);
  auto overrides = parse_udp_list(a.ports, "", false);
  if (!overrides) {
    std::fprintf(stderr, "svs: error: --port: %s\n", overrides.error().message.c_str());
    return 1;
  }
  for (const auto& e : *overrides) port[e.protocol] = e.port;
  std::map<datalink::Protocol, datalink::UdpSender> udp;
  std::optional<datalink::CanSender> can;
  for (const auto& [p, number] : port) {
    if (datalink::is_can(p)) {
      if (a.can_interface.empty()) {
        std::fprintf(stderr, "svs: error: %s sends %s over CAN: give --can IFACE\n", sc->name.c_str(), datalink::to_string(p));
        return 1;
      }
      if (!can) {
        auto s = datalink::CanSender::open(a.can_interface);
        if (!s) {
          std::fprintf(stderr, "svs: error: %s\n", s.error().message.c_str());
          return 1;
        }
        can.emplace(std::move(*s));
      }
      continue;
    }
    if (a.udp_host.empty()) {
      if (a.rref) continue;  // answering RREF only: the scenario's UDP streams stay unsent
      std::fprintf(stderr, "svs: error: %s sends %s over UDP: give --udp HOST (or --rref alone)\n", sc->name.c_str(),
                   datalink::to_string(p));
      return 1;
    }
    auto s = datalink::UdpSender::open(a.udp_host, number);
    if (!s) {
      std::fprintf(stderr, "svs: error: %s\n", s.error().message.c_str());
      return 1;
    }
    udp.emplace(p, std::move(*s));
    std::printf("svs sim: %s -> %s:%u\n", datalink::to_string(p), a.udp_host.c_str(), number);
  }
  if (can) std::printf("svs sim: CAN -> %s\n", a.can_interface.c_str());
  std::optional<datalink::UdpSocket> rref_socket;
  sim::XPlaneRrefServer rref;
  if (a.rref) {
    auto s = datalink::UdpSocket::bind(a.rref_bind, a.rref_port);
    if (!s) {
      std::fprintf(stderr, "svs: error: --rref: %s (is X-Plane, or another svs sim --rref, on this machine? --rref-port)\n",
                   s.error().message.c_str());
      return 1;
    }
    rref_socket.emplace(std::move(*s));
    std::printf("svs sim: answering X-Plane RREF subscriptions on [%s]:%u\n", a.rref_bind.c_str(), rref_socket->port());
    if (a.udp_host.empty()) std::printf("svs sim: no --udp: the scenario's UDP streams are not sent\n");
  }
  install_stop_handlers();
  std::uint64_t sent = 0, errors = 0;
  const TimePoint served_from = Clock::now();  // the RREF server's clock: real seconds, across --loop restarts
  do {
    auto simulator = sim::Simulator::create(*sc);
    if (!simulator) {
      std::fprintf(stderr, "svs: error: %s\n", simulator.error().message.c_str());
      return 1;
    }
    std::printf("svs sim: %s, %.1f s at %.2fx real time\n", sc->name.c_str(), (*simulator)->duration_s(), a.speed);
    std::fflush(stdout);
    const TimePoint start = Clock::now();
    // Real time: advance in 2 ms steps and send what fell due, each at its time.
    for (double t = 0.0; t <= (*simulator)->duration_s() && stop_requested() == 0; t += 0.002) {
      for (const sim::Outgoing& m : (*simulator)->advance_to(t)) {
        const auto to = udp.find(m.protocol);
        if (!m.is_can() && to == udp.end()) continue;  // --rref without --udp
        std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(Duration(m.t_s / a.speed)));
        const Status s = m.is_can() ? can->send(m.frame) : to->second.send(m.bytes);
        if (s) {
          ++sent;
        } else if (errors++ < 5) {
          std::fprintf(stderr, "svs sim: warning: %s\n", s.error().message.c_str());
        }
      }
      if (rref_socket) {
        std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(Duration(t / a.speed)));
        rref.service(*rref_socket, seconds_between(served_from, Clock::now()), **simulator);
      }
    }
  } while (a.loop && stop_requested() == 0);
  std::printf("svs sim: sent %llu messages, %llu send errors\n", static_cast<unsigned long long>(sent),
              static_cast<unsigned long long>(errors));
  if (rref_socket) print_rref_summary(rref);
  return errors > 0 || rref.counters().send_errors > 0 ? 1 : 0;
}

}  // namespace

void add_replay_command(CLI::App& app) {
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "fly a scenario, or replay a recording, through the real datalink into the display on a virtual clock; "
                "write frames, contact sheet, frame-time plot and stats.json; compare with golden frames and a timing "
                "baseline (docs/scenarios.md, docs/replay-ci.md)");
  cmd->add_option("scenario", a->scenario,
                  "scenario file or \"default\" (built in); or a recording: a folder of svs record, a .pcap/.pcapng, a candump log");
  cmd->add_option("--out", a->out_dir, "output folder (created)");
  cmd->add_option("--config", a->config_path, "display configuration (TOML); terrain and size come from the scenario");
  cmd->add_option("--size", a->size, "override the scenario's image size, WIDTHxHEIGHT");
  cmd->add_option("--can", a->can_interface,
                  "[PROTO:]IFACE: SocketCAN interface for CAN streams (e.g. vcan0); PROTO: what a bare candump log carries");
  cmd->add_option("--udp", a->udp, "PROTO:PORT[,...]: what a capture file's destination ports carry (overrides a manifest's)");
  cmd->add_option("--every", a->every_s, "write a frame every this many seconds (default: the scenario's; recordings 1 s)")
      ->check(CLI::Range(0.001, 1e6));
  cmd->add_option("--golden", a->golden, "compare the written frames with this folder's; report in OUT/golden/ (exit 2 on a difference)");
  cmd->add_flag("--update-golden", a->update_golden, "accept the written frames as the --golden folder's");
  cmd->add_option("--baseline", a->baseline, "a stats.json: fail (exit 2) on a render-time regression beyond the noise");
  cmd->add_option("--timing-tolerance", a->timing_tolerance,
                  "regression when the median ratio's 95% interval lies above 1 + this (default 0.10)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--max-duration", a->max_duration_s, "stop after this many simulated seconds");
  cmd->add_option("--max-latency-ms", a->max_latency_ms, "override the scenario's latency p99 bound (checks.max_latency_ms)")
      ->check(CLI::Range(1.0, 1e6));
  cmd->add_option("--rate", a->rate_hz, "frame rate of the replay (default: the scenario's)")->check(CLI::Range(1.0, 240.0));
  cmd->callback([a] { throw CLI::RuntimeError(run_replay_command(*a)); });
}

void add_sim_command(CLI::App& app) {
  auto a = std::make_shared<SimArgs>();
  CLI::App* cmd = app.add_subcommand("sim", "send a scenario's datalink traffic live, in real time (for svs run / monitor)");
  cmd->add_option("scenario", a->scenario, "scenario file, or \"default\" (built in)");
  cmd->add_option("--udp", a->udp_host, "destination host for the UDP streams (numeric IPv4/IPv6)");
  cmd->add_option("--port", a->ports, "PROTO:PORT, e.g. xplane:49003 (default: each protocol's usual port)");
  cmd->add_option("--can", a->can_interface, "SocketCAN interface for the CAN streams");
  cmd->add_option("--speed", a->speed, "time factor (2 = twice real time)")->check(CLI::Range(0.05, 100.0));
  cmd->add_flag("--loop", a->loop, "start over at the end");
  cmd->add_flag("--rref", a->rref,
                "act as X-Plane for RREF dataref subscriptions: listen on --rref-port, answer each subscriber at its rate "
                "(for svs run/monitor --udp xplane-rref:PORT --xplane-address HOST:PORT); without --udp nothing else is sent");
  cmd->add_option("--rref-port", a->rref_port, "UDP port the RREF requests arrive on (default 49000, X-Plane's; 0: any free port, printed)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--rref-bind", a->rref_bind, "local address for --rref (default :: = all IPv6 and IPv4)");
  cmd->callback([a] { throw CLI::RuntimeError(run_sim_command(*a)); });
}

}  // namespace svs::app
