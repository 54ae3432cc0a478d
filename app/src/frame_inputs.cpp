#include "svs/app/frame_inputs.h"

#include <cmath>
#include <numbers>

#include "svs/app/layers.h"
#include "svs/core/units.h"

namespace svs::app {

symbology::Validity to_validity(datalink::Quality q) {
  switch (q) {
    case datalink::Quality::kValid: return symbology::Validity::kValid;
    case datalink::Quality::kStale: return symbology::Validity::kStale;
    default: return symbology::Validity::kFailed;  // invalid, failed, never received: not drawn
  }
}

namespace {
symbology::PfdValue value(const datalink::ValueSnapshot& v) { return {v.value, to_validity(v.quality)}; }
}  // namespace

symbology::PfdState pfd_state_from(const datalink::StateSnapshot& snap) {
  using datalink::ValueId;
  symbology::PfdState s;
  s.pitch_deg = value(snap[ValueId::kPitch]);
  s.roll_deg = value(snap[ValueId::kRoll]);
  s.heading_deg = value(snap[ValueId::kHeading]);
  s.sideslip_deg = value(snap[ValueId::kSideslip]);
  s.ias_kt = value(snap[ValueId::kIndicatedAirspeed]);
  s.altitude_ft = value(snap[ValueId::kAltitudeMsl]);
  s.baro_hpa = value(snap[ValueId::kBaroSetting]);
  s.vs_fpm = value(snap[ValueId::kVerticalSpeed]);
  s.radar_alt_ft = value(snap[ValueId::kRadioHeight]);
  // Never received: no radio altimeter (many aircraft have none), not a failure.
  s.radar_altimeter_fitted = snap[ValueId::kRadioHeight].quality != datalink::Quality::kNeverReceived;
  s.ground_speed_kt = value(snap[ValueId::kGroundSpeed]);
  s.track_deg = value(snap[ValueId::kTrack]);
  s.position = to_validity(snap.position.quality);
  // Flight-path angle from vertical speed over ground speed; as good as the worse of the two.
  if (s.vs_fpm.good() && s.ground_speed_kt.good() && s.ground_speed_kt.value > 1.0) {
    s.fpa_deg = symbology::valid(std::atan2(s.vs_fpm.value / 60.0, s.ground_speed_kt.value * units::kFeetPerSecondPerKnot) * 180.0 /
                                 std::numbers::pi);
  } else {
    s.fpa_deg.validity = s.vs_fpm.good() ? s.ground_speed_kt.validity : s.vs_fpm.validity;
  }
  return s;
}

std::optional<display::AircraftPose> pose_from(const datalink::StateSnapshot& snap) {
  if (!snap.position.usable() || !snap.attitude.usable()) return std::nullopt;
  return display::AircraftPose{snap.position.value.lat_deg,      snap.position.value.lon_deg,
                               snap.position.value.altitude_ft_msl, snap.attitude.value.heading_deg,
                               snap.attitude.value.pitch_deg,    snap.attitude.value.roll_deg};
}

DisplayState display_state_from(const SymbologyConfig& symbology) {
  DisplayState d;
  d.declutter = symbology.declutter;
  d.minimums_ft = symbology.minimums_ft;
  d.baro_units = symbology.baro_units;
  d.transition_altitude_ft = symbology.transition_altitude_ft;
  d.speeds = symbology.speeds;
  d.heading_tape = symbology.heading_tape;
  return d;
}

void add_display_state(symbology::PfdState& s, const DisplayState& display) {
  s.declutter = display.unusual_attitude ? symbology::Declutter::kMinimal : display.declutter;
  s.declutter_auto = display.unusual_attitude;
  s.display_degraded = display.display_degraded;
  if (display.minimums_ft > 0.0) s.minimums_ft = display.minimums_ft;
  s.baro_units = display.baro_units;
  s.transition_altitude_ft = display.transition_altitude_ft;
  s.speeds = display.speeds;
  s.heading_tape = display.heading_tape;
  s.terrain_unavailable = display.coverage.gap || display.outside_terrain;
  if (display.coverage.gap) {
    s.terrain_gap_px =
        symbology::Point{static_cast<float>(display.coverage.gap_x_px), static_cast<float>(display.coverage.gap_y_px)};
  }
  s.below_terrain = display.below_terrain;
  s.terrain_partial = display.coverage.partial;
  if (display.coverage.partial) {
    s.terrain_partial_px = symbology::Point{static_cast<float>(display.coverage.partial_x_px),
                                            static_cast<float>(display.coverage.partial_y_px)};
  }
}

FrameInputs frame_inputs(const datalink::StateSnapshot& snap, const DisplayState& display, double heading_alignment_deg) {
  FrameInputs in;
  in.pfd = pfd_state_from(snap);
  add_display_state(in.pfd, display);
  in.pose = pose_from(snap);
  if (heading_alignment_deg != 0.0) {
    const auto aligned = [heading_alignment_deg](double h) {
      const double a = std::fmod(h + heading_alignment_deg, 360.0);
      return a < 0.0 ? a + 360.0 : a;
    };
    in.pfd.heading_deg.value = aligned(in.pfd.heading_deg.value);
    if (in.pose) in.pose->heading_deg = aligned(in.pose->heading_deg);
  }
  in.traffic = traffic_from(snap);
  in.weather_grid = snap.weather_grid;
  in.hazards = snap.hazards;
  in.nexrad = snap.nexrad;
  return in;
}

}  // namespace svs::app
