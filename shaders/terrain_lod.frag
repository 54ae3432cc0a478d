#version 320 es
// Forward shading of the chunked-LOD terrain: hypsometric colour, Lambert
// with the horizon map's sun visibility (shadow when the sun is below the
// terrain horizon in its azimuth, interpolated between the 8 stored ones) and
// ambient occlusion, and a light distance haze. The deferred renderer pairs
// terrain_lod.vert with gbuffer_terrain.frag instead.
precision highp float;

#include "common/hypsometric.glsl"

in vec3 v_normal;
in float v_height_m;
in float v_void;
in float v_distance_m;
in vec4 v_horizon_0;
in vec4 v_horizon_1;
in float v_ambient_occlusion;

uniform vec3 u_sun_direction;     // unit, scene ENU, towards the sun
uniform float u_sun_azimuth_rad;  // clockwise from north
uniform float u_sun_elevation_sin;
uniform float u_ambient;          // 0..1
uniform vec3 u_haze_colour;
uniform float u_haze_distance_m;
uniform int u_shadows;

layout(location = 0) out vec4 o_colour;

const vec3 kUnknownTerrain = vec3(0.42, 0.42, 0.42);  // neutral grey: no colour of the colour table (docs/symbology.md)

float horizon_sine(int i) { return i < 4 ? v_horizon_0[i] : v_horizon_1[i - 4]; }

void main() {
  vec3 albedo = v_height_m <= 0.5 ? kWater : hypsometric_colour(v_height_m);
  albedo = mix(albedo, kUnknownTerrain, clamp(v_void, 0.0, 1.0));
  float sun_visibility = 1.0;
  float ao = 1.0;
  if (u_shadows != 0) {
    float sector = u_sun_azimuth_rad / (6.28318530718 / 8.0);
    int i0 = int(floor(sector)) & 7;
    int i1 = (i0 + 1) & 7;
    float horizon = mix(horizon_sine(i0), horizon_sine(i1), fract(sector));
    sun_visibility = smoothstep(horizon - 0.02, horizon + 0.02, u_sun_elevation_sin);
    ao = clamp(v_ambient_occlusion, 0.0, 1.0);
  }
  float diffuse = max(dot(normalize(v_normal), u_sun_direction), 0.0) * sun_visibility;
  vec3 lit = albedo * (u_ambient * ao + (1.0 - u_ambient) * diffuse);
  float haze = clamp(v_distance_m / u_haze_distance_m, 0.0, 1.0);
  o_colour = vec4(mix(lit, u_haze_colour, 0.6 * haze * haze), 1.0);
}
