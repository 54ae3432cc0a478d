#include "svs/datalink/canfix.h"

#include <bit>
#include <cmath>
#include <string>

#include "bytes.h"

namespace svs::datalink {

using namespace detail;

namespace {

enum class FixType { kInt16, kUint16, kInt32, kFloat };

struct FixParam {
  std::uint16_t id;
  ValueId value;
  FixType type;
  double scale;  // wire units -> ours
};

// CAN-FIX protocol specification, "Parameter" table (Makerplane).
constexpr FixParam kParams[] = {
    {384, ValueId::kPitch, FixType::kInt16, 0.01},
    {385, ValueId::kRoll, FixType::kInt16, 0.01},
    {386, ValueId::kAngleOfAttack, FixType::kInt16, 0.01},
    {387, ValueId::kIndicatedAirspeed, FixType::kUint16, 0.1},
    {388, ValueId::kAltitudeMsl, FixType::kInt32, 1.0},
    {389, ValueId::kHeading, FixType::kUint16, 0.1},
    {390, ValueId::kVerticalSpeed, FixType::kInt16, 1.0},
    {451, ValueId::kLatitude, FixType::kFloat, 1.0},
    {452, ValueId::kLongitude, FixType::kFloat, 1.0},
    {453, ValueId::kGroundSpeed, FixType::kUint16, 0.1},
    {454, ValueId::kTrack, FixType::kUint16, 0.1},
};

const FixParam* find(std::uint32_t id) {
  for (const FixParam& p : kParams) {
    if (p.id == id) return &p;
  }
  return nullptr;
}

int size_of(FixType t) { return (t == FixType::kInt16 || t == FixType::kUint16) ? 2 : 4; }

}  // namespace

Decoded<CanfixParameter> canfix_decode(const CanFrame& f) {
  const std::string where = "can-fix parameter " + std::to_string(f.id);
  if (f.extended) return decode_failure(DecodeError::kUnsupported, where + ": 29-bit id (CAN-FIX uses 11-bit)");
  if (f.remote) return decode_failure(DecodeError::kUnsupported, where + ": remote frame");
  if (f.dlc > 8) return decode_failure(DecodeError::kBadLength, where + ": dlc " + std::to_string(f.dlc));
  const FixParam* p = find(f.id);
  if (!p) return decode_failure(DecodeError::kUnknownId, where + ": not a parameter we accept");
  const int need = 3 + size_of(p->type);
  if (f.dlc < need) return decode_failure(DecodeError::kTooShort, where + ": dlc " + std::to_string(f.dlc) + ", need " + std::to_string(need));
  if (f.dlc > need) return decode_failure(DecodeError::kTooLong, where + ": dlc " + std::to_string(f.dlc) + ", need " + std::to_string(need));
  CanfixParameter out;
  out.parameter_id = p->id;
  out.value_id = p->value;
  out.node_id = f.data[0];
  out.index = f.data[1];
  const std::uint8_t fcb = f.data[2];
  if ((fcb >> 4) != 0) return decode_failure(DecodeError::kUnsupported, where + ": meta data " + std::to_string(fcb >> 4));
  out.annunciate = (fcb & 0x01) != 0;
  out.quality_bad = (fcb & 0x02) != 0;
  out.failed = (fcb & 0x04) != 0;
  const std::uint8_t* d = &f.data[3];
  double raw = 0.0;
  switch (p->type) {
    case FixType::kInt16: raw = static_cast<std::int16_t>(le16(d)); break;
    case FixType::kUint16: raw = le16(d); break;
    case FixType::kInt32: raw = static_cast<std::int32_t>(le32(d)); break;
    case FixType::kFloat: raw = f32(le32(d)); break;
  }
  if (!std::isfinite(raw)) return decode_failure(DecodeError::kNonFinite, where + ": value is not finite");
  out.value = raw * p->scale;
  return out;
}

CanFrame canfix_encode(std::uint16_t parameter_id, std::uint8_t node_id, double value, bool quality_bad, bool failed) {
  CanFrame f;
  f.id = parameter_id;
  const FixParam* p = find(parameter_id);
  const FixType type = p ? p->type : FixType::kFloat;
  const double scale = p ? p->scale : 1.0;
  f.data[0] = node_id;
  f.data[1] = 0;
  f.data[2] = static_cast<std::uint8_t>((quality_bad ? 0x02 : 0) | (failed ? 0x04 : 0));
  std::uint32_t bits = 0;
  switch (type) {
    case FixType::kInt16: bits = static_cast<std::uint16_t>(static_cast<std::int16_t>(std::lround(value / scale))); break;
    case FixType::kUint16: bits = static_cast<std::uint16_t>(std::lround(value / scale)); break;
    case FixType::kInt32: bits = static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(value / scale))); break;
    case FixType::kFloat: bits = std::bit_cast<std::uint32_t>(static_cast<float>(value)); break;
  }
  const int n = size_of(type);
  for (int i = 0; i < n; ++i) f.data[static_cast<std::size_t>(3 + i)] = static_cast<std::uint8_t>(bits >> (8 * i));
  f.dlc = static_cast<std::uint8_t>(3 + n);
  return f;
}

}  // namespace svs::datalink
