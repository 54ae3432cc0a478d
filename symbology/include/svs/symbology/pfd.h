// svs/symbology/pfd.h — primary-flight symbology as a pure function of the
// aircraft state: horizon with heading marks, pitch ladder, roll scale with
// slip indicator, heading, airspeed and altitude tapes, vertical speed, radar
// altitude, flight path marker, and the failure flags that replace any value
// that is not good. Pixels, origin top-left; sizes scale with the display.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "svs/symbology/overlay.h"
#include "svs/symbology/text.h"

namespace svs::symbology {

// What the symbology needs to know of a value's quality (the datalink's
// valid/stale/invalid/failed/never-received map onto it: only kValid is drawn).
enum class Validity { kValid, kStale, kFailed };

struct PfdValue {
  double value = 0.0;
  Validity validity = Validity::kFailed;
  bool good() const { return validity == Validity::kValid; }
};

inline PfdValue valid(double v) { return {v, Validity::kValid}; }

struct PfdState {
  PfdValue pitch_deg, roll_deg;   // attitude (one flag: ATT)
  PfdValue heading_deg;           // HDG
  PfdValue sideslip_deg;          // slip/skid indicator (right positive); not drawn when not good
  PfdValue ias_kt, ias_trend_kt;  // IAS; trend = predicted change over 10 s
  PfdValue altitude_ft;           // ALT (MSL)
  PfdValue baro_hpa;              // BARO setting
  PfdValue vs_fpm;                // VS
  PfdValue radar_alt_ft;          // RA (shown below 2500 ft)
  PfdValue ground_speed_kt;       // GPS
  PfdValue track_deg, fpa_deg;    // flight path (GPS); FPM only when all good and GS >= 30 kt
  Validity position = Validity::kFailed;  // GPS position; lost -> SVS UNAVAILABLE
  std::optional<double> selected_altitude_ft, selected_heading_deg, selected_ias_kt;
};

struct PfdView {
  int width_px = 1024;
  int height_px = 768;
  double pixels_per_radian = 800.0;  // the camera's, so the horizon and FPM are conformal
};

struct Box {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool contains(Point p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

// Where each instrument sits for a display size (tests read pixels there).
struct PfdLayout {
  float unit = 1.0f;  // pixels per design pixel (1 at 1024x768)
  Point centre;       // boresight
  Box attitude, heading_tape, speed_tape, altitude_tape, vs_scale, radar_altitude, svs_flag;
};

PfdLayout pfd_layout(const PfdView& view);

// The annunciations the state calls for, e.g. "ATT FAIL", "GPS STALE", "SVS UNAVAILABLE".
std::vector<std::string> pfd_flags(const PfdState& state);

// Screen position of the flight path marker, or nothing when it must not be
// shown (attitude, heading, track, FPA or ground speed not good, GS < 30 kt).
std::optional<Point> flight_path_marker(const PfdState& state, const PfdView& view);

inline constexpr double kFpmMinGroundSpeedKt = 30.0;
inline constexpr double kRadarAltitudeMaxFt = 2500.0;

Overlay make_pfd_overlay(const PfdState& state, const PfdView& view, const Font& font);

}  // namespace svs::symbology
