// svs/symbology/declutter.h — the three declutter levels of the PFD, which
// symbols each may remove and which never go (docs/symbology.md has the
// table), and the automatic unusual-attitude declutter.
//
// Declutter never removes what the regulations require on a PFD (14 CFR 23.1311
// / 25.1303, AC 23.1311-1C, AC 25-11B): the attitude scales (pitch ladder, roll
// scale, sky pointer, slip/skid), the speed, altitude and heading scales, the
// baro setting, the selected altitude, the active and armed modes. It removes
// the 3D scene's secondary layers instead (display/declutter_layers.h: airport
// signs, traffic labels, weather glyphs and cells, then the grid and the
// weather colouring) and a few PFD orientation aids listed below. Never
// removed either: failure flags and cautions, the horizon line, aircraft
// reference, flight path marker, readouts, radar altitude, LOC/GS deviation,
// marker beacons and the unusual-attitude chevrons.
#pragma once

#include <optional>
#include <string_view>

namespace svs::symbology {

enum class Declutter { kFull, kReduced, kMinimal };

// The PFD symbols the declutter level is asked about.
enum class PfdSymbol {
  // Required: drawn at every level (required() is true).
  kPitchLadder,        // 10° ladder lines and their labels
  kRollScale,          // roll scale ticks
  kSkyPointer,         // the roll pointer
  kSlipIndicator,      // slip/skid under the sky pointer
  kTapeScales,         // ticks, labels and backgrounds of the speed, altitude and heading tapes
  kBaroSetting,        // baro setting under the altitude tape
  kSelectedAltitude,   // selected-altitude digits and bug
  kSelectedValues,     // selected IAS digits; IAS and heading bugs
  kActiveModes,        // active row of the mode annunciator
  kArmedModes,         // armed row of the mode annunciator
  kVsScaleTicks,       // VS scale ticks and background (pointer and digits too)
  // Removable.
  kHorizonHeadingMarks,  // conformal heading marks on the horizon line  (reduced)
  kMinorLadder,          // unlabelled 5° pitch-ladder lines             (reduced)
  kVsScaleLabels,        // the 1 / 2 digits of the VS scale             (reduced)
  kSpeedTrend,           // airspeed trend vector                        (minimal)
  kFpaReference,         // flight-path-angle reference cue              (minimal)
};

// True for the symbols no level removes.
bool required(PfdSymbol symbol);

// True when the symbol is drawn at this level.
bool shown(PfdSymbol symbol, Declutter level);

// full -> reduced -> minimal -> full (the key and the GPIO discrete step through).
Declutter next(Declutter level);

const char* to_string(Declutter level);           // "full", "reduced", "minimal"
std::optional<Declutter> parse_declutter(std::string_view name);

// The on-screen annunciation of a level: nothing at full, "DCLTR 1" (reduced),
// "DCLTR 2" (minimal), "DCLTR AUTO" while the unusual-attitude declutter holds.
const char* declutter_annunciation(Declutter level, bool automatic);

// Automatic declutter at an unusual attitude (the G1000's rule): entered when
// pitch > +30° or < -20° or |bank| > 65°, left when pitch is back within
// +25° / -15° and |bank| < 60° (the 5° gaps keep it from flickering at a
// threshold). While it holds the display shows the minimal level; on recovery
// the pilot's selected level returns. An attitude that is not valid never
// enters it and ends it (the ATT FAIL flag replaces the attitude anyway).
class UnusualAttitudeDeclutter {
 public:
  static constexpr double kEnterNoseUpDeg = 30.0, kEnterNoseDownDeg = -20.0, kEnterBankDeg = 65.0;
  static constexpr double kExitNoseUpDeg = 25.0, kExitNoseDownDeg = -15.0, kExitBankDeg = 60.0;

  // One attitude sample; returns whether the automatic declutter holds now.
  bool update(bool attitude_valid, double pitch_deg, double roll_deg);
  bool active() const { return active_; }
  // The level to show: minimal while active, else the pilot's.
  Declutter level(Declutter selected) const { return active_ ? Declutter::kMinimal : selected; }

 private:
  bool active_ = false;
};

}  // namespace svs::symbology
