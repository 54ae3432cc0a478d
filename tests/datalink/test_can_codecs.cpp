#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "svs/datalink/canaerospace.h"
#include "svs/datalink/canfix.h"

using namespace svs::datalink;

namespace {
CanFrame frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  f.dlc = static_cast<std::uint8_t>(bytes.size());
  std::size_t i = 0;
  for (auto b : bytes) f.data[i++] = b;
  return f;
}
}  // namespace

TEST(CanAerospace, DecodesBodyPitchFloatFromKnownBytes) {
  // id 311, node 0x0A, FLOAT, service 0, message code 7, 2.5f = 0x40200000 big-endian.
  auto m = canas_decode(frame(311, {0x0A, 0x02, 0x00, 0x07, 0x40, 0x20, 0x00, 0x00}));
  ASSERT_TRUE(m.ok()) << m.error().detail;
  EXPECT_EQ(m->node_id, 0x0A);
  EXPECT_EQ(m->message_code, 7);
  EXPECT_EQ(m->value_id, ValueId::kPitch);
  EXPECT_DOUBLE_EQ(*m->value, 2.5);
}

TEST(CanAerospace, ConvertsSiUnitsToOurs) {
  // 320 baro-corrected altitude 1000 m -> 3280.84 ft; 315 IAS 50 m/s -> 97.19 kt; 314 1 m/s -> 196.85 fpm.
  auto alt = canas_decode(canas_encode_float(320, 1, 0, 1000.0 / 0.3048));
  ASSERT_TRUE(alt.ok());
  EXPECT_NEAR(*alt->value, 3280.84, 0.01);
  auto raw = canas_decode(frame(315, {1, 2, 0, 0, 0x42, 0x48, 0x00, 0x00}));  // 50.0f
  ASSERT_TRUE(raw.ok());
  EXPECT_NEAR(*raw->value, 97.192, 0.001);
  auto vs = canas_decode(frame(314, {1, 2, 0, 0, 0x3F, 0x80, 0x00, 0x00}));  // 1.0f
  EXPECT_NEAR(*vs->value, 196.85, 0.01);
}

TEST(CanAerospace, AcceptsEveryRequiredNormalOperationId) {
  for (int i : {311, 312, 313, 314, 315, 316, 319, 320, 321, 322, 328, 1036, 1037, 1038, 1039, 1040, 1070}) {
    const auto id = static_cast<std::uint16_t>(i);
    EXPECT_TRUE(canas_value_for_id(id).has_value()) << id;
    EXPECT_TRUE(canas_decode(canas_encode_float(id, 1, 0, 10.0)).ok()) << id;
  }
}

TEST(CanAerospace, DecodesIntegerDataTypes) {
  auto s = canas_decode(frame(321, {1, 0x06, 0, 0, 0xFF, 0xF6}));  // SHORT -10
  ASSERT_TRUE(s.ok());
  EXPECT_DOUBLE_EQ(*s->value, -10.0);
  auto l = canas_decode(frame(1040, {1, 0x03, 0, 0, 0x00, 0x00, 0x01, 0x00}));  // LONG 256
  EXPECT_DOUBLE_EQ(*l->value, 256.0);
  auto c = canas_decode(frame(312, {1, 0x0A, 0, 0, 200}));  // UCHAR
  EXPECT_DOUBLE_EQ(*c->value, 200.0);
}

TEST(CanAerospace, NoDataCarriesNoValue) {
  auto m = canas_decode(frame(311, {1, 0x00, 0, 0}));
  ASSERT_TRUE(m.ok());
  EXPECT_FALSE(m->value.has_value());
}

TEST(CanAerospace, RejectsMalformedFrames) {
  EXPECT_EQ(canas_decode(frame(311, {1, 2, 0})).error().kind, DecodeError::kTooShort);
  EXPECT_EQ(canas_decode(frame(311, {1, 2, 0, 0, 0x40, 0x20})).error().kind, DecodeError::kBadLength);  // FLOAT in 2 bytes
  EXPECT_EQ(canas_decode(frame(311, {1, 0x06, 0, 0, 0x40, 0x20, 0, 0})).error().kind, DecodeError::kBadLength);
  EXPECT_EQ(canas_decode(frame(999, {1, 2, 0, 0, 0, 0, 0, 0})).error().kind, DecodeError::kUnknownId);
  EXPECT_EQ(canas_decode(frame(311, {1, 0x1E, 0, 0, 0, 0, 0, 0})).error().kind, DecodeError::kBadDataType);
  auto ext = frame(311, {1, 2, 0, 0, 0, 0, 0, 0});
  ext.extended = true;
  EXPECT_EQ(canas_decode(ext).error().kind, DecodeError::kUnsupported);
  auto bad_dlc = frame(311, {1, 2, 0, 0, 0, 0, 0, 0});
  bad_dlc.dlc = 9;
  EXPECT_EQ(canas_decode(bad_dlc).error().kind, DecodeError::kBadLength);
}

