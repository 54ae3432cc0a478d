// svs/datalink/flightgear.h — FlightGear's generic protocol as defined by
// sim/flightgear/svs.xml: one ASCII line per datagram, 15 comma-separated
// numbers, newline-terminated:
//   fgfs --generic=socket,out,30,127.0.0.1,PORT,udp,svs
// (FlightGear's native FDM format, which needs no protocol file, is
// svs/datalink/flightgear_native.h.)
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>

#include "svs/datalink/decode.h"

namespace svs::datalink {

inline constexpr std::size_t kFlightGearFieldCount = 15;

// The chunk names of sim/flightgear/svs.xml in the order they are decoded
// (a test compares this with the file).
extern const std::array<std::string_view, kFlightGearFieldCount> kFlightGearFieldNames;

// An AGL at or below this (feet) is "not known": FlightGear itself always knows
// its height above the ground; the simulator without terrain under the aircraft
// sends kFlightGearAglUnknownFt (as FGNetFDM marks its agl, flightgear_native.h).
inline constexpr double kFlightGearAglUnknownBelowFt = -9000.0;
inline constexpr double kFlightGearAglUnknownFt = -9999.0;

struct FlightGearData {
  double lat_deg = 0, lon_deg = 0, alt_ft_msl = 0, agl_ft = 0;
  double pitch_deg = 0, roll_deg = 0, heading_true_deg = 0;
  double ias_kt = 0, vertical_speed_fpm = 0, ground_speed_kt = 0, track_deg = 0;
  double aoa_deg = 0, sideslip_deg = 0;
  double tas_kt = 0, baro_hpa = 0;
  // Fields that read "nan" / "inf": returned as they are (per-field validity:
  // Ingest publishes those values invalid, the rest of the line valid).
  std::uint32_t non_finite_fields = 0;
};

Decoded<FlightGearData> flightgear_decode(std::span<const std::uint8_t> datagram);
// The line FlightGear sends for d, with svs.xml's formats.
std::string flightgear_encode(const FlightGearData& d);

}  // namespace svs::datalink
