#version 320 es
// Shading pass: local illumination (Lambert or Phong) with the configured sun,
// ambient occlusion and sun shadows from the horizon maps; sky pixels get a
// plain gradient (the aerial-perspective pass replaces it with its physical sky).
precision highp float;
// Samplers default to lowp in GLSL ES; Mesa then fetches in 16 bits, which overflows metres.
precision highp sampler2D;

#include "common/gbuffer.glsl"

in vec2 v_uv;
uniform int u_model;              // 0 Lambert, 1 Phong
uniform vec3 u_sun_direction;     // towards the sun, scene ENU
uniform float u_ambient;
uniform float u_ao_strength;      // 0 = off
uniform float u_shadow_strength;  // 0 = off
uniform float u_specular;
uniform float u_shininess;
uniform int u_layers;
uniform mat4 u_inverse_view_projection;
uniform vec3 u_zenith_colour;
uniform vec3 u_horizon_colour;

layout(location = 0) out vec4 o_colour;

vec3 gradient_sky(vec2 uv) {
  vec3 ray = VIEW_RAY(uv);
  float t = pow(clamp(ray.z, 0.0, 1.0), 0.45);
  return ray.z >= 0.0 ? mix(u_horizon_colour, u_zenith_colour, t)
                      : mix(u_horizon_colour, u_horizon_colour * 0.75, clamp(-ray.z * 3.0, 0.0, 1.0));
}

void main() {
  float layer = layer_here();
  if (layer == kLayerSky) {
    o_colour = vec4(gradient_sky(v_uv), 1.0);
    return;
  }
  vec3 albedo = OWN(u_albedo).rgb;
  if (!layer_enabled(layer, u_layers)) {
    o_colour = vec4(albedo, 1.0);
    return;
  }
  vec3 n = normalize(OWN(u_normal).xyz);
  vec4 material = OWN(u_material);
  float ao = mix(1.0, material.r, u_ao_strength);
  float sun = mix(1.0, material.g, u_shadow_strength);
  float diffuse = max(dot(n, u_sun_direction), 0.0) * sun;
  vec3 lit = albedo * (u_ambient * ao + (1.0 - u_ambient) * diffuse);
  if (u_model == 1) {
    vec3 to_eye = normalize(-OWN(u_position).xyz);
    vec3 h = normalize(to_eye + u_sun_direction);
    float spec_power = layer == kLayerWater ? u_shininess * 4.0 : u_shininess;
    lit += vec3(u_specular * pow(max(dot(n, h), 0.0), spec_power) * sun);
  }
  o_colour = vec4(lit, 1.0);
}
