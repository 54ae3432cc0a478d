#version 320 es
// Exponential height fog: density a·exp(-b·h); the optical depth along the
// eye->point segment has the closed form a·d·(e^{-b h_e} - e^{-b h_p}) / (b (h_p - h_e)).
precision highp float;
// Samplers default to lowp in GLSL ES; Mesa then fetches in 16 bits, which overflows metres.
precision highp sampler2D;

#include "common/gbuffer.glsl"

in vec2 v_uv;
uniform sampler2D u_colour;
uniform int u_layers;
uniform float u_density_per_m;     // a
uniform float u_falloff_per_m;     // b
uniform float u_eye_height_m;
uniform vec3 u_fog_colour;
uniform mat4 u_inverse_view_projection;

layout(location = 0) out vec4 o_colour;

void main() {
  vec3 base = texelFetch(u_colour, ivec2(gl_FragCoord.xy), 0).rgb;
  float layer = layer_here();
  if (!layer_enabled(layer, u_layers)) {
    o_colour = vec4(base, 1.0);
    return;
  }
  vec3 rel;
  if (layer == kLayerSky) {  // sky: fog along a long ray, saturating near the horizon
    rel = VIEW_RAY(v_uv) * 200000.0;
  } else {
    rel = OWN(u_position).xyz;
  }
  float d = length(rel);
  float dh = rel.z;
  float b = u_falloff_per_m;
  float he = exp(-b * u_eye_height_m);
  float optical = abs(dh) > 1.0 ? u_density_per_m * d * (he - exp(-b * (u_eye_height_m + dh))) / (b * dh)
                                : u_density_per_m * d * he;
  float transmittance = exp(-max(optical, 0.0));
#ifdef SVS_FORWARD_FRAGMENT
  fw_transmittance *= transmittance;  // the edges drawn later are fogged as much
#endif
  o_colour = vec4(mix(u_fog_colour, base, transmittance), 1.0);
}
