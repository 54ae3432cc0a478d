#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "svs/datalink/flightgear.h"
#include "svs/datalink/xplane.h"

using namespace svs::datalink;

namespace {
std::span<const std::uint8_t> bytes(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}
XPlaneRecord rec(std::int32_t i, std::array<float, 8> v) { return XPlaneRecord{i, v}; }
constexpr float kU = -999.0f;
}  // namespace

TEST(XPlane, DecodesTheRecordsWeUse) {
  const XPlaneRecord r[] = {rec(3, {110.0f, 109.0f, 118.0f, 121.0f, kU, 126.0f, 135.0f, 139.0f}),
                            rec(4, {0.18f, kU, 520.0f, kU, 1.0f, 0.0f, 0.0f, kU}),
                            rec(17, {-2.5f, 15.0f, 87.0f, 92.0f, kU, kU, kU, kU}),
                            rec(18, {3.1f, 0.4f, 88.5f, -1.0f, kU, kU, kU, 0.2f}),
                            rec(20, {22.1f, -159.6f, 6000.0f, 5200.0f, 0.0f, 6010.0f, 22.0f, -160.0f}),
                            rec(13, {0, 0, 0, 0, 0, 0, 0, 0})};
  auto x = xplane_decode(xplane_encode(r));
  ASSERT_TRUE(x.ok()) << x.error().detail;
  EXPECT_DOUBLE_EQ(*x->ias_kt, 110.0);
  EXPECT_DOUBLE_EQ(*x->tas_kt, 118.0);
  EXPECT_DOUBLE_EQ(*x->ground_speed_kt, 121.0);
  EXPECT_DOUBLE_EQ(*x->vertical_speed_fpm, 520.0);
  EXPECT_DOUBLE_EQ(*x->pitch_deg, -2.5);
  EXPECT_DOUBLE_EQ(*x->roll_deg, 15.0);
  EXPECT_DOUBLE_EQ(*x->heading_true_deg, 87.0);
  EXPECT_NEAR(*x->aoa_deg, 3.1, 1e-6);
  EXPECT_NEAR(*x->lat_deg, 22.1, 1e-5);
  EXPECT_DOUBLE_EQ(*x->alt_ft_msl, 6000.0);
  EXPECT_EQ(x->records, 6u);
  EXPECT_EQ(x->ignored_records, 1u);
}

TEST(XPlane, DecodesKnownBytes) {
  // "DATA*" + index 17 + pitch 1.0f, roll -999 (unused), ...
  std::vector<std::uint8_t> d{'D', 'A', 'T', 'A', '*', 17, 0, 0, 0, 0x00, 0x00, 0x80, 0x3F};
  for (int i = 0; i < 7; ++i) d.insert(d.end(), {0x00, 0xC0, 0x79, 0xC4});  // -999.0f
  auto x = xplane_decode(d);
  ASSERT_TRUE(x.ok()) << x.error().detail;
  EXPECT_DOUBLE_EQ(*x->pitch_deg, 1.0);
  EXPECT_FALSE(x->roll_deg.has_value());
}

TEST(XPlane, RejectsMalformedPackets) {
  const XPlaneRecord r[] = {rec(17, {1, 2, 3, 4, 5, 6, 7, 8})};
  auto good = xplane_encode(r);
  EXPECT_EQ(xplane_decode(std::vector<std::uint8_t>{'D', 'A'}).error().kind, DecodeError::kTooShort);
  auto magic = good;
  magic[0] = 'X';
  EXPECT_EQ(xplane_decode(magic).error().kind, DecodeError::kBadMagic);
  auto trunc = good;
  trunc.pop_back();
  EXPECT_EQ(xplane_decode(trunc).error().kind, DecodeError::kBadLength);
  EXPECT_EQ(xplane_decode(std::vector<std::uint8_t>(good.begin(), good.begin() + 5)).error().kind, DecodeError::kTooShort);
  const XPlaneRecord neg[] = {rec(-5, {0, 0, 0, 0, 0, 0, 0, 0})};
  EXPECT_EQ(xplane_decode(xplane_encode(neg)).error().kind, DecodeError::kOutOfRange);
}

