// The sea where no terrain was drawn (shaders/common/sea.glsl): the sea-level
// surface as a sphere about the aircraft -- the local Gaussian radius of
// curvature of WGS84, level with the geoid (MSL) under the aircraft -- so its
// horizon is at the true dip angle for the eye's height. Over 400 km the
// sphere departs from the ellipsoid by well under a metre of height, the
// geoid by a few metres: far below a pixel at the horizon.
#pragma once

#include <glm/mat2x2.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "gl/gl_objects.h"
#include "svs/display/camera.h"

namespace svs::display {

struct SeaSurface {
  bool on = false;
  glm::vec3 up{0.0f, 0.0f, 1.0f};  // unit, from the sphere's centre through the eye (scene ENU)
  double radius_m = 0.0;           // R
  double height_m = 0.0;           // h: the eye above the surface, at least kMinEyeHeightM
  double surface_msl_m = 0.0;      // the surface's height above MSL (0, or just under an eye below MSL)
  glm::vec3 view_forward{0.0f, 1.0f, 0.0f};
  glm::vec2 geo_eye_deg{0.0f};     // the eye's latitude / longitude offset from the scene origin
  glm::mat2 geo_per_m{0.0f};       // d(lat, lon) / d(east, north) at the eye

  // The surface keeps at least this far under the eye: at 0 ft MSL and below
  // (the Dead Sea is at -1,400 ft), the surface is just under the aircraft.
  static constexpr double kMinEyeHeightM = 1.0;

  // Squared sine of the horizon's dip below the eye's horizontal, h (2R + h) / (R + h)^2
  // (shaders/common/sea.glsl's u_sea_dip_s).
  double dip_sine_squared() const;
};

// The sea for this camera; on = whether it may be drawn (the terrain is).
SeaSurface sea_surface(const Camera& camera, bool on);

void set_sea_uniforms(GLuint program, const SeaSurface& sea);

// Where on screen the sky and the sea may be: a pixel box for each, found by
// sampling view rays on a grid and keeping every sample whose ray is within
// the grid's angular spacing of the horizon's dip on the side in question, a
// spacing wider. Conservative: every pixel whose ray meets the sea (as
// common/sea.glsl decides) is in the sea's box, every other in the sky's; the
// two overlap along the horizon. The forward frame scissors each program to
// its box, so a pixel runs one of the two programs but on the horizon.
struct ScreenBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixels, GL's (x, y from the bottom), [x0, x1) x [y0, y1)
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};
struct SeaSkySplit {
  ScreenBox sky, sea;
};
SeaSkySplit split_sea_and_sky(const SeaSurface& sea, const glm::mat4& inverse_view_projection, int width_px,
                              int height_px);

// A far-plane triangle under the depth test (shaders/fullscreen_far.vert): shades
// only the pixels no terrain covered; leaves the depth test on, the depth mask on.
void draw_where_no_terrain(GLuint vao);

}  // namespace svs::display
