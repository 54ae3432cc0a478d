// The World Magnetic Model (WMM2025) against NOAA's published test values,
// and magnetic headings made true by Ingest.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "svs/datalink/gdl90.h"
#include "svs/datalink/ingest.h"
#include "svs/datalink/magnetic_model.h"

using namespace svs;
using namespace svs::datalink;

namespace {

struct TestValue {
  double year, height_km, lat_deg, lon_deg, d_deg, i_deg, x_nt, y_nt, z_nt;
};

// Rows of NOAA NCEI's WMM2025_TestValues.txt (shipped with the coefficients in
// WMM2025COF.zip; the WMM2025 report's test table): every epoch of the five
// years, both poles' surroundings, the blackout zone, sea level to 98 km. D and
// I are published to 0.01 deg, X, Y, Z to 1e-6 nT.
constexpr TestValue kNoaa[] = {
    {2025.0, 28, 89, -121, -99.77, 88.47, -255.388723, -1482.460628, 56194.288771},
    {2025.0, 48, 80, -96, -29.91, 87.77, 1875.982280, -1079.269389, 55623.044051},
    {2025.0, 54, 82, 87, 54.89, 87.68, 1324.336929, 1883.428620, 56740.772059},
    {2025.0, 65, 43, 93, 0.50, 64.10, 24299.852822, 210.517066, 50037.923998},
    {2025.0, 51, -33, 109, -5.49, -67.50, 21737.778822, -2090.274098, -52710.003920},
    {2025.0, 3, -50, -103, 27.96, -54.89, 19526.532799, 10362.990980, -31437.562789},
    {2025.0, 18, 0, 21, 1.29, -26.06, 29274.811882, 659.800118, -14316.722540},
    {2025.5, 69, 38, -144, 12.93, 56.97, 22510.804524, 5167.636206, 35525.990264},
    {2025.5, 50, -70, -133, 57.21, -71.94, 9021.847823, 14001.865232, -51084.838301},
    {2025.5, 44, 33, -118, 11.10, 57.89, 23235.835850, 4558.379362, 37727.715752},
    {2026.0, 83, 86, -46, -30.61, 86.84, 2582.099403, -1527.839829, 54279.308437},
    {2026.0, 82, -64, 87, -81.74, -75.40, 2007.074870, -13829.362571, -53663.514288},
    {2026.5, 14, 0, 80, -3.10, -17.15, 39431.415992, -2133.456168, -12188.838466},
    {2026.5, 12, -79, 115, -137.58, -77.37, -9613.650418, -8785.714482, -58104.306533},
    {2027.0, 67, 72, -115, 13.73, 84.84, 4883.287833, 1192.857435, 55689.615237},
    {2027.0, 54, 54, 178, 0.63, 65.46, 20615.871559, 225.041793, 45149.631876},
    {2027.5, 98, -5, 159, 7.79, -23.22, 33544.960996, 4589.735713, -14525.780052},
    {2027.5, 0, -13, -59, -17.49, -15.26, 21365.849306, -6732.560620, -6112.313520},
    {2027.5, 72, -87, 38, -65.44, -70.97, 6926.051596, -15153.941754, -48295.635435},
    {2028.0, 75, 79, 125, -18.59, 87.42, 2447.595900, -823.235047, 57308.751756},
    {2028.0, 1, -76, -75, 29.87, -65.23, 16993.742946, 9761.147808, -42479.847250},
    {2028.5, 68, -58, 156, 41.57, -81.52, 6944.959164, 6159.591995, -62264.415929},
};

}  // namespace

TEST(MagneticModel, EmbeddedWmm2025Parses) {
  const MagneticModel& m = MagneticModel::wmm2025();
  EXPECT_EQ(m.name(), "WMM-2025");
  EXPECT_DOUBLE_EQ(m.epoch(), 2025.0);
}

TEST(MagneticModel, MatchesNoaasPublishedTestValues) {
  for (const TestValue& t : kNoaa) {
    const auto f = MagneticModel::wmm2025().field(t.lat_deg, t.lon_deg, t.height_km, t.year);
    ASSERT_TRUE(f) << f.error().message;
    const std::string where = std::to_string(t.year) + " " + std::to_string(t.lat_deg) + " " + std::to_string(t.lon_deg);
    // The declination to within 0.01 deg of the published (rounded) one, and
    // of the one the published components give (which is not rounded).
    EXPECT_NEAR(f->declination_deg, t.d_deg, 0.005 + 1e-9) << where;
    EXPECT_NEAR(f->declination_deg, std::atan2(t.y_nt, t.x_nt) * 180 / std::numbers::pi, 1e-4) << where;
    EXPECT_NEAR(f->inclination_deg, t.i_deg, 0.005 + 1e-9) << where;
    EXPECT_NEAR(f->north_nt, t.x_nt, 0.01) << where;
    EXPECT_NEAR(f->east_nt, t.y_nt, 0.01) << where;
    EXPECT_NEAR(f->down_nt, t.z_nt, 0.01) << where;
  }
}

TEST(MagneticModel, KauaiDeclinationIsAboutNineAndAHalfDegreesEast) {
  // Issue 16: a ForeFlight magnetic heading drawn as true was ~9.5 deg off here.
  const auto f = MagneticModel::wmm2025().field(22.05, -159.5, 0.0, 2026.0);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->declination_deg, 9.5, 0.5);
}

