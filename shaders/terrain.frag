#version 320 es
precision highp float;

#include "common/hypsometric.glsl"
#include "common/lighting.glsl"

in vec3 v_normal;
in float v_height_m;
in float v_void;
in float v_distance_m;

uniform vec3 u_sun_direction;   // unit, scene ENU, towards the sun
uniform float u_ambient;        // 0..1
uniform vec3 u_haze_colour;     // horizon colour the distance fades into
uniform float u_haze_distance_m;

layout(location = 0) out vec4 o_colour;

const vec3 kWater = vec3(0.16, 0.30, 0.52);
const vec3 kUnknownTerrain = vec3(0.55, 0.35, 0.55);

void main() {
  vec3 albedo = v_height_m <= 0.5 ? kWater : hypsometric_colour(v_height_m);
  albedo = mix(albedo, kUnknownTerrain, clamp(v_void, 0.0, 1.0));
  vec3 lit = lambert(albedo, v_normal, u_sun_direction, u_ambient);
  // A light linear haze only so distant ridges separate from near ones; the
  // aerial-perspective pass replaces this.
  float haze = clamp(v_distance_m / u_haze_distance_m, 0.0, 1.0);
  o_colour = vec4(mix(lit, u_haze_colour, 0.6 * haze * haze), 1.0);
}
