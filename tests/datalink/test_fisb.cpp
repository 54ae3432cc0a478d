#include <gtest/gtest.h>

#include <zlib.h>

#include <cstdio>
#include <map>
#include <string>

#include "svs/datalink/fisb.h"
#include "svs/datalink/gdl90.h"
#include "test_data.h"

using namespace svs::datalink;

namespace {
std::vector<std::string> read_gz_lines(const std::string& path) {
  std::vector<std::string> lines;
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return lines;
  char buf[8192];
  while (gzgets(f, buf, sizeof buf)) lines.emplace_back(buf);
  gzclose(f);
  return lines;
}
}  // namespace

TEST(Fisb, ParsesDump978Lines) {
  auto up = dump978_parse_line("+00a66ef1;rs=3;\n");
  ASSERT_TRUE(up.ok());
  EXPECT_TRUE(up->uplink);
  EXPECT_EQ(up->bytes, (std::vector<std::uint8_t>{0x00, 0xA6, 0x6E, 0xF1}));
  EXPECT_EQ(dump978_parse_line("*00;").error().kind, DecodeError::kBadText);
  EXPECT_EQ(dump978_parse_line("+0g;").error().kind, DecodeError::kBadText);
  EXPECT_EQ(dump978_parse_line("+000").error().kind, DecodeError::kBadText);
  EXPECT_EQ(dump978_parse_line("+abc;").error().kind, DecodeError::kBadText);
}

TEST(Fisb, DecodesRunLengthNexradBlock) {
  // Hand-built APDU: product 63, t_opt 0, 12:34; block 0x012345, scale 0, RLE:
  // runs of 32 (the longest a byte holds): 64 x intensity 0, then 64 x intensity 3.
  std::vector<std::uint8_t> apdu{0x00, 63 << 2, (12 << 2) | (34 >> 4), (34 & 0xF) << 4,
                                 0x81, 0x23, 0x45, (31 << 3) | 0, (31 << 3) | 0, (31 << 3) | 3, (31 << 3) | 3};
  auto a = fisb_decode_apdu(apdu);
  ASSERT_TRUE(a.ok()) << a.error().detail;
  EXPECT_EQ(a->product_id, 63);
  EXPECT_EQ(a->hours, 12);
  EXPECT_EQ(a->minutes, 34);
  auto b = nexrad_decode_block(*a);
  ASSERT_TRUE(b.ok()) << b.error().detail;
  EXPECT_TRUE(b->run_length);
  EXPECT_EQ(b->block_number, 0x012345u);
  EXPECT_EQ(b->bins[0], 0);
  EXPECT_EQ(b->bins[127], 3);
  // 0x12345 = 74565: ring 165 -> south edge 11.0 deg, column 315 -> 252 deg = -108 deg.
  EXPECT_NEAR(b->north_lat_deg, 165 * 4.0 / 60.0 + 4.0 / 60.0, 1e-9);
  EXPECT_NEAR(b->west_lon_deg, 315 * 0.8 - 360.0, 1e-9);
}

TEST(Fisb, RejectsRunLengthDataNotCovering128Bins) {
  std::vector<std::uint8_t> apdu{0x00, 63 << 2, 0, 0, 0x80, 0x00, 0x01, (31 << 3)};
  auto a = fisb_decode_apdu(apdu);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(nexrad_decode_block(*a).error().kind, DecodeError::kTooShort);
  apdu.insert(apdu.end(), {(31 << 3), (31 << 3), (31 << 3), (1 << 3)});
  a = fisb_decode_apdu(apdu);
  EXPECT_EQ(nexrad_decode_block(*a).error().kind, DecodeError::kTooLong);
}

TEST(Fisb, RejectsShortUplinkAndOverrunningInfoFrame) {
  std::vector<std::uint8_t> p(431, 0);
  EXPECT_EQ(uat_decode_uplink(p).error().kind, DecodeError::kTooShort);
  p.resize(432, 0);
  p[6] = 0x20;              // application data valid
  p[8] = 0xFF; p[9] = 0x80;  // frame length 511
  EXPECT_EQ(uat_decode_uplink(p).error().kind, DecodeError::kBadLength);
}

