// svs/datalink/xplane_rref.h — X-Plane 11/12 dataref subscription ("RREF").
// The display asks X-Plane (on its receive port, 49000) for each dataref it
// needs, at a rate, by an index of our choosing; X-Plane then sends, to the
// port the request came from, "RREF" + one byte + n x (int32 index, float32
// value), little-endian. So the user ticks no Data Output rows. X-Plane sends
// every dataref as float32: latitude/longitude are good to about 1 m.
// Per-field validity as for DATA (xplane.h): a NaN/Inf is returned as it is
// (Ingest publishes that value invalid); an index we did not subscribe is
// counted and skipped; only the datagram's structure rejects it as a whole.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "svs/datalink/decode.h"
#include "svs/datalink/values.h"

namespace svs::datalink {

inline constexpr std::uint16_t kXPlaneReceivePort = 49000;   // X-Plane's own UDP receive port
inline constexpr std::uint16_t kXPlaneRrefDefaultPort = 49010;  // ours, where the replies come back
inline constexpr std::int32_t kXPlaneRrefRateHz = 20;          // the rate every dataref is asked for
inline constexpr std::size_t kXPlaneRrefRequestBytes = 413;    // "RREF\0" + int32 + int32 + char[400]
inline constexpr std::size_t kXPlaneRrefPathBytes = 400;

// One dataref the display subscribes to: its index is its position in the
// table. The display's value is X-Plane's times `scale` (to our units).
// kRadioHeight is y_agl, published as a height above ground (no computed data
// above the radio altimeter's range, as for DATA).
struct XPlaneDataref {
  std::string_view path;
  ValueId value;
  double scale = 1.0;
};
std::span<const XPlaneDataref> xplane_rref_datarefs();

// A subscription request (frequency 0 cancels the index's subscription).
struct XPlaneRrefRequest {
  std::int32_t frequency_hz = 0;
  std::int32_t index = 0;
  std::string_view path;  // into the decoded datagram; < 400 bytes
};
std::array<std::uint8_t, kXPlaneRrefRequestBytes> xplane_rref_request(const XPlaneRrefRequest& r);
// What X-Plane does with a request: for the simulator side and the tests.
// Wrong size -> bad_length, magic -> bad_magic, no NUL in the path ->
// bad_text, negative frequency -> out_of_range.
Decoded<XPlaneRrefRequest> xplane_rref_request_decode(std::span<const std::uint8_t> datagram);
// One request per dataref of the table at this frequency (0: cancel them all).
std::vector<std::array<std::uint8_t, kXPlaneRrefRequestBytes>> xplane_rref_subscription(std::int32_t frequency_hz);

struct XPlaneRrefValue {
  std::int32_t index = 0;
  float value = 0.0f;
};

// A reply, mapped onto the display's values (scaled to our units).
struct XPlaneRrefData {
  std::array<std::optional<double>, kValueCount> values{};  // by ValueId
  std::uint32_t pairs = 0;
  std::uint32_t unknown_indices = 0;    // indices outside our table (counted as unknown_id)
  std::uint32_t non_finite_fields = 0;  // NaN/Inf values (returned as they are)
};
// Fewer than 5 bytes or no pairs -> too_short, wrong magic -> bad_magic,
// a body not a multiple of 8 -> bad_length.
Decoded<XPlaneRrefData> xplane_rref_decode(std::span<const std::uint8_t> datagram);
std::vector<std::uint8_t> xplane_rref_encode(std::span<const XPlaneRrefValue> values);

}  // namespace svs::datalink
