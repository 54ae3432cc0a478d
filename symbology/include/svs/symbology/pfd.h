// svs/symbology/pfd.h — primary-flight symbology as a pure function of the
// aircraft state: horizon with heading marks, pitch ladder, roll scale with
// slip indicator, heading, airspeed and altitude tapes, vertical speed, radar
// altitude, flight path marker and flight-path-angle reference cue, LOC/GS
// deviation during an approach, marker beacons, the flight-mode annunciator,
// chevrons at unusual pitch, declutter levels, and the failure flags and
// cautions that replace any value that is not good. Pixels, origin top-left;
// sizes scale with the display.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "svs/symbology/declutter.h"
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

enum class MarkerBeacon { kNone, kOuter, kMiddle, kInner };

// How the baro setting reads: hectopascals ("1013 HPA") or inches of mercury ("29.92 IN").
enum class BaroUnits { kHpa, kInHg };
inline constexpr double kStandardBaroHpa = 1013.25;
inline constexpr double kHpaPerInHg = 33.8639;

// Flight-mode annunciator (FMA): what the autopilot/flight director flies now
// (green) and what it will capture next (white). Empty strings are not shown.
struct FlightModes {
  std::string lateral, vertical;              // active, e.g. "LOC", "G/S", "HDG", "ALT"
  std::string lateral_armed, vertical_armed;  // armed, e.g. "LOC", "G/S"
  bool empty() const { return lateral.empty() && vertical.empty() && lateral_armed.empty() && vertical_armed.empty(); }
};

// The airframe's speeds (knots IAS, from [symbology] in the config) for the
// airspeed tape: a red low-speed band up to Vs0, the white flap band Vs0-Vfe,
// green Vs1-Vno, amber Vno-Vne, red and white above Vne; and V-speed bugs
// (R, X, Y, G ...) as cyan references. 0 = that limit is not set.
struct SpeedBug {
  std::string label;  // 1-3 characters, e.g. "R", "Y", "G"
  double kt = 0.0;
  bool operator==(const SpeedBug&) const = default;
};
struct SpeedScale {
  double vs0_kt = 0.0, vs1_kt = 0.0, vfe_kt = 0.0, vno_kt = 0.0, vne_kt = 0.0;
  std::vector<SpeedBug> bugs;
  bool operator==(const SpeedScale&) const = default;
};
// "R 55, X 62, Y 74, G 68" <-> bugs; an error names what is wrong.
Result<std::vector<SpeedBug>> parse_speed_bugs(std::string_view text);
std::string format_speed_bugs(const std::vector<SpeedBug>& bugs);
// Empty when the limits are in order (each set one positive, Vs0 <= Vs1 <=
// Vno <= Vne, Vs0 <= Vfe), else what is wrong.
std::string speed_scale_problem(const SpeedScale& s);

struct PfdState {
  PfdValue pitch_deg, roll_deg;   // attitude (one flag: ATT)
  PfdValue heading_deg;           // HDG
  PfdValue sideslip_deg;          // slip/skid indicator (right positive); not drawn when not good
  PfdValue ias_kt, ias_trend_kt;  // IAS; trend = predicted change over 10 s
  SpeedScale speeds;              // bands and V-speed bugs on the airspeed tape
  PfdValue altitude_ft;           // ALT (MSL)
  PfdValue baro_hpa;              // BARO setting
  BaroUnits baro_units = BaroUnits::kHpa;
  double transition_altitude_ft = 18000.0;  // at or above it the standard setting reads STD
  PfdValue vs_fpm;                // VS
  PfdValue radar_alt_ft;          // RA (shown below 2500 ft)
  bool radar_altimeter_fitted = false;     // a radio height has been received: its failure is RA FAIL
  std::optional<double> minimums_ft;       // radio minimums (decision height): MIN, MINIMUMS at or below
  PfdValue ground_speed_kt;       // GPS
  PfdValue track_deg, fpa_deg;    // flight path (GPS); FPM only when all good and GS >= 30 kt
  Validity position = Validity::kFailed;  // GPS position; lost -> SVS UNAVAILABLE
  std::optional<double> selected_altitude_ft, selected_heading_deg, selected_ias_kt;
  std::optional<double> fpa_reference_deg;  // selected flight-path angle: cue beside the FPM
  // Selected course (true, degrees): the HSI's course pointer, with the CDI
  // deflected by localizer_dots when an approach is flown.
  std::optional<double> selected_course_deg;

  // Approach: deviations in dots, present only while an approach is flown.
  // Localizer positive = the course is right of the aircraft (fly right);
  // glideslope positive = the path is above the aircraft (fly up).
  std::optional<double> localizer_dots, glideslope_dots;
  MarkerBeacon marker = MarkerBeacon::kNone;
  FlightModes modes;

