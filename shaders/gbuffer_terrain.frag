#version 320 es
// G-buffer pass, terrain: surface colour by the configured scheme, normal,
// eye-relative position, and the horizon-map terms (AO, sun visibility).
precision highp float;

#include "common/hypsometric.glsl"
#include "common/natural.glsl"

in vec3 v_normal;
in float v_height_m;
in float v_void;
in vec3 v_eye_relative;
in vec2 v_geo_deg;
in vec2 v_horizon;  // (horizon sine in the sun's azimuth, mean horizon sine), per vertex

uniform int u_scheme;                 // 0 hypsometric, 1 natural, 2 relative altitude
uniform float u_aircraft_height_m;    // orthometric, for the relative-altitude scheme
uniform float u_red_below_m;
uniform float u_yellow_below_m;
uniform vec3 u_view_forward;          // camera forward, scene ENU
uniform float u_sun_elevation_sin;

layout(location = 0) out vec4 o_albedo;
layout(location = 1) out vec4 o_normal;
layout(location = 2) out vec4 o_position;
layout(location = 3) out vec4 o_material;
layout(location = 4) out vec2 o_geo;

const vec3 kUnknownTerrain = vec3(0.42, 0.42, 0.42);  // neutral grey: no colour of the colour table (docs/symbology.md)
const vec3 kWarningRed = vec3(0.85, 0.08, 0.06);
const vec3 kCautionYellow = vec3(0.92, 0.78, 0.10);

void main() {
  vec3 n = normalize(v_normal);
  bool water = v_height_m <= 0.5;
  vec3 albedo;
  if (water) {
    albedo = kWater;
  } else if (u_scheme == 1) {
    albedo = natural_colour(v_height_m, n.z);
  } else {
    albedo = hypsometric_colour(v_height_m);
  }
  if (u_scheme == 2 && !water) {
    // TAWS-style colouring relative to the aircraft.
    float below_m = u_aircraft_height_m - v_height_m;
    if (below_m <= u_red_below_m) {
      albedo = kWarningRed;
    } else if (below_m <= u_yellow_below_m) {
      albedo = kCautionYellow;
    }
  }
  albedo = mix(albedo, kUnknownTerrain, clamp(v_void, 0.0, 1.0));

  // Horizon map: sun visibility from the horizon in the sun's azimuth, AO from the mean horizon.
  float horizon = v_horizon.x;
  float sun_visibility = smoothstep(horizon - 0.02, horizon + 0.02, u_sun_elevation_sin);
  float ao = clamp(1.0 - v_horizon.y, 0.0, 1.0);

  vec3 to_eye = normalize(-v_eye_relative);
  float layer = water ? 2.0 : 1.0;
  o_albedo = vec4(albedo, layer / 255.0);
  o_normal = vec4(n, dot(n, to_eye));
  o_position = vec4(v_eye_relative, dot(v_eye_relative, u_view_forward));
  o_material = vec4(ao, sun_visibility, clamp(v_void, 0.0, 1.0), 1.0);
  o_geo = v_geo_deg;
}
