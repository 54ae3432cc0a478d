#include "svs/datalink/pcap_reader.h"

#include <pcap/pcap.h>

#include <algorithm>
#include <iterator>

namespace svs::datalink {

struct PcapReader::Impl {
  pcap_t* pcap = nullptr;
  int link = 0;
  bool nano = false;
  std::string path;
  ~Impl() {
    if (pcap) pcap_close(pcap);
  }
};

namespace {

std::uint16_t be16(const std::uint8_t* p) { return static_cast<std::uint16_t>((p[0] << 8) | p[1]); }

enum class Parsed { kDatagram, kNotUdp, kFragment, kTruncated };

// The IP packet at p (n bytes captured): a UDP datagram's ports and payload.
Parsed parse_ip(const std::uint8_t* p, std::size_t n, PcapDatagram& out) {
  if (n < 1) return Parsed::kTruncated;
  const int version = p[0] >> 4;
  std::size_t udp_at = 0, ip_end = 0;
  if (version == 4) {
    if (n < 20) return Parsed::kTruncated;
    const std::size_t ihl = static_cast<std::size_t>(p[0] & 0x0F) * 4;
    const std::size_t total = be16(p + 2);
    if (ihl < 20 || total < ihl) return Parsed::kTruncated;
    if (p[9] != 17) return Parsed::kNotUdp;
    const std::uint16_t frag = be16(p + 6);
    if ((frag & 0x2000) != 0 || (frag & 0x1FFF) != 0) return Parsed::kFragment;  // more fragments, or an offset
    udp_at = ihl;
    ip_end = total;
  } else if (version == 6) {
    if (n < 40) return Parsed::kTruncated;
    if (p[6] != 17) return Parsed::kNotUdp;  // extension headers: not what a datalink sender writes
    udp_at = 40;
    ip_end = 40 + static_cast<std::size_t>(be16(p + 4));
    out.ipv6 = true;
  } else {
    return Parsed::kNotUdp;
  }
  if (ip_end > n || udp_at + 8 > ip_end) return Parsed::kTruncated;
  const std::uint8_t* u = p + udp_at;
  const std::size_t udp_len = be16(u + 4);
  if (udp_len < 8 || udp_at + udp_len > ip_end) return Parsed::kTruncated;
  out.src_port = be16(u);
  out.dst_port = be16(u + 2);
  out.payload.assign(u + 8, u + udp_len);
  return Parsed::kDatagram;
}

// Where the IP packet starts for this link type; nullopt: not IP.
std::optional<std::size_t> ip_offset(int link, const std::uint8_t* p, std::size_t n) {
  switch (link) {
    case DLT_RAW:
#ifdef DLT_IPV4
    case DLT_IPV4:
    case DLT_IPV6:
#endif
      return 0;
    case DLT_EN10MB: {
      std::size_t at = 12;
      while (at + 2 <= n && (be16(p + at) == 0x8100 || be16(p + at) == 0x88A8)) at += 4;  // VLAN tags
      if (at + 2 > n) return std::nullopt;
      const std::uint16_t type = be16(p + at);
      if (type != 0x0800 && type != 0x86DD) return std::nullopt;
      return at + 2;
    }
    case DLT_LINUX_SLL:
      if (n < 16 || (be16(p + 14) != 0x0800 && be16(p + 14) != 0x86DD)) return std::nullopt;
      return 16;
#ifdef DLT_LINUX_SLL2
    case DLT_LINUX_SLL2:
      if (n < 20 || (be16(p) != 0x0800 && be16(p) != 0x86DD)) return std::nullopt;
      return 20;
#endif
    case DLT_NULL:
    case DLT_LOOP:
      return 4;  // address family word (either byte order); the IP version nibble says the rest
    default:
      return std::nullopt;
  }
}

// The link types ip_offset reads.
bool link_supported(int link) {
  static constexpr int kLinks[] = {DLT_RAW, DLT_EN10MB, DLT_LINUX_SLL, DLT_NULL, DLT_LOOP,
#ifdef DLT_LINUX_SLL2
                                   DLT_LINUX_SLL2,
#endif
#ifdef DLT_IPV4
                                   DLT_IPV4, DLT_IPV6
#endif
  };
  return std::find(std::begin(kLinks), std::end(kLinks), link) != std::end(kLinks);
}

}  // namespace

PcapReader::PcapReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PcapReader::~PcapReader() = default;

Result<std::unique_ptr<PcapReader>> PcapReader::open(const std::string& path) {
  auto impl = std::make_unique<Impl>();
  char err[PCAP_ERRBUF_SIZE] = {};
  // Nanosecond precision is asked for so both kinds of file keep their resolution.
  impl->pcap = pcap_open_offline_with_tstamp_precision(path.c_str(), PCAP_TSTAMP_PRECISION_NANO, err);
  if (!impl->pcap) return make_error(ErrorCode::kIo, "pcap: " + path + ": " + err);
  impl->nano = pcap_get_tstamp_precision(impl->pcap) == PCAP_TSTAMP_PRECISION_NANO;
  impl->link = pcap_datalink(impl->pcap);
  impl->path = path;
  if (!link_supported(impl->link)) {
    const char* name = pcap_datalink_val_to_name(impl->link);
    return make_error(ErrorCode::kUnsupported, "pcap: " + path + ": link type " + (name ? name : std::to_string(impl->link)) +
                                                   " is not read (raw IP, Ethernet, Linux cooked or loopback captures are)");
  }
  return std::unique_ptr<PcapReader>(new PcapReader(std::move(impl)));
}

Result<std::optional<PcapDatagram>> PcapReader::next() {
  for (;;) {
    pcap_pkthdr* header = nullptr;
    const std::uint8_t* data = nullptr;
    const int r = pcap_next_ex(impl_->pcap, &header, &data);
    if (r == PCAP_ERROR_BREAK) return std::optional<PcapDatagram>{};  // end of file
    if (r != 1) {
      return make_error(ErrorCode::kIo, "pcap: " + impl_->path + ": record " + std::to_string(records_ + 1) + ": " +
                                            pcap_geterr(impl_->pcap));
    }
    ++records_;
    PcapDatagram d;
    d.time_us = static_cast<std::int64_t>(header->ts.tv_sec) * 1000000 +
                (impl_->nano ? header->ts.tv_usec / 1000 : header->ts.tv_usec);
    const std::size_t n = header->caplen;
    if (header->caplen < header->len) {
      ++skips_.truncated;
      continue;
    }
    const auto at = ip_offset(impl_->link, data, n);
    if (!at || *at > n) {
      ++skips_.not_udp;
      continue;
    }
    switch (parse_ip(data + *at, n - *at, d)) {
      case Parsed::kDatagram: return std::optional<PcapDatagram>{std::move(d)};
      case Parsed::kNotUdp: ++skips_.not_udp; break;
      case Parsed::kFragment: ++skips_.fragments; break;
      case Parsed::kTruncated: ++skips_.truncated; break;
    }
  }
}

}  // namespace svs::datalink
