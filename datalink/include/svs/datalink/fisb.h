// svs/datalink/fisb.h — FIS-B over UAT (RTCA DO-267A / DO-358 as implemented
// by dump978): the 432-byte uplink payload (8-byte header + information
// frames), FIS-B APDUs, and NEXRAD image blocks (products 63 regional, 64 CONUS).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "svs/datalink/decode.h"

namespace svs::datalink {

struct UatInfoFrame {
  std::uint8_t type = 0;  // 0 = FIS-B APDU
  std::span<const std::uint8_t> data;
};

struct UatUplink {
  double station_lat_deg = 0, station_lon_deg = 0;
  bool position_valid = false;
  bool utc_coupled = false;
  bool app_data_valid = false;
  std::uint8_t slot_id = 0;
  std::uint8_t tisb_site_id = 0;
  std::vector<UatInfoFrame> frames;  // refer into the payload
};

struct FisbApdu {
  bool a_flag = false, g_flag = false, p_flag = false, s_flag = false;
  std::uint16_t product_id = 0;
  std::optional<std::uint8_t> month, day, seconds;
  std::uint8_t hours = 0, minutes = 0;
  std::span<const std::uint8_t> payload;
};

struct NexradBlock {
  std::uint16_t product_id = 63;   // 63 regional, 64 CONUS
  std::uint32_t block_number = 0;  // 20 bits
  bool southern = false;
  std::uint8_t scale = 0;          // 0: 1x, 1: 5x, 2: 9x block size
  bool run_length = false;         // true: bins hold intensities; false: empty-block list
  std::array<std::uint8_t, 128> bins{};        // 32 x 4, intensity 0..7, row-major from NW
  std::vector<std::uint32_t> empty_blocks;     // for the empty-block representation
  std::uint8_t hours = 0, minutes = 0;
  double north_lat_deg = 0, west_lon_deg = 0, lat_size_deg = 0, lon_size_deg = 0;
  // Key unique per product, scale and block, for the store's mosaic.
  std::uint32_t key() const {
    return (static_cast<std::uint32_t>(product_id == 64) << 31) | (static_cast<std::uint32_t>(southern) << 30) |
           (static_cast<std::uint32_t>(scale & 3u) << 28) | (block_number & 0xFFFFFu);
  }
};

Decoded<UatUplink> uat_decode_uplink(std::span<const std::uint8_t> payload);
Decoded<FisbApdu> fisb_decode_apdu(std::span<const std::uint8_t> frame_data);
bool fisb_is_nexrad(std::uint16_t product_id);
Decoded<NexradBlock> nexrad_decode_block(const FisbApdu& apdu);

// All NEXRAD blocks of one uplink (non-NEXRAD frames skipped).
struct UplinkNexrad {
  std::vector<NexradBlock> blocks;
  std::uint32_t fisb_frames = 0;
  std::uint32_t skipped_segmented = 0;
};
Decoded<UplinkNexrad> uat_uplink_nexrad(std::span<const std::uint8_t> payload);

// One line of dump978's text output: '+' uplink (432 bytes) or '-' downlink,
// hex, ';' and optional "key=value;" trailers.
struct Dump978Line {
  bool uplink = false;
  std::vector<std::uint8_t> bytes;
};
Decoded<Dump978Line> dump978_parse_line(std::string_view line);

// --- The ground station's side: test feeds and `svs weather --fisb` ---------

// The regional (scale 1x, product 63) block that holds a point of the
// northern hemisphere below 60 deg, with its geometry filled in; nullopt elsewhere.
std::optional<NexradBlock> nexrad_block_at(double lat_deg, double lon_deg);
// A block's FIS-B APDU (t-option 0: hours and minutes), its bins run-length
// encoded (runs of up to 32 bins of one intensity).
std::vector<std::uint8_t> nexrad_encode_apdu(const NexradBlock& block);
// 432-byte uplink payloads from a ground station at (lat, lon): the APDUs
// packed as information frames in order, as many uplinks as they need.
std::vector<std::vector<std::uint8_t>> uat_encode_uplinks(double station_lat_deg, double station_lon_deg,
                                                          std::span<const std::vector<std::uint8_t>> apdus);
// dump978's text line for an uplink payload ("+hex;" and, when given, "t=SECONDS;").
std::string dump978_format_line(std::span<const std::uint8_t> payload, std::optional<double> t_s = std::nullopt);

}  // namespace svs::datalink
