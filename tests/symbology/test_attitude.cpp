#include <gtest/gtest.h>

#include <cmath>

#include "svs/symbology/attitude.h"

using namespace svs::symbology;

namespace {
AttitudeView view_at(double pitch, double roll) {
  AttitudeView v;
  v.pitch_deg = pitch;
  v.roll_deg = roll;
  v.pixels_per_radian = 803.6;
  return v;
}
}  // namespace

TEST(Attitude, HorizonSitsAboveCentreWhenNoseIsDown) {
  const AttitudeView v = view_at(-5.0, 0.0);
  const Point p = ladder_point(v, 0.0, 0.0);
  EXPECT_NEAR(p.x, 512.0f, 1e-3);
  EXPECT_NEAR(p.y, 384.0 - 803.6 * std::tan(5.0 * M_PI / 180.0), 1e-3);  // conformal: K·tan(5°) above
}

TEST(Attitude, RightRollRaisesTheHorizonsRightEnd) {
  const AttitudeView v = view_at(0.0, 20.0);
  const Point left = ladder_point(v, 0.0, -100.0);
  const Point right = ladder_point(v, 0.0, 100.0);
  EXPECT_LT(right.y, left.y);
  EXPECT_NEAR(std::atan2(left.y - right.y, right.x - left.x) * 180.0 / M_PI, 20.0, 1e-3);
}

TEST(Attitude, LadderHasFiveDegreeLinesAroundCurrentPitch) {
  const Overlay o = make_attitude_overlay(view_at(0.0, 0.0));
  ASSERT_EQ(o.groups.size(), 3u);        // horizon, ladder, aircraft reference
  EXPECT_EQ(o.groups[0].segments.size(), 1u);
  // ±5..±30 in 5° steps = 12 lines, each two halves with a tick: 4 segments.
  EXPECT_EQ(o.groups[1].segments.size(), 12u * 4u);
}

TEST(Attitude, FailedAttitudeRemovesHorizonAndShowsRedCross) {
  AttitudeView v = view_at(3.0, 4.0);
  v.attitude_valid = false;
  const Overlay o = make_attitude_overlay(v);
  ASSERT_EQ(o.groups.size(), 1u);
  EXPECT_EQ(o.groups[0].segments.size(), 2u);
  EXPECT_GT(o.groups[0].rgba[0], 0.9f);
  EXPECT_LT(o.groups[0].rgba[1], 0.3f);
}
