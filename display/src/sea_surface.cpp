#include "sea_surface.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "svs/core/units.h"

namespace svs::display {

namespace {

// Gaussian radius of curvature sqrt(M N) of WGS84 at a latitude.
double gaussian_radius_m(double lat_deg) {
  constexpr double a = 6378137.0;
  constexpr double f = 1.0 / 298.257223563;
  constexpr double e2 = f * (2.0 - f);
  const double s = std::sin(lat_deg * units::kDeg);
  const double w = 1.0 - e2 * s * s;
  const double meridian = a * (1.0 - e2) / (w * std::sqrt(w));
  const double normal = a / std::sqrt(w);
  return std::sqrt(meridian * normal);
}

}  // namespace

double SeaSurface::dip_sine_squared() const {
  const double rh = radius_m + height_m;
  return height_m * (2.0 * radius_m + height_m) / (rh * rh);
}

SeaSurface sea_surface(const Camera& camera, bool on) {
  SeaSurface sea;
  sea.on = on;
  const AircraftPose& pose = camera.pose();
  const double eye_msl = pose.altitude_ft_msl * units::kFeetToMetres;
  sea.surface_msl_m = std::min(0.0, eye_msl - SeaSurface::kMinEyeHeightM);
  sea.height_m = eye_msl - sea.surface_msl_m;
  sea.radius_m = gaussian_radius_m(pose.lat_deg);
  const glm::dvec3 eye = camera.eye_enu();
  // The ellipsoid's normal at the aircraft, in the scene's axes (they turn
  // away from the aircraft's own as it flies from the scene origin).
  sea.up = glm::vec3(glm::normalize(camera.to_enu(pose.lat_deg, pose.lon_deg, eye_msl + 1000.0) - eye));
  sea.view_forward = glm::vec3(camera.forward_enu());
  const terrain::Geodetic origin = camera.scene().origin();
  sea.geo_eye_deg = glm::vec2(static_cast<float>(pose.lat_deg - origin.lat_deg),
                              static_cast<float>(pose.lon_deg - origin.lon_deg));
  constexpr double kStepM = 1000.0;
  const terrain::Geodetic at = camera.scene().to_geodetic(eye);
  const terrain::Geodetic east = camera.scene().to_geodetic(eye + glm::dvec3(kStepM, 0.0, 0.0));
  const terrain::Geodetic north = camera.scene().to_geodetic(eye + glm::dvec3(0.0, kStepM, 0.0));
  sea.geo_per_m = glm::mat2(static_cast<float>((east.lat_deg - at.lat_deg) / kStepM),
                            static_cast<float>((east.lon_deg - at.lon_deg) / kStepM),
                            static_cast<float>((north.lat_deg - at.lat_deg) / kStepM),
                            static_cast<float>((north.lon_deg - at.lon_deg) / kStepM));
  return sea;
}

void set_sea_uniforms(GLuint program, const SeaSurface& sea) {
  const auto loc = [&](const char* name) { return glGetUniformLocation(program, name); };
  glUniform1i(loc("u_sea_on"), sea.on ? 1 : 0);
  glUniform3fv(loc("u_sea_up"), 1, glm::value_ptr(sea.up));
  glUniform1f(loc("u_sea_centre_distance_m"), static_cast<float>(sea.radius_m + sea.height_m));
  glUniform1f(loc("u_sea_dip_s"), static_cast<float>(sea.dip_sine_squared()));
  glUniform3fv(loc("u_sea_view_forward"), 1, glm::value_ptr(sea.view_forward));
  glUniform2fv(loc("u_sea_geo_eye_deg"), 1, glm::value_ptr(sea.geo_eye_deg));
  glUniformMatrix2fv(loc("u_sea_geo_per_m"), 1, GL_FALSE, glm::value_ptr(sea.geo_per_m));
}

void draw_where_no_terrain(GLuint vao) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(gl::kDepthNearerOrEqual);  // the far plane passes only where no terrain was drawn
  glDepthMask(GL_FALSE);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDepthFunc(gl::kDepthNearer);
}

}  // namespace svs::display