TEST(CanAerospace, RejectsNanAndInfinityPayloads) {
  EXPECT_EQ(canas_decode(frame(311, {1, 2, 0, 0, 0x7F, 0xC0, 0x00, 0x00})).error().kind, DecodeError::kNonFinite);
  EXPECT_EQ(canas_decode(frame(311, {1, 2, 0, 0, 0x7F, 0x80, 0x00, 0x00})).error().kind, DecodeError::kNonFinite);
  EXPECT_EQ(canas_decode(frame(311, {1, 2, 0, 0, 0xFF, 0x80, 0x00, 0x00})).error().kind, DecodeError::kNonFinite);
}

TEST(CanAerospace, MessageCodeDetectsGapsRepeatsAndWraps) {
  CanasSequence seq;
  EXPECT_EQ(seq.update(311, 254).gap, 0u);
  EXPECT_EQ(seq.update(311, 255).gap, 0u);
  EXPECT_EQ(seq.update(311, 0).gap, 0u);  // wraps
  EXPECT_TRUE(seq.update(311, 0).repeat);
  EXPECT_EQ(seq.update(311, 4).gap, 3u);  // 1, 2, 3 missing
  EXPECT_EQ(seq.update(312, 9).gap, 0u);  // per id
}

TEST(CanFix, DecodesPitchFromKnownBytes) {
  // id 384, node 0x20, index 0, fcb 0, -5.25 deg = -525 = 0xFDF3 little-endian.
  auto p = canfix_decode(frame(384, {0x20, 0x00, 0x00, 0xF3, 0xFD}));
  ASSERT_TRUE(p.ok()) << p.error().detail;
  EXPECT_EQ(p->value_id, ValueId::kPitch);
  EXPECT_DOUBLE_EQ(p->value, -5.25);
  EXPECT_EQ(p->quality(), svs::datalink::Quality::kValid);
}

TEST(CanFix, RoundTripsEveryAcceptedParameter) {
  const std::pair<std::uint16_t, double> cases[] = {{384, 3.5}, {385, -30.0}, {386, 6.2}, {387, 120.5}, {388, 6500},
                                                    {389, 271.3}, {390, -700}, {451, 47.25}, {452, -122.5},
                                                    {453, 140.2}, {454, 359.9}};
  for (auto [id, v] : cases) {
    auto p = canfix_decode(canfix_encode(id, 1, v));
    ASSERT_TRUE(p.ok()) << id;
    EXPECT_NEAR(p->value, v, 1e-4) << id;
  }
}

TEST(CanFix, MapsQualityAndFailureBitsToOurQuality) {
  EXPECT_EQ(canfix_decode(canfix_encode(385, 1, 2.0, true, false))->quality(), svs::datalink::Quality::kInvalid);
  EXPECT_EQ(canfix_decode(canfix_encode(385, 1, 2.0, false, true))->quality(), svs::datalink::Quality::kFailed);
  EXPECT_EQ(canfix_decode(canfix_encode(385, 1, 2.0, true, true))->quality(), svs::datalink::Quality::kFailed);
}

TEST(CanFix, RejectsMalformedFrames) {
  EXPECT_EQ(canfix_decode(frame(384, {0x20, 0, 0, 0xF3})).error().kind, DecodeError::kTooShort);
  EXPECT_EQ(canfix_decode(frame(384, {0x20, 0, 0, 0xF3, 0xFD, 0})).error().kind, DecodeError::kTooLong);
  EXPECT_EQ(canfix_decode(frame(300, {0x20, 0, 0, 0, 0})).error().kind, DecodeError::kUnknownId);
  EXPECT_EQ(canfix_decode(frame(384, {0x20, 0, 0x10, 0, 0})).error().kind, DecodeError::kUnsupported);  // meta data
  EXPECT_EQ(canfix_decode(frame(451, {1, 0, 0, 0x00, 0x00, 0xC0, 0x7F})).error().kind, DecodeError::kNonFinite);
  EXPECT_EQ(canfix_decode(frame(451, {1, 0, 0, 0x00, 0x00, 0x80, 0xFF})).error().kind, DecodeError::kNonFinite);
}
