#include "svs/app/record.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

#include "svs/app/config.h"
#include "svs/app/datalink_options.h"
#include "svs/app/recording.h"
#include "svs/app/session.h"
#include "svs/datalink/candump.h"
#include "svs/datalink/pcap_writer.h"
#include "svs/datalink/transport.h"

namespace svs::app {

namespace {

struct RecordOptions {
  UdpOptions udp;
  std::vector<std::string> can;
  std::string out_dir = "svs-record";
  double for_s = 0.0;
  std::string config_path;  // the display's configuration, kept in the recording (display.toml)
  std::string dem;
};

std::string utc_iso8601(std::int64_t unix_us) {
  const std::time_t t = static_cast<std::time_t>(unix_us / 1000000);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

int run_record(const RecordOptions& o) {
  // The display this traffic is for: what a replay of the recording draws with.
  Config display;
  if (Status s = apply_display_options(display, o.config_path, ""); !s) {
    std::fprintf(stderr, "svs record: %s\n", s.error().message.c_str());
    return 2;
  }
  if (!o.dem.empty()) {
    if (Status s = set_config_value(display, "terrain.dem", o.dem); !s) {
      std::fprintf(stderr, "svs record: %s\n", s.error().message.c_str());
      return 2;
    }
  }
  datalink::DatalinkConfig cfg;
  auto udp = udp_endpoints(o.udp, true);
  if (!udp) {
    std::fprintf(stderr, "svs record: %s\n", udp.error().message.c_str());
    return 2;
  }
  cfg.udp = std::move(udp).value();
  RecordingManifest manifest;
  manifest.program = std::string("svs ") + SVS_VERSION;
  for (const auto& e : cfg.udp) manifest.streams.push_back({e.protocol, false, e.port, "", "udp.pcap"});
  std::vector<std::string> can_names;
  for (const std::string& c : o.can) {
    auto ep = parse_can(c, true);
    if (!ep) {
      std::fprintf(stderr, "svs record: %s\n", ep.error().message.c_str());
      return 2;
    }
    can_names.push_back(ep->interface);
    manifest.streams.push_back({ep->protocol, true, 0, ep->interface, "can.log"});
    cfg.can.push_back(std::move(ep).value());
  }
  if (cfg.udp.empty() && cfg.can.empty()) {
    std::fprintf(stderr, "svs record: nothing to record (give --udp and/or --can)\n");
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "svs record: cannot create %s: %s\n", o.out_dir.c_str(), ec.message().c_str());
    return 1;
  }
  std::unique_ptr<datalink::PcapWriter> pcap;
  std::optional<datalink::CandumpWriter> candump;
  if (!cfg.udp.empty()) {
    auto w = datalink::PcapWriter::open(o.out_dir + "/udp.pcap");
    if (!w) {
      std::fprintf(stderr, "svs record: %s\n", w.error().message.c_str());
      return 1;
    }
    pcap = std::move(w).value();
  }
  if (!cfg.can.empty()) {
    auto w = datalink::CandumpWriter::open(o.out_dir + "/can.log");
    if (!w) {
      std::fprintf(stderr, "svs record: %s\n", w.error().message.c_str());
      return 1;
    }
    candump.emplace(std::move(w).value());
  }
  const std::size_t n_udp = cfg.udp.size();
  std::uint64_t written = 0, failed = 0, udp_written = 0, can_written = 0;
  std::int64_t first_us = 0, last_us = 0;
  std::string first_error;  // written by the decode thread, read after the datalink stopped
  cfg.decode = false;
  // A weather burst arrives in a few milliseconds: room for it in the kernel and the queue.
  cfg.socket_receive_buffer_bytes = 4 << 20;
  cfg.queue_capacity = 1 << 16;
  cfg.tap = [&](const datalink::Packet& p) {  // the decode thread: one writer at a time
    Status s;
    if (p.is_can) {
      s = candump->write({p.wall_time_us, can_names[p.channel - n_udp], p.frame});
    } else {
      s = pcap->write(p);
    }
    if (!s && failed == 0) first_error = s.error().message;
    (s ? written : failed)++;
    if (s) {
      (p.is_can ? can_written : udp_written)++;
      if (first_us == 0) first_us = p.wall_time_us;
      last_us = p.wall_time_us;
    }
  };
  datalink::StateStore store;
  auto link = datalink::Datalink::start(std::move(cfg), store);
  if (!link) {
    std::fprintf(stderr, "svs record: %s\n", link.error().message.c_str());
    return 1;
  }
  install_stop_handlers();
  const TimePoint t0 = Clock::now();
  const std::int64_t started_us =
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  while (stop_requested() == 0) {
    if (o.for_s > 0.0 && seconds_between(t0, Clock::now()) >= o.for_s) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  (*link)->stop();
  // The last buffer goes out here: a full disk at the end is a failure too.
  for (Status s : {pcap ? pcap->flush() : Status{}, candump ? candump->flush() : Status{}}) {
    if (!s && first_error.empty()) first_error = s.error().message;
    if (!s) ++failed;
  }
  std::uint64_t drops = 0;
  for (const auto& st : (*link)->stats()) drops += st.queue_drops + st.kernel_drops;
  manifest.started_unix_us = first_us != 0 ? first_us : started_us;
  manifest.started_utc = utc_iso8601(manifest.started_unix_us);
  manifest.duration_s = static_cast<double>(last_us - first_us) * 1e-6;
  manifest.udp_datagrams = udp_written;
  manifest.can_frames = can_written;
  if (Status s = write_recording(o.out_dir, manifest, display); !s) {
    std::fprintf(stderr, "svs record: error: %s; the recording in %s has no manifest\n", s.error().message.c_str(), o.out_dir.c_str());
    return 1;
  }
  std::printf("svs record: %llu written, %llu write errors, %llu dropped before recording -> %s\n",
              static_cast<unsigned long long>(written), static_cast<unsigned long long>(failed),
              static_cast<unsigned long long>(drops), o.out_dir.c_str());
  if (failed > 0) {
    // Buffered writes: packets accepted before the error was seen may be lost with it.
    std::fprintf(stderr, "svs record: error: %s; the recording in %s is incomplete\n", first_error.c_str(), o.out_dir.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

void add_record_command(CLI::App& app) {
  auto o = std::make_shared<RecordOptions>();
  CLI::App* cmd = app.add_subcommand("record", "record received traffic into a recording folder: UDP to pcap, CAN to a candump log, a manifest and the display configuration (docs/replay-ci.md)");
  add_udp_options(*cmd, o->udp, true);
  cmd->add_option("--can", o->can, "[PROTO:]IFACE: CAN interface to record (to OUT/can.log; repeatable)");
  cmd->add_option("--out-dir", o->out_dir, "output folder (default svs-record)");
  cmd->add_option("--for", o->for_s, "seconds to record (default: until Ctrl-C)");
  cmd->add_option("--config", o->config_path, "the display's configuration (TOML), kept as OUT/display.toml for svs replay");
  cmd->add_option("--dem", o->dem, "the display's DEM (terrain.dem), named with its CRC-32 in OUT/manifest.toml");
  cmd->callback([o] { throw CLI::RuntimeError(run_record(*o)); });
}

}  // namespace svs::app
