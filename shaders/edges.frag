#version 320 es
// Edge enhancement (global features), image space over the G-buffer:
//  - silhouettes: the linear depth jumps within a 3x3 window by more than a
//    threshold relative to the centre depth (so distant slopes, whose depth
//    changes fast per pixel, do not light up), and terrain/sky boundaries;
//  - ridges and valleys: normal variation across the window, signed by
//    convexity (normal change along the position change): ridges light, valleys dark;
//  - suggestive contours (DeCarlo et al. 2003, image-space form): local minima
//    of n·v below a threshold.
precision highp float;
// Samplers default to lowp in GLSL ES; Mesa then fetches in 16 bits, which overflows metres.
precision highp sampler2D;

#include "common/gbuffer.glsl"

in vec2 v_uv;
uniform sampler2D u_colour;
uniform vec2 u_texel;                  // 1 / viewport
uniform int u_layers;
uniform bool u_silhouettes;
uniform float u_silhouette_threshold;
uniform vec3 u_silhouette_colour;
uniform float u_silhouette_width_px;
uniform bool u_ridges;
uniform float u_ridge_threshold;
uniform vec3 u_ridge_colour;
uniform vec3 u_valley_colour;
uniform float u_ridge_width_px;
uniform bool u_contours;
uniform float u_contour_threshold;
uniform vec3 u_contour_colour;
uniform float u_contour_width_px;
uniform float u_opacity;
uniform float u_fade_distance_m;

layout(location = 0) out vec4 o_colour;

// Sky pixels hold kSkyDepth (the renderer clears the position target so):
// one fetch answers both "how far" and "is it surface".
float depth_at(vec2 uv) { return texture(u_position, uv).w; }

void main() {
  vec3 base = texelFetch(u_colour, ivec2(gl_FragCoord.xy), 0).rgb;
  float layer = layer_at(v_uv);
  float centre_depth = depth_at(v_uv);
  vec3 colour = base;

  if (u_silhouettes) {
    // The nearer side of a jump draws the line: a pixel is on the silhouette
    // when a neighbour is much farther (or sky) than it is.
    float jump = 0.0;
    for (int y = -1; y <= 1; ++y) {
      for (int x = -1; x <= 1; ++x) {
        vec2 uv = v_uv + vec2(x, y) * u_texel * u_silhouette_width_px;
        jump = max(jump, (depth_at(uv) - centre_depth) / centre_depth);
      }
    }
    if (is_surface(layer) && layer_enabled(layer, u_layers) && jump > u_silhouette_threshold) {
      float fade = 1.0 - smoothstep(0.5 * u_fade_distance_m, u_fade_distance_m, centre_depth);
      colour = mix(colour, u_silhouette_colour, u_opacity * max(fade, 0.35));
    }
  }

  if (is_surface(layer) && layer_enabled(layer, u_layers) && (u_ridges || u_contours)) {
    float fade = 1.0 - smoothstep(0.5 * u_fade_distance_m, u_fade_distance_m, centre_depth);
    vec3 n = texture(u_normal, v_uv).xyz;
    vec3 p = texture(u_position, v_uv).xyz;
    if (u_ridges) {
      // Curvature estimate across the window: sum over both image axes of
      // (n+ - n-)·(p+ - p-) / |p+ - p-|: > 0 convex (ridge), < 0 concave (valley).
      float curvature = 0.0;
      float w = u_ridge_width_px;
      for (int axis = 0; axis < 2; ++axis) {
        vec2 d = (axis == 0 ? vec2(u_texel.x, 0.0) : vec2(0.0, u_texel.y)) * w;
        vec4 np = texture(u_normal, v_uv + d), nm = texture(u_normal, v_uv - d);
        vec4 pp = texture(u_position, v_uv + d), pm = texture(u_position, v_uv - d);
        if (pp.w < kSkyDepth && pm.w < kSkyDepth) {
          vec3 dp = pp.xyz - pm.xyz;
          curvature += dot(np.xyz - nm.xyz, dp) / max(length(dp), 1e-3);
        }
      }
      if (curvature > u_ridge_threshold) {
        colour = mix(colour, u_ridge_colour, u_opacity * fade * smoothstep(u_ridge_threshold, 2.0 * u_ridge_threshold, curvature));
      } else if (curvature < -u_ridge_threshold) {
        colour = mix(colour, u_valley_colour, u_opacity * fade * smoothstep(u_ridge_threshold, 2.0 * u_ridge_threshold, -curvature));
      }
    }
    if (u_contours) {
      float ndotv = texture(u_normal, v_uv).w;
      float lowest = 1.0;
      for (int y = -1; y <= 1; ++y) {
        for (int x = -1; x <= 1; ++x) {
          if (x == 0 && y == 0) continue;
          vec2 uv = v_uv + vec2(x, y) * u_texel * u_contour_width_px;
          vec4 nb = texture(u_normal, uv);
          if (dot(nb.xyz, nb.xyz) > 0.25) lowest = min(lowest, nb.w);  // sky normals are cleared to 0
        }
      }
      if (ndotv < u_contour_threshold && ndotv <= lowest + 0.002) {
        colour = mix(colour, u_contour_colour, u_opacity * fade);
      }
    }
  }
  o_colour = vec4(colour, 1.0);
}
