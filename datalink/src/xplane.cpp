#include "svs/datalink/xplane.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <string>

#include "bytes.h"
#include "xplane_packet.h"

namespace svs::datalink {

using namespace detail;

namespace {

constexpr std::size_t kRecord = 36;
constexpr float kUnused = -999.0f;

// A slot the display reads. A NaN/Inf is returned as it is (Ingest publishes
// that value invalid): one bad field does not take down the datagram.
void take(XPlaneData& x, std::optional<double>& out, float v) {
  if (v == kUnused) return;
  out = static_cast<double>(v);
  if (!std::isfinite(v)) ++x.non_finite_fields;
}

}  // namespace

Decoded<XPlaneData> xplane_decode(std::span<const std::uint8_t> d) {
  const auto records = xplane_items(d, "DATA", kRecord, "x-plane");
  if (!records) return records.error();
  if (*records > 140) return decode_failure(DecodeError::kTooLong, "x-plane: more than 140 records");
  XPlaneData x;
  for (std::size_t off = kXPlaneHeader; off < d.size(); off += kRecord) {
    const std::int32_t index = static_cast<std::int32_t>(le32(&d[off]));
    std::array<float, 8> v{};
    for (std::size_t i = 0; i < 8; ++i) v[i] = f32(le32(&d[off + 4 + 4 * i]));
    ++x.records;
    switch (index) {
      case 3: take(x, x.ias_kt, v[0]); take(x, x.tas_kt, v[2]); take(x, x.ground_speed_kt, v[3]); break;
      case 4: take(x, x.vertical_speed_fpm, v[2]); break;
      case 17: take(x, x.pitch_deg, v[0]); take(x, x.roll_deg, v[1]); take(x, x.heading_true_deg, v[2]); break;
      case 18: take(x, x.aoa_deg, v[0]); take(x, x.sideslip_deg, v[1]); take(x, x.track_deg, v[2]); break;
      case 20: take(x, x.lat_deg, v[0]); take(x, x.lon_deg, v[1]); take(x, x.alt_ft_msl, v[2]); take(x, x.alt_ft_agl, v[3]); break;
      default:
        if (index < 0 || index > 255) return decode_failure(DecodeError::kOutOfRange, "x-plane: record index " + std::to_string(index));
        ++x.ignored_records;
        break;
    }
  }
  return x;
}

std::vector<std::uint8_t> xplane_encode(std::span<const XPlaneRecord> records) {
  std::vector<std::uint8_t> out{'D', 'A', 'T', 'A', '*'};
  for (const XPlaneRecord& r : records) {
    put_le32(out, static_cast<std::uint32_t>(r.index));
    for (float f : r.values) put_le32(out, std::bit_cast<std::uint32_t>(f));
  }
  return out;
}

}  // namespace svs::datalink
