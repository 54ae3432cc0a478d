#include "svs/datalink/flightgear_native.h"

#include <cmath>
#include <string>

#include "bytes.h"
#include "svs/core/units.h"

namespace svs::datalink {

namespace {

using detail::BeReader;

// Byte offsets in FGNetFDM v24 (net_fdm.hxx; every member 4 or 8 bytes, the
// doubles 8-aligned after version + padding).
constexpr std::size_t kOffEngines = 120;  // num_engines, then eng_state[4] and 9 float[4] arrays
constexpr std::size_t kOffTanks = 284;    // num_tanks, fuel_quantity[4]
constexpr std::size_t kOffWheels = 304;   // num_wheels, wow[3], 3 float[3] arrays
constexpr std::size_t kOffTime = 356;     // cur_time, warp, visibility, then 10 control-surface floats

}  // namespace

Decoded<FlightGearNativeData> flightgear_native_decode(std::span<const std::uint8_t> b) {
  if (b.size() < kFgNetFdmSize) {
    return decode_failure(DecodeError::kTooShort, "fgfs-native: " + std::to_string(b.size()) + " bytes, FGNetFDM v24 is " +
                                                      std::to_string(kFgNetFdmSize));
  }
  if (b.size() > kFgNetFdmSize) {
    return decode_failure(DecodeError::kTooLong, "fgfs-native: " + std::to_string(b.size()) + " bytes, FGNetFDM v24 is " +
                                                     std::to_string(kFgNetFdmSize));
  }
  BeReader r(b);
  const std::uint32_t version = r.u32();
  if (version != kFgNetFdmVersion) {
    std::string detail = "fgfs-native: version " + std::to_string(version) + ", need " + std::to_string(kFgNetFdmVersion);
    if (detail::le32(b.data()) == kFgNetFdmVersion) detail += " (sent in host byte order, not network order)";
    return decode_failure(DecodeError::kBadVersion, std::move(detail));
  }
  (void)r.u32();  // padding
  FlightGearNativeData d;
  d.longitude_rad = r.f64v();
  d.latitude_rad = r.f64v();
  d.altitude_m = r.f64v();
  // In wire order; `read`: flightgear_native_state turns it into a published value.
  const struct {
    float* field;
    bool read;
  } floats[] = {{&d.agl_m, true},           {&d.phi_rad, true},       {&d.theta_rad, true},
                {&d.psi_rad, true},         {&d.alpha_rad, true},     {&d.beta_rad, false},
                {&d.phidot_rad_s, false},   {&d.thetadot_rad_s, false}, {&d.psidot_rad_s, false},
                {&d.vcas_kt, true},         {&d.climb_rate_fps, true}, {&d.v_north_fps, true},
                {&d.v_east_fps, true},      {&d.v_down_fps, false},   {&d.u_body_fps, false},
                {&d.v_body_fps, false},     {&d.w_body_fps, false},   {&d.a_x_pilot, false},
                {&d.a_y_pilot, false},      {&d.a_z_pilot, false},    {&d.stall_warning, false},
                {&d.slip_deg, false}};
  // Per-field validity: a NaN/Inf where the display reads a value is returned
  // as it is (Ingest publishes that value invalid and counts it), as is a
  // latitude beyond the pole (the range check invalidates it); one in a field
  // the display does not read is ignored. Only the structure (length,
  // version, array counts) rejects the datagram.
  for (double v : {d.longitude_rad, d.latitude_rad, d.altitude_m}) d.non_finite_fields += std::isfinite(v) ? 0u : 1u;
  for (const auto& f : floats) {
    *f.field = r.f32v();
    if (f.read && !std::isfinite(*f.field)) ++d.non_finite_fields;
  }
  d.num_engines = detail::be32(&b[kOffEngines]);
  d.num_tanks = detail::be32(&b[kOffTanks]);
  d.num_wheels = detail::be32(&b[kOffWheels]);
  if (d.num_engines > kFgNetFdmMaxEngines || d.num_tanks > kFgNetFdmMaxTanks || d.num_wheels > kFgNetFdmMaxWheels) {
    return decode_failure(DecodeError::kOutOfRange, "fgfs-native: " + std::to_string(d.num_engines) + " engines, " +
                                                        std::to_string(d.num_tanks) + " tanks, " +
                                                        std::to_string(d.num_wheels) + " wheels (at most 4, 4, 3)");
  }
  d.cur_time = detail::be32(&b[kOffTime]);
  d.warp = static_cast<std::int32_t>(detail::be32(&b[kOffTime + 4]));
  d.visibility_m = detail::f32(detail::be32(&b[kOffTime + 8]));  // not read by the display
  return d;
}

std::vector<std::uint8_t> flightgear_native_encode(const FlightGearNativeData& d) {
  std::vector<std::uint8_t> o;
  o.reserve(kFgNetFdmSize);
  detail::put_be32(o, kFgNetFdmVersion);
  detail::put_be32(o, 0);  // padding
  detail::put_f64_be(o, d.longitude_rad);
  detail::put_f64_be(o, d.latitude_rad);
  detail::put_f64_be(o, d.altitude_m);
  for (float f : {d.agl_m, d.phi_rad, d.theta_rad, d.psi_rad, d.alpha_rad, d.beta_rad, d.phidot_rad_s, d.thetadot_rad_s,
                  d.psidot_rad_s, d.vcas_kt, d.climb_rate_fps, d.v_north_fps, d.v_east_fps, d.v_down_fps, d.u_body_fps,
                  d.v_body_fps, d.w_body_fps, d.a_x_pilot, d.a_y_pilot, d.a_z_pilot, d.stall_warning, d.slip_deg}) {
    detail::put_f32_be(o, f);
  }
  o.resize(kFgNetFdmSize, 0);  // engines, tanks, gear, environment, surfaces: zero unless set below
  const auto put_at = [&](std::size_t off, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) o[off + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
  };
  put_at(kOffEngines, d.num_engines);
  put_at(kOffTanks, d.num_tanks);
  put_at(kOffWheels, d.num_wheels);
  put_at(kOffTime, d.cur_time);
  put_at(kOffTime + 4, static_cast<std::uint32_t>(d.warp));
  put_at(kOffTime + 8, std::bit_cast<std::uint32_t>(d.visibility_m));
  return o;
}

FlightGearNativeState flightgear_native_state(const FlightGearNativeData& d) {
  FlightGearNativeState s;
  s.lat_deg = d.latitude_rad * units::kRadToDeg;
  s.lon_deg = d.longitude_rad * units::kRadToDeg;
  s.alt_ft_msl = d.altitude_m * units::kMetresToFeet;
  if (!(d.agl_m <= kFgNetFdmAglUnknownM)) s.agl_ft = static_cast<double>(d.agl_m) * units::kMetresToFeet;
  s.roll_deg = d.phi_rad * units::kRadToDeg;
  s.pitch_deg = d.theta_rad * units::kRadToDeg;
  s.heading_true_deg = d.psi_rad * units::kRadToDeg;
  s.aoa_deg = d.alpha_rad * units::kRadToDeg;
  s.sideslip_deg = d.beta_rad * units::kRadToDeg;
  s.cas_kt = d.vcas_kt;
  const double u = d.u_body_fps, v = d.v_body_fps, w = d.w_body_fps;
  s.tas_kt = std::sqrt(u * u + v * v + w * w) / units::kFeetPerSecondPerKnot;
  s.ground_speed_kt = std::hypot(static_cast<double>(d.v_north_fps), static_cast<double>(d.v_east_fps)) / units::kFeetPerSecondPerKnot;
  if (!std::isfinite(s.ground_speed_kt)) {
    s.track_deg = s.ground_speed_kt;  // no direction from a bad velocity: published invalid, not left out
  } else if (s.ground_speed_kt >= 1.0) {
    double t = std::atan2(static_cast<double>(d.v_east_fps), static_cast<double>(d.v_north_fps)) * units::kRadToDeg;
    s.track_deg = t < 0 ? t + 360.0 : t;
  }
  s.vertical_speed_fpm = d.climb_rate_fps * 60.0;
  return s;
}

FlightGearNativeData flightgear_native_from_state(const FlightGearNativeState& s) {
  FlightGearNativeData d;
  d.latitude_rad = s.lat_deg * units::kDeg;
  d.longitude_rad = s.lon_deg * units::kDeg;
  d.altitude_m = s.alt_ft_msl / units::kMetresToFeet;
  d.agl_m = s.agl_ft ? static_cast<float>(*s.agl_ft / units::kMetresToFeet) : -9999.0f;
  d.phi_rad = static_cast<float>(s.roll_deg * units::kDeg);
  d.theta_rad = static_cast<float>(s.pitch_deg * units::kDeg);
  d.psi_rad = static_cast<float>(s.heading_true_deg * units::kDeg);
  d.alpha_rad = static_cast<float>(s.aoa_deg * units::kDeg);
  d.beta_rad = static_cast<float>(s.sideslip_deg * units::kDeg);
  d.vcas_kt = static_cast<float>(s.cas_kt);
  d.climb_rate_fps = static_cast<float>(s.vertical_speed_fpm / 60.0);
  const double tas = s.tas_kt * units::kFeetPerSecondPerKnot;
  d.u_body_fps = static_cast<float>(tas * std::cos(s.aoa_deg * units::kDeg) * std::cos(s.sideslip_deg * units::kDeg));
  d.v_body_fps = static_cast<float>(tas * std::sin(s.sideslip_deg * units::kDeg));
  d.w_body_fps = static_cast<float>(tas * std::sin(s.aoa_deg * units::kDeg) * std::cos(s.sideslip_deg * units::kDeg));
  const double gs = s.ground_speed_kt * units::kFeetPerSecondPerKnot;
  const double trk = s.track_deg.value_or(s.heading_true_deg) * units::kDeg;
  d.v_north_fps = static_cast<float>(gs * std::cos(trk));
  d.v_east_fps = static_cast<float>(gs * std::sin(trk));
  d.v_down_fps = static_cast<float>(-s.vertical_speed_fpm / 60.0);
  return d;
}

}  // namespace svs::datalink