// Per-field validity: a NaN/Inf in a slot the display reads is returned as it
// is (Ingest publishes that value invalid), one in a slot it does not read is
// ignored; the datagram is not rejected for either.
TEST(XPlane, ReturnsNonFiniteFieldsAsTheyAre) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const XPlaneRecord r[] = {rec(17, {nan, 2, 3, 4, nan, 6, 7, 8}), rec(20, {22, inf, 3000, 500, 0, 0, 0, 0}),
                            rec(21, {nan, nan, nan, nan, nan, nan, nan, nan})};
  auto x = xplane_decode(xplane_encode(r));
  ASSERT_TRUE(x.ok()) << x.error().detail;
  EXPECT_EQ(x->non_finite_fields, 2u);  // pitch, longitude; slot 4 of 17 and index 21 are not read
  ASSERT_TRUE(x->pitch_deg);
  EXPECT_TRUE(std::isnan(*x->pitch_deg));
  EXPECT_DOUBLE_EQ(*x->roll_deg, 2.0);
  EXPECT_TRUE(std::isinf(*x->lon_deg));
  EXPECT_DOUBLE_EQ(*x->lat_deg, 22.0);
  EXPECT_EQ(x->ignored_records, 1u);
}

TEST(FlightGear, DecodesALineOfTheShippedProtocol) {
  auto f = flightgear_decode(bytes(
      "22.10000000,-159.60000000,6000.00,5200.0,-2.500,15.000,87.000,110.0,520.0,121.0,88.500,3.100,0.400,118.5,1013.25\n"));
  ASSERT_TRUE(f.ok()) << f.error().detail;
  EXPECT_DOUBLE_EQ(f->lat_deg, 22.1);
  EXPECT_DOUBLE_EQ(f->lon_deg, -159.6);
  EXPECT_DOUBLE_EQ(f->alt_ft_msl, 6000.0);
  EXPECT_DOUBLE_EQ(f->roll_deg, 15.0);
  EXPECT_DOUBLE_EQ(f->sideslip_deg, 0.4);
  EXPECT_DOUBLE_EQ(f->tas_kt, 118.5);
  EXPECT_DOUBLE_EQ(f->baro_hpa, 1013.25);
}

TEST(FlightGear, RoundTripsTheEncoder) {
  FlightGearData d{47.5, 8.5, 3000, 1500, 1, 2, 3, 100, -300, 105, 4, 5, 0.5, 104, 1009.5, 0};
  auto f = flightgear_decode(bytes(flightgear_encode(d)));
  ASSERT_TRUE(f.ok());
  EXPECT_DOUBLE_EQ(f->lat_deg, 47.5);
  EXPECT_DOUBLE_EQ(f->vertical_speed_fpm, -300.0);
  EXPECT_DOUBLE_EQ(f->tas_kt, 104.0);
  EXPECT_DOUBLE_EQ(f->baro_hpa, 1009.5);
}

TEST(FlightGear, PositionKeepsCentimetres) {
  // svs.xml sends position as double with 8 decimals (1e-8 deg = 1.1 mm);
  // the float it sent before was only good to ~1.5 m in longitude.
  FlightGearData d{};
  d.lat_deg = 22.0219876543;
  d.lon_deg = -159.7854321987;
  d.alt_ft_msl = 1234.5678;
  auto f = flightgear_decode(bytes(flightgear_encode(d)));
  ASSERT_TRUE(f.ok());
  EXPECT_NEAR(f->lat_deg, d.lat_deg, 1e-8);
  EXPECT_NEAR(f->lon_deg, d.lon_deg, 1e-8);
  EXPECT_NEAR(f->alt_ft_msl, d.alt_ft_msl, 0.01);
}

