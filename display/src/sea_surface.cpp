#include "sea_surface.h"

#include <algorithm>
#include <array>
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

SeaSkySplit split_sea_and_sky(const SeaSurface& sea, const glm::mat4& inverse_view_projection, int width_px,
                              int height_px) {
  constexpr int kSamples = 33;  // per axis, the image's edges included
  const glm::dmat4 inverse(inverse_view_projection);
  const glm::dvec3 up(sea.up);
  const double horizon_mu = -std::sqrt(sea.dip_sine_squared());  // the ray's dot with up at the horizon
  std::array<glm::dvec3, kSamples * kSamples> rays;
  double spacing = 0.0;  // the largest angle between neighbouring samples
  for (int j = 0; j < kSamples; ++j) {
    for (int i = 0; i < kSamples; ++i) {
      const glm::dvec2 uv(static_cast<double>(i) / (kSamples - 1), static_cast<double>(j) / (kSamples - 1));
      const glm::dvec4 far = inverse * glm::dvec4(uv * 2.0 - 1.0, 1.0, 1.0);
      const glm::dvec3 ray = glm::normalize(glm::dvec3(far) / far.w);
      rays[static_cast<std::size_t>(j * kSamples + i)] = ray;
      if (i > 0) spacing = std::max(spacing, std::acos(std::clamp(glm::dot(ray, rays[j * kSamples + i - 1]), -1.0, 1.0)));
      if (j > 0) spacing = std::max(spacing, std::acos(std::clamp(glm::dot(ray, rays[(j - 1) * kSamples + i]), -1.0, 1.0)));
    }
  }
  // A pixel's ray is within half a spacing of a sample's (its dot with up
  // within that angle), one sample step from it on screen.
  const double margin = spacing;
  struct Bounds {
    int i0 = kSamples, j0 = kSamples, i1 = -1, j1 = -1;
    void add(int i, int j) {
      i0 = std::min(i0, i);
      j0 = std::min(j0, j);
      i1 = std::max(i1, i);
      j1 = std::max(j1, j);
    }
    ScreenBox box(int w, int h) const {
      if (i1 < 0) return {};
      const auto px = [](int k, int size) {
        return static_cast<int>(std::clamp(static_cast<double>(k) / (kSamples - 1) * size, 0.0, static_cast<double>(size)));
      };
      const auto px_up = [](int k, int size) {
        return static_cast<int>(std::clamp(std::ceil(static_cast<double>(k) / (kSamples - 1) * size), 0.0, static_cast<double>(size)));
      };
      return {px(i0 - 1, w), px(j0 - 1, h), px_up(i1 + 1, w), px_up(j1 + 1, h)};
    }
  };
  Bounds sky, water;
  for (int j = 0; j < kSamples; ++j) {
    for (int i = 0; i < kSamples; ++i) {
      const double mu = glm::dot(rays[static_cast<std::size_t>(j * kSamples + i)], up);
      if (!sea.on || mu > horizon_mu - margin) sky.add(i, j);
      if (sea.on && mu < horizon_mu + margin) water.add(i, j);
    }
  }
  return {sky.box(width_px, height_px), water.box(width_px, height_px)};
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
