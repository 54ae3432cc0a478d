#include "svs/datalink/flightgear.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace svs::datalink {

// Field order = chunk order in sim/flightgear/svs.xml.
const std::array<std::string_view, kFlightGearFieldCount> kFlightGearFieldNames{
    "latitude", "longitude", "altitude_ft", "agl_ft", "pitch", "roll", "heading_true",
    "ias_kt", "vertical_speed_fpm", "ground_speed_kt", "track", "alpha", "sideslip",
    "tas_kt", "baro_hpa"};

namespace {
std::string field(std::size_t n) { return std::string(kFlightGearFieldNames[n]); }
}  // namespace

Decoded<FlightGearData> flightgear_decode(std::span<const std::uint8_t> d) {
  if (d.empty()) return decode_failure(DecodeError::kTooShort, "flightgear: empty datagram");
  if (d.size() > 1024) return decode_failure(DecodeError::kTooLong, "flightgear: " + std::to_string(d.size()) + " bytes");
  std::size_t end = d.size();
  if (d[end - 1] == '\n') --end;
  if (end > 0 && d[end - 1] == '\r') --end;
  const char* p = reinterpret_cast<const char*>(d.data());
  const char* const last = p + end;
  std::array<double, kFlightGearFieldCount> v{};
  std::size_t n = 0;
  std::uint32_t non_finite = 0;
  while (true) {
    const char* comma = p;
    while (comma < last && *comma != ',') ++comma;
    if (n == kFlightGearFieldCount) {
      return decode_failure(DecodeError::kBadText, "flightgear: more than " + std::to_string(kFlightGearFieldCount) + " fields");
    }
    const char* b = p;
    while (b < comma && *b == ' ') ++b;
    double x = 0.0;
    const auto r = std::from_chars(b, comma, x);
    if (r.ec != std::errc() || r.ptr != comma || b == comma) {
      return decode_failure(DecodeError::kBadText, "flightgear: field " + field(n) + " is not a number");
    }
    if (!std::isfinite(x)) ++non_finite;  // returned as it is: Ingest publishes that value invalid
    v[n++] = x;
    if (comma == last) break;
    p = comma + 1;
  }
  if (n != kFlightGearFieldCount) {
    return decode_failure(DecodeError::kBadText, "flightgear: " + std::to_string(n) + " fields, need " + std::to_string(kFlightGearFieldCount));
  }
  FlightGearData f{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11], v[12], v[13], v[14], non_finite};
  return f;
}

std::string flightgear_encode(const FlightGearData& f) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.8f,%.8f,%.2f,%.1f,%.3f,%.3f,%.3f,%.1f,%.1f,%.1f,%.3f,%.3f,%.3f,%.1f,%.2f\n",
                f.lat_deg, f.lon_deg, f.alt_ft_msl, f.agl_ft, f.pitch_deg, f.roll_deg, f.heading_true_deg, f.ias_kt,
                f.vertical_speed_fpm, f.ground_speed_kt, f.track_deg, f.aoa_deg, f.sideslip_deg, f.tas_kt, f.baro_hpa);
  return buf;
}

}  // namespace svs::datalink