TEST(Fisb, DecodesNexradBlocksOfTheDump978Sample) {
  SVS_REQUIRE_SHARED_FILE("weather/fisb/dump978_sample-data.txt.gz");
  const auto lines = read_gz_lines(svs::test::shared_file("weather/fisb/dump978_sample-data.txt.gz"));
  ASSERT_FALSE(lines.empty());
  std::size_t uplinks = 0, errors = 0, blocks = 0, rle = 0, empty = 0, regional = 0, conus = 0, fisb = 0, segmented = 0, empty_covered = 0;
  for (const auto& line : lines) {
    auto l = dump978_parse_line(line);
    ASSERT_TRUE(l.ok()) << l.error().detail;
    if (!l->uplink) continue;
    ++uplinks;
    // Through GDL90 as a receiver would send it: message 0x07 framed, unframed, decoded.
    Gdl90Uplink u;
    ASSERT_EQ(l->bytes.size(), u.payload.size());
    std::copy(l->bytes.begin(), l->bytes.end(), u.payload.begin());
    auto msg = gdl90_decode_message(*gdl90_unframe(gdl90_split(gdl90_frame(gdl90_encode_uplink(u)))[0].bytes));
    ASSERT_TRUE(msg.ok());
    auto n = uat_uplink_nexrad(std::get<Gdl90Uplink>(*msg).payload);
    if (!n) { ++errors; continue; }
    fisb += n->fisb_frames;
    segmented += n->skipped_segmented;
    for (const auto& b : n->blocks) {
      ++blocks;
      (b.run_length ? rle : empty)++;
      empty_covered += b.empty_blocks.size();
      (b.product_id == 63 ? regional : conus)++;
      EXPECT_LE(b.north_lat_deg, 90.0);
      EXPECT_GE(b.west_lon_deg, -180.0);
    }
  }
  std::printf("dump978 sample: %zu uplinks, %zu FIS-B APDUs, %zu NEXRAD blocks (%zu run-length, %zu empty; "
              "%zu regional, %zu CONUS; %zu empty blocks covered), %zu segmented skipped, %zu uplinks with errors\n",
              uplinks, fisb, blocks, rle, empty, regional, conus, empty_covered, segmented, errors);
  RecordProperty("nexrad_blocks", static_cast<int>(blocks));
  EXPECT_EQ(uplinks, 704u);
  EXPECT_EQ(errors, 0u);
  // Cross-checked with an independent Python reading of the same file.
  EXPECT_EQ(blocks, 200u);
  EXPECT_EQ(empty_covered, 1342u);
}

namespace svs::datalink {
namespace {

// The ground station's side against the receiver's: a block encoded, packed
// into uplinks and written as dump978 lines decodes to the same block.
TEST(FisbEncode, BlocksRoundTripThroughUplinksAndDump978Lines) {
  std::vector<NexradBlock> sent;
  std::vector<std::vector<std::uint8_t>> apdus;
  for (int k = 0; k < 40; ++k) {  // more than one uplink holds
    auto b = nexrad_block_at(22.05 + 0.07 * (k / 8), -159.9 + 0.8 * (k % 8));
    ASSERT_TRUE(b);
    b->hours = 7;
    b->minutes = 10;
    for (std::size_t i = 0; i < b->bins.size(); ++i) b->bins[i] = static_cast<std::uint8_t>((i * 7 + static_cast<std::size_t>(k)) / 9 % 8);
    sent.push_back(*b);
    apdus.push_back(nexrad_encode_apdu(*b));
  }
  const auto uplinks = uat_encode_uplinks(22.1, -159.5, apdus);
  ASSERT_GT(uplinks.size(), 1u);
  std::vector<NexradBlock> got;
  for (const auto& payload : uplinks) {
    ASSERT_EQ(payload.size(), kUatUplinkPayloadBytes);
    const auto line = dump978_parse_line(dump978_format_line(payload, 12.5));
    ASSERT_TRUE(line) << line.error().detail;
    ASSERT_TRUE(line->uplink);
    const auto up = uat_decode_uplink(line->bytes);
    ASSERT_TRUE(up) << up.error().detail;
    EXPECT_NEAR(up->station_lat_deg, 22.1, 1e-4);
    EXPECT_NEAR(up->station_lon_deg, -159.5, 1e-4);
    EXPECT_TRUE(up->position_valid && up->app_data_valid);
    const auto nexrad = uat_uplink_nexrad(line->bytes);
    ASSERT_TRUE(nexrad) << nexrad.error().detail;
    got.insert(got.end(), nexrad->blocks.begin(), nexrad->blocks.end());
  }
  ASSERT_EQ(got.size(), sent.size());
  for (std::size_t k = 0; k < sent.size(); ++k) {
    EXPECT_EQ(got[k].block_number, sent[k].block_number);
    EXPECT_EQ(got[k].bins, sent[k].bins) << k;
    EXPECT_TRUE(got[k].run_length);
    EXPECT_EQ(got[k].hours, 7);
    EXPECT_EQ(got[k].minutes, 10);
    EXPECT_DOUBLE_EQ(got[k].north_lat_deg, sent[k].north_lat_deg);
    EXPECT_DOUBLE_EQ(got[k].west_lon_deg, sent[k].west_lon_deg);
  }
  // The block holds its point; the southern hemisphere and the polar rows are not served.
  const auto kauai = nexrad_block_at(22.1, -159.5);
  ASSERT_TRUE(kauai);
  EXPECT_LE(kauai->north_lat_deg - kauai->lat_size_deg, 22.1);
  EXPECT_GT(kauai->north_lat_deg, 22.1);
  EXPECT_LE(kauai->west_lon_deg, -159.5);
  EXPECT_GT(kauai->west_lon_deg + kauai->lon_size_deg, -159.5);
  EXPECT_FALSE(nexrad_block_at(-10.0, 0.0));
  EXPECT_FALSE(nexrad_block_at(65.0, 0.0));
}

}  // namespace
}  // namespace svs::datalink
