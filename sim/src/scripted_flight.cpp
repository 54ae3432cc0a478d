#include "svs/sim/scripted_flight.h"
#include "svs/core/units.h"

#include <cmath>
#include <numbers>

namespace svs::sim {
namespace {
constexpr double kG = 9.80665;
constexpr double kStep_s = 0.01;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}  // namespace

ScriptedFlight::ScriptedFlight(const ScriptedFlightParams& params)
    : params_(params),
      frame_(terrain::Geodetic{params.start.lat_deg, params.start.lon_deg, 0.0}),
      heading_rad_(params.start_heading_deg * units::kDeg) {}

void ScriptedFlight::step(double dt_s) {
  const double v = params_.ground_speed_kt * units::kKnotsToMps;
  const double bank = params_.max_bank_deg * units::kDeg * std::sin(kTwoPi * t_s_ / params_.bank_period_s);
  heading_rad_ += kG * std::tan(bank) / v * dt_s;
  east_m_ += v * std::sin(heading_rad_) * dt_s;
  north_m_ += v * std::cos(heading_rad_) * dt_s;
  t_s_ += dt_s;
}

FlightState ScriptedFlight::at(double t_s) {
  if (t_s < t_s_) {  // rewind: restart the integration from the start pose
    t_s_ = 0.0;
    east_m_ = north_m_ = 0.0;
    heading_rad_ = params_.start_heading_deg * units::kDeg;
  }
  // Advance the stored state by whole steps only, then finish on a copy, so
  // the trajectory never depends on when it was sampled.
  while (t_s_ + kStep_s <= t_s + 1e-12) step(kStep_s);
  ScriptedFlight at_t = *this;
  if (t_s > at_t.t_s_) at_t.step(t_s - at_t.t_s_);
  return at_t.state();
}

FlightState ScriptedFlight::state() const {
  const double v = params_.ground_speed_kt * units::kKnotsToMps;
  const double w = kTwoPi / params_.bank_period_s;
  const double bank = params_.max_bank_deg * units::kDeg * std::sin(w * t_s_);
  // Altitude wave; its slope sets the flight-path angle.
  const double climb_w = kTwoPi / params_.climb_period_s;
  const double alt_ft = params_.start.altitude_ft_msl + params_.climb_amplitude_ft * std::sin(climb_w * t_s_);
  const double climb_rate_ms = params_.climb_amplitude_ft * units::kFeetToMetres * climb_w * std::cos(climb_w * t_s_);
  const double flight_path_deg = std::atan2(climb_rate_ms, v) / units::kDeg;

  const terrain::Geodetic g = frame_.to_geodetic({east_m_, north_m_, 0.0});
  FlightState s;
  s.position = {g.lat_deg, g.lon_deg, alt_ft};
  double heading_deg = std::fmod(heading_rad_ / units::kDeg, 360.0);
  if (heading_deg < 0.0) heading_deg += 360.0;
  s.attitude = {heading_deg, params_.start_pitch_deg + flight_path_deg, bank / units::kDeg};
  s.ground_speed_kt = params_.ground_speed_kt;
  return s;
}

}  // namespace svs::sim
