// svs/core/units.h — the unit conversions, defined once. Values inside the
// program are SI (metres, seconds, radians) except where a field's name says
// otherwise (altitude_ft, ias_kt, heading_deg), as the datalink and the PFD
// speak feet, knots and degrees.
#pragma once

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

}  // namespace svs::units
