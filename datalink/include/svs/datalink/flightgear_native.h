// svs/datalink/flightgear_native.h — FlightGear's native FDM format, struct
// FGNetFDM version 24 (FlightGear src/Network/net_fdm.hxx), as sent by
//   fgfs --native-fdm=socket,out,30,HOST,PORT,udp
// and by JSBSim's <output type="FLIGHTGEAR" ...>: one 408-byte datagram, every
// field in network (big-endian) byte order, angles in radians, position in
// radians and metres, velocities in ft/s. Needs no file installed in
// FlightGear. Layout and units: docs/protocols/flightgear-native.md.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "svs/datalink/decode.h"

namespace svs::datalink {

inline constexpr std::uint16_t kFlightGearNativeDefaultPort = 5501;
inline constexpr std::uint32_t kFgNetFdmVersion = 24;
inline constexpr std::size_t kFgNetFdmSize = 408;  // sizeof(FGNetFDM) v24, 8-byte aligned
inline constexpr std::uint32_t kFgNetFdmMaxEngines = 4, kFgNetFdmMaxTanks = 4, kFgNetFdmMaxWheels = 3;
// FlightGear's reader treats agl <= this (metres) as "not known".
inline constexpr float kFgNetFdmAglUnknownM = -9000.0f;

// The FGNetFDM fields the display can use, in the wire's units. Engine, fuel,
// gear and control-surface arrays are checked for their counts and otherwise
// skipped (sent as zero by the encoder).
struct FlightGearNativeData {
  double longitude_rad = 0, latitude_rad = 0, altitude_m = 0;  // geodetic, MSL
  float agl_m = 0;
  float phi_rad = 0, theta_rad = 0, psi_rad = 0;  // roll, pitch, true heading
  float alpha_rad = 0, beta_rad = 0;              // angle of attack, sideslip
  float phidot_rad_s = 0, thetadot_rad_s = 0, psidot_rad_s = 0;
  float vcas_kt = 0;         // calibrated airspeed
  float climb_rate_fps = 0;  // ft/s
  float v_north_fps = 0, v_east_fps = 0, v_down_fps = 0;  // local frame, over ground
  float u_body_fps = 0, v_body_fps = 0, w_body_fps = 0;   // body frame, relative to the air mass
  float a_x_pilot = 0, a_y_pilot = 0, a_z_pilot = 0;      // ft/s^2
  float stall_warning = 0, slip_deg = 0;
  std::uint32_t num_engines = kFgNetFdmMaxEngines, num_tanks = kFgNetFdmMaxTanks, num_wheels = kFgNetFdmMaxWheels;
  std::uint32_t cur_time = 0;  // unix seconds
  std::int32_t warp = 0;
  float visibility_m = 0;
  // NaN/Inf in the fields the display reads (position, agl, attitude, alpha,
  // vcas, climb rate, v_north/v_east): returned as they are, so Ingest
  // publishes only those values invalid (per-field validity).
  std::uint32_t non_finite_fields = 0;
};

// The same, in the display's units (degrees, feet, knots, ft/min).
struct FlightGearNativeState {
  double lat_deg = 0, lon_deg = 0, alt_ft_msl = 0;
  std::optional<double> agl_ft;  // none when the sender marks it unknown; NaN stays NaN (an error)
  double roll_deg = 0, pitch_deg = 0, heading_true_deg = 0, aoa_deg = 0, sideslip_deg = 0;
  // tas_kt: |v_wind_body_*|. JSBSim fills those with air-mass-relative
  // velocities; FlightGear 2020.3 with ground-relative ones (measured), so
  // Ingest does not publish it, nor sideslip (FlightGear sends beta = 0).
  double cas_kt = 0, tas_kt = 0, ground_speed_kt = 0, vertical_speed_fpm = 0;
  // none below 1 kt ground speed (no direction of travel); NaN when the
  // velocity is (so the track is published invalid, not silently left out)
  std::optional<double> track_deg;
};

Decoded<FlightGearNativeData> flightgear_native_decode(std::span<const std::uint8_t> datagram);
std::vector<std::uint8_t> flightgear_native_encode(const FlightGearNativeData& d);  // kFgNetFdmSize bytes

FlightGearNativeState flightgear_native_state(const FlightGearNativeData& d);
// The inverse of flightgear_native_state for what it carries (the simulator's
// encoder): TAS is put along the body x axis with the given angles of attack
// and sideslip, ground velocity along the track.
FlightGearNativeData flightgear_native_from_state(const FlightGearNativeState& s);

}  // namespace svs::datalink
