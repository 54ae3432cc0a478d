// svs/datalink/canaerospace.h — CANaerospace (Stock Flight Systems, v1.7)
// normal-operation data: 11-bit CAN id = message id; data bytes 0..3 =
// node id, data type, service code, message code; bytes 4.. = payload,
// big-endian. Units on the wire are SI (m, m/s, deg, hPa).
#pragma once

#include <cstdint>
#include <optional>

#include "svs/datalink/can_frame.h"
#include "svs/datalink/decode.h"
#include "svs/datalink/values.h"

namespace svs::datalink {

enum class CanasDataType : std::uint8_t {
  kNoData = 0, kError = 1, kFloat = 2, kLong = 3, kUlong = 4, kBlong = 5,
  kShort = 6, kUshort = 7, kBshort = 8, kChar = 9, kUchar = 10, kBchar = 11,
};

struct CanasMessage {
  std::uint16_t message_id = 0;
  std::uint8_t node_id = 0;
  CanasDataType data_type = CanasDataType::kNoData;
  std::uint8_t service_code = 0;
  std::uint8_t message_code = 0;
  ValueId value_id = ValueId::kPitch;
  std::optional<double> value;  // in our unit (values.h); absent for NODATA / ERROR
};

// The ids we accept and what they carry (docs/protocols/canaerospace.md).
std::optional<ValueId> canas_value_for_id(std::uint16_t message_id) noexcept;

Decoded<CanasMessage> canas_decode(const CanFrame& frame);

// Encodes a FLOAT message; `value` in our unit, converted back to SI.
CanFrame canas_encode_float(std::uint16_t message_id, std::uint8_t node_id, std::uint8_t message_code,
                            double value);

// Message-code continuity per message id: normal-operation messages count
// 0..255 and wrap. Stateful but tiny; one per source.
class CanasSequence {
 public:
  struct Result { std::uint32_t gap = 0; bool repeat = false; };
  Result update(std::uint16_t message_id, std::uint8_t message_code);

 private:
  std::array<std::int16_t, 2048> last_{[] { std::array<std::int16_t, 2048> a{}; a.fill(-1); return a; }()};
};

}  // namespace svs::datalink
