#include "svs/datalink/pcap_writer.h"

#include <pcap/pcap.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace svs::datalink {

struct PcapWriter::Impl {
  pcap_t* dead = nullptr;
  pcap_dumper_t* dumper = nullptr;
  std::string path;
  ~Impl() {
    if (dumper) pcap_dump_close(dumper);
    if (dead) pcap_close(dead);
  }
};

namespace {

void put16(std::vector<std::uint8_t>& v, std::size_t at, std::uint32_t x) {
  v[at] = static_cast<std::uint8_t>(x >> 8);
  v[at + 1] = static_cast<std::uint8_t>(x);
}

std::uint16_t ip_checksum(const std::uint8_t* p, std::size_t n) {
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i + 1 < n; i += 2) sum += static_cast<std::uint32_t>((p[i] << 8) | p[i + 1]);
  while (sum >> 16) sum = (sum & 0xFFFF) + (sum >> 16);
  return static_cast<std::uint16_t>(~sum);
}

}  // namespace

PcapWriter::PcapWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PcapWriter::~PcapWriter() = default;

Result<std::unique_ptr<PcapWriter>> PcapWriter::open(const std::string& path) {
  auto impl = std::make_unique<Impl>();
  impl->dead = pcap_open_dead_with_tstamp_precision(DLT_RAW, 65535, PCAP_TSTAMP_PRECISION_MICRO);
  if (!impl->dead) return make_error(ErrorCode::kPlatform, "pcap: pcap_open_dead failed");
  impl->dumper = pcap_dump_open(impl->dead, path.c_str());
  if (!impl->dumper) return make_error(ErrorCode::kIo, "pcap: cannot create " + path + ": " + pcap_geterr(impl->dead));
  impl->path = path;
  return std::unique_ptr<PcapWriter>(new PcapWriter(std::move(impl)));
}

Status PcapWriter::write(const Packet& p) {
  if (p.is_can) return make_error(ErrorCode::kUnsupported, "pcap: CAN frames go to the candump log");
  const std::size_t udp_len = 8 + p.bytes.size();
  std::vector<std::uint8_t> pkt;
  if (!p.ipv6) {
    pkt.assign(20 + udp_len, 0);
    pkt[0] = 0x45;
    put16(pkt, 2, static_cast<std::uint32_t>(pkt.size()));
    pkt[6] = 0x40;  // don't fragment
    pkt[8] = 64;
    pkt[9] = 17;    // UDP
    std::memcpy(&pkt[12], p.src_addr.data(), 4);
    std::memcpy(&pkt[16], p.dst_addr.data(), 4);
    put16(pkt, 10, ip_checksum(pkt.data(), 20));
  } else {
    pkt.assign(40 + udp_len, 0);
    pkt[0] = 0x60;
    put16(pkt, 4, static_cast<std::uint32_t>(udp_len));
    pkt[6] = 17;
    pkt[7] = 64;
    std::memcpy(&pkt[8], p.src_addr.data(), 16);
    std::memcpy(&pkt[24], p.dst_addr.data(), 16);
  }
  const std::size_t u = pkt.size() - udp_len;
  put16(pkt, u, p.src_port);
  put16(pkt, u + 2, p.dst_port);
  put16(pkt, u + 4, static_cast<std::uint32_t>(udp_len));
  // UDP checksum 0: "not computed" for IPv4; Wireshark accepts it for IPv6 captures too.
  if (!p.bytes.empty()) std::memcpy(&pkt[u + 8], p.bytes.data(), p.bytes.size());  // an empty datagram is legal UDP
  pcap_pkthdr h{};
  h.ts.tv_sec = static_cast<time_t>(p.wall_time_us / 1000000);
  h.ts.tv_usec = static_cast<suseconds_t>(p.wall_time_us % 1000000);
  h.caplen = static_cast<bpf_u_int32>(pkt.size());
  h.len = h.caplen;
  // pcap_dump() reports nothing: the stream's error flag says whether stdio
  // could write its buffer out (ENOSPC, EFBIG, EIO).
  FILE* f = pcap_dump_file(impl_->dumper);
  errno = 0;
  pcap_dump(reinterpret_cast<u_char*>(impl_->dumper), &h, pkt.data());
  if (std::ferror(f) != 0) {
    return make_error(ErrorCode::kIo, "pcap: writing " + impl_->path + ": " + (errno != 0 ? std::strerror(errno) : "write error"));
  }
  return {};
}

Status PcapWriter::flush() {
  errno = 0;
  if (pcap_dump_flush(impl_->dumper) != 0 || std::ferror(pcap_dump_file(impl_->dumper)) != 0) {
    return make_error(ErrorCode::kIo, "pcap: writing " + impl_->path + ": " + (errno != 0 ? std::strerror(errno) : "write error"));
  }
  return {};
}

}  // namespace svs::datalink
