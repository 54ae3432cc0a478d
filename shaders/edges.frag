#version 320 es
// Edge enhancement (global features), image space over the G-buffer:
//  - silhouettes: a neighbour in the 3x3 window lies farther, by more than a
//    threshold relative to its depth, than the surface through the centre and
//    the opposite neighbour predicts (so slopes and plains, whose depth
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
uniform int u_silhouette_step;         // window spacing, whole pixels
uniform bool u_ridges;
uniform float u_ridge_threshold;
uniform vec3 u_ridge_colour;
uniform vec3 u_valley_colour;
uniform int u_ridge_step;
uniform bool u_contours;
uniform float u_contour_threshold;
uniform vec3 u_contour_colour;
uniform int u_contour_step;
uniform float u_opacity;
uniform float u_fade_distance_m;

layout(location = 0) out vec4 o_colour;

// Reads at whole-pixel offsets: with the steps compiled in (fused), the
// silhouette window's four axis neighbours are the ridge estimate's too and are
// fetched once.
vec4 position_at(ivec2 offset) { return NEIGHBOUR(u_position, offset); }
vec4 normal_at(ivec2 offset) { return NEIGHBOUR(u_normal, offset); }

void main() {
  vec3 base = texelFetch(u_colour, ivec2(gl_FragCoord.xy), 0).rgb;
  float layer = layer_here();
  vec4 centre = OWN(u_position);
  // Sky pixels hold kSkyDepth (the renderer clears the position target so):
  // one fetch answers both "how far" and "is it surface".
  float centre_depth = centre.w;
  vec3 colour = base;
#ifdef SVS_FORWARD_TARGETS
  // The forward frame draws the edges after the aerial perspective and fog:
  // an edge is hazed as much as the surface under it (mix(colour, e, a) hazed
  // is mix(hazed colour, e, a * t) with t its transmittance, to first order).
  float opacity = u_opacity * forward_transmittance();
#else
  float opacity = u_opacity;
#endif
  bool applies = is_surface(layer) && layer_enabled(layer, u_layers);

  if (u_silhouettes) {
    // The nearer side of a jump draws the line: a pixel is on the silhouette
    // when a neighbour is much farther (or sky) than the surface through the
    // centre and the opposite neighbour puts it. On a plane the inverse depth
    // is affine in the image, so the opposite side predicts 1/d = 2/d_c - 1/d_opp:
    // a flat sea or plain seen at a grazing angle (depth growing fast towards
    // the horizon) is no silhouette, a ridge against what lies behind it is.
    float w_centre = 1.0 / centre_depth;
    bool jump = false;
    for (int i = 0; i < 4; ++i) {  // the four opposite pairs of the 3x3 window
      ivec2 o = (i == 0 ? ivec2(1, 0) : (i == 1 ? ivec2(0, 1) : (i == 2 ? ivec2(1, 1) : ivec2(1, -1)))) * u_silhouette_step;
      float w_a = 1.0 / position_at(o).w, w_b = 1.0 / position_at(-o).w;
      // d_a > (1 + threshold) d_predicted, in inverse depths (no division by a
      // prediction that passes infinity: a plane reaching the horizon).
      jump = jump || w_a * (1.0 + u_silhouette_threshold) < 2.0 * w_centre - w_b ||
             w_b * (1.0 + u_silhouette_threshold) < 2.0 * w_centre - w_a;
    }
    if (applies && jump) {
      float fade = 1.0 - smoothstep(0.5 * u_fade_distance_m, u_fade_distance_m, centre_depth);
      colour = mix(colour, u_silhouette_colour, opacity * max(fade, 0.35));
    }
  }

  if (applies && (u_ridges || u_contours)) {
    float fade = 1.0 - smoothstep(0.5 * u_fade_distance_m, u_fade_distance_m, centre_depth);
    if (u_ridges) {
      // Curvature estimate across the window: sum over both image axes of
      // (n+ - n-)·(p+ - p-) / |p+ - p-|: > 0 convex (ridge), < 0 concave (valley).
      float curvature = 0.0;
      for (int axis = 0; axis < 2; ++axis) {
        ivec2 d = (axis == 0 ? ivec2(1, 0) : ivec2(0, 1)) * u_ridge_step;
        vec4 np = normal_at(d), nm = normal_at(-d);
        vec4 pp = position_at(d), pm = position_at(-d);
        if (pp.w < kSkyDepth && pm.w < kSkyDepth) {
          vec3 dp = pp.xyz - pm.xyz;
          curvature += dot(np.xyz - nm.xyz, dp) * inversesqrt(max(dot(dp, dp), 1e-6));
        }
      }
      if (curvature > u_ridge_threshold) {
        colour = mix(colour, u_ridge_colour, opacity * fade * smoothstep(u_ridge_threshold, 2.0 * u_ridge_threshold, curvature));
      } else if (curvature < -u_ridge_threshold) {
        colour = mix(colour, u_valley_colour, opacity * fade * smoothstep(u_ridge_threshold, 2.0 * u_ridge_threshold, -curvature));
      }
    }
    if (u_contours) {
      float ndotv = OWN(u_normal).w;
      float lowest = 1.0;
      for (int y = -1; y <= 1; ++y) {
        for (int x = -1; x <= 1; ++x) {
          if (x == 0 && y == 0) continue;
          vec4 nb = normal_at(ivec2(x, y) * u_contour_step);
          if (dot(nb.xyz, nb.xyz) > 0.25) lowest = min(lowest, nb.w);  // sky normals are cleared to 0
        }
      }
      if (ndotv < u_contour_threshold && ndotv <= lowest + 0.002) {
        colour = mix(colour, u_contour_colour, opacity * fade);
      }
    }
  }
  o_colour = vec4(colour, 1.0);
}
