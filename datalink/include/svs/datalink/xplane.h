// svs/datalink/xplane.h — X-Plane UDP "DATA" output: "DATA" + one byte, then
// records of int32 index + 8 float32, little-endian. Indices we use: 3 speeds,
// 4 Mach/VVI/g, 17 pitch/roll/headings, 18 AoA/sideslip/paths, 20 lat/lon/alt.
// Per-field validity: a NaN/Inf in a slot we read is returned as it is (the
// optional holds it; Ingest publishes that value invalid and counts it), one
// in a slot we do not read is ignored; only the datagram's structure (magic,
// length, record index) rejects it as a whole.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "svs/datalink/decode.h"

namespace svs::datalink {

inline constexpr std::uint16_t kXPlaneDefaultPort = 49003;

struct XPlaneData {
  std::optional<double> ias_kt, tas_kt, ground_speed_kt;   // index 3
  std::optional<double> vertical_speed_fpm;                // index 4
  std::optional<double> pitch_deg, roll_deg, heading_true_deg;  // index 17
  std::optional<double> aoa_deg, sideslip_deg, track_deg;       // index 18 (hpath = track)
  std::optional<double> lat_deg, lon_deg, alt_ft_msl, alt_ft_agl;  // index 20
  std::uint32_t records = 0;
  std::uint32_t ignored_records = 0;  // indices we do not use
  std::uint32_t non_finite_fields = 0;  // NaN/Inf in slots we read (returned as they are)
};

Decoded<XPlaneData> xplane_decode(std::span<const std::uint8_t> datagram);

struct XPlaneRecord {
  std::int32_t index = 0;
  std::array<float, 8> values{};
};
std::vector<std::uint8_t> xplane_encode(std::span<const XPlaneRecord> records);

}  // namespace svs::datalink
