#include "svs/app/record.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

#include "svs/app/datalink_options.h"
#include "svs/datalink/candump.h"
#include "svs/datalink/pcap_writer.h"
#include "svs/datalink/transport.h"

namespace svs::app {

namespace {

struct RecordOptions {
  std::vector<std::string> udp;
  std::vector<std::string> can;
  std::string out_dir = "svs-record";
  std::string bind = "::";
  double for_s = 0.0;
};

int run_record(const RecordOptions& o) {
  datalink::DatalinkConfig cfg;
  auto udp = parse_udp_list(o.udp, o.bind, true);
  if (!udp) {
    std::fprintf(stderr, "svs record: %s\n", udp.error().message.c_str());
    return 2;
  }
  cfg.udp = std::move(udp).value();
  std::vector<std::string> can_names;
  for (const std::string& c : o.can) {
    auto ep = parse_can(c, true);
    if (!ep) {
      std::fprintf(stderr, "svs record: %s\n", ep.error().message.c_str());
      return 2;
    }
    can_names.push_back(ep->interface);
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
  std::uint64_t written = 0, failed = 0;
  std::string first_error;  // written by the decode thread, read after the datalink stopped
  cfg.decode = false;
  cfg.tap = [&](const datalink::Packet& p) {  // the decode thread: one writer at a time
    Status s;
    if (p.is_can) {
      s = candump->write({p.wall_time_us, can_names[p.channel - n_udp], p.frame});
    } else {
      s = pcap->write(p);
    }
    if (!s && failed == 0) first_error = s.error().message;
    (s ? written : failed)++;
  };
  datalink::StateStore store;
  auto link = datalink::Datalink::start(std::move(cfg), store);
  if (!link) {
    std::fprintf(stderr, "svs record: %s\n", link.error().message.c_str());
    return 1;
  }
  install_stop_handlers();
  const TimePoint t0 = Clock::now();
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
  CLI::App* cmd = app.add_subcommand("record", "record received traffic: UDP to pcap, CAN to a candump log");
  cmd->add_option("--udp", o->udp, "[PROTO:]PORT[,...]: UDP ports to record (to OUT/udp.pcap)");
  cmd->add_option("--can", o->can, "[PROTO:]IFACE: CAN interface to record (to OUT/can.log; repeatable)");
  cmd->add_option("--out-dir", o->out_dir, "output folder (default svs-record)");
  cmd->add_option("--bind", o->bind, "local address for --udp (default ::)");
  cmd->add_option("--for", o->for_s, "seconds to record (default: until Ctrl-C)");
  cmd->callback([o] { throw CLI::RuntimeError(run_record(*o)); });
}

}  // namespace svs::app
