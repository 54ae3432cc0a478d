#include "svs/datalink/fisb.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "svs/datalink/gdl90.h"

namespace svs::datalink {

namespace {

// NEXRAD block geometry (DO-358 "global block representation"): blocks of
// 4' latitude x 48' longitude (x scale), 450 per ring; above 60 deg the
// blocks are twice as wide.
constexpr double kBlockHeightDeg = 4.0 / 60.0;
constexpr double kBlockWidthDeg = 48.0 / 60.0;
constexpr std::uint32_t kBlocksPerRing = 450;
constexpr std::uint32_t kWideThreshold = 405000;  // 60 deg * 15 rings/deg * 450

void locate(NexradBlock& b) {
  const double scale = b.scale == 1 ? 5.0 : b.scale == 2 ? 9.0 : 1.0;
  std::uint32_t bn = b.block_number;
  const bool wide = bn >= kWideThreshold;
  if (wide) bn &= ~1u;
  const double lat_south = kBlockHeightDeg * static_cast<double>(bn / kBlocksPerRing);
  double lon_w = static_cast<double>(bn % kBlocksPerRing) * kBlockWidthDeg;
  b.lon_size_deg = (wide ? 2.0 * kBlockWidthDeg : kBlockWidthDeg) * scale;
  b.lat_size_deg = kBlockHeightDeg * scale;
  b.north_lat_deg = b.southern ? -lat_south : lat_south + b.lat_size_deg;
  if (lon_w >= 180.0) lon_w -= 360.0;
  b.west_lon_deg = lon_w;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

Decoded<UatUplink> uat_decode_uplink(std::span<const std::uint8_t> p) {
  if (p.size() < kUatUplinkPayloadBytes) return decode_failure(DecodeError::kTooShort, "uat uplink: " + std::to_string(p.size()) + " bytes, need 432");
  if (p.size() > kUatUplinkPayloadBytes) return decode_failure(DecodeError::kTooLong, "uat uplink: " + std::to_string(p.size()) + " bytes, need 432");
  UatUplink u;
  const std::uint32_t raw_lat = (static_cast<std::uint32_t>(p[0]) << 15) | (static_cast<std::uint32_t>(p[1]) << 7) | (p[2] >> 1);
  const std::uint32_t raw_lon = (static_cast<std::uint32_t>(p[2] & 1) << 23) | (static_cast<std::uint32_t>(p[3]) << 15) |
                                (static_cast<std::uint32_t>(p[4]) << 7) | (p[5] >> 1);
  u.station_lat_deg = raw_lat * 360.0 / 16777216.0;
  if (u.station_lat_deg > 90.0) u.station_lat_deg -= 180.0;
  u.station_lon_deg = raw_lon * 360.0 / 16777216.0;
  if (u.station_lon_deg > 180.0) u.station_lon_deg -= 360.0;
  u.position_valid = (p[5] & 1) != 0;
  u.utc_coupled = (p[6] & 0x80) != 0;
  u.app_data_valid = (p[6] & 0x20) != 0;
  u.slot_id = p[6] & 0x1F;
  u.tisb_site_id = static_cast<std::uint8_t>(p[7] >> 4);
  if (!u.app_data_valid) return u;
  std::size_t i = 8;
  while (i + 2 <= p.size()) {
    const std::size_t length = (static_cast<std::size_t>(p[i]) << 1) | (p[i + 1] >> 7);
    const std::uint8_t type = p[i + 1] & 0x0F;
    if (length == 0 && type == 0) break;  // no more frames
    if (i + 2 + length > p.size()) {
      return decode_failure(DecodeError::kBadLength, "uat uplink: info frame of " + std::to_string(length) + " bytes overruns the payload");
    }
    u.frames.push_back(UatInfoFrame{type, p.subspan(i + 2, length)});
    i += 2 + length;
  }
  return u;
}

Decoded<FisbApdu> fisb_decode_apdu(std::span<const std::uint8_t> d) {
  if (d.size() < 4) return decode_failure(DecodeError::kTooShort, "fis-b apdu: " + std::to_string(d.size()) + " bytes");
  FisbApdu a;
  a.a_flag = (d[0] & 0x80) != 0;
  a.g_flag = (d[0] & 0x40) != 0;
  a.p_flag = (d[0] & 0x20) != 0;
  a.product_id = static_cast<std::uint16_t>(((d[0] & 0x1F) << 6) | (d[1] >> 2));
  a.s_flag = (d[1] & 0x02) != 0;
  const unsigned t_opt = ((d[1] & 0x01u) << 1) | (d[2] >> 7);
  std::size_t header = 4;
  switch (t_opt) {
    case 0:
      a.hours = static_cast<std::uint8_t>((d[2] & 0x7C) >> 2);
      a.minutes = static_cast<std::uint8_t>(((d[2] & 0x03) << 4) | (d[3] >> 4));
      break;
    case 1:
      if (d.size() < 5) return decode_failure(DecodeError::kTooShort, "fis-b apdu: time with seconds truncated");
      a.hours = static_cast<std::uint8_t>((d[2] & 0x7C) >> 2);
      a.minutes = static_cast<std::uint8_t>(((d[2] & 0x03) << 4) | (d[3] >> 4));
      a.seconds = static_cast<std::uint8_t>(((d[3] & 0x0F) << 2) | (d[4] >> 6));
      header = 5;
      break;
    case 2:
      if (d.size() < 5) return decode_failure(DecodeError::kTooShort, "fis-b apdu: month/day time truncated");
      a.month = static_cast<std::uint8_t>((d[2] & 0x78) >> 3);
      a.day = static_cast<std::uint8_t>(((d[2] & 0x07) << 2) | (d[3] >> 6));
      a.hours = static_cast<std::uint8_t>((d[3] & 0x3E) >> 1);
      a.minutes = static_cast<std::uint8_t>(((d[3] & 0x01) << 5) | (d[4] >> 3));
      header = 5;
      break;
    default:
      if (d.size() < 6) return decode_failure(DecodeError::kTooShort, "fis-b apdu: full time truncated");
      a.month = static_cast<std::uint8_t>((d[2] & 0x78) >> 3);
      a.day = static_cast<std::uint8_t>(((d[2] & 0x07) << 2) | (d[3] >> 6));
      a.hours = static_cast<std::uint8_t>((d[3] & 0x3E) >> 1);
      a.minutes = static_cast<std::uint8_t>(((d[3] & 0x01) << 5) | (d[4] >> 3));
      a.seconds = static_cast<std::uint8_t>(((d[4] & 0x03) << 3) | (d[5] >> 5));
      header = 6;
      break;
  }
  if (a.hours > 23 || a.minutes > 59) return decode_failure(DecodeError::kOutOfRange, "fis-b apdu: time " + std::to_string(a.hours) + ":" + std::to_string(a.minutes));
  a.payload = d.subspan(header);
  return a;
}

bool fisb_is_nexrad(std::uint16_t product_id) { return product_id == 63 || product_id == 64; }

Decoded<NexradBlock> nexrad_decode_block(const FisbApdu& a) {
  if (!fisb_is_nexrad(a.product_id)) return decode_failure(DecodeError::kUnknownId, "nexrad: product " + std::to_string(a.product_id));
  if (a.s_flag) return decode_failure(DecodeError::kUnsupported, "nexrad: segmented apdu");
  const auto& d = a.payload;
  if (d.size() < 4) return decode_failure(DecodeError::kTooShort, "nexrad: block of " + std::to_string(d.size()) + " bytes");
  NexradBlock b;
  b.product_id = a.product_id;
  b.hours = a.hours;
  b.minutes = a.minutes;
  b.run_length = (d[0] & 0x80) != 0;
  b.southern = (d[0] & 0x40) != 0;
  b.scale = static_cast<std::uint8_t>((d[0] & 0x30) >> 4);
  if (b.scale == 3) return decode_failure(DecodeError::kOutOfRange, "nexrad: scale factor 3 is reserved");
  b.block_number = (static_cast<std::uint32_t>(d[0] & 0x0F) << 16) | (static_cast<std::uint32_t>(d[1]) << 8) | d[2];
  if (b.block_number >= kBlocksPerRing * 1350u) {  // 90 deg * 15 rings/deg
    return decode_failure(DecodeError::kOutOfRange, "nexrad: block number " + std::to_string(b.block_number));
  }
  locate(b);
  if (b.run_length) {
    std::size_t bin = 0;
    for (std::size_t i = 3; i < d.size(); ++i) {
      const std::uint8_t intensity = d[i] & 0x07;
      const std::size_t run = (d[i] >> 3) + 1u;
      if (bin + run > b.bins.size()) return decode_failure(DecodeError::kTooLong, "nexrad: run-length data exceeds 128 bins");
      for (std::size_t k = 0; k < run; ++k) b.bins[bin++] = intensity;
    }
    if (bin != b.bins.size()) return decode_failure(DecodeError::kTooShort, "nexrad: run-length data covers " + std::to_string(bin) + " of 128 bins");
  } else {
    // Empty-block representation: this block plus a bitmap of following ones.
    const std::size_t bitmap_len = d[3] & 0x0F;
    if (d.size() < 4 + bitmap_len) return decode_failure(DecodeError::kTooShort, "nexrad: empty-block bitmap truncated");
    if (d.size() > 4 + bitmap_len) return decode_failure(DecodeError::kTooLong, "nexrad: bytes after the empty-block bitmap");
    b.empty_blocks.push_back(b.block_number);
    const std::uint32_t row_start = b.block_number - (b.block_number % kBlocksPerRing);
    auto add = [&](std::uint32_t offset) {
      std::uint32_t n = b.block_number + offset;
      if (n - row_start >= kBlocksPerRing) n -= kBlocksPerRing;  // wraps within the ring
      b.empty_blocks.push_back(n);
    };
    if (d[3] & 0x10) add(1);
    if (d[3] & 0x20) add(2);
    if (d[3] & 0x40) add(3);
    if (d[3] & 0x80) add(4);
    for (std::size_t i = 0; i < bitmap_len; ++i) {
      for (std::uint32_t bit = 0; bit < 8; ++bit) {
        if (d[4 + i] & (1u << bit)) add(static_cast<std::uint32_t>(i) * 8 + bit + 5);
      }
    }
  }
  return b;
}

Decoded<UplinkNexrad> uat_uplink_nexrad(std::span<const std::uint8_t> payload) {
  auto up = uat_decode_uplink(payload);
  if (!up) return up.error();
  UplinkNexrad out;
  for (const UatInfoFrame& f : up->frames) {
    if (f.type != 0) continue;
    auto apdu = fisb_decode_apdu(f.data);
    if (!apdu) return apdu.error();
    ++out.fisb_frames;
    if (!fisb_is_nexrad(apdu->product_id)) continue;
    if (apdu->s_flag) {
      ++out.skipped_segmented;
      continue;
    }
    auto block = nexrad_decode_block(*apdu);
    if (!block) return block.error();
    out.blocks.push_back(std::move(block).value());
  }
  return out;
}

Decoded<Dump978Line> dump978_parse_line(std::string_view line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  if (line.empty()) return decode_failure(DecodeError::kTooShort, "dump978: empty line");
  Dump978Line out;
  if (line[0] == '+') out.uplink = true;
  else if (line[0] != '-') return decode_failure(DecodeError::kBadText, "dump978: line starts with neither + nor -");
  const auto semi = line.find(';');
  if (semi == std::string_view::npos) return decode_failure(DecodeError::kBadText, "dump978: no ';' after the hex");
  const std::string_view hex = line.substr(1, semi - 1);
  if (hex.size() % 2 != 0) return decode_failure(DecodeError::kBadText, "dump978: odd number of hex digits");
  if (hex.size() > 2 * kUatUplinkPayloadBytes) return decode_failure(DecodeError::kTooLong, "dump978: more than 432 bytes");
  out.bytes.reserve(hex.size() / 2);
  for (std::size_t i = 0; i < hex.size(); i += 2) {
    const int hi = hex_value(hex[i]), lo = hex_value(hex[i + 1]);
    if (hi < 0 || lo < 0) return decode_failure(DecodeError::kBadText, "dump978: not a hex digit at column " + std::to_string(i + 1));
    out.bytes.push_back(static_cast<std::uint8_t>((hi << 4) | lo));
  }
  return out;
}


std::optional<NexradBlock> nexrad_block_at(double lat_deg, double lon_deg) {
  if (!(lat_deg >= 0.0 && lat_deg < 60.0) || !std::isfinite(lon_deg)) return std::nullopt;
  double east = std::fmod(lon_deg, 360.0);
  if (east < 0.0) east += 360.0;
  const auto row = static_cast<std::uint32_t>(lat_deg / kBlockHeightDeg);
  const auto col = std::min(kBlocksPerRing - 1, static_cast<std::uint32_t>(east / kBlockWidthDeg));
  NexradBlock b;
  b.product_id = 63;
  b.block_number = row * kBlocksPerRing + col;
  b.run_length = true;
  locate(b);
  return b;
}

std::vector<std::uint8_t> nexrad_encode_apdu(const NexradBlock& b) {
  // Header (DO-267A): A, G, P flags 0; product id (11 bits); S 0; t-option 0.
  const std::uint16_t id = b.product_id;
  std::vector<std::uint8_t> out{static_cast<std::uint8_t>((id >> 6) & 0x1F), static_cast<std::uint8_t>((id & 0x3F) << 2),
                                static_cast<std::uint8_t>(((b.hours & 0x1F) << 2) | ((b.minutes >> 4) & 0x03)),
                                static_cast<std::uint8_t>((b.minutes & 0x0F) << 4)};
  out.push_back(static_cast<std::uint8_t>(0x80 | (b.southern ? 0x40 : 0) | ((b.scale & 3) << 4) | ((b.block_number >> 16) & 0x0F)));
  out.push_back(static_cast<std::uint8_t>(b.block_number >> 8));
  out.push_back(static_cast<std::uint8_t>(b.block_number));
  for (std::size_t i = 0; i < b.bins.size();) {
    const std::uint8_t v = b.bins[i] & 0x07;
    std::size_t run = 1;
    while (i + run < b.bins.size() && run < 32 && (b.bins[i + run] & 0x07) == v) ++run;
    out.push_back(static_cast<std::uint8_t>(((run - 1) << 3) | v));
    i += run;
  }
  return out;
}

std::vector<std::vector<std::uint8_t>> uat_encode_uplinks(double lat, double lon, std::span<const std::vector<std::uint8_t>> apdus) {
  const auto header = [&] {
    std::vector<std::uint8_t> p(kUatUplinkPayloadBytes, 0);
    const auto raw_lat = static_cast<std::uint32_t>(std::lround((lat < 0.0 ? lat + 180.0 : lat) * 16777216.0 / 360.0)) & 0x7FFFFFu;
    const auto raw_lon = static_cast<std::uint32_t>(std::lround((lon < 0.0 ? lon + 360.0 : lon) * 16777216.0 / 360.0)) & 0xFFFFFFu;
    p[0] = static_cast<std::uint8_t>(raw_lat >> 15);
    p[1] = static_cast<std::uint8_t>(raw_lat >> 7);
    p[2] = static_cast<std::uint8_t>(((raw_lat & 0x7F) << 1) | (raw_lon >> 23));
    p[3] = static_cast<std::uint8_t>(raw_lon >> 15);
    p[4] = static_cast<std::uint8_t>(raw_lon >> 7);
    p[5] = static_cast<std::uint8_t>(((raw_lon & 0x7F) << 1) | 1);  // position valid
    p[6] = 0x80 | 0x20;                                                // UTC coupled, application data valid
    return p;
  };
  std::vector<std::vector<std::uint8_t>> out;
  std::size_t at = kUatUplinkPayloadBytes;  // no uplink open yet
  for (const auto& a : apdus) {
    if (a.empty() || a.size() > kUatUplinkPayloadBytes - 8 - 2) continue;  // a frame that cannot fit any uplink
    if (at + 2 + a.size() > kUatUplinkPayloadBytes) {
      out.push_back(header());
      at = 8;
    }
    auto& p = out.back();
    p[at] = static_cast<std::uint8_t>(a.size() >> 1);
    p[at + 1] = static_cast<std::uint8_t>((a.size() & 1) << 7);  // type 0: FIS-B APDU
    std::copy(a.begin(), a.end(), p.begin() + static_cast<std::ptrdiff_t>(at + 2));
    at += 2 + a.size();
  }
  return out;
}

std::string dump978_format_line(std::span<const std::uint8_t> payload, std::optional<double> t_s) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string line = "+";
  line.reserve(2 * payload.size() + 24);
  for (std::uint8_t b : payload) {
    line += kHex[b >> 4];
    line += kHex[b & 0x0F];
  }
  line += ';';
  if (t_s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "t=%.3f;", *t_s);
    line += buf;
  }
  return line;
}

}  // namespace svs::datalink
