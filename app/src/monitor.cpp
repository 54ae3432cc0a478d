#include "svs/app/monitor.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include "svs/app/datalink_options.h"
#include "svs/app/nexrad_weather.h"
#include "svs/datalink/candump.h"
#include "svs/datalink/ingest.h"
#include "svs/datalink/snapshot_json.h"
#include "svs/datalink/transport.h"

namespace svs::app {

namespace {

struct MonitorOptions {
  UdpOptions udp;
  std::vector<std::string> can;
  std::string candump;
  std::string uat;
  double for_s = 0.0;
  double interval_s = 1.0;
};

int run_monitor(const MonitorOptions& o) {
  datalink::StateStore store;
  datalink::DatalinkConfig cfg;
  auto udp = udp_endpoints(o.udp, false);
  if (!udp) {
    std::fprintf(stderr, "svs monitor: %s\n", udp.error().message.c_str());
    return 2;
  }
  cfg.udp = std::move(udp).value();
  for (const std::string& c : o.can) {
    auto ep = parse_can(c, false);
    if (!ep) {
      std::fprintf(stderr, "svs monitor: %s\n", ep.error().message.c_str());
      return 2;
    }
    cfg.can.push_back(std::move(ep).value());
  }
  std::unique_ptr<datalink::Datalink> link;
  if (!cfg.udp.empty() || !cfg.can.empty()) {
    auto started = datalink::Datalink::start(std::move(cfg), store);
    if (!started) {
      std::fprintf(stderr, "svs monitor: %s\n", started.error().message.c_str());
      return 1;
    }
    link = std::move(started).value();
  }
  install_stop_handlers();
  const TimePoint t0 = Clock::now();
  if (!o.candump.empty()) {
    // PROTO:FILE, decoded as fast as it reads (receive time = now).
    const auto colon = o.candump.find(':');
    std::optional<datalink::Protocol> proto;
    if (colon != std::string::npos) proto = datalink::protocol_from_name(o.candump.substr(0, colon));
    if (!proto.has_value() || !datalink::is_can(proto.value())) {
      std::fprintf(stderr, "svs monitor: --candump: expected PROTO:FILE with PROTO canaerospace or canfix\n");
      return 2;
    }
    const std::string path = o.candump.substr(colon + 1);
    auto reader = datalink::CandumpReader::open(path);
    if (!reader) {
      std::fprintf(stderr, "svs monitor: %s\n", reader.error().message.c_str());
      return 1;
    }
    const auto src = store.add_source({std::string(to_string(*proto)) + ":" + path, datalink::default_priority(*proto), 0.0, *proto});
    datalink::Ingest ingest(store, *proto, src);
    while (auto rec = reader->next()) {
      if (!rec->ok()) {
        store.count_error(src, rec->error().kind);
        continue;
      }
      ingest.can_frame((*rec)->frame, Clock::now());
    }
  }
  if (!o.uat.empty()) {
    // A dump978 / Stratux capture: its FIS-B NEXRAD blocks into the store (the last line shows them).
    auto cap = read_uat_capture(o.uat);
    if (!cap) {
      std::fprintf(stderr, "svs monitor: %s\n", cap.error().message.c_str());
      return 1;
    }
    const auto src = store.add_source({"uat:" + o.uat, datalink::default_priority(datalink::Protocol::kGdl90), 0.0, datalink::Protocol::kGdl90});
    std::vector<datalink::NexradBlock> blocks;
    int max_level = 0;
    for (const auto& [key, b] : cap->blocks) {
      blocks.push_back(b);
      for (std::uint8_t v : b.bins) max_level = std::max<int>(max_level, v);
    }
    const NexradExtent x = nexrad_extent(cap->blocks);
    store.publish_nexrad(src, blocks, Clock::now());
    for (std::uint64_t i = 0; i < cap->bad_lines; ++i) store.count_error(src, datalink::DecodeError::kBadText);
    std::fprintf(stderr,
                 "svs monitor: %s: %llu lines, %llu uplinks, %llu downlinks, %llu malformed%s%s; %zu NEXRAD blocks "
                 "(%llu received), lat %.2f..%.2f, lon %.2f..%.2f, strongest level %d (%.1f dBZ)\n",
                 o.uat.c_str(), static_cast<unsigned long long>(cap->lines), static_cast<unsigned long long>(cap->uplinks),
                 static_cast<unsigned long long>(cap->downlinks), static_cast<unsigned long long>(cap->bad_lines),
                 cap->bad_lines ? ", the first " : "", cap->first_error.c_str(), cap->blocks.size(),
                 static_cast<unsigned long long>(cap->nexrad_blocks), x.south, x.north, x.west, x.east, max_level,
                 static_cast<double>(nexrad_level_dbz(static_cast<std::uint8_t>(max_level))));
  }
  const auto interval = std::chrono::duration<double>(o.interval_s > 0 ? o.interval_s : 1.0);
  auto next = t0 + std::chrono::duration_cast<Clock::duration>(interval);
  const bool bounded = o.for_s > 0.0;
  const auto end = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.for_s));
  if (link || !o.candump.empty()) {
    while (link && stop_requested() == 0) {
      const auto now = Clock::now();
      if (bounded && now >= end) break;
      if (now >= next) {
        const auto channels = link->stats();
        std::printf("%s\n", datalink::snapshot_to_json(store.snapshot(now), seconds_between(t0, now), channels).c_str());
        std::fflush(stdout);
        next += std::chrono::duration_cast<Clock::duration>(interval);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  if (link) {
    link->stop();
  }
  const auto now = Clock::now();
  const std::vector<datalink::ChannelStats> channels = link ? link->stats() : std::vector<datalink::ChannelStats>{};
  std::printf("%s\n", datalink::snapshot_to_json(store.snapshot(now), seconds_between(t0, now), channels).c_str());
  std::fflush(stdout);
  return 0;
}

}  // namespace

void add_monitor_command(CLI::App& app) {
  auto o = std::make_shared<MonitorOptions>();
  CLI::App* cmd = app.add_subcommand("monitor", "receive datalink sources and print the state store as JSON lines");
  add_udp_options(*cmd, o->udp, false);
  cmd->add_option("--can", o->can, "PROTO:IFACE, PROTO canaerospace or canfix (repeatable)");
  cmd->add_option("--candump", o->candump, "PROTO:FILE: decode a candump log instead of (or besides) live sources");
  cmd->add_option("--uat", o->uat, "a dump978 or Stratux capture (.txt, .txt.gz): its FIS-B NEXRAD blocks, summarised");
  cmd->add_option("--for", o->for_s, "seconds to run, then print a last line and exit (default: until Ctrl-C)");
  cmd->add_option("--interval", o->interval_s, "seconds between lines (default 1)");
  cmd->callback([o] { throw CLI::RuntimeError(run_monitor(*o)); });
}

}  // namespace svs::app
