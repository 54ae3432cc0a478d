// aircraft.cpp — point-mass dynamics, autopilot and wind (svs/sim/aircraft.h).
#include "svs/sim/aircraft.h"
#include "svs/core/units.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace svs::sim {
namespace {

constexpr double kG = 9.80665;
constexpr double kKtToMps = 0.514444;
constexpr double kGustTimeConstantS = 2.0;

double wrap_pi(double a) {
  while (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  while (a < -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}


// Wind "from" direction and speed -> velocity (towards east, north).
glm::dvec2 wind_vector(double from_deg, double speed_kt) {
  const double to = (from_deg + 180.0) * units::kDeg;
  return glm::dvec2{std::sin(to), std::cos(to)} * (speed_kt * kKtToMps);
}

}  // namespace

WindModel::WindModel(const WindSpec& spec, std::uint64_t seed) : spec_(spec), rng_(seed ^ 0x9e3779b97f4a7c15ULL) {}

// Box–Muller on the generator's raw output: the same numbers with every standard library.
double WindModel::gaussian() {
  const double u1 = (static_cast<double>(rng_() >> 11) + 0.5) / 9007199254740992.0;
  const double u2 = static_cast<double>(rng_() >> 11) / 9007199254740992.0;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

glm::dvec3 WindModel::steady(double altitude_ft) const {
  glm::dvec2 w = wind_vector(spec_.from_deg, spec_.speed_kt);
  const auto& layers = spec_.layers;
  if (!layers.empty()) {
    // Below the first layer the surface wind blends into it; above the last, the last holds.
    double alt0 = 0.0;
    glm::dvec2 w0 = w;
    glm::dvec2 result = wind_vector(layers.back().from_deg, layers.back().speed_kt);
    for (const WindLayer& l : layers) {
      const glm::dvec2 w1 = wind_vector(l.from_deg, l.speed_kt);
      if (altitude_ft <= l.altitude_ft) {
        const double t = l.altitude_ft > alt0 ? std::clamp((altitude_ft - alt0) / (l.altitude_ft - alt0), 0.0, 1.0) : 1.0;
        result = w0 + (w1 - w0) * t;
        break;
      }
      alt0 = l.altitude_ft;
      w0 = w1;
    }
    w = result;
  }
  return {w.x, w.y, 0.0};
}

glm::dvec3 WindModel::step(double altitude_ft, double dt_s) {
  if (spec_.turbulence_mps > 0.0) {
    // First-order Gauss–Markov: stationary standard deviation = turbulence_mps.
    const double a = std::exp(-dt_s / kGustTimeConstantS);
    const double b = spec_.turbulence_mps * std::sqrt(1.0 - a * a);
    gust_ = gust_ * a + glm::dvec3(gaussian(), gaussian(), 0.5 * gaussian()) * b;
  }
  return steady(altitude_ft) + gust_;
}

Aircraft::Aircraft(const Scenario& scenario, const ApproachPath& path, TerrainHeight terrain)
    : scenario_(scenario), path_(path), terrain_(std::move(terrain)), wind_(scenario.wind, scenario.seed) {
  const auto& pts = path_.points();
  if (pts.size() >= 2) {
    state_.enu = pts.front().enu;
    const glm::dvec2 d = glm::dvec2(pts[1].enu) - glm::dvec2(pts[0].enu);
    heading_rad_ = std::atan2(d.x, d.y);
    state_.remaining_m = pts.front().remaining_m;
  }
  ias_mps_ = scheduled_ias_kt(state_.remaining_m) * kKtToMps;
  wind_now_ = wind_.steady(state_.enu.z / units::kFeetToMetres);
  // Start crabbed into the wind so the first seconds are not a correction.
  const double tas = ias_mps_ * (1.0 + 0.02 * state_.enu.z / units::kFeetToMetres / 1000.0);
  const glm::dvec2 w(wind_now_);
  const glm::dvec2 along{std::sin(heading_rad_), std::cos(heading_rad_)};
  const double cross = along.x * w.y - along.y * w.x;
  heading_rad_ -= std::asin(std::clamp(cross / tas, -0.5, 0.5));
  ground_velocity_ = glm::dvec2{std::sin(heading_rad_), std::cos(heading_rad_)} * tas + w;
  update_outputs();
}

double Aircraft::scheduled_ias_kt(double remaining_m) const {
  const auto& s = scenario_.speeds;  // ascending distance
  const double d = remaining_m / units::kMetresPerNm;
  if (d <= s.front().distance_nm) return s.front().ias_kt;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (d <= s[i].distance_nm) {
      const double t = (d - s[i - 1].distance_nm) / (s[i].distance_nm - s[i - 1].distance_nm);
      return s[i - 1].ias_kt + (s[i].ias_kt - s[i - 1].ias_kt) * t;
    }
  }
  return s.back().ias_kt;
}

void Aircraft::step() {
  const double dt = kStepS;
  const double alt_ft = state_.enu.z / units::kFeetToMetres;
  wind_now_ = wind_.step(alt_ft, dt);
  const double tas = std::max(20.0, ias_mps_ * (1.0 + 0.02 * alt_ft / 1000.0));  // 2 % per 1000 ft

  // Lateral: L1 guidance towards a point one look-ahead ahead on the path.
  const double vg = std::max(10.0, glm::length(ground_velocity_));
  const double l1 = std::clamp(vg * 10.0, 400.0, 2500.0);
  const PathGuidance g = path_.guide(state_.enu, l1, segment_);
  segment_ = g.segment;
  const glm::dvec2 to_aim = g.aim - glm::dvec2(state_.enu);
  const double eta = wrap_pi(std::atan2(to_aim.x, to_aim.y) - std::atan2(ground_velocity_.x, ground_velocity_.y));
  const double lateral_accel = 2.0 * vg * vg / std::max(l1, glm::length(to_aim)) * std::sin(eta);
  const double max_bank = (scenario_.approach.turn_bank_deg + 5.0) * units::kDeg;
  const double bank_cmd = std::clamp(std::atan(lateral_accel / kG), -max_bank, max_bank);
  // Roll: first order (0.8 s) with a 10 deg/s rate limit.
  const double roll_rate = std::clamp((bank_cmd - bank_rad_) / 0.8, -10.0 * units::kDeg, 10.0 * units::kDeg);
  bank_rad_ += roll_rate * dt;
  heading_rad_ = wrap_pi(heading_rad_ + kG * std::tan(bank_rad_) / tas * dt);

  // Vertical: follow the path angle, correct the height error; first order (1.5 s).
  const double vs_cmd = std::clamp(vg * std::tan(g.path_angle_rad) + 0.2 * (g.desired_height_m - state_.enu.z), -10.0, 10.0);
  vs_mps_ += (vs_cmd - vs_mps_) / 1.5 * dt;

  // Speed: the schedule, at most 1 kt/s.
  const double ias_cmd = scheduled_ias_kt(g.remaining_m) * kKtToMps;
  ias_mps_ += std::clamp(ias_cmd - ias_mps_, -kKtToMps * dt, kKtToMps * dt);

  const glm::dvec2 air = glm::dvec2{std::sin(heading_rad_), std::cos(heading_rad_)} * tas;
  ground_velocity_ = air + glm::dvec2(wind_now_);
  // Vertical gusts move the aircraft; the autopilot then corrects the height error.
  const double climb = vs_mps_ + wind_now_.z;
  state_.enu += glm::dvec3(ground_velocity_ * dt, climb * dt);
  state_.t_s += dt;
  state_.remaining_m = g.remaining_m;
  update_outputs();
}

void Aircraft::update_outputs() {
  AircraftState& s = state_;
  const double alt_ft = s.enu.z / units::kFeetToMetres;
  const double tas = std::max(20.0, ias_mps_ * (1.0 + 0.02 * alt_ft / 1000.0));
  const terrain::Geodetic geo = path_.frame().to_geodetic({s.enu.x, s.enu.y, 0.0});
  s.position = {geo.lat_deg, geo.lon_deg, alt_ft};
  s.height_ellipsoid_ft = alt_ft;
  s.heading_deg = wrap_360(heading_rad_ / units::kDeg);
  s.roll_deg = bank_rad_ / units::kDeg;
  s.ias_kt = ias_mps_ / kKtToMps;
  s.tas_kt = tas / kKtToMps;
  s.ground_speed_kt = glm::length(ground_velocity_) / kKtToMps;
  s.track_deg = wrap_360(std::atan2(ground_velocity_.x, ground_velocity_.y) / units::kDeg);
  const double climb = vs_mps_ + wind_now_.z;
  s.vs_fpm = climb / units::kFeetToMetres * 60.0;
  s.fpa_deg = std::atan2(climb, std::max(1.0, glm::length(ground_velocity_))) / units::kDeg;
  // Lift model: AoA 4 deg at 130 kt IAS in level flight, scaling with 1/V^2 and the load factor.
  const double ias_kt = std::max(50.0, s.ias_kt);
  s.aoa_deg = 4.0 * (130.0 / ias_kt) * (130.0 / ias_kt) / std::cos(bank_rad_);
  const double air_path_deg = std::asin(std::clamp(vs_mps_ / tas, -1.0, 1.0)) / units::kDeg;
  s.pitch_deg = air_path_deg + s.aoa_deg * std::cos(bank_rad_);
  s.sideslip_deg = 0.0;  // coordinated
  s.pressure_altitude_ft = alt_ft + (1013.25 - s.baro_hpa) * 27.0;  // ~27 ft per hPa near sea level
  const glm::dvec3 w = wind_.steady(alt_ft);
  s.wind_kt = glm::length(glm::dvec2(w)) / kKtToMps;
  s.wind_from_deg = wrap_360(std::atan2(-w.x, -w.y) / units::kDeg);
  s.radio_height_ft.reset();
  if (terrain_) {
    if (const auto h = terrain_(geo.lat_deg, geo.lon_deg)) s.radio_height_ft = (s.enu.z - *h) / units::kFeetToMetres;
  }
}

}  // namespace svs::sim
