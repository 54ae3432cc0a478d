#include "svs/datalink/values.h"

#include <cmath>

#include "svs/datalink/decode.h"

namespace svs::datalink {

namespace {

// Expected periods: AHRS 50 Hz, air data 10 Hz, GNSS 5 Hz (CANaerospace
// typical rates); a source may declare its own (SourceConfig).
// Ranges (inclusive; docs/protocols/README.md "Plausibility"): latitude and
// longitude the globe; altitudes from below the Dead Sea to above any aircraft
// the display serves; pitch +-90 and roll +-180 (what an attitude can be);
// heading and track one turn either way, so 0..360 and -180..180 sources are
// both accepted, then stored in [0, 360); speeds allow -50 kt (simulators
// report small negative speeds rolling backwards); radio height up to the
// radio altimeter's range (above it the simulator decoders publish "no
// computed data", not an error).
constexpr std::array<ValueInfo, kValueCount> kInfo{{
    {"latitude", "deg", 0.2, -90.0, 90.0},
    {"longitude", "deg", 0.2, -180.0, 180.0},
    {"altitude_msl", "ft", 0.1, -2000.0, 100000.0},
    {"pressure_altitude", "ft", 0.1, -2000.0, 100000.0},
    {"height_ellipsoid", "ft", 0.2, -2000.0, 100000.0},
    {"pitch", "deg", 0.02, -90.0, 90.0},
    {"roll", "deg", 0.02, -180.0, 180.0},
    {"heading", "deg", 0.02, -360.0, 360.0, Normalise::kWrap360},
    {"sideslip", "deg", 0.02, -90.0, 90.0},
    {"angle_of_attack", "deg", 0.02, -90.0, 90.0},
    {"vertical_speed", "ft/min", 0.1, -60000.0, 60000.0},
    {"indicated_airspeed", "kt", 0.1, -50.0, 1000.0},
    {"true_airspeed", "kt", 0.1, -50.0, 2000.0},
    {"ground_speed", "kt", 0.2, -50.0, 2000.0},
    {"track", "deg", 0.2, -360.0, 360.0, Normalise::kWrap360},
    {"baro_setting", "hPa", 1.0, 800.0, 1100.0},
    {"radio_height", "ft", 0.1, -100.0, 10000.0},
}};

}  // namespace

const ValueInfo& value_info(ValueId id) noexcept { return kInfo[index_of(id)]; }

bool in_range(ValueId id, double v) noexcept {
  const ValueInfo& info = kInfo[index_of(id)];
  return std::isfinite(v) && v >= info.min && v <= info.max;
}

double normalised(ValueId id, double v) noexcept {
  if (kInfo[index_of(id)].normalise != Normalise::kWrap360) return v;
  const double d = std::fmod(v, 360.0);
  const double w = d < 0.0 ? d + 360.0 : d;
  return w >= 360.0 ? 0.0 : w;  // -1e-17 + 360 rounds to 360
}

std::optional<ValueId> value_from_name(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kValueCount; ++i) {
    if (kInfo[i].name == name) return value_at(i);
  }
  return std::nullopt;
}

const char* to_string(DecodeError e) noexcept {
  switch (e) {
    case DecodeError::kTooShort: return "too_short";
    case DecodeError::kTooLong: return "too_long";
    case DecodeError::kBadLength: return "bad_length";
    case DecodeError::kBadFraming: return "bad_framing";
    case DecodeError::kBadStuffing: return "bad_stuffing";
    case DecodeError::kBadCrc: return "bad_crc";
    case DecodeError::kUnknownId: return "unknown_id";
    case DecodeError::kBadDataType: return "bad_data_type";
    case DecodeError::kNonFinite: return "non_finite";
    case DecodeError::kOutOfRange: return "out_of_range";
    case DecodeError::kBadMagic: return "bad_magic";
    case DecodeError::kBadVersion: return "bad_version";
    case DecodeError::kBadText: return "bad_text";
    case DecodeError::kUnsupported: return "unsupported";
  }
  return "unknown";
}

}  // namespace svs::datalink
