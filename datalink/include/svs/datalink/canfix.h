// svs/datalink/canfix.h — CAN-FIX (Makerplane) parameter messages: 11-bit id
// = parameter; data byte 0 node, 1 index, 2 function code (bit0 annunciate,
// bit1 quality bad, bit2 failure, high nibble meta data), 3.. value
// little-endian scaled per parameter.
#pragma once

#include <cstdint>

#include "svs/datalink/can_frame.h"
#include "svs/datalink/decode.h"
#include "svs/datalink/ownship.h"
#include "svs/datalink/values.h"

namespace svs::datalink {

struct CanfixParameter {
  std::uint16_t parameter_id = 0;
  std::uint8_t node_id = 0;
  std::uint8_t index = 0;
  bool annunciate = false;
  bool quality_bad = false;
  bool failed = false;
  ValueId value_id = ValueId::kPitch;
  double value = 0.0;  // in our unit
  Quality quality() const { return failed ? Quality::kFailed : quality_bad ? Quality::kInvalid : Quality::kValid; }
};

Decoded<CanfixParameter> canfix_decode(const CanFrame& frame);

CanFrame canfix_encode(std::uint16_t parameter_id, std::uint8_t node_id, double value,
                       bool quality_bad = false, bool failed = false);

}  // namespace svs::datalink
