// svs/core/units.h — the unit conversions, defined once. Values inside the
// program are SI (metres, seconds, radians) except where a field's name says
// otherwise (altitude_ft, ias_kt, heading_deg), as the datalink and the PFD
// speak feet, knots and degrees.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace svs::units {

inline constexpr double kDeg = std::numbers::pi / 180.0;     // one degree in radians
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;
inline constexpr double kFeetToMetres = 0.3048;              // international foot
inline constexpr double kMetresToFeet = 1.0 / kFeetToMetres;
inline constexpr double kMetresPerNm = 1852.0;               // international nautical mile
inline constexpr double kKnotsToMps = kMetresPerNm / 3600.0;
inline constexpr double kFeetPerSecondPerKnot = kKnotsToMps / kFeetToMetres;
inline constexpr double kFpmToMps = kFeetToMetres / 60.0;    // feet per minute to metres per second

// Lengths of a degree on WGS84 at a latitude (series in latitude, good to about
// 1 m per degree): for windows, small offsets and rates, never for a position
// (those go through GeographicLib).
inline double metres_per_deg_lat(double lat_deg) {
  const double r = lat_deg * kDeg;
  return 111132.954 - 559.822 * std::cos(2.0 * r) + 1.175 * std::cos(4.0 * r);
}
inline double metres_per_deg_lon(double lat_deg) {  // at least 1 m: finite at the poles
  const double r = lat_deg * kDeg;
  return std::max(1.0, 111412.84 * std::cos(r) - 93.5 * std::cos(3.0 * r));
}

}  // namespace svs::units
