#include <gtest/gtest.h>

#include <cmath>

#include "svs/sim/scripted_flight.h"

using namespace svs::sim;

namespace {
ScriptedFlightParams params() {
  ScriptedFlightParams p;
  p.start = {46.42, 7.87, 9500.0};
  p.start_heading_deg = 60.0;
  return p;
}
}  // namespace

TEST(ScriptedFlight, StartsAtTheStartPose) {
  ScriptedFlight f(params());
  const FlightState s = f.at(0.0);
  EXPECT_NEAR(s.position.lat_deg, 46.42, 1e-9);
  EXPECT_NEAR(s.position.lon_deg, 7.87, 1e-9);
  EXPECT_NEAR(s.position.altitude_ft_msl, 9500.0, 1e-9);
  EXPECT_NEAR(s.attitude.heading_deg, 60.0, 1e-9);
  EXPECT_NEAR(s.attitude.roll_deg, 0.0, 1e-9);
}

TEST(ScriptedFlight, IsDeterministicHoweverItIsSampled) {
  ScriptedFlight coarse(params()), fine(params());
  for (int i = 0; i <= 300; ++i) fine.at(i / 30.0);
  const FlightState a = coarse.at(10.0), b = fine.at(10.0);
  EXPECT_DOUBLE_EQ(a.position.lat_deg, b.position.lat_deg);
  EXPECT_DOUBLE_EQ(a.attitude.heading_deg, b.attitude.heading_deg);
  ScriptedFlight rewound(params());
  rewound.at(20.0);
  EXPECT_DOUBLE_EQ(rewound.at(10.0).position.lon_deg, a.position.lon_deg);
}

TEST(ScriptedFlight, CoversGroundAtItsSpeedAndTurnsWithBank) {
  ScriptedFlight f(params());
  const FlightState s = f.at(5.0);  // first half-cycle: banked right, heading increases
  EXPECT_GT(s.attitude.roll_deg, 5.0);
  EXPECT_GT(s.attitude.heading_deg, 60.0);
  // ~160 kt for 5 s is ~411 m; the turn shortens the chord only slightly.
  const double dlat_m = (s.position.lat_deg - 46.42) * 111200.0;
  const double dlon_m = (s.position.lon_deg - 7.87) * 111200.0 * std::cos(46.42 * M_PI / 180.0);
  EXPECT_NEAR(std::hypot(dlat_m, dlon_m), 411.0, 10.0);
  EXPECT_LT(std::abs(s.attitude.pitch_deg), 6.0);
}
