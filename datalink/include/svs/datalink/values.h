// svs/datalink/values.h — the aircraft-state values the datalink knows, with
// their unit, expected update period and plausible range. Every codec maps
// what it decodes onto these ids; the state store keeps one slot per id.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace svs::datalink {

enum class ValueId : std::uint8_t {
  kLatitude,          // deg, WGS84
  kLongitude,         // deg, WGS84
  kAltitudeMsl,       // ft, baro-corrected (or simulator MSL) altitude
  kPressureAltitude,  // ft, standard (1013.25 hPa) altitude
  kHeightEllipsoid,   // ft, GNSS height above the WGS84 ellipsoid
  kPitch,             // deg, nose up positive
  kRoll,              // deg, right wing down positive
  kHeading,           // deg, as the source reports it (see docs/protocols)
  kSideslip,          // deg
  kAngleOfAttack,     // deg
  kVerticalSpeed,     // ft/min
  kIndicatedAirspeed, // kt
  kTrueAirspeed,      // kt
  kGroundSpeed,       // kt
  kTrack,             // deg true
  kBaroSetting,       // hPa
  kRadioHeight,       // ft
};
inline constexpr std::size_t kValueCount = 17;

// How a value accepted by the range check is stored.
enum class Normalise : std::uint8_t {
  kNone,
  kWrap360,  // an angle: [min, max] accepted (0..360 and -180..180 conventions alike), stored in [0, 360)
};

// The range check (Ingest, before anything is stored): a value that is not
// finite, or outside [min, max], is published *invalid* and counted
// (SourceCounters::range_errors per value; one `non_finite` / `out_of_range`
// per message in errors_by_kind). Nothing is clamped or wrapped into range:
// a heading of 720, -720 or 1e30 is invalid, not 0. The ranges are what is
// physically possible for an aircraft (and what the sources' conventions
// allow), not an envelope: docs/protocols/README.md has the table and why.
struct ValueInfo {
  std::string_view name;       // snake_case, used in JSON and config
  std::string_view unit;
  double expected_period_s;    // nominal update period; the default freshness limit derives from it (FreshnessLimits, state_store.h)
  double min;                  // plausible range, inclusive; outside -> invalid
  double max;
  Normalise normalise = Normalise::kNone;
};

// The range check of one value: true when v is finite and within the value's
// [min, max]. Pure; Ingest applies it to every sample it publishes.
bool in_range(ValueId id, double v) noexcept;
// A value that passed in_range, as it is stored (headings/tracks in [0, 360)).
double normalised(ValueId id, double v) noexcept;

const ValueInfo& value_info(ValueId id) noexcept;
std::optional<ValueId> value_from_name(std::string_view name) noexcept;

inline constexpr std::size_t index_of(ValueId id) noexcept { return static_cast<std::size_t>(id); }
inline constexpr ValueId value_at(std::size_t i) noexcept { return static_cast<ValueId>(i); }

}  // namespace svs::datalink