  // The display's own state, not the aircraft's.
  bool terrain_unavailable = false;      // the view has a terrain database gap (G-buffer void flag)
  std::optional<Point> terrain_gap_px;   // where on screen the gap is (centroid), if known
  // Part of the view lies beyond the terrain the display has (the sea drawn
  // there, where land would not show): TERRAIN PARTIAL, where it is.
  bool terrain_partial = false;
  std::optional<Point> terrain_partial_px;
  // The aircraft is under the terrain database's surface: position or altitude
  // is wrong, the synthetic terrain is removed (SVS UNAVAILABLE, BELOW TERRAIN).
  bool below_terrain = false;
  bool display_degraded = false;         // frame deadlines missed N times in a row: DISPLAY caution
  // The synthetic terrain is not drawn this frame, for whatever cause (a
  // failed value, below the terrain, SVS switched off): with a good attitude
  // the overlay draws the blue-over-brown attitude background instead, so the
  // sky/ground cue never goes.
  bool terrain_removed = false;
  // The ±30° heading tape at the top ([symbology] heading_tape): optional, the
  // HSI below the attitude carries heading, track and course either way.
  bool heading_tape = true;
  Declutter declutter = Declutter::kFull;  // the level shown (the unusual-attitude declutter's minimal while it holds)
  bool declutter_auto = false;             // the unusual-attitude declutter holds: DCLTR AUTO
};

struct PfdView {
  int width_px = 1024;
  int height_px = 768;
  double pixels_per_radian = 800.0;  // the camera's, so the horizon and FPM are conformal
};


// Where each instrument sits for a display size (tests read pixels there).
struct PfdLayout {
  float unit = 1.0f;  // pixels per design pixel (1 at 1024x768)
  Point centre;       // boresight
  Box attitude, heading_tape, speed_tape, altitude_tape, vs_scale, radar_altitude, svs_flag;
  Box modes;             // flight-mode annunciator strip: lateral left half, vertical right half
  Box localizer_scale;   // horizontal, under the attitude centre
  Box glideslope_scale;  // vertical, right edge of the attitude area
  Box marker;            // OM / MM / IM box
  Box display_flag;      // DISPLAY caution
  Box terrain_flag;      // TERRAIN UNAVAILABLE / PARTIAL: the SVS status place (svs_flag's; never both)
  Box declutter_flag;    // DCLTR 1 / 2 / AUTO: top right, mirroring the DISPLAY caution
  // Free space for the 3D layers' legends (the weather legend, drawn by the
  // display, fitted into it): the lower right, right of the HSI, under the
  // altitude tape's baro setting; clear of every instrument (the layout check).
  Box legend;
  // The HSI: a heading-up compass rose below the attitude (the basic T's
  // heading instrument), its centre and radius; hsi is its bounding box.
  Point hsi_centre;
  float hsi_radius_px = 76.0f;
  Box hsi;
  float dot_px = 50.0f;  // one dot of LOC/GS deviation
};

PfdLayout pfd_layout(const PfdView& view);

// The annunciations the state calls for, e.g. "ATT FAIL", "GPS STALE", "SVS UNAVAILABLE".
std::vector<std::string> pfd_flags(const PfdState& state);

// Whether the values the synthetic view needs are good: attitude, heading,
// position, and the aircraft above the terrain database. False: the terrain
// is removed and SVS UNAVAILABLE shown (for each of these causes).
bool svs_available(const PfdState& state);

// Screen position of the flight path marker, or nothing when it must not be
// shown (attitude, heading, track, FPA or ground speed not good, GS < 30 kt).
std::optional<Point> flight_path_marker(const PfdState& state, const PfdView& view);

// Where the flight path marker is drawn ghosted when the conformal one is off
// the attitude area (its inputs good): on the line from the boresight towards
// it, pinned inside the area's edge. Nothing while the FPM itself is shown.
std::optional<Point> pinned_flight_path_marker(const PfdState& state, const PfdView& view);

// Where the flight-path-angle reference cue sits (its centre; drawn as two
// magenta bars either side), or nothing when the FPM is not shown or no
// reference is selected: the cue only means something next to the FPM.
std::optional<Point> fpa_reference_cue(const PfdState& state, const PfdView& view);

// LOC/GS deviation pointers (magenta diamonds); nothing outside an approach or
// without attitude. Clamped to kDeviationLimitDots (drawn hollow beyond 2 dots).
std::optional<Point> localizer_diamond(const PfdState& state, const PfdView& view);
std::optional<Point> glideslope_diamond(const PfdState& state, const PfdView& view);

// The HSI's rose: where a heading (true, degrees) sits on the ring of radius
// r around the rose's centre, the current heading at the top (heading up).
Point hsi_point(const PfdLayout& layout, double heading_now_deg, double bearing_deg, float radius_px);

// The CDI bar's centre: from the rose's centre across the course by the
// localizer deviation (positive = course to the right: the bar is right of
// the aircraft symbol when flying a course up the display), clamped to
// kDeviationLimitDots; nothing without a selected course and an approach.
std::optional<Point> hsi_cdi_centre(const PfdState& state, const PfdView& view);

// Red chevrons on the pitch ladder at unusual pitch (|pitch| > kChevronPitchDeg),
// each pointing at the horizon: apex towards it, arms away.
struct Chevron {
  double elevation_deg = 0.0;  // ladder line it sits on
  Point apex, left, right;
};
std::vector<Chevron> pitch_chevrons(const PfdState& state, const PfdView& view);

inline constexpr double kFpmMinGroundSpeedKt = 30.0;
inline constexpr double kRadarAltitudeMaxFt = 2500.0;
inline constexpr double kChevronPitchDeg = 30.0;
inline constexpr double kDeviationLimitDots = 2.5;

Overlay make_pfd_overlay(const PfdState& state, const PfdView& view, const Font& font);

}  // namespace svs::symbology
