// svs/datalink/flightgear.h — FlightGear's generic protocol as defined by
// sim/flightgear/svs.xml: one ASCII line per datagram, 13 comma-separated
// numbers, newline-terminated:
//   fgfs --generic=socket,out,30,127.0.0.1,PORT,udp,svs
#pragma once

#include <span>
#include <string>

#include "svs/datalink/decode.h"

namespace svs::datalink {

inline constexpr std::size_t kFlightGearFieldCount = 13;

struct FlightGearData {
  double lat_deg = 0, lon_deg = 0, alt_ft_msl = 0, agl_ft = 0;
  double pitch_deg = 0, roll_deg = 0, heading_true_deg = 0;
  double ias_kt = 0, vertical_speed_fpm = 0, ground_speed_kt = 0, track_deg = 0;
  double aoa_deg = 0, sideslip_deg = 0;
};

Decoded<FlightGearData> flightgear_decode(std::span<const std::uint8_t> datagram);
std::string flightgear_encode(const FlightGearData& d);

}  // namespace svs::datalink
