// svs/datalink/magnetic_model.h — the World Magnetic Model (NOAA NCEI / BGS),
// evaluated in code: a degree-12 spherical-harmonic expansion of the main
// field with linear secular variation, as the WMM technical report gives it
// (geodetic -> geocentric spherical coordinates, Schmidt semi-normalised
// associated Legendre functions, the field rotated back to the geodetic
// frame). WMM2025's coefficient file (datalink/data/wmm/WMM2025.COF, public
// domain) is embedded at build time. Used to turn a magnetic heading into a
// true one where a source says its heading is magnetic (GDL 90 / ForeFlight).
// GeographicLib's MagneticModel reads only its own .wmm/.wmm.cof pair, not
// NOAA's COF text, so the model is evaluated here instead.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "svs/core/result.h"

namespace svs::datalink {

struct MagneticField {
  double north_nt = 0, east_nt = 0, down_nt = 0;  // X, Y, Z in the geodetic (local) frame
  double horizontal_nt = 0, total_nt = 0;         // H, F
  double declination_deg = 0;  // D: magnetic north east of true north; true = magnetic + D
  double inclination_deg = 0;  // I: down from the horizontal
};

class MagneticModel {
 public:
  static constexpr int kDegree = 12;

  // A coefficient file in NOAA's WMM.COF format: a header line "EPOCH NAME
  // DATE", then "n m g h g_dot h_dot" for n = 1..12, m = 0..n (nT, nT/year),
  // ending with a line of 9s. Errors name the line.
  static Result<MagneticModel> parse(std::string_view cof_text, const std::string& name);
  // WMM2025, embedded at build time (valid 2025.0 to 2030.0).
  static const MagneticModel& wmm2025();

  // The field at a geodetic position (WGS84 latitude/longitude in degrees,
  // height above the ellipsoid in km) on a decimal year. An error for a
  // non-finite input, a pole (no declination), a height outside
  // [-1, 850] km or a date outside the model's five years of validity.
  Result<MagneticField> field(double lat_deg, double lon_deg, double height_km, double decimal_year) const;

  double epoch() const { return epoch_; }
  const std::string& name() const { return name_; }

 private:
  static constexpr std::size_t kTerms = (kDegree + 1) * (kDegree + 2) / 2;  // n = 0..12, m = 0..n
  static constexpr std::size_t index(int n, int m) { return static_cast<std::size_t>(n * (n + 1) / 2 + m); }
  double epoch_ = 0;
  std::string name_;
  std::array<double, kTerms> g_{}, h_{}, g_dot_{}, h_dot_{};
};

// A decimal year (2025.5 = mid 2025) from a UNIX time in seconds, counting the
// days into that UTC year.
double decimal_year_from_unix(double unix_seconds);

}  // namespace svs::datalink