TEST(MagneticModel, RejectsWhatItCannotAnswer) {
  const MagneticModel& m = MagneticModel::wmm2025();
  EXPECT_EQ(m.field(90.0, 0.0, 0.0, 2026.0).error().code, ErrorCode::kRange);  // no declination at the pole
  EXPECT_EQ(m.field(std::nan(""), 0.0, 0.0, 2026.0).error().code, ErrorCode::kRange);
  EXPECT_EQ(m.field(22.0, -159.0, 900.0, 2026.0).error().code, ErrorCode::kRange);
  const auto expired = m.field(22.0, -159.0, 0.0, 2030.5);
  ASSERT_FALSE(expired);
  EXPECT_NE(expired.error().message.find("valid"), std::string::npos);
  EXPECT_FALSE(m.field(22.0, -159.0, 0.0, 2024.9));
}

TEST(MagneticModel, ParseNamesTheBadLine) {
  EXPECT_EQ(MagneticModel::parse("", "x.cof").error().code, ErrorCode::kFormat);
  const auto bad = MagneticModel::parse("2025.0 WMM-2025 11/13/2024\n  1  0  -29351.8  0.0  twelve  0.0\n", "x.cof");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("x.cof:2"), std::string::npos) << bad.error().message;
  const auto order = MagneticModel::parse("2025.0 WMM-2025\n 13 0 1 0 0 0\n", "x.cof");
  EXPECT_NE(order.error().message.find("outside"), std::string::npos);
  const auto missing = MagneticModel::parse("2025.0 WMM-2025\n 1 0 1 0 0 0\n9999\n", "x.cof");
  EXPECT_NE(missing.error().message.find("missing"), std::string::npos);
  const auto truncated = MagneticModel::parse("2025.0 WMM-2025\n 1 0 1 0 0 0\n", "x.cof");
  EXPECT_NE(truncated.error().message.find("truncated"), std::string::npos);
}

TEST(MagneticModel, DecimalYearCountsTheDaysIntoTheYear) {
  EXPECT_NEAR(decimal_year_from_unix(1767225600.0), 2026.0, 1e-12);  // 2026-01-01T00:00:00Z
  EXPECT_NEAR(decimal_year_from_unix(1782993600.0), 2026.5, 1e-9);   // 2026-07-02T12:00:00Z (365-day year)
  EXPECT_NEAR(decimal_year_from_unix(1719792000.0), 2024.0 + 182.0 / 366.0, 1e-9);  // 2024-07-01, a leap year
}

namespace {

std::vector<std::uint8_t> framed(const std::vector<std::uint8_t>& message) { return gdl90_frame(message); }

Gdl90Traffic kauai_ownship() {
  Gdl90Traffic o;
  o.ownship = true;
  o.lat_deg = 22.05;
  o.lon_deg = -159.5;
  o.nic = 8;
  o.pressure_altitude_ft = 3000;
  o.ground_speed_kt = 100;
  o.track_type = 1;
  o.track_deg = 80;
  return o;
}

}  // namespace

TEST(MagneticModel, ForeFlightMagneticHeadingIsPublishedTrue) {
  StateStore store;
  const SourceId src = store.add_source({"gdl90:4000", 10, 0.2, Protocol::kGdl90});
  Ingest in(store, Protocol::kGdl90, src);
  in.set_decimal_year(2026.0);
  ForeFlightAhrs a;
  a.roll_deg = 0;
  a.pitch_deg = 0;
  a.heading_deg = 70.0;
  a.heading_magnetic = true;
  const TimePoint t = Clock::now();
  in.datagram(framed(gdl90_encode_foreflight_ahrs(a)), t);  // no position yet: cannot be converted
  auto s = store.snapshot(t);
  EXPECT_EQ(s[ValueId::kHeading].quality, Quality::kInvalid);
  EXPECT_EQ(s.sources[src].counters.magnetic_unconverted, 1u);
  EXPECT_EQ(s[ValueId::kRoll].quality, Quality::kValid);

  in.datagram(framed(gdl90_encode_traffic(kauai_ownship())), t);
  in.datagram(framed(gdl90_encode_foreflight_ahrs(a)), t);
  s = store.snapshot(t);
  const double d = MagneticModel::wmm2025().field(22.05, -159.5, 3000 * 0.3048 / 1000, 2026.0)->declination_deg;
  EXPECT_EQ(s[ValueId::kHeading].quality, Quality::kValid);
  EXPECT_NEAR(s[ValueId::kHeading].value, 70.0 + d, 1e-4);  // the report quantises the position and altitude
  EXPECT_GT(d, 9.0);  // the ~9.5 deg the issue saw drawn wrong
  EXPECT_EQ(s.sources[src].counters.magnetic_unconverted, 1u);

  a.heading_magnetic = false;  // a true heading is published as sent
  in.datagram(framed(gdl90_encode_foreflight_ahrs(a)), t);
  EXPECT_NEAR(store.snapshot(t)[ValueId::kHeading].value, 70.0, 1e-9);
}

TEST(MagneticModel, Gdl90OwnshipHeadingTypesArePublishedAsHeadings) {
  StateStore store;
  const SourceId src = store.add_source({"gdl90:4000", 10, 0.2, Protocol::kGdl90});
  Ingest in(store, Protocol::kGdl90, src);
  in.set_decimal_year(2026.0);
  const TimePoint t = Clock::now();
  Gdl90Traffic o = kauai_ownship();
  o.track_type = 3;  // true heading
  o.track_deg = 45;
  in.datagram(framed(gdl90_encode_traffic(o)), t);
  EXPECT_NEAR(store.snapshot(t)[ValueId::kHeading].value, 45.0, 0.5);  // 360/256 deg resolution
  o.track_type = 2;  // magnetic heading
  in.datagram(framed(gdl90_encode_traffic(o)), t);
  const auto s = store.snapshot(t);
  EXPECT_NEAR(s[ValueId::kHeading].value, 45.0 + 9.5, 1.0);
  EXPECT_EQ(s.sources[src].counters.magnetic_unconverted, 0u);
}
