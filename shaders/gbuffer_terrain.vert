#version 320 es
// G-buffer pass, terrain. Vertices are ENU metres relative to their mesh
// origin; the CPU sends (mesh origin - eye) computed in double, so positions
// reach the GPU relative to the eye and float precision is spent where the
// viewer is.
precision highp float;

#if defined(SVS_AERIAL_PER_VERTEX)
#include "common/aerial_vertex.glsl"
#endif

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_height_m;
layout(location = 3) in float a_void;
layout(location = 4) in vec2 a_geo_deg;      // lat/lon offset from the scene origin
layout(location = 5) in vec4 a_horizon_0;    // sin(horizon) N, NE, E, SE
layout(location = 6) in vec4 a_horizon_1;    // sin(horizon) S, SW, W, NW

uniform mat4 u_view_projection;   // rotation-only view (eye at origin) * projection
uniform vec3 u_origin_minus_eye;  // metres, scene ENU
// The horizon map in the sun's azimuth: weights of the 8 stored sines (two
// neighbours, linear between them; terrain_pass.h sun_sector_weights).
uniform vec4 u_sun_weights_0;
uniform vec4 u_sun_weights_1;

out vec3 v_normal;
out float v_height_m;
out float v_void;
out vec3 v_eye_relative;
out vec2 v_geo_deg;
out vec2 v_horizon;  // (sine of the horizon in the sun's azimuth, mean horizon sine)

void main() {
  v_eye_relative = a_position + u_origin_minus_eye;
  v_normal = a_normal;
  v_height_m = a_height_m;
  v_void = a_void;
  v_geo_deg = a_geo_deg;
  // The horizon map's two linear terms per vertex: interpolating them equals
  // interpolating all 8 sines and combining per pixel, with 6 fewer varyings
  // (llvmpipe's fragment stage pays for each). The non-linear steps stay per pixel.
  // Weights rather than an array indexed by the sector: llvmpipe would spill
  // the array to memory and gather from it per vertex.
  v_horizon = vec2(dot(a_horizon_0, u_sun_weights_0) + dot(a_horizon_1, u_sun_weights_1),
                   (dot(a_horizon_0, vec4(0.25)) + dot(a_horizon_1, vec4(0.25))) * 0.5);
  gl_Position = u_view_projection * vec4(v_eye_relative, 1.0);
#if defined(SVS_AERIAL_PER_VERTEX)
  aerial_per_vertex(v_eye_relative);
#endif
}
