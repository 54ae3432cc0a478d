// Private: the framing X-Plane's UDP packets share (DATA, RREF): a 4-byte
// magic, one byte X-Plane uses internally, then fixed-size items.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <string>

#include "svs/datalink/decode.h"

namespace svs::datalink::detail {

inline constexpr std::size_t kXPlaneHeader = 5;

// The number of items, or why the packet is not one: too_short (no header or
// no items), bad_magic, bad_length (not a whole number of items).
inline Decoded<std::size_t> xplane_items(std::span<const std::uint8_t> d, const char (&magic)[5], std::size_t item_bytes,
                                         const std::string& what) {
  if (d.size() < kXPlaneHeader) {
    return decode_failure(DecodeError::kTooShort, what + ": " + std::to_string(d.size()) + " bytes, header needs 5");
  }
  if (std::memcmp(d.data(), magic, 4) != 0) return decode_failure(DecodeError::kBadMagic, what + ": not a " + magic + " packet");
  const std::size_t body = d.size() - kXPlaneHeader;
  if (body == 0) return decode_failure(DecodeError::kTooShort, what + ": " + magic + " packet without items");
  if (body % item_bytes != 0) {
    return decode_failure(DecodeError::kBadLength, what + ": " + std::to_string(body) + " item bytes, not a multiple of " +
                                                       std::to_string(item_bytes));
  }
  return body / item_bytes;
}

}  // namespace svs::datalink::detail
