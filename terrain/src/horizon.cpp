#include "svs/terrain/horizon.h"
#include "svs/core/units.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace svs::terrain {
namespace {
constexpr double kMetresPerDegLat = 111320.0;

// Bilinear height without range checks beyond clamping (callers stay inside).
double height_at(const DemGrid& dem, double lat_deg, double lon_deg) {
  const double fc = (lon_deg - dem.lon_west_deg) / dem.lon_step_deg();
  const double fr = (dem.lat_north_deg - lat_deg) / dem.lat_step_deg();
  const double c = std::clamp(fc, 0.0, static_cast<double>(dem.width - 1));
  const double r = std::clamp(fr, 0.0, static_cast<double>(dem.height - 1));
  const int c0 = std::min(static_cast<int>(c), dem.width - 2);
  const int r0 = std::min(static_cast<int>(r), dem.height - 2);
  const double tc = c - c0, tr = r - r0;
  const double h00 = dem.at(c0, r0), h10 = dem.at(c0 + 1, r0);
  const double h01 = dem.at(c0, r0 + 1), h11 = dem.at(c0 + 1, r0 + 1);
  return (h00 * (1 - tc) + h10 * tc) * (1 - tr) + (h01 * (1 - tc) + h11 * tc) * tr;
}
}  // namespace

HorizonSines horizon_at(const DemGrid& dem, double lat_deg, double lon_deg, double height_m,
                        const HorizonOptions& options) {
  HorizonSines sines{};
  if (dem.width < 2 || dem.height < 2) return sines;
  const double m_per_deg_lon = kMetresPerDegLat * std::cos(lat_deg * units::kDeg);
  const double spacing_m = dem.lat_step_deg() * kMetresPerDegLat;
  const double first = options.first_step_m > 0.0 ? options.first_step_m : spacing_m;
  for (int a = 0; a < kHorizonAzimuths; ++a) {
    const double az = a * (360.0 / kHorizonAzimuths) * units::kDeg;
    const double de = std::sin(az), dn = std::cos(az);
    double best_tan = 0.0;
    // Steps never shorter than one DEM spacing, growing geometrically farther out.
    for (double d = first; d <= options.max_distance_m; d = std::max(d * options.step_growth, d + first)) {
      const double lat = lat_deg + dn * d / kMetresPerDegLat;
      const double lon = lon_deg + de * d / m_per_deg_lon;
      if (!dem.contains(lat, lon)) break;  // beyond the DEM: nothing known, nothing occludes
      // Earth curvature drops distant terrain by d²/2R.
      const double rise = height_at(dem, lat, lon) - height_m - d * d / (2.0 * 6371000.0);
      best_tan = std::max(best_tan, rise / d);
    }
    sines[a] = static_cast<float>(best_tan / std::sqrt(1.0 + best_tan * best_tan));
  }
  return sines;
}

float ambient_occlusion(const HorizonSines& h) {
  float sum = 0.0f;
  for (float s : h) sum += s;
  return std::clamp(1.0f - sum / static_cast<float>(h.size()), 0.0f, 1.0f);
}

}  // namespace svs::terrain
