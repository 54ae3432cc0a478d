#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "svs/display/camera.h"

using namespace svs;
using namespace svs::display;
using svs::terrain::Geodetic;
using svs::terrain::LocalFrame;

namespace {
constexpr double kTol = 1e-9;
}

TEST(Camera, HeadingNinetyLooksEastAndLevel) {
  LocalFrame frame(Geodetic{22.1, -159.6, 0.0});
  Camera cam(frame, nullptr);
  cam.set_pose({22.1, -159.6, 6000.0, 90.0, 0.0, 0.0});
  EXPECT_NEAR(cam.forward_enu().x, 1.0, kTol);
  EXPECT_NEAR(cam.forward_enu().z, 0.0, kTol);
  EXPECT_NEAR(cam.up_enu().z, 1.0, kTol);
  EXPECT_NEAR(cam.right_enu().y, -1.0, kTol);  // right wing points south when heading east
  EXPECT_NEAR(cam.eye_enu().z, 6000.0 * 0.3048, 1e-6);
}

TEST(Camera, PitchDownAndRightRollFollowAviationSigns) {
  LocalFrame frame(Geodetic{0.0, 0.0, 0.0});
  Camera cam(frame, nullptr);
  cam.set_pose({0.0, 0.0, 1000.0, 0.0, -10.0, 0.0});
  EXPECT_NEAR(cam.forward_enu().z, -std::sin(glm::radians(10.0)), kTol);
  cam.set_pose({0.0, 0.0, 1000.0, 0.0, 0.0, 20.0});
  EXPECT_NEAR(cam.right_enu().z, -std::sin(glm::radians(20.0)), kTol);  // right wing down
}

TEST(Camera, PointStraightAheadProjectsToImageCentre) {
  LocalFrame frame(Geodetic{46.5, 8.0, 0.0});
  Camera cam(frame, nullptr);
  cam.set_viewport(1024, 768);
  cam.set_pose({46.5, 8.0, 10000.0, 30.0, -5.0, 15.0});
  double x = 0, y = 0;
  ASSERT_TRUE(cam.project(cam.eye_enu() + 5000.0 * cam.forward_enu(), x, y));
  EXPECT_NEAR(x, 512.0, 1e-6);
  EXPECT_NEAR(y, 384.0, 1e-6);
  // A point behind is rejected.
  EXPECT_FALSE(cam.project(cam.eye_enu() - 100.0 * cam.forward_enu(), x, y));
}

TEST(Camera, HorizontalFovSpansTheImageWidth) {
  LocalFrame frame(Geodetic{0.0, 0.0, 0.0});
  Camera cam(frame, nullptr);
  cam.set_viewport(1024, 768);
  cam.set_pose({0.0, 0.0, 0.0, 0.0, 0.0, 0.0});  // looking north
  const double half = glm::radians(65.0 / 2.0);
  double x = 0, y = 0;
  ASSERT_TRUE(cam.project(glm::dvec3(1000.0 * std::tan(half), 1000.0, 0.0), x, y));
  EXPECT_NEAR(x, 1024.0, 1e-6);
  EXPECT_NEAR(cam.pixels_per_radian(), 512.0 / std::tan(half), 1e-9);
  EXPECT_NEAR(cam.vertical_fov_deg(), glm::degrees(2.0 * std::atan(std::tan(half) * 0.75)), 1e-9);
}

TEST(Camera, StaysConformalFarFromTheSceneOrigin) {
  // 100 km east of the origin the local vertical differs by ~0.9°: a level
  // attitude there must be level in the aircraft's own frame, not the scene's.
  LocalFrame frame(Geodetic{46.0, 8.0, 0.0});
  Camera cam(frame, nullptr);
  const Geodetic far = frame.to_geodetic({100000.0, 0.0, 0.0});
  cam.set_pose({far.lat_deg, far.lon_deg, 5000.0, 90.0, 0.0, 0.0});
  const glm::dvec3 up_there = glm::normalize(frame.to_enu(Geodetic{far.lat_deg, far.lon_deg, 1000.0}) -
                                             frame.to_enu(Geodetic{far.lat_deg, far.lon_deg, 0.0}));
  EXPECT_NEAR(glm::dot(cam.forward_enu(), up_there), 0.0, 1e-9);
  EXPECT_NEAR(glm::dot(cam.up_enu(), up_there), 1.0, 1e-9);
  EXPECT_GT(glm::degrees(std::acos(up_there.z)), 0.8);  // the test is not vacuous
}
