// svs/sim/nexrad_level3.h — NEXRAD Level III (WSR-88D RPG) product decoder,
// after the NWS ICD for the RPG to Class 1 User (2620001): an optional WMO
// text header, the Message Header Block (18 bytes), the Product Description
// Block (102 bytes), then the Product Symbology Block, bzip2-compressed where
// the description says so (products 94, 99, 153-165, ...). Radial images come
// from packet 16 (digital radial data array, one byte per bin) or packet AF1F
// (16-level run-length radials). Pure function of the bytes: every malformed
// input is a typed Level3Failure, never a crash (tests/fuzz/fuzz_nexrad.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "svs/core/result.h"

namespace svs::sim {

enum class Level3Error : std::uint8_t {
  kTruncated,               // the bytes end inside a block or packet
  kBadMessageHeader,        // message code, length or block count impossible
  kBadDivider,              // a block or layer divider is not -1
  kBadProductDescription,   // radar position, dates or elevation out of range
  kUnsupportedCompression,  // compression method other than none / bzip2
  kDecompression,           // bzip2 stream corrupt, or not the declared size
  kBadSymbologyBlock,       // block id, length or layer count inconsistent
  kUnsupportedPacket,       // no radial packet (16, AF1F) we decode in the product
  kBadPacket,               // packet header or radial values impossible
};
inline constexpr std::size_t kLevel3ErrorCount = 9;
const char* to_string(Level3Error e) noexcept;

struct Level3Failure {
  Level3Error kind = Level3Error::kTruncated;
  std::size_t offset = 0;  // byte offset in the (decompressed) data where it was found
  std::string detail;      // one line: which field, what value
};

template <typename T>
using Level3Result = Result<T, Level3Failure>;

struct Level3Radial {
  double start_angle_deg = 0.0;  // clockwise from true north
  double width_deg = 0.0;
  std::vector<std::uint8_t> levels;  // one data level per range bin
};

struct Level3Product {
  std::string wmo_header;  // e.g. "SDUS53 KLOT 150709 N0QLOT"; empty when absent
  // Message Header Block.
  std::int16_t message_code = 0;
  std::int64_t message_time_unix_s = 0;
  std::uint32_t message_length = 0;
  std::int16_t source_id = 0;
  // Product Description Block.
  double radar_lat_deg = 0.0, radar_lon_deg = 0.0;
  double radar_height_ft = 0.0;
  std::int16_t product_code = 0;
  std::int16_t operational_mode = 0;  // 0 maintenance, 1 clear air, 2 precipitation
  std::int16_t vcp = 0;
  std::int16_t sequence_number = 0;
  std::int16_t volume_scan_number = 0;
  std::int64_t volume_scan_time_unix_s = 0;
  std::int64_t generation_time_unix_s = 0;
  std::int16_t elevation_number = 0;
  double elevation_deg = 0.0;                 // from product-dependent halfword 30 (tenths of a degree)
  std::array<std::int16_t, 16> thresholds{};  // halfwords 31-46 (data level encoding)
  std::array<std::int16_t, 10> dependent{};   // p1..p10 (p1, p2 = hw 27-28, p3 = hw 30, p4..p10 = hw 47-53)
  std::uint8_t version = 0;
  bool compressed = false;                    // bzip2 (p8 = 1)
  std::uint32_t uncompressed_bytes = 0;       // p9..p10 when compressed
  // The radial image.
  std::uint16_t packet_code = 0;              // 16 or 0xAF1F
  int first_bin = 0;
  int bin_count = 0;
  double bin_km = 0.0;                        // range bin length (product table; see bin_km_from_table)
  bool bin_km_from_table = false;             // false: taken from the range scale factor (unknown product)
  std::vector<Level3Radial> radials;
  std::size_t ignored_packets = 0;            // packets of other kinds (text, symbols) skipped

  // Physical value of a data level for the products coded as minimum +
  // increment (94 and 153 reflectivity dBZ, 99 and 154 velocity m/s, ...):
  // nullopt for level 0 (below threshold), 1 (range folded / missing) and for
  // products coded otherwise (dual-pol, hydrometeor classes).
  std::optional<double> value(std::uint8_t level) const;
  // Range of bin i's centre, km.
  double bin_centre_km(int i) const { return (first_bin + i + 0.5) * bin_km; }
  // The radial covering an azimuth (deg, clockwise from north), or null.
  const Level3Radial* radial_at(double azimuth_deg) const;
};

// Decodes a whole product file's bytes. Decompressed data is capped at
// max_uncompressed_bytes (a hostile stream must not eat memory).
Level3Result<Level3Product> decode_level3(std::span<const std::uint8_t> bytes,
                                          std::size_t max_uncompressed_bytes = 16u << 20);

// Reads and decodes a file; the error names the file and the failure.
Result<Level3Product> read_level3_file(const std::string& path);

}  // namespace svs::sim
