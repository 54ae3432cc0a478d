#include "svs/datalink/xplane_rref.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <string>

#include "bytes.h"
#include "xplane_packet.h"
#include "svs/core/units.h"

namespace svs::datalink {

using namespace detail;

namespace {

constexpr std::size_t kPair = 8;
constexpr double kMpsToKt = 1.0 / units::kKnotsToMps;
constexpr double kInHgToHpa = 33.8639;  // 1 inHg at 0 deg C

// Names as X-Plane 11/12 publish them (developer.x-plane.com/datarefs). The
// flight model's true heading/pitch/roll and hpath (track), its IAS (kt), TAS
// and ground speed (m/s), VVI (fpm), elevation and y_agl (m), the pilot's
// altimeter setting (inHg).
constexpr XPlaneDataref kDatarefs[] = {
    {"sim/flightmodel/position/latitude", ValueId::kLatitude},
    {"sim/flightmodel/position/longitude", ValueId::kLongitude},
    {"sim/flightmodel/position/elevation", ValueId::kAltitudeMsl, units::kMetresToFeet},
    {"sim/flightmodel/position/y_agl", ValueId::kRadioHeight, units::kMetresToFeet},
    {"sim/flightmodel/position/psi", ValueId::kHeading},
    {"sim/flightmodel/position/theta", ValueId::kPitch},
    {"sim/flightmodel/position/phi", ValueId::kRoll},
    {"sim/flightmodel/position/indicated_airspeed", ValueId::kIndicatedAirspeed},
    {"sim/flightmodel/position/true_airspeed", ValueId::kTrueAirspeed, kMpsToKt},
    {"sim/flightmodel/position/vh_ind_fpm", ValueId::kVerticalSpeed},
    {"sim/flightmodel/position/groundspeed", ValueId::kGroundSpeed, kMpsToKt},
    {"sim/flightmodel/position/hpath", ValueId::kTrack},
    {"sim/flightmodel/position/alpha", ValueId::kAngleOfAttack},
    {"sim/flightmodel/position/beta", ValueId::kSideslip},
    {"sim/cockpit2/gauges/actuators/barometer_setting_in_hg_pilot", ValueId::kBaroSetting, kInHgToHpa},
};
static_assert(std::size(kDatarefs) <= kValueCount, "one dataref per value: a reply fills each value at most once");

void put_i32(std::uint8_t* p, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(u >> (8 * i));
}

}  // namespace

std::span<const XPlaneDataref> xplane_rref_datarefs() { return kDatarefs; }

std::array<std::uint8_t, kXPlaneRrefRequestBytes> xplane_rref_request(const XPlaneRrefRequest& r) {
  std::array<std::uint8_t, kXPlaneRrefRequestBytes> out{'R', 'R', 'E', 'F', 0};  // the rest NUL: the path's padding
  put_i32(&out[5], r.frequency_hz);
  put_i32(&out[9], r.index);
  std::memcpy(&out[13], r.path.data(), std::min(r.path.size(), kXPlaneRrefPathBytes - 1));  // keeps a NUL
  return out;
}

Decoded<XPlaneRrefRequest> xplane_rref_request_decode(std::span<const std::uint8_t> d) {
  if (d.size() != kXPlaneRrefRequestBytes) {
    return decode_failure(DecodeError::kBadLength, "x-plane rref request: " + std::to_string(d.size()) + " bytes, not 413");
  }
  if (std::memcmp(d.data(), "RREF", 5) != 0) return decode_failure(DecodeError::kBadMagic, "x-plane rref request: not \"RREF\\0\"");
  const char* path = reinterpret_cast<const char*>(&d[13]);
  const void* nul = std::memchr(path, 0, kXPlaneRrefPathBytes);
  if (nul == nullptr) return decode_failure(DecodeError::kBadText, "x-plane rref request: dataref path without a NUL");
  XPlaneRrefRequest r;
  r.frequency_hz = static_cast<std::int32_t>(le32(&d[5]));
  r.index = static_cast<std::int32_t>(le32(&d[9]));
  r.path = std::string_view(path, static_cast<std::size_t>(static_cast<const char*>(nul) - path));
  if (r.frequency_hz < 0) {
    return decode_failure(DecodeError::kOutOfRange, "x-plane rref request: frequency " + std::to_string(r.frequency_hz));
  }
  return r;
}

std::vector<std::array<std::uint8_t, kXPlaneRrefRequestBytes>> xplane_rref_subscription(std::int32_t frequency_hz) {
  std::vector<std::array<std::uint8_t, kXPlaneRrefRequestBytes>> out;
  for (std::size_t i = 0; i < std::size(kDatarefs); ++i) {
    out.push_back(xplane_rref_request({frequency_hz, static_cast<std::int32_t>(i), kDatarefs[i].path}));
  }
  return out;
}

Decoded<XPlaneRrefData> xplane_rref_decode(std::span<const std::uint8_t> d) {
  const auto pairs = xplane_items(d, "RREF", kPair, "x-plane rref");
  if (!pairs) return pairs.error();
  XPlaneRrefData x;
  for (std::size_t off = kXPlaneHeader; off < d.size(); off += kPair) {
    const auto index = static_cast<std::int32_t>(le32(&d[off]));
    const float v = f32(le32(&d[off + 4]));
    ++x.pairs;
    if (index < 0 || static_cast<std::size_t>(index) >= std::size(kDatarefs)) {
      ++x.unknown_indices;
      continue;
    }
    const XPlaneDataref& ref = kDatarefs[static_cast<std::size_t>(index)];
    if (!std::isfinite(v)) ++x.non_finite_fields;
    // A NaN stays a NaN through the scale: Ingest's range check counts it.
    x.values[index_of(ref.value)] = static_cast<double>(v) * ref.scale;
  }
  return x;
}

std::vector<std::uint8_t> xplane_rref_encode(std::span<const XPlaneRrefValue> values) {
  std::vector<std::uint8_t> out{'R', 'R', 'E', 'F', ','};  // X-Plane 11/12 send ',' here
  for (const XPlaneRrefValue& v : values) {
    put_le32(out, static_cast<std::uint32_t>(v.index));
    put_le32(out, std::bit_cast<std::uint32_t>(v.value));
  }
  return out;
}

}  // namespace svs::datalink
