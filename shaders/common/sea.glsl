// The sea where no terrain was drawn: the sea-level surface (a sphere of the
// local radius of curvature, level with the geoid under the aircraft) met along
// the pixel's view ray. Its horizon sits at the dip angle of the eye's height
// (geometric, no refraction), beyond the mesh's edge and beyond every DEM,
// and the ground under the nose is never a hole. The surface is terrain the
// display does not have: its pixels carry the beyond flag, so the view's
// coverage (svs/display/terrain_coverage.h) annunciates TERRAIN PARTIAL.
// Values from display/src/sea_surface.cpp; needs kWater (common/hypsometric.glsl)
// and u_inverse_view_projection declared before it.

uniform bool u_sea_on;                  // off where no terrain may be drawn
uniform vec3 u_sea_up;                  // unit, from the sphere's centre through the eye (scene ENU)
uniform float u_sea_centre_distance_m;  // the eye's distance from the centre, R + h
uniform float u_sea_dip_s;              // h (2R + h) / (R + h)^2: dot(ray, up)^2 of the horizon ray
uniform vec3 u_sea_view_forward;        // camera forward, scene ENU (the linear depth)
uniform vec2 u_sea_geo_eye_deg;         // the eye's latitude / longitude offset from the scene origin
uniform mat2 u_sea_geo_per_m;           // d(lat, lon) / d(east, north) at the eye, degrees per metre

struct SeaPoint {
  vec3 eye_relative;  // scene ENU, metres
  vec3 normal;
  float view_depth;
  float n_dot_v;
  vec2 geo_deg;       // first order about the eye: the geo grid on the sea only
};

vec3 sea_view_ray(vec2 uv) {
#if defined(SVS_FORWARD_FRAGMENT)
  return fw_ray;  // common/gbuffer.glsl: set once per pixel
#else
  vec4 far_point = u_inverse_view_projection * vec4(uv * 2.0 - 1.0, 1.0, 1.0);
  return normalize(far_point.xyz / far_point.w);
#endif
}

// The near intersection of the ray with the sphere, in the form that keeps
// float precision at the horizon: t = (R + h) s / (sqrt(mu^2 - s) - mu).
bool sea_point(vec3 ray, out SeaPoint p) {
  float mu = dot(ray, u_sea_up);
  float disc = mu * mu - u_sea_dip_s;
  if (!u_sea_on || mu >= 0.0 || disc < 0.0) return false;
  float t = u_sea_centre_distance_m * u_sea_dip_s / (sqrt(disc) - mu);
  p.eye_relative = t * ray;
  p.normal = normalize(u_sea_up + ray * (t / u_sea_centre_distance_m));
  p.view_depth = t * dot(ray, u_sea_view_forward);
  p.n_dot_v = -dot(p.normal, ray);
  p.geo_deg = u_sea_geo_eye_deg + u_sea_geo_per_m * p.eye_relative.xy;
  return true;
}

#if defined(SVS_FORWARD_FRAGMENT)
// The forward frame draws the sky and the sea as two programs, each
// discarding the other's pixels first: on a SIMD rasteriser a branch runs both
// sides for every pixel of a block, and a block that discards all its pixels
// stops there, so each pixel pays for one of the two and only the blocks on
// the horizon pay for both (docs/performance.md).

// The sky's G-buffer values: constants, so the passes' surface code folds away.
void sky_own() {
  u_albedo_own = vec4(0.0);
  u_normal_own = vec4(0.0);
  u_position_own = vec4(0.0, 0.0, 0.0, kSkyDepth);
  u_material_own = vec4(0.0);
  u_geo_own = vec4(0.0);
}

bool is_sea_pixel() {
  SeaPoint p;
  return sea_point(sea_view_ray(v_uv), p);
}

// The sea's G-buffer values where the ray meets it (true).
bool sea_own() {
  SeaPoint p;
  if (!sea_point(sea_view_ray(v_uv), p)) return false;
  u_albedo_own = vec4(kWater, kLayerWater / 255.0);
  u_normal_own = vec4(p.normal, p.n_dot_v);
  u_position_own = vec4(p.eye_relative, p.view_depth);
  u_material_own = vec4(1.0, 1.0, 0.0, 1.0);  // open to the sky, sunlit, no void (the beyond bit is the caller's)
  u_geo_own = vec4(p.geo_deg, 0.0, 0.0);
  return true;
}
#endif
