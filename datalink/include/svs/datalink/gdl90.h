// svs/datalink/gdl90.h — GDL 90 (Garmin ICD 560-1058-00 Rev A) over UDP, plus
// the ForeFlight extension (message 0x65: device ID and AHRS). Framing:
// 0x7E flag, 0x7D escape (next byte XOR 0x20), CRC-CCITT (poly 0x1021, init 0)
// over the message id and data, sent least significant byte first.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "svs/datalink/decode.h"

namespace svs::datalink {

inline constexpr std::uint16_t kGdl90DefaultPort = 4000;
inline constexpr std::size_t kUatUplinkPayloadBytes = 432;

std::uint16_t gdl90_crc(std::span<const std::uint8_t> bytes) noexcept;

// Adds CRC, byte stuffing and flags around `message` (id + data).
std::vector<std::uint8_t> gdl90_frame(std::span<const std::uint8_t> message);

// The frames of a datagram: the byte ranges between 0x7E flags (flags not
// included); `delimited` is false for bytes not enclosed by flags (a framing error).
struct Gdl90Slice {
  std::span<const std::uint8_t> bytes;
  bool delimited = false;
};
std::vector<Gdl90Slice> gdl90_split(std::span<const std::uint8_t> datagram);

// One frame's content (between the flags) -> message (id + data), CRC checked.
Decoded<std::vector<std::uint8_t>> gdl90_unframe(std::span<const std::uint8_t> stuffed);

struct Gdl90Heartbeat {
  bool gps_position_valid = false;
  bool maintenance_required = false;
  bool uat_initialized = false;
  bool utc_ok = false;
  std::uint32_t seconds_since_midnight = 0;  // 17 bits
  std::uint16_t uplinks_received = 0;        // 5 bits
  std::uint16_t basic_long_received = 0;     // 10 bits
};

// Ownship (0x0A) and traffic (0x14) reports share one layout. Per-field
// validity: a latitude beyond +-90 is returned as decoded and a reserved
// vertical-velocity code as vertical_speed_reserved; the report is not
// rejected for either (Ingest invalidates those fields and counts them).
struct Gdl90Traffic {
  bool ownship = false;
  std::uint8_t alert_status = 0;
  std::uint8_t address_type = 0;
  std::uint32_t address = 0;  // 24 bits
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  std::optional<double> pressure_altitude_ft;  // 25 ft resolution; absent if 0xFFF
  bool airborne = false;
  bool extrapolated = false;
  std::uint8_t track_type = 0;  // 0 invalid, 1 true track, 2 magnetic heading, 3 true heading
  std::uint8_t nic = 0;
  std::uint8_t nacp = 0;
  std::optional<double> ground_speed_kt;
  std::optional<double> vertical_speed_fpm;
  bool vertical_speed_reserved = false;  // a code beyond +-510 (reserved): no vertical speed, counted by Ingest
  double track_deg = 0.0;
  std::uint8_t emitter_category = 0;
  std::string callsign;  // trailing spaces trimmed
  std::uint8_t emergency = 0;
  bool position_valid() const { return nic != 0 || lat_deg != 0.0 || lon_deg != 0.0; }
};

struct Gdl90GeoAltitude {
  double height_ellipsoid_ft = 0.0;  // 5 ft resolution
  bool vertical_warning = false;
  std::optional<double> vfom_m;       // absent if 0x7FFF (not available)
};

struct Gdl90Uplink {
  std::optional<std::uint32_t> time_of_reception_80ns;  // absent if 0xFFFFFF
  std::array<std::uint8_t, kUatUplinkPayloadBytes> payload{};
};

struct ForeFlightId {
  std::uint8_t version = 0;
  std::uint64_t serial = 0;
  std::string name;        // 8 chars
  std::string long_name;   // 16 chars
  std::uint32_t capabilities = 0;
};

// Roll, pitch and heading are returned as decoded even beyond +-180 / +-90 /
// +-360 (per-field validity: Ingest's range check invalidates that value alone).
struct ForeFlightAhrs {
  std::optional<double> roll_deg;
  std::optional<double> pitch_deg;
  std::optional<double> heading_deg;
  bool heading_magnetic = false;
  std::optional<double> ias_kt;
  std::optional<double> tas_kt;
};

using Gdl90Message = std::variant<Gdl90Heartbeat, Gdl90Traffic, Gdl90GeoAltitude, Gdl90Uplink,
                                  ForeFlightId, ForeFlightAhrs>;

// Message (id + data, unstuffed, CRC removed) -> typed message.
Decoded<Gdl90Message> gdl90_decode_message(std::span<const std::uint8_t> message);

// Encoders (message id + data, unframed) for tests, the simulator and fuzz seeds.
std::vector<std::uint8_t> gdl90_encode_heartbeat(const Gdl90Heartbeat& h);
std::vector<std::uint8_t> gdl90_encode_traffic(const Gdl90Traffic& t);
std::vector<std::uint8_t> gdl90_encode_geo_altitude(const Gdl90GeoAltitude& g);
std::vector<std::uint8_t> gdl90_encode_uplink(const Gdl90Uplink& u);
std::vector<std::uint8_t> gdl90_encode_foreflight_ahrs(const ForeFlightAhrs& a);
std::vector<std::uint8_t> gdl90_encode_foreflight_id(const ForeFlightId& id);

}  // namespace svs::datalink
