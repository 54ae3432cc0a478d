// svs/display/camera.h — the conformal camera: the pilot's eye at the
// aircraft's position and attitude.
//
// Geodetic position and Euler attitude come in; double-precision eye position
// and a rotation-only view matrix (eye at the origin) go out, so the GPU only
// ever sees camera-relative floats. Attitude is relative to the local
// East-North-Up frame *at the aircraft*; the camera rotates it into the scene's
// ENU frame, so the view stays conformal far from the scene origin.
// Pure maths, no GL: testable on its own.
#pragma once

#include <glm/ext/matrix_double4x4.hpp>
#include <glm/ext/vector_double3.hpp>
#include <glm/mat4x4.hpp>

#include "svs/terrain/geodesy.h"

namespace svs::display {

struct AircraftPose {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double altitude_ft_msl = 0.0;  // orthometric (above the geoid)
  double heading_deg = 0.0;      // true, clockwise from north
  double pitch_deg = 0.0;        // nose up positive
  double roll_deg = 0.0;         // right wing down positive
};

struct CameraOptions {
  double horizontal_fov_deg = 65.0;  // about a PFD's field of view
  // Reversed-Z float depth (gl::set_depth_convention) keeps precision at any
  // distance, so the near plane can sit close enough for the ground under the
  // nose at 0 ft AGL, and the far one beyond the horizon from FL450 (450 km).
  double near_m = 0.3;
  double far_m = 600000.0;
};

class Camera {
 public:
  // geoid may be null: altitude MSL is then taken as ellipsoidal height (and
  // the terrain mesh was built the same way), which is consistent but offset
  // by the local undulation.
  Camera(const terrain::LocalFrame& scene, const terrain::GeoidModel* geoid);

  void set_pose(const AircraftPose& pose);
  void set_viewport(int width_px, int height_px);
  void set_options(const CameraOptions& options) { options_ = options; }

  const AircraftPose& pose() const { return pose_; }
  // The scene frame and geoid the camera places positions with. to_enu places
  // any geodetic point (altitude above MSL, metres) exactly as the eye is placed:
  // the geo-spatial layers use it so a path flown by the camera stays under it.
  const terrain::LocalFrame& scene() const { return *scene_; }
  const terrain::GeoidModel* geoid() const { return geoid_; }
  glm::dvec3 to_enu(double lat_deg, double lon_deg, double altitude_m_msl) const;
  const CameraOptions& options() const { return options_; }
  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }

  glm::dvec3 eye_enu() const { return eye_enu_; }          // scene ENU, metres
  glm::dvec3 forward_enu() const { return forward_; }       // unit
  glm::dvec3 up_enu() const { return up_; }                 // unit, body up
  glm::dvec3 right_enu() const { return right_; }           // unit, right wing

  // Rotation-only view (eye at the origin) and perspective projection.
  glm::dmat4 view_rotation() const;
  glm::dmat4 projection() const;
  glm::mat4 view_projection_f() const { return glm::mat4(projection() * view_rotation()); }

  double vertical_fov_deg() const;
  // Pixels per radian at the image centre, K = width / (2 tan(hfov/2)):
  // Ulrich's screen-space error factor.
  double pixels_per_radian() const;

  // Pixel position (origin top-left) of a scene ENU point; false when behind.
  bool project(const glm::dvec3& enu, double& x_px, double& y_px) const;

 private:
  const terrain::LocalFrame* scene_;
  const terrain::GeoidModel* geoid_;
  AircraftPose pose_;
  CameraOptions options_;
  int width_px_ = 1024;
  int height_px_ = 768;
  glm::dvec3 eye_enu_{0.0};
  glm::dvec3 forward_{0.0, 1.0, 0.0};
  glm::dvec3 up_{0.0, 0.0, 1.0};
  glm::dvec3 right_{1.0, 0.0, 0.0};
};

}  // namespace svs::display
