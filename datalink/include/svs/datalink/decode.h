// svs/datalink/decode.h — what a decoder returns: the typed message, or a
// typed error naming what was wrong with the bytes. Decoders are pure
// functions (bytes in, value out); they never throw and never crash on input.
#pragma once

#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <variant>

#include "svs/core/result.h"

namespace svs::datalink {

enum class DecodeError : std::uint8_t {
  kTooShort,      // fewer bytes than the message type needs
  kTooLong,       // more bytes than the message type allows
  kBadLength,     // a length field / DLC disagrees with the data type or payload
  kBadFraming,    // missing or misplaced frame delimiters
  kBadStuffing,   // an escape byte at the end, or escaping a byte that needs none
  kBadCrc,        // checksum mismatch
  kUnknownId,     // message / parameter id we do not accept
  kBadDataType,   // data type field not valid for this id
  kNonFinite,     // NaN or infinity where a number is required
  kOutOfRange,    // a field outside what the format allows
  kBadMagic,      // wrong protocol marker
  kBadVersion,    // protocol version we do not speak
  kBadText,       // ASCII protocol: not a number, wrong field count
  kUnsupported,   // well-formed but not something we handle (e.g. segmented APDU)
};
inline constexpr std::size_t kDecodeErrorCount = 14;

const char* to_string(DecodeError e) noexcept;

struct DecodeFailure {
  DecodeError kind = DecodeError::kTooShort;
  std::string detail;  // one line: which field, what value
};

inline DecodeFailure decode_failure(DecodeError kind, std::string detail) {
  return DecodeFailure{kind, std::move(detail)};
}

// Result<T> of svs/core with a typed decode error.
template <typename T>
using Decoded = Result<T, DecodeFailure>;

}  // namespace svs::datalink
