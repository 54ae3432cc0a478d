#version 320 es
// The deferred frame's sea (common/sea.glsl): a far-plane triangle under the
// depth test after the terrain writes the sea's G-buffer values where no
// terrain was drawn and the view ray meets the sea; the sky stays elsewhere.
precision highp float;

uniform mat4 u_inverse_view_projection;
uniform vec2 u_texel;

#include "common/hypsometric.glsl"
#include "common/sea.glsl"

layout(location = 0) out vec4 o_albedo;
layout(location = 1) out vec4 o_normal;
layout(location = 2) out vec4 o_position;
layout(location = 3) out vec4 o_material;
layout(location = 4) out vec2 o_geo;

void main() {
  SeaPoint p;
  if (!sea_point(sea_view_ray(gl_FragCoord.xy * u_texel), p)) discard;
  o_albedo = vec4(kWater, 2.0 / 255.0);  // layer id: water (common/gbuffer.glsl)
  o_normal = vec4(p.normal, p.n_dot_v);
  o_position = vec4(p.eye_relative, p.view_depth);
  o_material = vec4(1.0, 1.0, 0.0, 0.5);  // open to the sky, sunlit, no void; a = 0.5: beyond the terrain (common/gbuffer.glsl)
  o_geo = p.geo_deg;
}
