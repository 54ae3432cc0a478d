#version 320 es
// Chunked-LOD terrain (display/src/passes/terrain_lod_pass.cpp). Each vertex
// has its own position and its parent level's ("coarse") one, both relative
// to the chunk origin; the CPU sends (chunk origin - eye) computed in double.
// Geomorph: k = 1 - smoothstep(tau/4, tau/2, |coarse - fine| * K / distance)
// slides the vertex onto the parent surface when the difference would be
// sub-pixel; chunk edges that meet a coarser neighbour are forced coarse
// (k = 1), edges meeting a finer one forced fine (k = 0), so shared edges
// coincide (terrain/chunk_mesh.h; morph_factor() there is the CPU twin).
precision highp float;

#if defined(SVS_AERIAL_PER_VERTEX)
#include "common/aerial_vertex.glsl"
#endif

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_height_m;
layout(location = 3) in float a_void;
layout(location = 4) in vec3 a_coarse_position;
layout(location = 5) in float a_coarse_height_m;
layout(location = 6) in float a_edge_mask;
layout(location = 7) in float a_ambient_occlusion;
layout(location = 8) in vec4 a_horizon_0;  // elevation / 90 deg: N, NE, E, SE
layout(location = 9) in vec4 a_horizon_1;  // S, SW, W, NW
layout(location = 10) in vec2 a_geo_deg;   // lat/lon minus the scene origin's

uniform mat4 u_view_projection;   // rotation-only view (eye at origin) * projection
uniform vec3 u_origin_minus_eye;  // metres, scene ENU
uniform float u_pixels_per_radian;
uniform float u_tau_px;
uniform int u_coarser_edges;
uniform int u_finer_edges;
uniform int u_morph;
uniform float u_sun_azimuth_rad;
uniform vec4 u_sun_weights_0;  // as gbuffer_terrain.vert
uniform vec4 u_sun_weights_1;

out vec3 v_normal;
out float v_height_m;
out float v_void;
out float v_distance_m;
out vec3 v_eye_relative;
out vec2 v_geo_deg;
out vec4 v_horizon_0;  // sin(horizon elevation), as gbuffer_terrain.vert
out vec4 v_horizon_1;
out float v_ambient_occlusion;
out vec2 v_horizon;  // (horizon sine in the sun's azimuth, mean horizon sine) for gbuffer_terrain.frag

const float kHalfPi = 1.57079632679;

float morph_factor(vec3 fine_eye_relative) {
  if (u_morph == 0) return 0.0;
  int edges = int(a_edge_mask + 0.5);
  if ((edges & u_coarser_edges) != 0) return 1.0;
  if ((edges & u_finer_edges) != 0) return 0.0;
  float d = max(length(fine_eye_relative), 1.0);
  float projected_px = length(a_coarse_position - a_position) * u_pixels_per_radian / d;
  return 1.0 - smoothstep(0.25 * u_tau_px, 0.5 * u_tau_px, projected_px);
}

void main() {
  vec3 fine = a_position + u_origin_minus_eye;
  float k = morph_factor(fine);
  vec3 eye_relative = mix(a_position, a_coarse_position, k) + u_origin_minus_eye;
  v_normal = a_normal;
  v_height_m = mix(a_height_m, a_coarse_height_m, k);
  v_void = a_void;
  v_distance_m = length(eye_relative);
  v_eye_relative = eye_relative;
  v_geo_deg = a_geo_deg;
  v_horizon_0 = sin(a_horizon_0 * kHalfPi);
  v_horizon_1 = sin(a_horizon_1 * kHalfPi);
  v_ambient_occlusion = a_ambient_occlusion;
  // The deferred path's per-vertex horizon terms (as gbuffer_terrain.vert).
  v_horizon = vec2(dot(v_horizon_0, u_sun_weights_0) + dot(v_horizon_1, u_sun_weights_1),
                   (dot(v_horizon_0, vec4(0.25)) + dot(v_horizon_1, vec4(0.25))) * 0.5);
  gl_Position = u_view_projection * vec4(eye_relative, 1.0);
#if defined(SVS_AERIAL_PER_VERTEX)
  aerial_per_vertex(eye_relative);
#endif
}
