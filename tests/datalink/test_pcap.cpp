// pcap: what svs record writes, svs replay reads back (raw IP, v4 and v6); an
// Ethernet capture with a VLAN tag as tcpdump writes it; and the errors: not a
// capture, a link type we do not read, a file cut inside a record.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "svs/datalink/pcap_reader.h"
#include "svs/datalink/pcap_writer.h"

namespace svs::datalink {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("svs-test-pcap-" + std::to_string(::getpid()) + "-" + name)).string();
}

Packet udp_packet(bool v6, std::uint16_t port, std::vector<std::uint8_t> bytes, std::int64_t us) {
  Packet p;
  p.ipv6 = v6;
  p.src_addr[v6 ? 15 : 0] = v6 ? 1 : 127;
  if (!v6) p.src_addr[3] = 1;
  p.dst_addr = p.src_addr;
  p.src_port = 40000;
  p.dst_port = port;
  p.bytes = std::move(bytes);
  p.wall_time_us = us;
  return p;
}

// Little-endian pcap: global header and records, link type as given.
void put32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xFF);
}
std::string pcap_header(std::uint32_t link) {
  std::string s;
  put32(s, 0xA1B2C3D4u);
  s += std::string("\x02\x00\x04\x00", 4);
  put32(s, 0);
  put32(s, 0);
  put32(s, 65535);
  put32(s, link);
  return s;
}
void pcap_record(std::string& s, const std::string& frame, std::uint32_t sec, std::uint32_t usec) {
  put32(s, sec);
  put32(s, usec);
  put32(s, static_cast<std::uint32_t>(frame.size()));
  put32(s, static_cast<std::uint32_t>(frame.size()));
  s += frame;
}
void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST(Pcap, WhatTheRecorderWritesReadsBackV4AndV6) {
  const std::string path = temp_path("roundtrip.pcap");
  {
    auto w = PcapWriter::open(path);
    ASSERT_TRUE(w.ok()) << w.error().message;
    ASSERT_TRUE((*w)->write(udp_packet(false, 49003, {1, 2, 3}, 1'700'000'000'123'456)).ok());
    ASSERT_TRUE((*w)->write(udp_packet(true, 4000, {0x7E, 0x0A, 0x7E}, 1'700'000'000'223'456)).ok());
    ASSERT_TRUE((*w)->write(udp_packet(false, 4010, {}, 1'700'000'000'323'456)).ok());
    ASSERT_TRUE((*w)->flush().ok());
  }
  auto r = PcapReader::open(path);
  ASSERT_TRUE(r.ok()) << r.error().message;
  auto a = (*r)->next();
  ASSERT_TRUE(a.ok() && a->has_value());
  EXPECT_EQ((*a)->dst_port, 49003);
  EXPECT_EQ((*a)->src_port, 40000);
  EXPECT_FALSE((*a)->ipv6);
  EXPECT_EQ((*a)->payload, (std::vector<std::uint8_t>{1, 2, 3}));
  EXPECT_EQ((*a)->time_us, 1'700'000'000'123'456);
  auto b = (*r)->next();
  ASSERT_TRUE(b.ok() && b->has_value());
  EXPECT_TRUE((*b)->ipv6);
  EXPECT_EQ((*b)->dst_port, 4000);
  EXPECT_EQ((*b)->payload.size(), 3u);
  auto c = (*r)->next();
  ASSERT_TRUE(c.ok() && c->has_value());
  EXPECT_TRUE((*c)->payload.empty());
  auto end = (*r)->next();
  ASSERT_TRUE(end.ok());
  EXPECT_FALSE(end->has_value());
  EXPECT_EQ((*r)->records(), 3u);
  std::filesystem::remove(path);
}

TEST(Pcap, EthernetWithAVlanTagAndOtherTrafficSkippedAndCounted) {
  // Ethernet + 802.1Q + IPv4 + UDP to port 5500, then an ARP frame, then a TCP segment.
  std::string eth(12, '\0');
  eth += std::string("\x81\x00\x00\x05\x08\x00", 6);
  std::string ip = std::string("\x45\x00\x00\x1E\x00\x00\x40\x00\x40\x11\x00\x00", 12) + std::string("\x7F\x00\x00\x01\x7F\x00\x00\x01", 8);
  std::string udp = std::string("\x9C\x40\x15\x7C\x00\x0A\x00\x00", 8) + "hi";
  std::string arp = std::string(12, '\0') + std::string("\x08\x06", 2) + std::string(28, '\0');
  std::string tcp_ip = ip;
  tcp_ip[9] = 6;
  std::string file = pcap_header(1);
  pcap_record(file, eth + ip + udp, 10, 5);
  pcap_record(file, arp, 11, 0);
  pcap_record(file, eth + tcp_ip + udp, 12, 0);
  const std::string path = temp_path("eth.pcap");
  write_file(path, file);
  auto r = PcapReader::open(path);
  ASSERT_TRUE(r.ok()) << r.error().message;
  auto d = (*r)->next();
  ASSERT_TRUE(d.ok() && d->has_value());
  EXPECT_EQ((*d)->dst_port, 5500);
  EXPECT_EQ(std::string((*d)->payload.begin(), (*d)->payload.end()), "hi");
  EXPECT_EQ((*d)->time_us, 10'000'005);
  auto end = (*r)->next();
  ASSERT_TRUE(end.ok());
  EXPECT_FALSE(end->has_value());
  EXPECT_EQ((*r)->skips().not_udp, 2u);
  std::filesystem::remove(path);
}

TEST(Pcap, ErrorsNameTheFileAndTheReason) {
  const std::string text = temp_path("text.pcap");
  write_file(text, "this is not a capture\n");
  auto a = PcapReader::open(text);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find(text), std::string::npos) << a.error().message;

  const std::string usb = temp_path("usb.pcap");
  write_file(usb, pcap_header(189));  // LINKTYPE_USB_LINUX_MMAPPED
  auto b = PcapReader::open(usb);
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().message.find("is not read"), std::string::npos) << b.error().message;

  // A record header that promises 64 bytes, and 10 of them.
  std::string cut = pcap_header(101);
  put32(cut, 1);
  put32(cut, 0);
  put32(cut, 64);
  put32(cut, 64);
  cut += std::string(10, '\x45');
  const std::string short_file = temp_path("cut.pcap");
  write_file(short_file, cut);
  auto c = PcapReader::open(short_file);
  ASSERT_TRUE(c.ok()) << c.error().message;
  auto rec = (*c)->next();
  ASSERT_FALSE(rec.ok());
  EXPECT_NE(rec.error().message.find("record 1"), std::string::npos) << rec.error().message;
  for (const auto& p : {text, usb, short_file}) std::filesystem::remove(p);
}

}  // namespace
}  // namespace svs::datalink
