// svs/datalink/pcap_writer.h — writes received UDP datagrams as a pcap file
// (libpcap; LINKTYPE_RAW with rebuilt IPv4/IPv6 + UDP headers) that tshark and
// Wireshark read, and that tcpreplay-style tools can replay.
#pragma once

#include <memory>
#include <string>

#include "svs/core/result.h"
#include "svs/datalink/transport.h"

namespace svs::datalink {

class PcapWriter {
 public:
  static Result<std::unique_ptr<PcapWriter>> open(const std::string& path);
  ~PcapWriter();
  PcapWriter(const PcapWriter&) = delete;
  PcapWriter& operator=(const PcapWriter&) = delete;
  // Uses wall_time_us, addresses, ports, bytes. Writes are buffered: a full
  // disk shows at the write whose buffer could not be written out (and at
  // every write after it), never silently.
  Status write(const Packet& udp_packet);
  // Writes the buffer out; an error names the file and the reason.
  Status flush();
  struct Impl;

 private:
  explicit PcapWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace svs::datalink
