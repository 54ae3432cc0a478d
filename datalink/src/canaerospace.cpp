#include "svs/datalink/canaerospace.h"
#include "svs/core/units.h"

#include <bit>
#include <cmath>
#include <string>

#include "bytes.h"

namespace svs::datalink {

using namespace detail;

namespace {
constexpr double kKtPerMps = 3600.0 / units::kMetresPerNm;
constexpr double kFpmPerMps = 60.0 / units::kFeetToMetres;

struct CanasId {
  std::uint16_t id;
  ValueId value;
  double to_ours;  // multiply SI value by this
};

constexpr CanasId kIds[] = {
    {311, ValueId::kPitch, 1.0},
    {312, ValueId::kRoll, 1.0},
    {313, ValueId::kSideslip, 1.0},
    {314, ValueId::kVerticalSpeed, kFpmPerMps},
    {315, ValueId::kIndicatedAirspeed, kKtPerMps},
    {316, ValueId::kTrueAirspeed, kKtPerMps},
    {319, ValueId::kBaroSetting, 1.0},
    {320, ValueId::kAltitudeMsl, units::kMetresToFeet},
    {321, ValueId::kHeading, 1.0},
    {322, ValueId::kPressureAltitude, units::kMetresToFeet},
    {328, ValueId::kAngleOfAttack, 1.0},
    {1036, ValueId::kLatitude, 1.0},
    {1037, ValueId::kLongitude, 1.0},
    {1038, ValueId::kHeightEllipsoid, units::kMetresToFeet},
    {1039, ValueId::kGroundSpeed, kKtPerMps},
    {1040, ValueId::kTrack, 1.0},
    {1070, ValueId::kRadioHeight, units::kMetresToFeet},
};

const CanasId* find_id(std::uint16_t id) {
  for (const CanasId& c : kIds) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

// Payload bytes each accepted data type carries; -1 = not accepted.
int payload_size(CanasDataType t) {
  switch (t) {
    case CanasDataType::kNoData: return 0;
    case CanasDataType::kError:
    case CanasDataType::kFloat:
    case CanasDataType::kLong:
    case CanasDataType::kUlong: return 4;
    case CanasDataType::kShort:
    case CanasDataType::kUshort: return 2;
    case CanasDataType::kChar:
    case CanasDataType::kUchar: return 1;
    default: return -1;
  }
}

}  // namespace

std::optional<ValueId> canas_value_for_id(std::uint16_t message_id) noexcept {
  const CanasId* c = find_id(message_id);
  if (!c) return std::nullopt;
  return c->value;
}

Decoded<CanasMessage> canas_decode(const CanFrame& f) {
  const std::string where = "canaerospace id " + std::to_string(f.id);
  if (f.extended) return decode_failure(DecodeError::kUnsupported, where + ": 29-bit id (CANaerospace uses 11-bit)");
  if (f.remote) return decode_failure(DecodeError::kUnsupported, where + ": remote frame");
  if (f.dlc > 8) return decode_failure(DecodeError::kBadLength, where + ": dlc " + std::to_string(f.dlc));
  if (f.dlc < 4) return decode_failure(DecodeError::kTooShort, where + ": dlc " + std::to_string(f.dlc) + ", header needs 4");
  const CanasId* id = find_id(static_cast<std::uint16_t>(f.id));
  if (!id) return decode_failure(DecodeError::kUnknownId, where + ": not a message id we accept");
  CanasMessage m;
  m.message_id = id->id;
  m.value_id = id->value;
  m.node_id = f.data[0];
  m.data_type = static_cast<CanasDataType>(f.data[1]);
  m.service_code = f.data[2];
  m.message_code = f.data[3];
  const int size = payload_size(m.data_type);
  if (size < 0) return decode_failure(DecodeError::kBadDataType, where + ": data type " + std::to_string(f.data[1]));
  if (f.dlc - 4 != size) {
    return decode_failure(DecodeError::kBadLength, where + ": data type " + std::to_string(f.data[1]) + " needs dlc " +
                                                       std::to_string(4 + size) + ", got " + std::to_string(f.dlc));
  }
  const std::uint8_t* p = &f.data[4];
  double si = 0.0;
  switch (m.data_type) {
    case CanasDataType::kNoData:
    case CanasDataType::kError: return m;  // no value: the source has none / reports an error
    case CanasDataType::kFloat: si = f32(be32(p)); break;
    case CanasDataType::kLong: si = static_cast<std::int32_t>(be32(p)); break;
    case CanasDataType::kUlong: si = be32(p); break;
    case CanasDataType::kShort: si = static_cast<std::int16_t>(be16(p)); break;
    case CanasDataType::kUshort: si = be16(p); break;
    case CanasDataType::kChar: si = static_cast<std::int8_t>(p[0]); break;
    case CanasDataType::kUchar: si = p[0]; break;
    default: break;
  }
  if (!std::isfinite(si)) return decode_failure(DecodeError::kNonFinite, where + ": payload is not finite");
  m.value = si * id->to_ours;
  return m;
}

CanFrame canas_encode_float(std::uint16_t message_id, std::uint8_t node_id, std::uint8_t message_code, double value) {
  CanFrame f;
  f.id = message_id;
  f.dlc = 8;
  f.data[0] = node_id;
  f.data[1] = static_cast<std::uint8_t>(CanasDataType::kFloat);
  f.data[2] = 0;
  f.data[3] = message_code;
  const CanasId* id = find_id(message_id);
  const float si = static_cast<float>(id ? value / id->to_ours : value);
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(si);
  for (int i = 0; i < 4; ++i) f.data[static_cast<std::size_t>(4 + i)] = static_cast<std::uint8_t>(bits >> (24 - 8 * i));
  return f;
}

CanasSequence::Result CanasSequence::update(std::uint16_t message_id, std::uint8_t message_code) {
  Result r;
  std::int16_t& last = last_[message_id & 0x7FF];
  if (last >= 0) {
    const std::uint8_t expected = static_cast<std::uint8_t>(last + 1);
    if (message_code == static_cast<std::uint8_t>(last)) {
      r.repeat = true;
    } else if (message_code != expected) {
      r.gap = static_cast<std::uint8_t>(message_code - expected);
    }
  }
  last = message_code;
  return r;
}

}  // namespace svs::datalink
