#version 320 es
// Text: the atlas holds FreeType's 8-bit coverage in the red channel, used as
// the alpha of the group's colour, drawn over the halo: the coverage dilated
// by u_halo_px screen pixels (eight taps on a circle) in the halo colour.
precision highp float;
uniform sampler2D u_atlas;
uniform vec4 u_colour;
uniform vec4 u_halo;      // a = 0: no halo
uniform float u_halo_px;
in vec2 v_uv;
layout(location = 0) out vec4 o_colour;
void main() {
  float coverage = texture(u_atlas, v_uv).r;
  float around = coverage;
  if (u_halo.a > 0.0) {
    // One screen pixel in atlas coordinates, whatever the text's scale.
    vec2 px = vec2(dFdx(v_uv).x, dFdy(v_uv).y) * u_halo_px;
    const float d = 0.70710678;
    around = max(around, texture(u_atlas, v_uv + px * vec2(1.0, 0.0)).r);
    around = max(around, texture(u_atlas, v_uv + px * vec2(-1.0, 0.0)).r);
    around = max(around, texture(u_atlas, v_uv + px * vec2(0.0, 1.0)).r);
    around = max(around, texture(u_atlas, v_uv + px * vec2(0.0, -1.0)).r);
    around = max(around, texture(u_atlas, v_uv + px * vec2(d, d)).r);
    around = max(around, texture(u_atlas, v_uv + px * vec2(-d, d)).r);
    around = max(around, texture(u_atlas, v_uv + px * vec2(d, -d)).r);
    around = max(around, texture(u_atlas, v_uv + px * vec2(-d, -d)).r);
  }
  // Past a glyph's anti-aliased rim the halo is full: half-covered texels round
  // the ink would otherwise leave a grey, not dark, outline.
  around = clamp(2.0 * around, 0.0, 1.0);
  float a_text = u_colour.a * coverage;
  float a_halo = u_halo.a * around * (1.0 - a_text);
  float a = a_text + a_halo;
  vec3 rgb = a > 0.0 ? (u_colour.rgb * a_text + u_halo.rgb * a_halo) / a : vec3(0.0);
  o_colour = vec4(rgb, a);
}