TEST(FlightGear, RejectsMalformedLines) {
  EXPECT_EQ(flightgear_decode(bytes("")).error().kind, DecodeError::kTooShort);
  EXPECT_EQ(flightgear_decode(bytes("1,2,3\n")).error().kind, DecodeError::kBadText);
  // The old 13-field line (before TAS and baro were added) is refused, not misread.
  EXPECT_EQ(flightgear_decode(bytes("1,2,3,4,5,6,7,8,9,10,11,12,13\n")).error().kind, DecodeError::kBadText);
  EXPECT_EQ(flightgear_decode(bytes("1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16\n")).error().kind, DecodeError::kBadText);
  EXPECT_EQ(flightgear_decode(bytes("1,2,x,4,5,6,7,8,9,10,11,12,13,14,15\n")).error().kind, DecodeError::kBadText);
  EXPECT_EQ(flightgear_decode(bytes("1,2,,4,5,6,7,8,9,10,11,12,13,14,15\n")).error().kind, DecodeError::kBadText);
  // nan/inf are numbers to the line format: returned as they are (per-field validity).
  const auto nan = flightgear_decode(bytes("1,2,nan,4,5,6,7,8,9,10,11,12,13,14,inf\n"));
  ASSERT_TRUE(nan.ok()) << nan.error().detail;
  EXPECT_EQ(nan->non_finite_fields, 2u);
  EXPECT_TRUE(std::isnan(nan->alt_ft_msl));
  EXPECT_TRUE(std::isinf(nan->baro_hpa));
  EXPECT_DOUBLE_EQ(nan->lat_deg, 1.0);
  EXPECT_EQ(flightgear_decode(bytes(std::string(2000, '1'))).error().kind, DecodeError::kTooLong);
}

namespace {
std::string read_text(const std::string& path) {
  std::string text;
  FILE* f = std::fopen(path.c_str(), "r");
  if (!f) return text;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  std::fclose(f);
  return text;
}
// The text of the first <tag>...</tag> in [from, to), or "" when absent.
std::string element(const std::string& text, const std::string& tag, std::size_t from, std::size_t to) {
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  const std::size_t b = text.find(open, from);
  if (b == std::string::npos || b >= to) return "";
  const std::size_t e = text.find(close, b);
  if (e == std::string::npos || e > to) return "";
  return text.substr(b + open.size(), e - b - open.size());
}
}  // namespace

TEST(FlightGear, ShippedProtocolFileDeclaresTheDecodedFieldsInOrder) {
  // sim/flightgear/svs.xml and the decoder must agree on every chunk's name and
  // order. (ctest FlightGear.ProtocolFileIsWellFormedXml parses the same file
  // with python3's expat, the parser family SimGear's property reader uses.)
  const std::string path = std::string(SVS_SOURCE_DIR) + "/sim/flightgear/svs.xml";
  const std::string text = read_text(path);
  ASSERT_FALSE(text.empty()) << path;
  std::vector<std::string> names, types;
  for (std::size_t p = text.find("<chunk>"); p != std::string::npos; p = text.find("<chunk>", p + 1)) {
    const std::size_t end = text.find("</chunk>", p);
    ASSERT_NE(end, std::string::npos);
    names.push_back(element(text, "name", p, end));
    types.push_back(element(text, "type", p, end));
    EXPECT_FALSE(element(text, "node", p, end).empty()) << names.back();
  }
  ASSERT_EQ(names.size(), kFlightGearFieldCount);
  for (std::size_t i = 0; i < kFlightGearFieldCount; ++i) EXPECT_EQ(names[i], kFlightGearFieldNames[i]) << "chunk " << i;
  // Position as double: a float longitude is only good to about 1.5 m.
  EXPECT_EQ(types[0], "double");
  EXPECT_EQ(types[1], "double");
  EXPECT_EQ(types[2], "double");
  EXPECT_NE(text.find("<var_separator>,</var_separator>"), std::string::npos);
  EXPECT_NE(text.find("<line_separator>newline</line_separator>"), std::string::npos);
  EXPECT_NE(text.find("<binary_mode>false</binary_mode>"), std::string::npos);
  // XML forbids "--" inside a comment; FlightGear 2020.3 refused the file for it.
  for (std::size_t c = text.find("<!--"); c != std::string::npos; c = text.find("<!--", c + 4)) {
    const std::size_t e = text.find("-->", c + 4);
    ASSERT_NE(e, std::string::npos);
    EXPECT_EQ(text.substr(c + 4, e - c - 4).find("--"), std::string::npos) << "a comment contains --";
  }
}
