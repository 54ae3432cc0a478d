#include <gtest/gtest.h>

#include <cmath>

#include "svs/display/atmosphere.h"

using namespace svs::display;

namespace {
constexpr int kE = AtmosphereLuts::kElevations;
constexpr int kD = AtmosphereLuts::kDistances;
float cell(const std::vector<float>& lut, int e, int d, int c) {
  return lut[(static_cast<std::size_t>(d) * kE + static_cast<std::size_t>(e)) * 4 + static_cast<std::size_t>(c)];
}
int horizontal() { return kE / 2; }  // the bin just above elevation 0
}  // namespace

TEST(Atmosphere, ElevationCoordinateRoundTrips) {
  for (double s : {-1.0, -0.3, -0.01, 0.0, 0.02, 0.5, 1.0}) {
    EXPECT_NEAR(sin_elevation_from_coord(elevation_coord(s)), s, 1e-12);
  }
}

TEST(Atmosphere, ShortRaysAreClearAndLongRaysHazy) {
  const AtmosphereLuts luts = build_atmosphere_luts({1500.0, 35.0, 2.0, 200000.0});
  const int e = horizontal();
  // The first bin is metres long: nearly no extinction, nearly no in-scattering.
  EXPECT_GT(cell(luts.transmittance, e, 0, 2), 0.999f);
  EXPECT_LT(cell(luts.inscatter, e, 0, 2), 1e-3f);
  // Transmittance falls and in-scattering grows with distance, blue most.
  for (int d = 1; d < kD; ++d) {
    EXPECT_LE(cell(luts.transmittance, e, d, 2), cell(luts.transmittance, e, d - 1, 2) + 1e-6f) << d;
    EXPECT_GE(cell(luts.inscatter, e, d, 2), cell(luts.inscatter, e, d - 1, 2) - 1e-6f) << d;
  }
  const int ten_km = static_cast<int>(std::sqrt(10000.0 / 200000.0) * kD);
  EXPECT_LT(cell(luts.transmittance, e, ten_km, 2), cell(luts.transmittance, e, ten_km, 0));  // blue scatters more
  EXPECT_GT(cell(luts.transmittance, e, ten_km, 1), 0.6f);  // 10 km is not a wall of haze
}

TEST(Atmosphere, ZenithSkyIsBlueAndHorizonBrighter) {
  const AtmosphereLuts luts = build_atmosphere_luts({1500.0, 35.0, 2.0, 200000.0});
  const std::size_t zenith = (AtmosphereLuts::kSkyElevations - 1) * 4;
  EXPECT_GT(luts.sky[zenith + 2], 2.0f * luts.sky[zenith + 0]);
  const std::size_t near_horizon = (AtmosphereLuts::kSkyElevations / 2 + 1) * 4;
  EXPECT_GT(luts.sky[near_horizon + 0], luts.sky[zenith + 0]);  // longer path, more light
}

TEST(Atmosphere, HigherEyeSeesLessHaze) {
  const AtmosphereLuts low = build_atmosphere_luts({300.0, 35.0, 2.0, 200000.0});
  const AtmosphereLuts high = build_atmosphere_luts({9000.0, 35.0, 2.0, 200000.0});
  const int e = horizontal();
  EXPECT_GT(cell(high.transmittance, e, kD / 2, 1), cell(low.transmittance, e, kD / 2, 1));
}
