#version 320 es
// Volumetric light: light shafts and the terrain's shadows in the air, as a
// screen-space radial integration towards the sun (Mitchell, GPU Gems 3 ch. 13):
// lit air is where the sky is visible; terrain between a pixel and the sun
// blocks it, leaving dark shafts. The sun may be off screen; its projected
// position still gives the shafts' direction.
precision highp float;
// Samplers default to lowp in GLSL ES; Mesa then fetches in 16 bits, which overflows metres.
precision highp sampler2D;

#include "common/gbuffer.glsl"

in vec2 v_uv;
uniform sampler2D u_colour;
uniform vec2 u_sun_uv;          // the sun's projection, may lie outside [0,1]
uniform bool u_sun_in_front;
uniform float u_strength;
uniform int u_samples;
uniform float u_decay;
uniform vec3 u_light_colour;

layout(location = 0) out vec4 o_colour;

void main() {
  vec3 base = texelFetch(u_colour, ivec2(gl_FragCoord.xy), 0).rgb;
  if (!u_sun_in_front) {
    o_colour = vec4(base, 1.0);
    return;
  }
  vec2 step_uv = (u_sun_uv - v_uv) / float(u_samples);
  vec2 uv = v_uv;
  float illumination = 0.0;
  float weight = 1.0;
  float total = 0.0;
  for (int i = 0; i < 128; ++i) {
    if (i >= u_samples) break;
    uv += step_uv;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) break;
    float sky = texture(u_position, uv).w >= kSkyDepth ? 1.0 : 0.0;
    illumination += sky * weight;
    total += weight;
    weight *= u_decay;
  }
  float shafts = total > 0.0 ? illumination / total : 1.0;
  // Brighten lit air, darken shadowed air, both proportional to strength.
  float proximity = 1.0 - clamp(length(u_sun_uv - v_uv) / 1.5, 0.0, 1.0);
  vec3 colour = base * mix(1.0, 0.55 + 0.45 * shafts, u_strength) +
                u_light_colour * shafts * u_strength * 0.35 * proximity;
  o_colour = vec4(colour, 1.0);
}
