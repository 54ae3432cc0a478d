// G-buffer layout (display/src/gbuffer.h is the C++ side):
//   u_albedo   RGBA8   rgb albedo (colouring applied), a = layer id / 255
//   u_normal   RGBA16F xyz unit normal (scene ENU), w = n·v (towards the eye)
//   u_position RGBA32F xyz position relative to the eye (scene ENU, metres), w = linear view depth
//                      (kSkyDepth where nothing was drawn)
//   u_material RGBA8   r = ambient occlusion, g = sun visibility, b = void flag (interpolated: > 0.5),
//                      a = 1 on terrain, 0.5 on the sea beyond the terrain (common/sea.glsl), 0 sky
//   u_geo      RG32F   latitude / longitude offset from the scene origin, degrees
//
// Where the G-buffer values come from (the frame: docs/performance.md "The frame"):
//   (default)            the deferred G-buffer above, a full-screen pass reading it;
//   SVS_FORWARD_FRAGMENT the terrain's (or the sky's) own fragment: the values are
//                        globals the generated shader fills before the passes run;
//   SVS_FORWARD_TARGETS  a full-screen pass over the forward frame's two targets:
//                        u_colour (rgb, a = layer id + 4 * void flag + 8 * beyond flag
//                        + 16 * transmittance x 15, / 255) and
//                        u_surface RGBA32F (n.x, n.y, n.v, linear view depth); the
//                        position is rebuilt from the depth and the pixel's view ray.

// Linear depth the renderer clears the position target to: sky is "infinitely" far.
const float kSkyDepth = 1.0e9;

const float kLayerSky = 0.0;
const float kLayerTerrain = 1.0;
const float kLayerWater = 2.0;
const float kLayerData = 3.0;

// GLSL ES has no token pasting: in the forward modes the G-buffer names are
// constants that select a value, and the selection folds away when inlined.
#if defined(SVS_FORWARD_FRAGMENT)
const int u_albedo = 0, u_normal = 1, u_position = 2, u_material = 3, u_geo = 4;
vec4 u_albedo_own, u_normal_own, u_position_own, u_material_own, u_geo_own;
float fw_transmittance = 1.0;  // what reaches the eye of the surface's colour (aerial perspective, fog)
vec2 v_uv;  // the pixel's place in the scene, [0, 1] (set from gl_FragCoord first)
vec4 fw_own(int s) {
  return s == 0 ? u_albedo_own : (s == 1 ? u_normal_own : (s == 2 ? u_position_own : (s == 3 ? u_material_own : u_geo_own)));
}
#define OWN(s) fw_own(s)
// The pixel's unit view ray (scene ENU), set once by the generated main():
// the terrain's from its own position, the sky's and the sea's from the far
// plane's point interpolated by fullscreen_far.vert (no matrix per pixel).
vec3 fw_ray;
#define VIEW_RAY(uv) fw_ray
// No NEIGHBOUR: a pass that reads around its pixel cannot run in the terrain's fragment.
#define layer_here() floor(u_albedo_own.a * 255.0 + 0.5)
#elif defined(SVS_FORWARD_TARGETS)
const int u_albedo = 0, u_normal = 1, u_position = 2;  // no material or geo: a pass reading them is not for here
uniform sampler2D u_surface;
uniform vec3 u_ray_origin;  // view ray scaled to unit view depth at v_uv = (0, 0)...
uniform vec3 u_ray_du;      // ...and its change across the image: ray(uv) = o + u du + v dv
uniform vec3 u_ray_dv;
vec4 fw_at(int s, vec2 uv) {
  if (s == 0) return texture(u_colour, uv);
  vec4 t = texture(u_surface, uv);
  if (s == 2) return t.w < kSkyDepth ? vec4(t.w * (u_ray_origin + uv.x * u_ray_du + uv.y * u_ray_dv), t.w) : vec4(0.0, 0.0, 0.0, t.w);
  // Surfaces face up: n.z from the two stored components.
  return t.w < kSkyDepth ? vec4(t.xy, sqrt(max(1.0 - dot(t.xy, t.xy), 0.0)), t.z) : vec4(0.0);
}
#define OWN(s) fw_at(s, v_uv)
#define NEIGHBOUR(s, offset) fw_at(s, v_uv + vec2(offset) * u_texel)
#define layer_here() mod(floor(texture(u_colour, v_uv).a * 255.0 + 0.5), 4.0)
// The colour's alpha byte: layer id (bits 0-1), void flag (bit 2), beyond flag (bit 3), transmittance x 15 (bits 4-7).
float forward_transmittance() { return floor(floor(texture(u_colour, v_uv).a * 255.0 + 0.5) / 16.0) / 15.0; }
#else
uniform sampler2D u_albedo;
uniform sampler2D u_normal;
uniform sampler2D u_position;
uniform sampler2D u_material;
uniform sampler2D u_geo;

float layer_at(vec2 uv) { return floor(texture(u_albedo, uv).a * 255.0 + 0.5); }
// The fragment's own G-buffer texel, and one whole pixels away (clamped at the
// image's edge). Macros, expanded where the pass has declared v_uv and u_texel.
// On llvmpipe texture() with nearest filtering and clamp-to-edge is cheaper
// than texelFetch, which checks its bounds per lane (docs/performance.md).
#define OWN(s) texture(s, v_uv)
#define NEIGHBOUR(s, offset) texture(s, v_uv + vec2(offset) * u_texel)
#define layer_here() floor(OWN(u_albedo).a * 255.0 + 0.5)
#endif
#if !defined(SVS_FORWARD_FRAGMENT)
// The pixel's unit view ray through uv from the inverse view-projection
// (rotation only: the eye at the origin), which the pass declares.
vec3 ray_through(mat4 inverse_view_projection, vec2 uv) {
  vec4 far_point = inverse_view_projection * vec4(uv * 2.0 - 1.0, 1.0, 1.0);
  return normalize(far_point.xyz / far_point.w);
}
#define VIEW_RAY(uv) ray_through(u_inverse_view_projection, uv)
#endif
bool is_surface(float layer) { return layer == kLayerTerrain || layer == kLayerWater; }
// Per-layer switch: bit i of mask set = the pass applies to layer i.
bool layer_enabled(float layer, int mask) { return ((mask >> int(layer)) & 1) != 0; }
