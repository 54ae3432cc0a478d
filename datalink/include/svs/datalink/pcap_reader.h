// svs/datalink/pcap_reader.h — the UDP datagrams of a capture file, for
// `svs replay RECORDING`. libpcap reads it, so pcap and pcapng from tcpdump,
// tshark, Wireshark and `svs record` alike; the link layers handled are the ones
// those write for UDP: raw IP (svs record), Ethernet (with 802.1Q tags), Linux
// cooked v1/v2 (`tcpdump -i any`) and BSD loopback.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "svs/core/result.h"

namespace svs::datalink {

struct PcapDatagram {
  std::int64_t time_us = 0;  // capture time, Unix epoch
  bool ipv6 = false;
  std::uint16_t src_port = 0, dst_port = 0;
  std::vector<std::uint8_t> payload;
};

// Packets that are not whole UDP datagrams (TCP, ARP, fragments, truncated
// captures) are skipped and counted, never returned as data.
struct PcapSkips {
  std::uint64_t not_udp = 0;      // another protocol or link type payload
  std::uint64_t fragments = 0;    // IPv4 fragments: the datagram is not whole
  std::uint64_t truncated = 0;    // snap length or a header shorter than it says
};

class PcapReader {
 public:
  // Errors: the file cannot be opened, is not a capture, or has a link type we do not read.
  static Result<std::unique_ptr<PcapReader>> open(const std::string& path);
  ~PcapReader();
  PcapReader(const PcapReader&) = delete;
  PcapReader& operator=(const PcapReader&) = delete;

  // The next UDP datagram; nullopt at the end. A read error (a file cut short
  // inside a record) is an error naming the record.
  Result<std::optional<PcapDatagram>> next();
  const PcapSkips& skips() const { return skips_; }
  std::uint64_t records() const { return records_; }
  struct Impl;

 private:
  explicit PcapReader(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  PcapSkips skips_;
  std::uint64_t records_ = 0;
};

}  // namespace svs::datalink
