// weather_cells.cpp — moving, growing cells -> weather products (svs/sim/weather_cells.h).
#include "svs/sim/weather_cells.h"
#include "svs/core/units.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace svs::sim {
namespace {
constexpr double kKtToMps = 0.514444;
constexpr double kMPerDegLat = 111132.954;
constexpr double kMinDbz = 5.0;
constexpr double kHazardDbz = 40.0;
constexpr int kPolygonVertices = 16;

}  // namespace

WeatherModel::WeatherModel(const Scenario& scenario, WeatherGridSpec grid)
    : cells_(scenario.weather_cells), runway_(scenario.runway), wind_(scenario.wind, scenario.seed), spec_(std::move(grid)) {}

WeatherModel::Centre WeatherModel::centre(std::size_t i, double t_s) const {
  const WeatherCellSpec& c = cells_[i];
  const double to = (c.motion_from_deg + 180.0) * units::kDeg;
  const double d = c.motion_kt * kKtToMps * t_s;
  return {c.lat_deg + d * std::cos(to) / kMPerDegLat,
          c.lon_deg + d * std::sin(to) / (kMPerDegLat * std::cos(c.lat_deg * units::kDeg))};
}

double WeatherModel::peak_dbz(std::size_t i, double t_s) const {
  return std::clamp(cells_[i].peak_dbz + cells_[i].growth_dbz_per_min * t_s / 60.0, 0.0, 75.0);
}

double WeatherModel::reflectivity_dbz(double lat_deg, double lon_deg, double altitude_ft, double t_s) const {
  double best = 0.0;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    const WeatherCellSpec& c = cells_[i];
    if (altitude_ft < c.base_ft || altitude_ft > c.top_ft) continue;
    const Centre m = centre(i, t_s);
    const double dn = (lat_deg - m.lat_deg) * kMPerDegLat;
    const double de = (lon_deg - m.lon_deg) * kMPerDegLat * std::cos(m.lat_deg * units::kDeg);
    const double r = std::hypot(dn, de) / (c.radius_nm * units::kMetresPerNm);
    if (r >= 1.0) continue;
    // Peak at the core, falling off with r^2 to 5 dBZ at the radius; weaker near the top.
    const double vertical = 1.0 - 0.3 * std::clamp((altitude_ft - c.base_ft) / (c.top_ft - c.base_ft), 0.0, 1.0);
    const double peak = peak_dbz(i, t_s) * vertical;
    best = std::max(best, kMinDbz + (peak - kMinDbz) * (1.0 - r * r));
  }
  return best;
}

datalink::WeatherGrid WeatherModel::grid(double t_s, std::uint16_t sequence) const {
  datalink::WeatherGrid g;
  g.sequence = sequence;
  const double cos_lat = std::cos(runway_.lat_deg * units::kDeg);
  g.cell_lat_deg = spec_.cell_km * 1000.0 / kMPerDegLat;
  g.cell_lon_deg = spec_.cell_km * 1000.0 / (kMPerDegLat * cos_lat);
  const int n = static_cast<int>(std::ceil(2.0 * spec_.half_extent_km / spec_.cell_km));
  g.nx = static_cast<std::uint16_t>(n);
  g.ny = static_cast<std::uint16_t>(n);
  g.south_lat_deg = runway_.lat_deg - spec_.half_extent_km * 1000.0 / kMPerDegLat;
  g.west_lon_deg = runway_.lon_deg - spec_.half_extent_km * 1000.0 / (kMPerDegLat * cos_lat);
  g.layer_base_ft = spec_.layer_base_ft;
  const std::size_t nz = g.layer_base_ft.size();
  g.cells.resize(static_cast<std::size_t>(n) * n * nz);
  for (std::size_t z = 0; z < nz; ++z) {
    const double top = z + 1 < nz ? g.layer_base_ft[z + 1] : g.layer_base_ft[z] + 10000.0;
    const double mid_ft = 0.5 * (g.layer_base_ft[z] + top);
    const glm::dvec3 w = wind_.steady(mid_ft);
    for (int row = 0; row < n; ++row) {
      const double lat = g.south_lat_deg + (row + 0.5) * g.cell_lat_deg;
      for (int col = 0; col < n; ++col) {
        const double lon = g.west_lon_deg + (col + 0.5) * g.cell_lon_deg;
        datalink::WeatherCell& c = g.cells[(z * n + static_cast<std::size_t>(row)) * n + static_cast<std::size_t>(col)];
        const double dbz = reflectivity_dbz(lat, lon, mid_ft, t_s);
        c.reflectivity_dbz = static_cast<float>(dbz);
        c.wind_u_mps = static_cast<float>(w.x);
        c.wind_v_mps = static_cast<float>(w.y);
        // Updraughts and turbulence scale with the reflectivity above the hazard level.
        const double strength = std::clamp((dbz - 30.0) / 30.0, 0.0, 1.0);
        c.wind_w_mps = static_cast<float>(8.0 * strength);
        c.turbulence_edr = static_cast<float>(0.05 + 0.45 * strength);
      }
    }
  }
  return g;
}

datalink::HazardSet WeatherModel::hazards(double t_s, std::uint16_t sequence) const {
  datalink::HazardSet set;
  set.sequence = sequence;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    const WeatherCellSpec& c = cells_[i];
    const double peak = peak_dbz(i, t_s);
    if (peak < kHazardDbz) continue;
    // The 40 dBZ contour of the r^2 profile.
    const double r_m = c.radius_nm * units::kMetresPerNm * std::sqrt(1.0 - (kHazardDbz - kMinDbz) / (peak - kMinDbz));
    const Centre m = centre(i, t_s);
    datalink::HazardCell h;
    h.id = static_cast<std::uint32_t>(i + 1);
    h.base_ft = static_cast<float>(c.base_ft);
    h.top_ft = static_cast<float>(c.top_ft);
    h.intensity = datalink::vip_level(peak);
    h.trend = c.growth_dbz_per_min > 0.1 ? datalink::HazardTrend::kGrowing
              : c.growth_dbz_per_min < -0.1 ? datalink::HazardTrend::kDecaying
                                            : datalink::HazardTrend::kSteady;
    for (int k = 0; k < kPolygonVertices; ++k) {
      const double a = 2.0 * std::numbers::pi * k / kPolygonVertices;
      h.polygon.push_back({m.lat_deg + r_m * std::cos(a) / kMPerDegLat,
                           m.lon_deg + r_m * std::sin(a) / (kMPerDegLat * std::cos(m.lat_deg * units::kDeg))});
    }
    set.cells.push_back(std::move(h));
  }
  return set;
}

}  // namespace svs::sim
