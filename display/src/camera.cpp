#include "svs/display/camera.h"

#include <cassert>
#include <cmath>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace svs::display {
namespace {

// ECEF directions of the local East, North, Up axes at a geodetic point.
void enu_axes_ecef(double lat_deg, double lon_deg, glm::dvec3& e, glm::dvec3& n, glm::dvec3& u) {
  const double phi = glm::radians(lat_deg), lambda = glm::radians(lon_deg);
  e = {-std::sin(lambda), std::cos(lambda), 0.0};
  n = {-std::sin(phi) * std::cos(lambda), -std::sin(phi) * std::sin(lambda), std::cos(phi)};
  u = {std::cos(phi) * std::cos(lambda), std::cos(phi) * std::sin(lambda), std::sin(phi)};
}

}  // namespace

Camera::Camera(const terrain::LocalFrame& scene, const terrain::GeoidModel* geoid)
    : scene_(&scene), geoid_(geoid) {
  set_pose(AircraftPose{scene.origin().lat_deg, scene.origin().lon_deg, 0.0, 0.0, 0.0, 0.0});
}

void Camera::set_viewport(int width_px, int height_px) {
  assert(width_px > 0 && height_px > 0);
  width_px_ = width_px;
  height_px_ = height_px;
}

glm::dvec3 Camera::to_enu(double lat_deg, double lon_deg, double altitude_m_msl) const {
  const double h = geoid_ != nullptr ? geoid_->orthometric_to_ellipsoidal(lat_deg, lon_deg, altitude_m_msl)
                                     : altitude_m_msl;
  return scene_->to_enu(terrain::Geodetic{lat_deg, lon_deg, h});
}

void Camera::set_pose(const AircraftPose& pose) {
  pose_ = pose;
  eye_enu_ = to_enu(pose.lat_deg, pose.lon_deg, pose.altitude_ft_msl * terrain::kFeetToMetres);

  // Body axes in the aircraft's own ENU: M = Rz(-heading) * Rx(pitch) * Ry(roll)
  // applied to right=(1,0,0), forward=(0,1,0), up=(0,0,1).
  const double psi = glm::radians(pose.heading_deg);
  const double theta = glm::radians(pose.pitch_deg);
  const double phi = glm::radians(pose.roll_deg);
  const double cps = std::cos(psi), sps = std::sin(psi);
  const double cth = std::cos(theta), sth = std::sin(theta);
  const double cph = std::cos(phi), sph = std::sin(phi);
  auto heading_rot = [&](glm::dvec3 v) {  // Rz(-psi)
    return glm::dvec3(cps * v.x + sps * v.y, -sps * v.x + cps * v.y, v.z);
  };
  auto pitch_rot = [&](glm::dvec3 v) {  // Rx(theta)
    return glm::dvec3(v.x, cth * v.y - sth * v.z, sth * v.y + cth * v.z);
  };
  auto roll_rot = [&](glm::dvec3 v) {  // Ry(phi)
    return glm::dvec3(cph * v.x + sph * v.z, v.y, -sph * v.x + cph * v.z);
  };
  auto body = [&](glm::dvec3 v) { return heading_rot(pitch_rot(roll_rot(v))); };
  const glm::dvec3 right_local = body({1, 0, 0});
  const glm::dvec3 forward_local = body({0, 1, 0});
  const glm::dvec3 up_local = body({0, 0, 1});

  // Aircraft ENU -> ECEF -> scene ENU (both rotations exact).
  glm::dvec3 ea, na, ua, es, ns, us;
  enu_axes_ecef(pose.lat_deg, pose.lon_deg, ea, na, ua);
  enu_axes_ecef(scene_->origin().lat_deg, scene_->origin().lon_deg, es, ns, us);
  auto to_scene = [&](glm::dvec3 v) {
    const glm::dvec3 ecef = v.x * ea + v.y * na + v.z * ua;
    return glm::dvec3(glm::dot(ecef, es), glm::dot(ecef, ns), glm::dot(ecef, us));
  };
  right_ = glm::normalize(to_scene(right_local));
  forward_ = glm::normalize(to_scene(forward_local));
  up_ = glm::normalize(to_scene(up_local));
}

glm::dmat4 Camera::view_rotation() const {
  // Rows: right, up, -forward (GL camera looks down -Z).
  glm::dmat4 v(1.0);
  for (int c = 0; c < 3; ++c) {
    v[c][0] = right_[c];
    v[c][1] = up_[c];
    v[c][2] = -forward_[c];
  }
  return v;
}

double Camera::vertical_fov_deg() const {
  const double aspect = static_cast<double>(width_px_) / static_cast<double>(height_px_);
  const double half_h = glm::radians(options_.horizontal_fov_deg) / 2.0;
  return glm::degrees(2.0 * std::atan(std::tan(half_h) / aspect));
}

glm::dmat4 Camera::projection() const {
  const double aspect = static_cast<double>(width_px_) / static_cast<double>(height_px_);
  // Reversed Z in [0, 1] (gl::set_depth_convention): glm's zero-to-one
  // perspective with the planes swapped puts the near plane at 1, the far at 0.
  return glm::perspectiveRH_ZO(glm::radians(vertical_fov_deg()), aspect, options_.far_m, options_.near_m);
}

double Camera::pixels_per_radian() const {
  return width_px_ / (2.0 * std::tan(glm::radians(options_.horizontal_fov_deg) / 2.0));
}

bool Camera::project(const glm::dvec3& enu, double& x_px, double& y_px) const {
  const glm::dvec4 clip = projection() * view_rotation() * glm::dvec4(enu - eye_enu_, 1.0);
  if (clip.w <= 0.0) return false;
  x_px = (clip.x / clip.w * 0.5 + 0.5) * width_px_;
  y_px = (0.5 - clip.y / clip.w * 0.5) * height_px_;
  return true;
}

}  // namespace svs::display
