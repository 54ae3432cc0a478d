#version 320 es
// Aerial perspective and sky from precomputed single-scattering lookup tables
// (display/src/atmosphere.cpp, in the spirit of Bruneton & Neyret 2008 and
// Hillaire 2020): for the current eye altitude and sun, u_inscatter holds
// Rayleigh in-scattering (rgb) and Mie (a) along a view ray of given elevation
// and length, u_transmittance the ray's transmittance. The phase functions
// depend on the angle to the sun and are applied here. Sky pixels use the
// rays' full length to the top of the atmosphere (or the ground), so terrain
// and sky match at the horizon.
precision highp float;
// Samplers default to lowp in GLSL ES; Mesa then fetches in 16 bits, which overflows metres.
precision highp sampler2D;

#include "common/aerial.glsl"
#include "common/gbuffer.glsl"

in vec2 v_uv;
uniform sampler2D u_colour;
uniform sampler2D u_inscatter;      // x: elevation, y: distance (LUT parameterisation)
uniform sampler2D u_transmittance;
uniform sampler2D u_sky;            // x: elevation, single row: ray to the atmosphere's end
uniform int u_layers;
uniform mat4 u_inverse_view_projection;
uniform vec3 u_sun_direction;
uniform float u_sun_intensity;
uniform float u_exposure;
uniform float u_max_distance_m;
uniform float u_mie_g;

layout(location = 0) out vec4 o_colour;

void main() {
  vec3 base = texelFetch(u_colour, ivec2(gl_FragCoord.xy), 0).rgb;
  float layer = layer_here();
  if (!layer_enabled(layer, u_layers)) {
    o_colour = vec4(base, 1.0);
    return;
  }
#if defined(SVS_AERIAL_PER_VERTEX)
  // The forward terrain's fragment (never the sky): interpolated from its
  // vertices (common/aerial_vertex.glsl).
  vec3 transmittance = v_aerial_transmittance;
  vec3 inscatter = v_aerial_inscatter;
#else
  vec3 ray = VIEW_RAY(v_uv);
  float mu = dot(ray, u_sun_direction);
  float e = aerial_elevation_coord(ray.z);
  if (layer == kLayerSky) {
    vec3 sky = aerial_tone(aerial_scattered(textureLod(u_sky, vec2(e, 0.5), 0.0), mu, u_mie_g, u_sun_intensity), u_exposure);
    // The sun's disc (0.53°), limb-darkened a little.
    float disc = smoothstep(0.99996, 0.99999, mu);
    o_colour = vec4(sky + vec3(disc), 1.0);
    return;
  }
  float d = length(OWN(u_position).xyz);
  vec2 lut = vec2(e, aerial_distance_coord(d, u_max_distance_m));
  vec3 transmittance = textureLod(u_transmittance, lut, 0.0).rgb;
  vec3 inscatter = aerial_tone(aerial_scattered(textureLod(u_inscatter, lut, 0.0), mu, u_mie_g, u_sun_intensity), u_exposure);
#endif
#ifdef SVS_FORWARD_FRAGMENT
  fw_transmittance *= dot(transmittance, vec3(1.0 / 3.0));  // the edges drawn later are hazed as much
#endif
  o_colour = vec4(base * transmittance + inscatter, 1.0);
}
